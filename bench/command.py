"""``minidiarc bench [--quick] [--json] [--only FAMILY ...]``: the command-line face of the benchmarks.

:func:`add_arguments` fills an :mod:`argparse` parser and :func:`run` runs it and returns the exit code
(the CLI's ``bench`` subcommand wires the two; ``python -m minidiarc.bench`` uses them directly). Progress
goes to stderr so that ``--json`` leaves stdout one JSON object. The exit code is 0 when every family
ran (whether or not each target was met: targets are reported, not enforced) and 1 when one failed.
"""

from __future__ import annotations

import argparse
import sys

from rich.console import Console


def add_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser.add_argument("--quick", action="store_true",
                        help="fewer repetitions and smaller sizes (a 20,000-script store); within 60 s")
    parser.add_argument("--smoke", action="store_true",
                        help="a tenth of --quick's sizes: that every family runs and reports, figures not worth quoting")
    parser.add_argument("--json", action="store_true", help="print one JSON object with every figure")
    parser.add_argument("--only", nargs="+", metavar="FAMILY",
                        help="run only these families (ops, nl, store, planning, bus, dialogue, startup, sim, reaction, team)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the generated scripts (default 0)")
    parser.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    return parser


def run(args: argparse.Namespace) -> int:
    from . import report, runner
    err = Console(stderr=True, highlight=False)

    def progress(line: str) -> None:
        if not args.quiet:
            err.print(line, markup=False, highlight=False, soft_wrap=True)

    try:
        result = runner.run(args.quick, only=args.only, progress=progress, seed=args.seed, smoke=args.smoke)
    except ValueError as e:
        err.print(f"error: {e}", markup=False)
        return 2
    if args.json:
        sys.stdout.write(report.dumps(result) + "\n")
    else:
        report.print_table(result)
    return 1 if result.errors else 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m minidiarc.bench",
                                     description="minidiarc's benchmarks, each figure beside a baseline "
                                                 "measured in the same run.")
    return run(add_arguments(parser).parse_args(argv))
