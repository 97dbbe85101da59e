#!/usr/bin/env python3
"""Writes the seeds of fuzz_rosbridge_cbor (corpus/rosbridge_cbor/*.seed): rosbridge binary frames
as rosbridge_server sends them with compression "cbor" (numeric arrays as RFC 8746 typed arrays),
each behind a 2-byte little-endian length, as the harness reads its input. A small CBOR encoder of
its own: no Python package needed."""
import os
import struct
import sys


def head(major, n):
    if n < 24:
        return bytes([major << 5 | n])
    for code, fmt in ((24, "B"), (25, ">H"), (26, ">I"), (27, ">Q")):
        if n < 1 << (8 * struct.calcsize(fmt)):
            return bytes([major << 5 | code]) + struct.pack(fmt, n)
    raise ValueError(n)


class Tagged:
    def __init__(self, tag, value):
        self.tag, self.value = tag, value


def enc(v):
    if v is None:
        return b"\xf6"
    if isinstance(v, bool):
        return b"\xf5" if v else b"\xf4"
    if isinstance(v, int):
        return head(0, v) if v >= 0 else head(1, -1 - v)
    if isinstance(v, float):
        return b"\xfb" + struct.pack(">d", v)
    if isinstance(v, str):
        b = v.encode()
        return head(3, len(b)) + b
    if isinstance(v, bytes):
        return head(2, len(v)) + v
    if isinstance(v, Tagged):
        return head(6, v.tag) + enc(v.value)
    if isinstance(v, list):
        return head(4, len(v)) + b"".join(enc(x) for x in v)
    if isinstance(v, dict):
        return head(5, len(v)) + b"".join(enc(k) + enc(x) for k, x in v.items())
    raise TypeError(v)


def frames(*docs):
    out = b""
    for d in docs:
        b = enc(d)
        out += struct.pack("<H", len(b)) + b
    return out


def stamp(s, ros2):
    return {"sec": s, "nanosec": 0} if ros2 else {"secs": s, "nsecs": 0}


def stream(ros2):
    tf = {"op": "publish", "topic": "/tf", "msg": {"transforms": [
        {"header": {"stamp": stamp(1, ros2), "frame_id": "odom"}, "child_frame_id": "base_link",
         "transform": {"translation": {"x": 0.5, "y": 0.0, "z": 0.0},
                       "rotation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}},
        {"header": {"stamp": stamp(3, ros2), "frame_id": "odom"}, "child_frame_id": "base_link",
         "transform": {"translation": {"x": 0.7, "y": 0.1, "z": 0.0},
                       "rotation": {"x": 0.0, "y": 0.0, "z": 0.1, "w": 0.995}}}]}}
    scan = {"op": "publish", "topic": "/scan", "msg": {
        "header": {"stamp": stamp(2, ros2), "frame_id": "base_link"},
        "angle_min": -1.0, "angle_max": 1.0, "angle_increment": 0.5, "range_min": 0.1,
        "range_max": 20.0,
        "ranges": Tagged(85, struct.pack("<5f", 1.0, 2.0, float("nan"), 3.5, 25.0)),
        "intensities": Tagged(85, b"")}}
    scan64 = dict(scan, msg=dict(scan["msg"], ranges=Tagged(86, struct.pack("<3d", 1, 2, 3))))
    return frames(tf, scan, scan64)


def grid():
    msg = {"header": {"stamp": stamp(1, False), "frame_id": "map"},
           "info": {"resolution": 0.05, "width": 4, "height": 2,
                    "origin": {"position": {"x": 0.0, "y": 0.0, "z": 0.0},
                               "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}},
           "data": Tagged(72, bytes([0, 100, 255, 156, 0, 0, 100, 0]))}
    return frames({"op": "publish", "topic": "/Edited_map", "msg": msg})


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "rosbridge_cbor")
    os.makedirs(out, exist_ok=True)
    for name, data in (("ros1-stream", stream(False)), ("ros2-stream", stream(True)),
                       ("edited-map", grid())):
        with open(os.path.join(out, name + ".seed"), "wb") as f:
            f.write(data)
    return 0


if __name__ == "__main__":
    sys.exit(main())
