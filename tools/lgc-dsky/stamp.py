"""The bench's udpm stamp (sim/core/bus_stamp.hpp), read and written from Python.

A framed (udpm) bench bus appends 32 bytes after every LCM payload it sends, big-endian:
run_id u64, frame i64, node u16, publisher u16, seq u32, crc u32 (CRC-32 IEEE of the payload,
zlib's), magic "LGCB". LCM decoders ignore it, so the display decodes with or without it; the
DSKY server reads it for the run's identity and stamps its key messages with the same run id.
"""
import struct
import zlib

SIZE = 32
MAGIC = 0x4C474342  # "LGCB"
CONTROL = 0xFFFF
# The publisher index a process outside the lockstep puts in its stamp (bus::kExternalPublisher,
# docs/lgc-dsky.md, "Joining a live run"): no component has it; a bench that accepts the channel
# holds the message for its gateway, any other process of the run ignores it.
EXTERNAL = 0xFFFE
_FMT = ">QqHHIII"


class Stamp:
    __slots__ = ("run_id", "frame", "node", "publisher", "seq", "crc")

    def __init__(self, run_id=0, frame=0, node=0, publisher=0, seq=0, crc=0):
        self.run_id, self.frame, self.node = run_id, frame, node
        self.publisher, self.seq, self.crc = publisher, seq, crc


class Corrupt(ValueError):
    pass


def split(data):
    """(payload, Stamp or None: a datagram from outside the bench, lcm-logplayer's say).
    Raises Corrupt when the stamp is there and the payload's CRC is not its own."""
    if len(data) < SIZE:
        return data, None
    run_id, frame, node, publisher, seq, crc, magic = struct.unpack(_FMT, data[-SIZE:])
    if magic != MAGIC:
        return data, None
    payload = data[:-SIZE]
    if zlib.crc32(payload) & 0xFFFFFFFF != crc:
        raise Corrupt(f"CRC-32 {zlib.crc32(payload) & 0xFFFFFFFF:08x}, stamp says {crc:08x}")
    return payload, Stamp(run_id, frame, node, publisher, seq, crc)


def append(payload, s):
    crc = zlib.crc32(payload) & 0xFFFFFFFF
    return payload + struct.pack(_FMT, s.run_id, s.frame, s.node, s.publisher, s.seq, crc, MAGIC)
