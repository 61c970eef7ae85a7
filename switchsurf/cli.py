"""Command line: ``switchsurf demo`` and ``switchsurf build``.

Run ``switchsurf --help`` (or ``python -m switchsurf --help``).
"""

from __future__ import annotations

import argparse
import sys

from .errors import SwitchSurfError


def _demo(args):
    from .demo import run

    run(args.out)
    return 0


def _parser():
    p = argparse.ArgumentParser(prog="switchsurf", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True)
    d = sub.add_parser("demo", help="summarise the bundled demo switch and write its figures")
    d.add_argument("--out", default="demo-output", help="output folder (default: demo-output)")
    d.set_defaults(func=_demo)
    for register in _REGISTRY:
        register(sub)
    return p


#: Functions that add further subcommands: each takes the subparsers object.
_REGISTRY = []


def main(argv=None):
    """Entry point; returns the process exit code."""
    args = _parser().parse_args(argv)
    try:
        return args.func(args)
    except SwitchSurfError as exc:
        print(f"switchsurf: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
