"""The ``sctc`` command line. Exit codes: 0 clean, 1 errors (or a failed run), 2 usage."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from sctc import __version__

if TYPE_CHECKING:
    from sctc.diagnostics import Diagnostic

# Start-up imports only argparse and sctc itself: each command imports what it uses when it
# runs (`sctc --version` and `sctc lint` in an editor hook must not load the simulation).
# These commands need the runtime and simulation packages (`sctc.commands`, `sctc.tablet`).
OPTIONAL_COMMANDS = ("run", "demo", "study", "bench", "tablet")


def _print_diags(
    diags: list[Diagnostic], sources: dict[str, str], fmt: str, stream=sys.stderr
) -> None:
    from sctc.diagnostics import render_json, render_sarif, render_text

    if fmt == "json":
        print(render_json(diags), file=sys.stdout)
    elif fmt == "sarif":
        print(render_sarif(diags, __version__), file=sys.stdout)
    elif diags:
        print(render_text(diags, sources), file=stream)


def _check(args, run_lint: bool) -> tuple[int, list]:
    from sctc.frontend import check_file

    results = []
    all_diags: list[Diagnostic] = []
    sources: dict[str, str] = {}
    worst = 0
    for f in args.files:
        res = check_file(
            f,
            run_lint=run_lint,
            extra_roots=tuple(args.path or ()),
            geometry=run_lint and not getattr(args, "fast", False),
        )
        results.append((f, res))
        all_diags += res.diagnostics
        sources.update(res.sources)
        if not res.ok:
            worst = 1
    _print_diags(all_diags, sources, args.format)
    return worst, results


def cmd_compile(args) -> int:
    from sctc.diagnostics import summary

    code, results = _check(args, run_lint=False)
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


def cmd_lint(args) -> int:
    from sctc.diagnostics import summary

    code, results = _check(args, run_lint=True)
    if args.format == "text":
        diags = [d for _, r in results for d in r.diagnostics]
        print(
            summary(diags) if diags else f"{len(results)} file(s): no issues found",
            file=sys.stderr if diags else sys.stdout,
        )
    return code


def cmd_lsp(args) -> int:
    try:
        from sctc.lsp.server import main as serve
    except ImportError as exc:
        print(f"sctc lsp: needs the lsp extra: pip install 'sctc[lsp]' ({exc})", file=sys.stderr)
        return 2
    return serve()


def cmd_fmt(args) -> int:
    from sctc.fmt import format_module
    from sctc.parse import parse_text
    from sctc.source import read

    worst = 0
    for f in args.files:
        if Path(f).suffix in (".yaml", ".yml"):
            print(
                f"{f}: sctc fmt formats .sct files; `sctc convert {f} -o FILE.sct` turns "
                "YAML into .sct",
                file=sys.stderr,
            )
            worst = 1
            continue
        src, diags = read(f)
        module = None
        if src is not None:
            module, diags = parse_text(src.text, src.path)
        if module is None:
            _print_diags(diags, {src.path: src.text} if src else {}, "text")
            worst = 1
            continue
        out = format_module(module, src.text)
        if args.check:
            if out != src.text:
                print(f"{f}: would reformat", file=sys.stderr)
                worst = 1
        elif args.in_place:
            if out != src.text:
                Path(f).write_text(out, encoding="utf-8")
                print(f"{f}: reformatted")
        else:
            sys.stdout.write(out)
    return worst


def cmd_convert(args) -> int:
    from sctc.analyze.program import load_module
    from sctc.fmt import format_module
    from sctc.yamlskill.exporter import to_yaml

    src = Path(args.file)
    module, text, diags = load_module(src)
    if module is None or any(d.is_error for d in diags):
        _print_diags(diags, {str(src): text or ""}, "text")
        return 1
    out = Path(args.output) if args.output else None
    to = args.to or (
        out.suffix.lstrip(".") if out else ("sct" if module.kind == "yaml" else "yaml")
    )
    if to in ("yml",):
        to = "yaml"
    if to not in ("sct", "yaml"):
        print(f"sctc convert: cannot convert to `{to}`; use .sct or .yaml", file=sys.stderr)
        return 2
    result = (
        format_module(module, text if module.kind == "sct" else None)
        if to == "sct"
        else to_yaml(module)
    )
    if out:
        out.write_text(result, encoding="utf-8")
        print(f"{src} -> {out}")
    else:
        sys.stdout.write(result)
    return 0


def cmd_objects(args) -> int:
    """The classes on the search path (parent, model, properties, frames), or the builders of
    parametric models with their parameters and defaults."""
    from sctc.diagnostics import did_you_mean, read_sources

    if args.builders:
        from sctc.objects.models import builders

        known = builders()
        for n in args.names:
            if n not in known:
                hint = did_you_mean(n, known) or f"builders: {', '.join(sorted(known))}"
                print(f"sctc objects: no builder `{n}`; {hint}", file=sys.stderr)
                return 1
        units = {"length": "m", "angle": "rad", "mass": "kg"}
        for name, b in sorted(known.items()):
            if args.names and name not in args.names:
                continue
            kind = "loose" if b.free else "fixed"
            print(
                f"{name} ({kind}; parts: {', '.join(b.parts)}; frames on `{b.frames_on}`"
                + (f"; joints: {', '.join(b.joints)}" if b.joints else "")
                + ")"
            )
            print(f"  {b.doc}")
            for prm in b.params:
                unit = units.get(prm.dim, "")
                print(f"  {prm.name:<16} {prm.default:g} {unit:<4} {prm.doc}")
        return 0
    from sctc.objects.db import load_db_checked

    db, diags = load_db_checked()
    if diags:
        _print_diags(diags, read_sources(diags), "text")
        return 1
    if args.markdown:
        from sctc.objects.reference import classes_markdown

        sys.stdout.write(classes_markdown(db))
        return 0
    for n in args.names:
        if not db.has(n):
            hint = did_you_mean(n, db.names) or f"classes: {', '.join(sorted(db.names))}"
            print(f"sctc objects: no class `{n}`; {hint}", file=sys.stderr)
            return 1
    for c in sorted(db.classes, key=lambda c: c.name):
        if args.names and c.name not in args.names:
            continue
        found = db.model(c.name)
        model = ""
        if found is not None:
            m = found[1]
            model = f"; model: {m.builder or m.mjcf}" + (
                f" (from {found[0]})" if found[0] != c.name else ""
            )
        where = f"{c.span.path}:{c.span.line}" if c.span else ""
        print(f"{c.name}" + (f" is {c.parent}" if c.parent else "") + model + f"  [{where}]")
        props = db.properties(c.name)
        if props:
            print("  properties: " + ", ".join(f"{p.name} = {p.text}" for p in props.values()))
        print("  frames: " + ", ".join(sorted(db.frames(c.name))))
    return 0


def cmd_tasks(args) -> int:
    import json

    from sctc.objects import load_world
    from sctc.objects.db import load_db_checked
    from sctc.tasks import available_tasks

    db, diags = load_db_checked()
    world, wdiags = load_world(args.scene, db)
    diags += wdiags
    if world is None or any(d.is_error for d in diags):
        from sctc.diagnostics import read_sources

        _print_diags(diags, read_sources(diags), "text")
        return 1
    tasks = available_tasks(world, db)
    if args.format == "json":
        print(
            json.dumps(
                {
                    "world": world.path,
                    "tasks": [
                        {
                            "skill": t.skill,
                            "path": t.path,
                            "binding": dict(t.binding),
                            "needs_in_hand": list(t.needs_in_hand),
                        }
                        for t in tasks
                    ],
                },
                indent=2,
            )
        )
    else:
        names = ", ".join(f"{i.name} ({i.cls})" for i in world.instances)
        print(f"objects: {names}")
        for t in tasks:
            print("  " + t.label())
        if not tasks:
            print("  no skill applies to these objects")
    return 0


def cmd_viz(args) -> int:
    from sctc.frontend import check_file
    from sctc.viz import GraphvizMissing, build_graph, to_dot, to_html, to_mermaid, to_svg

    res = check_file(args.file)
    if res.skill is None:
        _print_diags(res.diagnostics, res.sources, "text")
        if res.ok:
            print(f"{args.file}: a library file has no skill to draw", file=sys.stderr)
        return 1
    g = build_graph(res.skill)
    try:
        if args.format == "dot":
            out = to_dot(g)
        elif args.format == "mermaid":
            out = to_mermaid(g)
        elif args.format == "svg":
            out = to_svg(g)
        else:
            out = to_html(g, res.sources.get(str(args.file), ""), str(args.file))
    except GraphvizMissing as exc:
        print(f"sctc viz: {exc}", file=sys.stderr)
        return 1
    if args.output:
        Path(args.output).write_text(out, encoding="utf-8")
        print(f"{args.file} -> {args.output}")
    else:
        sys.stdout.write(out)
    return 0


def add_objects_option(c) -> None:
    """``--objects DIR``: a folder of object class files (``*.yaml``), for any command."""
    c.add_argument(
        "--objects",
        action="append",
        metavar="DIR",
        help="add a folder of object class files (*.yaml) to the object database",
    )


def _use_objects(args) -> None:
    """Put ``--objects`` folders on ``$SCTC_OBJECTS``, where every loader of classes (and
    the study's worker processes) finds them."""
    dirs = [str(Path(d).resolve()) for d in getattr(args, "objects", None) or ()]
    if dirs:
        old = os.environ.get("SCTC_OBJECTS", "")
        os.environ["SCTC_OBJECTS"] = os.pathsep.join(dirs + ([old] if old else []))


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="sctc", description="Shared Control Template compiler")
    p.add_argument("--version", action="version", version=f"sctc {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    def files_cmd(name: str, help_: str):
        c = sub.add_parser(name, help=help_)
        c.add_argument("files", nargs="+", metavar="SKILL", help=".sct or .yaml skill files")
        c.add_argument("--format", choices=("text", "json", "sarif"), default="text")
        c.add_argument(
            "--path",
            action="append",
            metavar="DIR",
            help="add a folder to the skill search path (imports)",
        )
        add_objects_option(c)
        return c

    c = files_cmd("compile", "check a skill and compile it (with -o, write an artifact)")
    c.add_argument("-o", "--output", metavar="OUT", help="write a .sctc artifact")
    c.add_argument(
        "--codegen",
        choices=("none", "c"),
        default="none",
        help="also emit C and build a shared library",
    )
    c.set_defaults(fn=cmd_compile)
    c = files_cmd("lint", "check a skill for mistakes")
    c.add_argument(
        "--fast",
        action="store_true",
        help="skip the geometric checks (which solve over the constraint set)",
    )
    c.set_defaults(fn=cmd_lint)

    c = sub.add_parser("fmt", help="print a .sct file in canonical form")
    c.add_argument("files", nargs="+", metavar="SKILL")
    g = c.add_mutually_exclusive_group()
    g.add_argument("-i", "--in-place", action="store_true", help="rewrite the files")
    g.add_argument("--check", action="store_true", help="exit 1 if a file would change")
    c.set_defaults(fn=cmd_fmt)

    c = sub.add_parser("lsp", help="the language server, over stdio (for editors)")
    c.set_defaults(fn=cmd_lsp)

    c = sub.add_parser("convert", help="convert between the paper's YAML and .sct")
    c.add_argument("file", metavar="SKILL")
    c.add_argument("-o", "--output", metavar="OUT")
    c.add_argument("--to", choices=("sct", "yaml"))
    c.set_defaults(fn=cmd_convert)

    c = sub.add_parser("tasks", help="list the skills that apply to a world's objects")
    c.add_argument("scene", metavar="WORLD", help="a world file, or kitchen, drawer, door")
    c.add_argument("--format", choices=("text", "json"), default="text")
    add_objects_option(c)
    c.set_defaults(fn=cmd_tasks)

    c = sub.add_parser("objects", help="list the object classes, or the model builders")
    c.add_argument("names", nargs="*", metavar="CLASS", help="only these classes (or builders)")
    c.add_argument(
        "--builders", action="store_true", help="the parametric models and their parameters"
    )
    c.add_argument(
        "--markdown", action="store_true", help="the reference of docs/objects.md, in Markdown"
    )
    add_objects_option(c)
    c.set_defaults(fn=cmd_objects)

    c = sub.add_parser("viz", help="draw a skill's phases and transitions")
    c.add_argument("file", metavar="SKILL")
    c.add_argument("--format", choices=("dot", "svg", "mermaid", "html"), default="html")
    c.add_argument("-o", "--output", metavar="FILE")
    c.set_defaults(fn=cmd_viz)

    _register_optional(sub)
    return p


def _register_optional(sub) -> None:
    """Commands whose implementation lives in other packages (runtime, simulation).

    Only their argument parsers are imported here (`sctc.commands`, `sctc.tablet.cli`: the
    standard library at module level); a command imports the runtime and the simulation when
    it runs, and :func:`main` reports a missing piece then (see :data:`OPTIONAL_COMMANDS`).
    """
    try:
        from sctc import commands
        from sctc.tablet import cli as tablet_cli
    except ImportError as e:  # a broken install: say so rather than hide the commands
        print(f"sctc: warning: run, demo, study, bench and tablet are unavailable: {e}; "
              "reinstall with `pip install sctc`", file=sys.stderr)  # fmt: skip
        return
    commands.register(sub)
    tablet_cli.register(sub)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "fn", None):
        parser.print_help()
        return 2
    _use_objects(args)
    try:
        return int(args.fn(args) or 0)
    except ImportError as e:
        if args.command not in OPTIONAL_COMMANDS:
            raise
        # a broken install: what used to be a warning at start-up, now for the command that
        # needs the missing piece
        print(f"sctc {args.command}: unavailable: {e}; a Python package or a system library "
              "is missing (`bash .ci/setup` in a checkout installs both, or reinstall sctc "
              "with pip)", file=sys.stderr)  # fmt: skip
        return 1
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
