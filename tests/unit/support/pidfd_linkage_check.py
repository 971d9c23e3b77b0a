#!/usr/bin/env python3
"""Checks that no translation unit references a C++-mangled pidfd_* symbol
when compiled against the <sys/pidfd.h> of Debian 12's libc6-dev up to
2.36-9+deb12u14, which lacks __BEGIN_DECLS/__END_DECLS (issue 13).

The old header is the installed one with those two lines removed (on such a
machine it is the installed one unchanged). It is placed first on the include
path of every TU that includes <sys/pidfd.h> or defines the project's
pidfdOpen helper, each compiled with its own command from
compile_commands.json; `nm -u` on the object must show no `_Z...pidfd_`.
Exit 0 when all pass, 1 on a mangled reference, 2 when the check cannot run.
"""
import argparse
import json
import os
import re
import shlex
import subprocess
import sys

HELPER = "tests/integration/support/process.cpp"
MANGLED = re.compile(r"\b_Z\w*pidfd_\w*")


def installed_header(compiler):
    """Path of the <sys/pidfd.h> the compiler finds (from its -M output)."""
    out = subprocess.run([compiler, "-x", "c++", "-M", "-"], input="#include <sys/pidfd.h>\n",
                         capture_output=True, text=True, check=True).stdout
    for tok in out.replace("\\\n", " ").split():
        if tok.endswith("/sys/pidfd.h"):
            return tok
    raise RuntimeError("compiler found no sys/pidfd.h")


def write_old_header(src, work):
    os.makedirs(os.path.join(work, "include", "sys"), exist_ok=True)
    with open(src) as f:
        lines = [l for l in f if l.strip() not in ("__BEGIN_DECLS", "__END_DECLS")]
    with open(os.path.join(work, "include", "sys", "pidfd.h"), "w") as f:
        f.writelines(lines)
    return os.path.join(work, "include")


def reaches_pidfd(path, root):
    if os.path.relpath(path, root) == HELPER:
        return True
    try:
        with open(path, errors="replace") as f:
            text = f.read()
    except OSError:
        return False
    return re.search(r"#\s*include\s*<sys/pidfd\.h>", text) is not None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--compile-commands", required=True)
    ap.add_argument("--root", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    root = os.path.realpath(a.root)
    try:
        with open(a.compile_commands) as f:
            entries = json.load(f)
    except (OSError, ValueError) as e:
        print(f"pidfd_linkage: cannot read {a.compile_commands}: {e}")
        return 2
    tus = {}
    for e in entries:
        path = os.path.realpath(os.path.join(e["directory"], e["file"]))
        if path.startswith(root + os.sep) and reaches_pidfd(path, root):
            tus.setdefault(path, e)
    if not any(os.path.relpath(p, root) == HELPER for p in tus):
        print(f"pidfd_linkage: {HELPER} is not in {a.compile_commands}")
        return 2
    failed = 0
    include = None
    for path, e in sorted(tus.items()):
        args = e["arguments"] if "arguments" in e else shlex.split(e["command"])
        if include is None:
            include = write_old_header(installed_header(args[0]), a.work)
        obj = os.path.join(a.work, re.sub(r"\W", "_", os.path.relpath(path, root)) + ".o")
        cmd, skip = [args[0], "-I" + include], False
        for arg in args[1:]:  # the TU's own flags, its own output replaced
            if skip:
                skip = False
                continue
            if arg == "-o":
                skip = True
                continue
            if arg in ("-MD", "-MMD") or arg.startswith(("-MF", "-MT", "-MQ")):
                skip = arg in ("-MF", "-MT", "-MQ")
                continue
            cmd.append(arg)
        cmd += ["-o", obj]
        r = subprocess.run(cmd, cwd=e["directory"], capture_output=True, text=True)
        rel = os.path.relpath(path, root)
        if r.returncode != 0:
            print(f"FAIL {rel}: does not compile with the old header:\n{r.stderr[-2000:]}")
            failed += 1
            continue
        undef = subprocess.run(["nm", "-u", obj], capture_output=True, text=True, check=True).stdout
        bad = sorted(set(MANGLED.findall(undef)))
        if bad:
            print(f"FAIL {rel}: references C++-mangled {', '.join(bad)} (no library defines it)")
            failed += 1
        else:
            print(f"ok   {rel}")
    print(f"pidfd_linkage: {len(tus) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
