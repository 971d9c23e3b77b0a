"""Shared main() of the scripts that turn run outputs into the docs' Markdown
tables (tools/sim/corridor_table.py, tools/demo/metrics_table.py)."""
import sys


def run(argv, doc, header, row):
    """Prints `header` (column names), the rule, and row(arg) for every
    argument; a bad argument is an error naming it (exit 1); no argument
    prints `doc` (exit 2)."""
    if len(argv) < 2:
        print(doc.strip(), file=sys.stderr)
        return 2
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    name = argv[0].rsplit("/", 1)[-1]
    for a in argv[1:]:
        try:
            print(row(a))
        except (OSError, ValueError, KeyError, TypeError) as e:
            print(f"{name}: {a}: {e}", file=sys.stderr)
            return 1
    return 0
