#!/usr/bin/env python3
"""Runs every binary of the project with bad input (docs/RELIABILITY.md "Bad input").

Each line of a cases file is one run:

    binary | exit | message | arguments

  exit     the expected exit status: a number, or !0 for "any non-zero status";
           a run killed by a signal (crash, abort, sanitizer) always fails, and
           so does one that is still running after --timeout seconds
  message  text that must appear in stdout or stderr (it names the bad input)
  arguments  shell-like words; {data} is tests/integration/cli/data, {work} a
           scratch directory holding empty.yaml (0 bytes), garbage.bin (random
           bytes), adir/ (a directory), fifo (a FIFO without a writer),
           missing/ (never created), map/ (a copy of tests/data/maps/intel.*),
           a fresh copy of every data/campaign_* directory and campaign_zero/
           (a 0-byte trials.csv), {esc} an ESC byte (0x1b), {repo} the
           repository root

    run_bad_input.py --bin-dir BUILD/bin --cases cases.txt [--only BINARY] [--table]

--table prints a Markdown table of what happened (for the docs). The exit
status is 0 when every case held, 1 otherwise; every failure is explained.
"""
import argparse
import os
import pathlib
import random
import re
import shlex
import shutil
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parents[2]
CRASH_MARKERS = ("AddressSanitizer", "runtime error:", "ThreadSanitizer", "LeakSanitizer",
                 "terminate called", "Segmentation fault", "core dumped", "Assertion")


def parse_cases(path, only):
    cases = []
    for n, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        parts = [p.strip() for p in line.split(" | ", 3)]
        if len(parts) != 4:
            sys.exit(f"{path}:{n}: expected 'binary | exit | message | arguments'")
        if only and parts[0] != only:
            continue
        cases.append((n, *parts))
    return cases


def make_work(work):
    work.mkdir(parents=True, exist_ok=True)
    (work / "empty.yaml").write_bytes(b"")
    rng = random.Random(1)
    (work / "garbage.bin").write_bytes(bytes(rng.randrange(256) for _ in range(4096)))
    (work / "adir").mkdir(exist_ok=True)
    fifo = work / "fifo"
    if not fifo.is_fifo():
        fifo.unlink(missing_ok=True)
        os.mkfifo(fifo)  # no writer: a blocking open() never returns
    # Copies that a case may try to overwrite (never the repository's files).
    maps = work / "map"
    maps.mkdir(exist_ok=True)
    for name in ("intel.yaml", "intel.pgm"):
        shutil.copyfile(REPO / "tests/data/maps" / name, maps / name)
    for d in (HERE / "data").glob("campaign_*"):
        shutil.rmtree(work / d.name, ignore_errors=True)
        shutil.copytree(d, work / d.name)
    (work / "campaign_zero").mkdir(exist_ok=True)
    (work / "campaign_zero" / "trials.csv").write_bytes(b"")


def run_case(bin_dir, work, timeout, case):
    n, binary, exit_spec, message, args = case
    subst = {"{data}": str(HERE / "data"), "{work}": str(work), "{repo}": str(REPO), "{esc}": "\x1b"}
    for k, v in subst.items():
        args = args.replace(k, v)
        message = message.replace(k, v)
    argv = [str(bin_dir / binary)] + shlex.split(args)
    env = dict(os.environ)
    env.setdefault("CYCLONEDDS_URI", "file://" + str(REPO / "config/dds/cyclonedds-loopback.xml"))
    env["ROS_DOMAIN_ID"] = str(100 + os.getpid() % 100)
    try:
        p = subprocess.run(argv, stdin=subprocess.DEVNULL, capture_output=True, timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        return None, "", f"still running after {timeout} s"
    out = (p.stdout + p.stderr).decode(errors="replace")
    problems = []
    if p.returncode < 0:
        problems.append(f"killed by signal {-p.returncode}")
    elif exit_spec == "!0":
        if p.returncode == 0:
            problems.append("exit status 0, expected non-zero")
    elif p.returncode != int(exit_spec):
        problems.append(f"exit status {p.returncode}, expected {exit_spec}")
    if message not in out:
        problems.append(f"output does not contain '{message}'")
    for marker in CRASH_MARKERS:
        if marker in out:
            problems.append(f"output contains '{marker}'")
    if "\x1b" in out:  # an echoed argument or file content could drive the terminal
        problems.append("output contains a raw ESC byte (expected it escaped as \\x1b)")
    return p.returncode, out, "; ".join(problems)


def first_line(out):
    for line in out.splitlines():
        if line.strip():
            return line.strip()
    return ""


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin-dir", required=True, type=pathlib.Path)
    ap.add_argument("--cases", default=HERE / "cases.txt", type=pathlib.Path)
    ap.add_argument("--only", help="only the cases of this binary")
    ap.add_argument("--work", type=pathlib.Path, help="scratch directory (default: under /tmp)")
    ap.add_argument("--timeout", type=float, default=30.0)
    ap.add_argument("--table", action="store_true")
    a = ap.parse_args()
    work = a.work or pathlib.Path(f"/tmp/pecman-cli-bad-input-{os.getpid()}")
    make_work(work)
    cases = parse_cases(a.cases, a.only)
    if not cases:
        sys.exit(f"no cases{' for ' + a.only if a.only else ''} in {a.cases}")
    failures = 0
    if a.table:
        print("| binary | arguments | exit | message (first line) |")
        print("|---|---|---|---|")
    for case in cases:
        rc, out, problem = run_case(a.bin_dir, work, a.timeout, case)
        n, binary, _, _, args = case
        if a.table:
            msg = re.sub(r"^\d{4}-\d\d-\d\dT[\d:.]+Z ", "", first_line(out))  # log timestamps vary
            msg = msg.replace("|", "\\|").replace(str(work), "{work}").replace(str(REPO), "{repo}")
            print(f"| {binary} | `{args}` | {rc} | {msg[:140]} |")
        if problem:
            failures += 1
            print(f"FAIL {a.cases.name}:{n}: {binary} {args}\n  {problem}\n  output: {out.strip()[:2000]}",
                  file=sys.stderr)
        elif not a.table:
            print(f"ok   {binary} {args} -> {rc}: {first_line(out)[:120]}")
    print(f"{len(cases) - failures}/{len(cases)} bad-input cases held", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
