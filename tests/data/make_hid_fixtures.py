#!/usr/bin/env python3
"""Writes the HID test fixtures from the formats alone, independently of the C++ code:
  tests/data/rift_turn.soshid       a capture (docs/hid-capture.md) of a Rift DK2 at rest for 1 s, then turning at
                                    0.5 rad/s about the vertical for 1 s; two 1 kHz samples per 0x0B report at 500 Hz
  tests/data/rift_truncated.soshid  the same, cut inside its last record
  tests/hmd/umockdev/rift_dk2.script  what umockdev's fake /dev/hidraw0 answers to reads: three 0x0B reports
Run from the repository root: python3 tests/data/make_hid_fixtures.py"""
import json
import struct

def pack21(values):
    bits = 0
    for v in values:
        bits = (bits << 21) | (v & 0x1FFFFF)
    return (bits << 1).to_bytes(8, "big")

def rift_report(count, timestamp_us, samples):
    r = bytearray(64)
    r[0] = 0x0B
    r[3] = len(samples)
    struct.pack_into("<HhI", r, 4, count & 0xFFFF, 2340, timestamp_us & 0xFFFFFFFF)
    for i, (accel, gyro) in enumerate(samples):
        r[12 + 16 * i:20 + 16 * i] = pack21([round(a / 1e-4) for a in accel])
        r[20 + 16 * i:28 + 16 * i] = pack21([round(g / 1e-4) for g in gyro])
    return bytes(r)

def record(kind, time_ns, payload=b""):
    return struct.pack("<BBHq", kind, 0, len(payload), time_ns) + payload

def capture():
    device = {"path": "/dev/hidraw0", "vendor_id": 0x2833, "product_id": 0x0021, "manufacturer": "Oculus VR, Inc.",
              "product": "Rift DK2", "serial": "FIXTURE1", "interface": 0, "usage_page": 0xFF00, "usage": 1}
    text = json.dumps(device).encode()
    out = bytearray(b"SOSVRHID" + struct.pack("<HI", 1, len(text)) + text)
    out += record(3, 0, bytes([0x11, 0, 0, 0x0B, 0x10, 0x27]))  # the keep-alive the host sent at open
    for k in range(1000):
        turning = k >= 500
        sample = ((0.0, 9.80665, 0.0), (0.0, 0.5 if turning else 0.0, 0.0))
        out += record(1, (2 * k + 2) * 1_000_000, rift_report(2 * k + 2, 1000 + 2000 * k, [sample, sample]))
    return bytes(out)

def umockdev_escape(data):
    # umockdev's script format: bytes below 32 as '^' + (b + 64), '^' itself as "^`", everything else verbatim.
    out = bytearray()
    for b in data:
        out += b"^`" if b == 94 else bytes([94, b + 64]) if b < 32 else bytes([b])
    return bytes(out)

def umockdev_script():
    # 100 ms between reports: umockdev hands a large read buffer every scripted byte already due, so reports must
    # not be due together (a real hidraw read returns one report, whatever the buffer).
    lines = []
    for k in range(3):
        sample = ((0.0, 9.80665, 0.0), (0.0, 0.5, -0.25))
        lines.append(b"r %d " % (0 if k == 0 else 100) + umockdev_escape(rift_report(2 * k + 2, 1000 + 2000 * k, [sample, sample])))
    return b"\n".join(lines) + b"\n"

data = capture()
open("tests/data/rift_turn.soshid", "wb").write(data)
open("tests/data/rift_truncated.soshid", "wb").write(data[:-30])
open("tests/hmd/umockdev/rift_dk2.script", "wb").write(umockdev_script())
