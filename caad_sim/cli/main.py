"""The `caad-sim` command: the parser assembled from one module per command, and the one place
that turns every failure into an exit status."""

from __future__ import annotations

import argparse
import sys

from caad_sim import __version__, logs
from caad_sim.cli import collect, compare, export, gate, listing, pdms, replay, report, routes, run, train, validity
from caad_sim.cli.common import EXIT_INTERRUPTED, EXIT_TERMINATED, _error

COMMANDS = (run, collect, train, export, replay, compare, report, gate, validity, pdms, routes, listing)  # --help's order


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="caad-sim",
        description="Closed-loop Bench2Drive-protocol evaluation of driving planners on SUMO, on a CPU.",
        epilog="Example: caad-sim run --routes smoke --policy expert --jobs 2",
    )
    p.add_argument("--version", action="version", version=f"caad-sim {__version__}")
    sub = p.add_subparsers(dest="command", required=True)
    for command in COMMANDS:
        command.add(sub)
    return p


def main(argv=None) -> int:
    from caad_sim.core.errors import SpecError
    from caad_sim.runner.signals import Terminated, terminate_like_interrupt

    args = build_parser().parse_args(argv)
    logs.configure()
    if getattr(args, "jobs", 1) is not None and getattr(args, "jobs", 1) < 1:
        return _error("--jobs: expected a positive number of worker processes")
    try:
        with terminate_like_interrupt():
            return args.func(args)
    except SpecError as e:
        return _error(str(e))
    except FileNotFoundError as e:
        return _error(str(e))
    except (KeyboardInterrupt, Terminated) as e:
        what = "terminated" if isinstance(e, Terminated) else "interrupted"
        resume = " (rerun with --resume to continue)" if args.command in ("run", "collect") else ""
        print(f"\ncaad-sim: {what}; the routes already finished are saved{resume}", file=sys.stderr)
        return EXIT_TERMINATED if isinstance(e, Terminated) else EXIT_INTERRUPTED
    except BrokenPipeError:  # `caad-sim list scenarios | head`
        sys.stderr.close()
        return 0
    except OSError as e:  # the environment's fault (disk full, a file-size limit, a folder where a file goes)
        where = f"{e.filename}: " if e.filename else ""
        resume = "; what was written before is intact (rerun with --resume)" if args.command in ("run", "collect") else ""
        return _error(f"{where}{e.strerror or e}{resume}")


if __name__ == "__main__":
    sys.exit(main())
