#!/usr/bin/python3
"""Decodes frames written by can_dbc_table (the C++ codecs) with the .dbc
files in config/can using python3-canmatrix, and checks every signal equals
the C++ decoder's value and that the DBC has no signal the C++ side lacks.

usage: dbc_crosscheck.py --table-exe EXE --dbc-dir DIR
"""
import argparse
import os
import subprocess
import sys
import tempfile
import warnings

warnings.simplefilter("ignore")
import logging  # noqa: E402

logging.disable(logging.WARNING)
import canmatrix  # noqa: E402
import canmatrix.formats  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--table-exe", required=True)
    ap.add_argument("--dbc-dir", required=True)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        table = os.path.join(tmp, "frames.txt")
        subprocess.run([args.table_exe, table], check=True)
        lines = open(table).read().splitlines()
    dbs = {}
    failures = []
    for line in lines:
        words = line.split()
        dbc, frame = words[0], words[1]
        expected = dict(w.split("=", 1) for w in words[2:])
        if dbc not in dbs:
            dbs[dbc] = canmatrix.formats.loadp_flat(os.path.join(args.dbc_dir, dbc))
        ident, data = frame.split("#")
        payload = bytes.fromhex(data)
        msg = dbs[dbc].frame_by_id(canmatrix.ArbitrationId(int(ident, 16)))
        if msg is None:
            failures.append(f"{dbc}: no message with id 0x{ident} ({line})")
            continue
        if msg.size != len(payload):
            failures.append(f"{dbc} {msg.name}: DBC length {msg.size}, C++ dlc {len(payload)}")
            continue
        decoded = msg.decode(payload) if msg.signals else {}
        names = set(decoded)
        if names != set(expected):
            failures.append(f"{dbc} {msg.name}: DBC signals {sorted(names)}, C++ fields {sorted(expected)}")
            continue
        for name, want in expected.items():
            got = float(decoded[name].phys_value)
            w = float(want)
            if abs(got - w) > 1e-6 * max(1.0, abs(w)):
                failures.append(f"{dbc} {msg.name}.{name}: DBC {got}, C++ {w} ({frame})")
    print(f"dbc_crosscheck: {len(lines)} frames, {len(failures)} mismatches")
    for f in failures:
        print("  " + f)
    return 1 if failures or not lines else 0


if __name__ == "__main__":
    sys.exit(main())
