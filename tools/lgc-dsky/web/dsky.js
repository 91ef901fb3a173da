// The browser DSKY: renders what decode.js reads from the computer's words and sends the keys.
// window.dsky is for tests and the curious: check (the page's decoding against the bench's
// strings on every message), sent and refused counts, the last status.
"use strict";

// Seven segments a-g (a top, b upper right, c lower right, d bottom, e lower left, f upper left,
// g middle) in a 30 x 46 box, slanted a little as the DSKY's electroluminescent digits are not:
// upright, like them.
const SEGS = {
  a: "6,2 24,2 20,6 10,6", b: "25,3 25,21 21,19 21,7", c: "25,25 25,43 21,39 21,27",
  d: "6,44 24,44 20,40 10,40", e: "5,25 9,27 9,39 5,43", f: "5,3 9,7 9,19 5,21", g: "6,23 10,21 20,21 24,23 20,25 10,25",
};
const LIT = { "0": "abcdef", "1": "bc", "2": "abdeg", "3": "abcdg", "4": "bcfg", "5": "acdfg", "6": "acdefg",
              "7": "abc", "8": "abcdefg", "9": "abcdfg", " ": "", "?": "adg" };
const NS = "http://www.w3.org/2000/svg";

function makeDigit(sign) {
  const svg = document.createElementNS(NS, "svg");
  svg.setAttribute("viewBox", "0 0 30 46");
  svg.classList.add(sign ? "sign" : "digit");
  const parts = sign ? { h: "3,21 27,21 27,25 3,25", v: "13,11 17,11 17,35 13,35" } : SEGS;
  for (const [name, pts] of Object.entries(parts)) {
    const p = document.createElementNS(NS, "polygon");
    p.setAttribute("points", pts);
    p.classList.add("seg");
    p.dataset.seg = name;
    svg.appendChild(p);
  }
  return svg;
}

function setDigit(svg, ch) {
  const lit = svg.classList.contains("sign") ? (ch === "+" ? "hv" : ch === "-" ? "h" : "") : LIT[ch] ?? "";
  for (const p of svg.children) p.classList.toggle("on", lit.includes(p.dataset.seg));
}

const fields = {};
for (const [id, n, sign] of [["prog", 2, false], ["verb", 2, false], ["noun", 2, false],
                             ["r1", 5, true], ["r2", 5, true], ["r3", 5, true]]) {
  const el = document.getElementById(id);
  const cells = [];
  if (sign) cells.push(el.appendChild(makeDigit(true)));
  for (let i = 0; i < n; i++) cells.push(el.appendChild(makeDigit(false)));
  fields[id] = { el, cells };
}
const LAMPS = ["comp_acty", "uplink_acty", "temp", "key_rel", "opr_err", "prog_lamp", "restart", "stby", "gimbal_lock",
               "no_att", "tracker", "alt", "vel", "prio_disp", "no_dap"];
// Strings and lamps the bench decodes too: the page's own decoding must give the same.
const CHECKED = ["prog", "verb", "noun", "r1", "r2", "r3", "flash", "uplink_acty", "temp", "key_rel",
                 "opr_err", "prog_lamp", "gimbal_lock", "no_att", "tracker", "alt", "vel"];

const dsky = { check: { compared: 0, mismatches: 0, bad_codes: 0, first_mismatch: null }, sent: 0, refused: [],
               status: null, display: null, t_s: null };
window.dsky = dsky;

function render(msg) {
  const d = decodeDisplay(msg.relay, msg.ch11);
  // RESTART and STBY come from no word the computer writes (GOJAM and the standby switch light
  // them in the DSKY itself), and the bench lights COMP ACTY from the frame's Executive duty, not
  // from channel 11 bit 2 (lgc/io/bus_adapter.cpp): for these three the bench's lamps are the
  // only source.
  d.restart = msg.decoded.restart;
  d.stby = msg.decoded.stby;
  d.comp_acty = msg.decoded.comp_acty;
  for (const id of ["prog", "verb", "noun", "r1", "r2", "r3"]) {
    const chars = [...d[id]];
    fields[id].cells.forEach((svg, i) => setDigit(svg, chars[i] ?? " "));
  }
  for (const id of ["verb", "noun"]) fields[id].el.classList.toggle("flashing", d.flash);
  for (const name of LAMPS) {
    const el = document.getElementById("l-" + name);
    if (el) el.classList.toggle("on", !!d[name]);
  }
  dsky.check.compared++;
  dsky.check.bad_codes += d.bad_codes;
  const diff = CHECKED.filter((k) => d[k] !== msg.decoded[k]);
  if (diff.length) {
    dsky.check.mismatches++;
    if (!dsky.check.first_mismatch)
      dsky.check.first_mismatch = { frame: msg.frame, fields: diff.map((k) => [k, d[k], msg.decoded[k]]) };
  }
  dsky.display = d;
  dsky.t_s = msg.t_ns / 1e9;
}

const statusEl = document.getElementById("status");
function showStatus(extra) {
  const s = dsky.status;
  let line = s ? `${s.mode} ${s.source}${s.run ? " run " + s.run : ""}${s.keys ? "" : " (read-only)"}` : "";
  if (s && s.done) line += " - replay ended";
  if (dsky.t_s !== null) line += `   t = ${dsky.t_s.toFixed(2)} s`;
  if (dsky.check.mismatches) line += `\ndecoding disagrees with the bench on ${dsky.check.mismatches} messages`;
  if (extra) line += "\n" + extra;
  statusEl.textContent = line;
  statusEl.classList.toggle("bad", !!extra || dsky.check.mismatches > 0);
}

let ws = null;
function connect() {
  ws = new WebSocket(`ws://${location.host}/ws`);
  ws.onmessage = (ev) => {
    const msg = JSON.parse(ev.data);
    if (msg.type === "display") {
      render(msg);
      showStatus();
    } else if (msg.type === "status") {
      dsky.status = msg;
      showStatus();
    } else if (msg.type === "refused") {
      dsky.refused.push(msg);
      showStatus("refused: " + msg.reason);
    } else if (msg.type === "sent") {
      dsky.sent++;
    }
  };
  ws.onclose = () => {
    showStatus("server gone: reconnecting");
    setTimeout(connect, 1000);
  };
}
connect();

function send(obj) {
  if (ws && ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify(obj));
}
const buttons = {};
for (const b of document.querySelectorAll("#keys button")) buttons[b.dataset.key] = b;
function flashButton(name) {
  const b = buttons[name];
  b.classList.add("down");
  setTimeout(() => b.classList.remove("down"), 120);
}
let proDown = false;
function pro(down) {
  if (down === proDown) return;
  proDown = down;
  buttons.PRO.classList.toggle("down", down);
  send({ type: "pro", down });
}
function press(name) {
  if (name === "PRO") return;
  flashButton(name);
  send({ type: "key", key: name });
}
dsky.press = press;
dsky.pro = pro;

for (const [name, b] of Object.entries(buttons)) {
  if (name === "PRO") {
    b.addEventListener("pointerdown", (e) => { e.preventDefault(); pro(true); });
    for (const ev of ["pointerup", "pointerleave", "pointercancel"]) b.addEventListener(ev, () => pro(false));
  } else {
    b.addEventListener("pointerdown", (e) => { e.preventDefault(); press(name); });
  }
}
const KEYBOARD = { v: "VERB", n: "NOUN", "+": "+", "-": "-", Enter: "ENTR", c: "CLR", r: "RSET", k: "KEY REL" };
document.addEventListener("keydown", (e) => {
  if (e.ctrlKey || e.altKey || e.metaKey) return;
  const k = e.key.length === 1 ? e.key.toLowerCase() : e.key;
  if (k === "p") {
    if (!e.repeat) pro(true);
  } else if (!e.repeat && /^[0-9]$/.test(k)) {
    press(k);
  } else if (!e.repeat && KEYBOARD[k]) {
    press(KEYBOARD[k]);
  } else {
    return;
  }
  e.preventDefault();
});
document.addEventListener("keyup", (e) => {
  if (e.key.toLowerCase() === "p") pro(false);
});
window.addEventListener("blur", () => pro(false));
document.getElementById("dsky").focus();
