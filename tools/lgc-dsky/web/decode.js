// The DSKY's display decoded from the words the computer drove (lcmtypes/dsky_display_t.lcm):
// channel 10's relay words, by relay-word select, and channel 11. The page shows this decoding,
// not the bench's strings; it only checks itself against them (dsky.js, window.dsky.check).
//
// A relay word: bits 15-12 the row, bit 11 a sign (or flag) relay, bits 10-6 the left digit,
// bits 5-1 the right one, in the DSKY's 5-bit digit codes.
"use strict";

const DIGIT_CODES = { 0: " ", 21: "0", 3: "1", 25: "2", 27: "3", 15: "4", 30: "5", 28: "6", 19: "7", 29: "8", 31: "9" };

// Which digit each row's left (bits 10-6) and right (bits 5-1) half drive, and its sign relay.
const ROWS = {
  11: { left: ["prog", 0], right: ["prog", 1] },
  10: { left: ["verb", 0], right: ["verb", 1] },
  9: { left: ["noun", 0], right: ["noun", 1] },
  8: { right: ["r1", 0] },
  7: { left: ["r1", 1], right: ["r1", 2], sign: ["r1", "+"] },
  6: { left: ["r1", 3], right: ["r1", 4], sign: ["r1", "-"] },
  5: { left: ["r2", 0], right: ["r2", 1], sign: ["r2", "+"] },
  4: { left: ["r2", 2], right: ["r2", 3], sign: ["r2", "-"] },
  3: { left: ["r2", 4], right: ["r3", 0] },
  2: { left: ["r3", 1], right: ["r3", 2], sign: ["r3", "+"] },
  1: { left: ["r3", 3], right: ["r3", 4], sign: ["r3", "-"] },
};

// Row 12's indicator bits (bit n is 1 << (n - 1)); bit 7 drives nothing on the LM's DSKY.
const ROW12 = { prio_disp: 1, no_dap: 2, vel: 3, no_att: 4, alt: 5, gimbal_lock: 6, tracker: 8, prog_lamp: 9 };
const CH11 = { comp_acty: 2, uplink_acty: 3, temp: 4, key_rel: 5, flash: 6, opr_err: 7 };

function bit(word, n) {
  return ((word >> (n - 1)) & 1) === 1;
}

// -> {prog, verb, noun, r1, r2, r3 (sign + 5 digits), lamps..., bad_codes}. A 5-bit code that is
// no digit is '?' (as the bus adapter decodes it, lgc/io/dsky_relay.hpp), drawn as a broken digit
// and counted in bad_codes.
function decodeDisplay(relay, ch11) {
  const d = { prog: ["", ""], verb: ["", ""], noun: ["", ""], r1: [], r2: [], r3: [], bad_codes: 0 };
  const signs = { r1: { "+": false, "-": false }, r2: { "+": false, "-": false }, r3: { "+": false, "-": false } };
  const digit = (code) => {
    if (code in DIGIT_CODES) return DIGIT_CODES[code];
    d.bad_codes++;
    return "?";
  };
  for (let row = 1; row <= 11; row++) {
    const w = relay[row - 1] & 0x7fff;
    const layout = ROWS[row];
    // Zero: never written since power-up (blank). Any other select than its own row breaks the
    // contract: shown blank, counted.
    const valid = (w >> 11) === row;
    if (!valid && w !== 0) d.bad_codes++;
    const left = valid ? (w >> 5) & 31 : 0;
    const right = valid ? w & 31 : 0;
    if (layout.left) d[layout.left[0]][layout.left[1]] = digit(left);
    if (layout.right) d[layout.right[0]][layout.right[1]] = digit(right);
    if (layout.sign) signs[layout.sign[0]][layout.sign[1]] = valid && bit(w, 11);
  }
  for (const r of ["r1", "r2", "r3"]) {
    const s = signs[r];
    const sign = s["+"] && !s["-"] ? "+" : s["-"] && !s["+"] ? "-" : " ";
    d[r] = sign + d[r].join("");
  }
  for (const k of ["prog", "verb", "noun"]) d[k] = d[k].join("");
  const w12 = relay[11] & 0x7fff;
  const row12 = (w12 >> 11) === 12;
  for (const [name, n] of Object.entries(ROW12)) d[name] = row12 && bit(w12, n);
  for (const [name, n] of Object.entries(CH11)) d[name] = bit(ch11, n);
  return d;
}

if (typeof module !== "undefined") module.exports = { decodeDisplay, DIGIT_CODES };
