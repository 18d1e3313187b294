"""``sctc compile``: check skills and compile them (``-o``: write an artifact)."""

from __future__ import annotations

import sys
from pathlib import Path

from sctc.cli.common import add_files_arguments, check_files


def add_arguments(c) -> None:
    add_files_arguments(c)
    c.add_argument("-o", "--output", metavar="OUT", help="write a .sctc artifact")
    c.add_argument(
        "--codegen",
        choices=("none", "c"),
        default="none",
        help="also emit C and build a shared library",
    )


def run(args) -> int:
    from sctc.diagnostics import summary

    code, results = check_files(args, run_lint=False)
    if code:
        if args.format == "text":
            print(summary([d for _, r in results for d in r.diagnostics]), file=sys.stderr)
        return code
    for f, res in results:
        sk = res.skill
        if sk is None:
            if args.format == "text":
                print(f"{f}: ok: library, {len(res.program.root.blocks)} blocks")
            continue
        n_c = sum(len(p.constraints) for p in sk.phases)
        n_t = sum(len(p.transitions) for p in sk.phases)
        if args.output:
            try:
                from sctc import artifact
            except ImportError:
                print(
                    "sctc: writing artifacts needs the runtime (sctc.artifact), which this "
                    "installation lacks",
                    file=sys.stderr,
                )
                return 1
            out = Path(args.output)
            if len(results) > 1:
                out = out / (Path(f).stem + ".sctc")
            out.parent.mkdir(parents=True, exist_ok=True)
            artifact.build(sk, out, codegen=None if args.codegen == "none" else args.codegen)
            if args.format == "text":
                print(f"{f}: wrote {out}")
            if args.codegen == "c":
                artifact.load(out, use_c=True)  # builds the shared library once, cached by hash
                if args.format == "text":
                    print(f"{f}: built the C library (cache: {artifact.cache_dir()})")
        elif args.format == "text":
            print(
                f"{f}: ok: skill {sk.name}, {len(sk.phases)} phases, {n_c} constraints, "
                f"{n_t} transitions"
            )
    return 0
