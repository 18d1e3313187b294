"""The ``sctc`` command line. Exit codes: 0 clean, 1 errors (or a failed run), 2 usage.

One module per command (``sctc/cli/cmd_<name>.py``, each with ``add_arguments(parser)`` and
``run(args) -> int``), found through :data:`COMMANDS`. Start-up imports argparse and sctc's
version only; the command given is the only module imported, and it imports what it needs
when it runs (`sctc --version`, and `sctc lint` in an editor hook, must not load the
simulation).
"""

from __future__ import annotations

import argparse
import importlib
import sys

from sctc import __version__

# name -> (module, one line of help); `sctc --help` lists them without importing any
COMMANDS: dict[str, tuple[str, str]] = {
    "compile": ("sctc.cli.cmd_compile", "check a skill and compile it (-o: write an artifact)"),
    "lint": ("sctc.cli.cmd_lint", "check a skill for mistakes"),
    "fmt": ("sctc.cli.cmd_fmt", "print a .sct file in canonical form"),
    "lsp": ("sctc.cli.cmd_lsp", "the language server, over stdio (for editors)"),
    "convert": ("sctc.cli.cmd_convert", "convert between the paper's YAML and .sct"),
    "tasks": ("sctc.cli.cmd_tasks", "list the skills that apply to a world's objects"),
    "objects": ("sctc.cli.cmd_objects", "list the object classes, or the model builders"),
    "viz": ("sctc.cli.cmd_viz", "draw a skill's phases and transitions"),
    "run": ("sctc.cli.cmd_run", "run a skill on the simulated EDAN with a user"),
    "demo": ("sctc.cli.cmd_demo", "pour water in the kitchen with a simulated user"),
    "study": ("sctc.cli.cmd_study", "the pilot study in simulation: shared vs manual control"),
    "bench": ("sctc.cli.cmd_bench", "measure parse, compile, step, controller and scene speed"),
    "tablet": ("sctc.cli.cmd_tablet", "the wheelchair's tablet: a live web page on the simulation"),
}
# these need the runtime and the simulation: a missing piece is reported by the command
OPTIONAL_COMMANDS = ("run", "demo", "study", "bench", "tablet")


def _command_in(argv: list[str]) -> str | None:
    """The command word of ``argv`` (the first argument that is not an option)."""
    for a in argv:
        if not a.startswith("-"):
            return a if a in COMMANDS else None
    return None


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The parser; ``command``'s own arguments are added (its module imported) only."""
    p = argparse.ArgumentParser(prog="sctc", description="Shared Control Template compiler")
    p.add_argument("--version", action="version", version=f"sctc {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    for name, (module, help_) in COMMANDS.items():
        c = sub.add_parser(name, help=help_, description=help_)
        if name == command:
            importlib.import_module(module).add_arguments(c)
            c.set_defaults(module=module)
    return p


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser(_command_in(argv))
    args = parser.parse_args(argv)
    module = getattr(args, "module", None)
    if module is None:
        parser.print_help()
        return 2
    from sctc.cli.common import use_objects

    use_objects(args)
    try:
        return int(importlib.import_module(module).run(args) or 0)
    except ImportError as e:
        if args.command not in OPTIONAL_COMMANDS:
            raise
        # a broken install: the command that needs the missing piece says so
        print(
            f"sctc {args.command}: unavailable: {e}; a Python package or a system library "
            "is missing (`bash .ci/setup` in a checkout installs both, or reinstall sctc "
            "with pip)",
            file=sys.stderr,
        )
        return 1
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return 0
