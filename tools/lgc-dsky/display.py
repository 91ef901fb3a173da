"""A dsky_display_t as the page receives it: the words (which the page decodes itself) and the
bench's decoded strings and lamps (which the page checks its decoding against)."""

FIELDS = ("prog", "verb", "noun", "r1", "r2", "r3", "flash", "comp_acty", "uplink_acty", "temp", "key_rel",
          "opr_err", "prog_lamp", "restart", "stby", "gimbal_lock", "no_att", "tracker", "alt", "vel")


def to_json(msg):
    out = {"type": "display", "t_ns": msg.t_ns, "frame": msg.frame, "relay": list(msg.relay), "ch11": msg.ch11}
    out["decoded"] = {f: getattr(msg, f) for f in FIELDS}
    return out
