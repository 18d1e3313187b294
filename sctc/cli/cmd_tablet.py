"""``sctc tablet``: the simulation and the tablet's web page on a local port."""

from __future__ import annotations

import sys
import time


def add_arguments(c) -> None:
    c.add_argument("--world", metavar="FILE", help="world file (default: the kitchen)")
    c.add_argument("--port", type=int, default=8765, help="0 picks a free port")
    c.add_argument("--host", default="127.0.0.1", help="bind address (default: this machine only)")
    c.add_argument(
        "--user",
        default="page",
        help="who drives the arm: page (the controlling tab), spacemouse or semg "
        "(simulated users), device:spacemouse, device:gamepad",
    )
    c.add_argument("--speed", type=float, default=1.0, help="simulated per wall second; 0: max")
    c.add_argument("--rate", type=float, default=20.0, help="page updates per second [Hz]")
    c.add_argument("--seed", type=int, default=0)
    c.add_argument("--out", metavar="DIR", help="keep each task's log, metrics and events here")
    c.add_argument("--duration", type=float, metavar="S", help="stop after S simulated seconds")


def run(args) -> int:
    from sctc.objects.world import resolve_world_path
    from sctc.tablet import start_tablet
    from sctc.tablet.loop import SWITCH_INTERVAL_S

    # the server's thread gets the interpreter within 0.5 ms instead of 5 ms: the control
    # loop's cycles are not held up behind a page update (see `sctc bench --only tablet`)
    sys.setswitchinterval(SWITCH_INTERVAL_S)
    world = args.world or "kitchen"
    if not resolve_world_path(world).exists():
        print(
            f"sctc tablet: error: no world file {world!r}; give a path or a bundled world "
            "(kitchen, drawer, door)",
            file=sys.stderr,
        )
        return 2
    try:
        h = start_tablet(
            world,
            port=args.port,
            host=args.host,
            user=args.user,
            speed=args.speed,
            rate_hz=args.rate,
            seed=args.seed,
            out_dir=args.out,
        )
    except (OSError, RuntimeError, ValueError) as e:
        print(f"sctc tablet: error: {e}", file=sys.stderr)
        return 1
    print(
        f"sctc tablet: serving {h.url} (world {h.tablet.world_path}, input: {args.user}); "
        "Ctrl-C stops",
        flush=True,
    )
    if args.host not in ("127.0.0.1", "localhost"):
        print(
            "sctc tablet: warning: listening beyond this machine; anyone who can reach the "
            "port can watch, and the first tab to connect controls",
            file=sys.stderr,
        )
    try:
        while h.thread.is_alive():
            time.sleep(0.5)
            if args.duration and h.loop.cycles * 0.001 >= args.duration:
                break
    except KeyboardInterrupt:
        pass
    finally:
        h.close()
    return 0
