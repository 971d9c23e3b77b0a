#!/usr/bin/env python3
"""Writes the seed corpora tests/fuzz/corpus/<target>/ (docs/RELIABILITY.md).

Everything is generated here or copied from the project's own files
(config/*.yaml, tests/data): nothing is downloaded. Re-run after changing a
target's input format; the output is deterministic.

    python3 tests/fuzz/make_corpus.py
"""
import gzip
import pathlib
import shutil
import struct
import zlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = ROOT / "tests" / "fuzz" / "corpus"


def write(target, name, data):
    d = OUT / target
    d.mkdir(parents=True, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    (d / name).write_bytes(data)


def copy(target, path):
    src = ROOT / path
    write(target, src.name, src.read_bytes())


# --- CAN -------------------------------------------------------------------
# can_estop_edge input: ops (tag % 4): 0 frame (selector, dlc, data), 1 step
# (dt byte), 2 reset, 3 topic (bit 0). Selector 0: id 0x001, 2: motor heartbeat.
def estop_frame(flags, source=5, dlc=4):
    data = bytes([flags, source, 0x00, 0x02])[:dlc].ljust(min(dlc, 8), b"\0")
    return bytes([0, 0, dlc]) + data


def estop_edge_corpus():
    step, reset = bytes([1, 199]), bytes([2])
    seeds = {
        "assert_release_one_period": estop_frame(1) + estop_frame(0) + step * 3 + reset + step,
        "reserved_flag_bit": estop_frame(0x02) + step + estop_frame(0) + step + reset + step,
        "dlc_8": estop_frame(0, dlc=8) + step + estop_frame(0) + step + reset + step,
        "dlc_0": estop_frame(0, dlc=0) + step + reset + step,
        "own_frames": estop_frame(1, source=0) + step + estop_frame(0, source=0) + step,
        "topic_true_false": bytes([3, 1, 3, 0]) + step + reset + step,
        "heartbeat_only": bytes([0, 2, 4, 2, 0, 7, 0]) + step * 2,
    }
    for name, data in seeds.items():
        write("can_estop_edge", name, data)


# can_frames input: profile byte, id u32 LE (bit 31 extended), dlc, 8 data bytes.
def can_seed(profile, can_id, data, dlc=None, extended=False):
    raw = can_id | (1 << 31 if extended else 0)
    dlc = len(data) if dlc is None else dlc
    return bytes([profile]) + struct.pack("<IB", raw, dlc) + bytes(data).ljust(8, b"\0")


NATIVE = {  # the frames of docs/CAN.md, node 1
    "estop": (0x001, [1, 0, 0x00, 0x02]),
    "drive_control": (0x021, [1, 0]),
    "fault": (0x081, [1, 0, 0x10, 0x00]),
    "wheel_command": (0x101, [0xE8, 0x03, 0x18, 0xFC, 0x00, 0x01]),
    "encoder": (0x181, list(struct.pack("<ii", 12345, -6789))),
    "wheel_state": (0x201, list(struct.pack("<hhhh", 1000, -1000, 150, -20))),
    "heartbeat": (0x701, [2, 0, 7, 0]),
}


def odrive_id(node, cmd):
    return (node & 0x3F) << 5 | cmd


ODRIVE = {  # CANSimple, node 1
    "heartbeat": (odrive_id(1, 0x01), list(struct.pack("<IBBBB", 0, 8, 0, 1, 0))),
    "estop": (odrive_id(1, 0x02), []),
    "set_axis_state": (odrive_id(1, 0x07), list(struct.pack("<I", 8))),
    "encoder_estimates": (odrive_id(1, 0x09), list(struct.pack("<ff", 1.25, -0.5))),
    "set_controller_mode": (odrive_id(1, 0x0B), list(struct.pack("<II", 2, 1))),
    "set_input_vel": (odrive_id(1, 0x0D), list(struct.pack("<ff", 2.0, 0.0))),
    "clear_errors": (odrive_id(1, 0x18), []),
}


def can_corpus():
    for name, (i, d) in NATIVE.items():
        write("can_frames", "native_" + name, can_seed(0, i, d))
        write("candump", "native_" + name, "%03X#%s" % (i, bytes(d).hex().upper()))
    for name, (i, d) in ODRIVE.items():
        write("can_frames", "odrive_" + name, can_seed(1, i, d))
        write("candump", "odrive_" + name, "%03X#%s" % (i, bytes(d).hex().upper()))
    write("can_frames", "native_wheel_command_dlc9", can_seed(0, 0x101, [0] * 8, dlc=9))
    write("can_frames", "native_extended", can_seed(0, 0x101, [0] * 8, extended=True))
    write("can_frames", "odrive_heartbeat_short", can_seed(1, odrive_id(1, 1), [0] * 4))
    write("candump", "extended", "1FFFFFFF#0011223344556677")
    write("candump", "empty_data", "7FF#")
    write("candump", "remote", "123#R")


# --- text formats ----------------------------------------------------------
def text_corpus():
    copy("walls_text", "tests/data/building41.walls")
    write("walls_text", "origin_comments.walls",
          "# a room\nbounds 10 8   # metres\norigin -5 -4\n-5 -4 5 -4\n5 -4 5 4\n\n5 4 -5 4\n")
    write("walls_text", "empty_map.walls", "bounds 1e-4 100000\n")
    for y in ("intel.yaml", "warehouse.yaml", "building_31.yaml", "willow-2010-02-18-0.10.yaml"):
        copy("map_yaml", "tests/data/maps/" + y)
    write("map_yaml", "scale_negate.yaml",
          "image: \"floor plan.png\"\nresolution: 0.1\norigin: [-1.5, 2.0, 0.3]\nnegate: true\n"
          "occupied_thresh: 0.9\nfree_thresh: 0.1\nmode: scale\nextra_key: [1, 2]\n")
    copy("fleet_config", "config/central.yaml")
    copy("fleet_config", "config/examples/central-independent-pool.yaml")
    copy("onboard_config", "config/onboard.yaml")
    write("onboard_config", "minimal.yaml", "robot: robot2\ncan:\n  bus: unix:/tmp/pecman/robot2-can\n")
    copy("world_config", "config/world.yaml")
    for e in ("world-map.yaml", "world-cmd-vel.yaml", "world-walls.yaml"):
        copy("world_config", "config/examples/" + e)


# --- map images --------------------------------------------------------------
# map_image input: a flag byte (mode, negate, wall extraction options), then the file.
def room(w, h, free=254, wall=0, unknown=205):
    px = []
    for y in range(h):
        for x in range(w):
            if x in (0, w - 1) or y in (0, h - 1) or (x == w // 2 and y < h - 3):
                px.append(wall)
            elif x > w - 4 and y > h - 4:
                px.append(unknown)
            else:
                px.append(free)
    return px


def png_chunk(kind, data):
    c = kind + data
    return struct.pack(">I", len(data)) + c + struct.pack(">I", zlib.crc32(c) & 0xFFFFFFFF)


def png(w, h, colour_type, rows, bit_depth=8, palette=None):
    raw = b"".join(b"\0" + r for r in rows)
    out = b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, bit_depth, colour_type, 0, 0, 0))
    if palette:
        out += png_chunk(b"PLTE", palette)
    return out + png_chunk(b"IDAT", zlib.compress(raw)) + png_chunk(b"IEND", b"")


def image_corpus():
    w, h = 12, 9
    px = room(w, h)
    p5 = b"P5\n# a room\n%d %d\n255\n" % (w, h) + bytes(px)
    p2 = ("P2\n%d %d\n255\n" % (w, h) + "\n".join(
        " ".join(str(v) for v in px[r * w:(r + 1) * w]) for r in range(h)) + "\n").encode()
    p6 = b"P6 %d %d 255\n" % (w, h) + bytes(v for p in px for v in (p, p, p))
    p3 = ("P3 %d %d 255\n" % (w, h) + " ".join("%d %d %d" % (p, p, p) for p in px) + "\n").encode()
    p5_16 = b"P5 %d %d 65535\n" % (w, h) + b"".join(struct.pack(">H", p * 257) for p in px)
    grey_rows = [bytes(px[r * w:(r + 1) * w]) for r in range(h)]
    rgba_rows = [bytes(v for p in px[r * w:(r + 1) * w] for v in (p, p, p, 255 if p != 205 else 0))
                 for r in range(h)]
    pal_rows = [bytes({0: 0, 254: 1, 205: 2}[p] for p in px[r * w:(r + 1) * w]) for r in range(h)]
    seeds = {
        "p5_trinary": (0x00, p5), "p2_scale": (0x01, p2), "p6_raw": (0x02, p6),
        "p3_negate": (0x04, p3), "p5_16bit_unknown_is_wall": (0x08, p5_16),
        "png_grey_thin": (0x10, png(w, h, 0, grey_rows)),
        "png_rgba_scale_closing": (0x21, png(w, h, 6, rgba_rows)),
        "png_palette": (0x40, png(w, h, 3, pal_rows, palette=bytes([0, 0, 0, 254, 254, 254, 205, 205, 205]))),
    }
    for name, (flags, data) in seeds.items():
        write("map_image", name, bytes([flags]) + data)


# --- campaign trials.csv ----------------------------------------------------
# trials_csv input: a whole trials.csv file (header, rows), from the snapshot
# of the last campaign in docs/campaign plus rows with every status.
def csv_corpus():
    lines = gzip.decompress((ROOT / "docs/campaign/trials.csv.gz").read_bytes()).decode().splitlines()
    header, ok_rows = lines[0], lines[1:3]
    timeout = next(l for l in lines if ",timeout," in l)
    other = [
        "building,7,4,swift,shared,crash,0,0,,0,0,0,0,0,0,0,0,0,0,0,worker died (signal 11)",
        "hospital,3,2,lazy,independent,error,0,0,,0,0,0,0,0,0,0,0,0,0,0,planner: bad start",
        "campus,9,3,eager,shared,ok,0,1e2,1.5;-0;inf,1,2,0.25,1,2,3,40,5,6,nan,-0.0,",
    ]
    write("trials_csv", "snapshot_rows.csv", "\n".join([header] + ok_rows + [timeout]) + "\n")
    write("trials_csv", "every_status.csv", "\n".join([header] + other) + "\n\n")
    write("trials_csv", "partial_last_line.csv", "\n".join([header, ok_rows[0], ok_rows[1][:40]]))
    write("trials_csv", "header_only.csv", header + "\n")
    write("trials_csv", "crlf.csv", "\r\n".join([header, ok_rows[0]]) + "\r\n")


# --- DDS samples -------------------------------------------------------------
# Mirrors tests/fuzz/byte_reader.hpp and dds_sample_builder.hpp: every
# number() is tag 6 + int16 (value = k / 64), names use the "robot1/map" tag.
def num(v):
    return bytes([6]) + struct.pack("<h", int(round(v * 64)))


def real(v):
    return bytes([1]) + num(v)


def name(tag):  # 0 robot1/map, 1 map, 2 robot1, 3 ""
    return bytes([tag])


def header(frame_tag=0):
    return struct.pack("<II", 1700000000, 5000) + bytes([0]) + name(frame_tag)


def pose(x, y, yaw):
    return num(x) + num(y) + num(0) + bytes([1]) + num(yaw)


def dds_corpus():
    def seed(name_, which, body, small=0):
        write("dds_samples", name_, bytes([which, small]) + body)

    seed("pose", 0, header() + pose(1.5, -2.0, 0.5))
    seed("pose_map_frame_small", 0, header(1) + pose(3.0, 4.0, -1.0), small=1)
    cells = bytes([0, 0, 100, 101, 0] * 4)  # b % 102 - 1: -1, -1, 99, 100, -1
    seed("grid", 1, header() + struct.pack("<II", 0, 0) + real(0.05) + struct.pack("<H", 20) + bytes([1, 4])
         + pose(-1.0, -1.0, 0.0) + cells)
    path = header() + struct.pack("<H", 3) + b"".join(bytes([0]) + pose(i, i * 0.5, 0) for i in range(3))
    seed("path", 2, path)
    ranges = b"".join(real(1.0 + 0.25 * i) for i in range(8))
    seed("scan", 3, header() + real(-3.0) + real(3.0) + real(0.75) + real(0) + real(0.1) + real(0.1) + real(10.0)
         + struct.pack("<H", 8) + ranges + bytes([0]))
    obst = header() + struct.pack("<H", 2) + b"".join(
        struct.pack("<I", i) + num(i) + num(2) + num(0) + num(0.5) + num(0) + num(0) + num(0.3) for i in range(2))
    seed("obstacles", 4, obst)
    seed("coord", 5, header() + name(2) + bytes([2]) + num(4.0) + num(1.0) + num(0) + num(0.5)
         + struct.pack("<i", 0))
    seed("heartbeat", 6, header(3) + bytes([5]) + struct.pack("<H", 7) + b"central" + struct.pack("<QB", 42, 0))
    seed("estop_state", 7, header() + bytes([1]) + struct.pack("<I", 2 | 512) + name(3))
    walls = header(1) + name(2) + struct.pack("<QH", 7, 2) + b"".join(num(v) for v in (0, 0, 5, 0, 5, 0, 5, 5))
    seed("map_delta", 8, walls)
    seed("twist", 9, num(0.5) + num(0) + num(0) + num(0) + num(0) + num(0.2))
    seed("bool", 10, bytes([1]))


if __name__ == "__main__":
    if OUT.exists():
        shutil.rmtree(OUT)
    can_corpus()
    estop_edge_corpus()
    text_corpus()
    image_corpus()
    csv_corpus()
    dds_corpus()
    for d in sorted(OUT.iterdir()):
        print("%-16s %d files" % (d.name, len(list(d.iterdir()))))
