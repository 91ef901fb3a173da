"""The DSKY's 19 keys: their names on the page and their codes on the bus
(lcmtypes/dsky_keys_t.lcm: the keyboard's own 5-bit encoding; PRO is no code but a held discrete).
A frame from the page is validated here; anything else is refused with the reason, never sent."""
import json

CODES = {"0": 16, "1": 1, "2": 2, "3": 3, "4": 4, "5": 5, "6": 6, "7": 7, "8": 8, "9": 9,
         "VERB": 17, "RSET": 18, "KEY REL": 25, "+": 26, "-": 27, "ENTR": 28, "CLR": 30, "NOUN": 31}
PRO = "PRO"
NAMES = tuple(CODES) + (PRO,)
MAX_FRAME_BYTES = 256  # a key frame is ~40 bytes; anything far larger is not from the page


class Refused(ValueError):
    """A page frame that is not a key press; `kind` is the counter it goes to."""

    def __init__(self, kind, reason):
        super().__init__(reason)
        self.kind = kind


def parse(frame):
    """A page frame -> ("key", code) or ("pro", down). Raises Refused."""
    if isinstance(frame, (bytes, bytearray)):
        raise Refused("binary", "binary frame: the page sends JSON text frames")
    if len(frame) > MAX_FRAME_BYTES:
        raise Refused("oversized", f"frame of {len(frame)} bytes (at most {MAX_FRAME_BYTES})")
    try:
        msg = json.loads(frame)
    except ValueError as e:
        raise Refused("junk", f"not JSON: {e}") from None
    if not isinstance(msg, dict):
        raise Refused("junk", "not a JSON object")
    kind = msg.get("type")
    if kind == "key":
        name = msg.get("key")
        if not isinstance(name, str) or name not in CODES:
            if name == PRO:
                raise Refused("unknown_key", "PRO is not a key code: send {\"type\": \"pro\", \"down\": true|false}")
            raise Refused("unknown_key", f"unknown key {name!r} (keys: {', '.join(CODES)})")
        return "key", CODES[name]
    if kind == "pro":
        down = msg.get("down")
        if not isinstance(down, bool):
            raise Refused("junk", "pro needs \"down\": true or false")
        return "pro", down
    raise Refused("junk", f"unknown frame type {kind!r} (key, pro)")
