"""`caad-sim collect`: closed-loop expert runs that write training data."""

from __future__ import annotations

from caad_sim import ROUTE_TIMEOUT_S
from caad_sim.cli.common import DEFAULT_JOBS, _positive, _seconds


def cmd_collect(args) -> int:
    from caad_sim.scenario.spec import load_route_set
    from caad_sim.train.collect import CollectSettings, collect

    route_set = load_route_set(args.routes)
    if args.student is not None:
        from caad_sim.model.checkpoint import load

        load(args.student)  # a bad checkpoint is bad input before any route runs
    settings = CollectSettings(stride=args.stride, noise=not args.no_noise, student=args.student, run_seed=args.seed,
                               max_steps=args.max_steps)
    m = collect(route_set, args.out, settings, jobs=args.jobs, progress=not args.quiet, resume=args.resume,
                route_timeout=args.route_timeout or None)
    print(f"\n{m['rows']} samples from {len(m['routes'])} routes in {args.out} ({m['wall_s']:.0f} s)"
          + (f"; {len(m['failed'])} route(s) gave none: {', '.join(sorted(m['failed']))}" if m["failed"] else ""))
    return 0


def add(sub) -> None:
    co = sub.add_parser("collect", help="closed-loop expert runs that write training data",
                        description="Drive every route of a training set with the privileged expert (or, with "
                                    "--student, a checkpoint, DAgger-style) and write each sampled step's Observation "
                                    "with its labels (the expert's 4 s plan and path, the logged futures of the ego "
                                    "and of every agent) as one Parquet file per route, plus manifest.json.")
    co.add_argument("--routes", default="train", metavar="NAME|FILE", help="a training route set (default: train)")
    co.add_argument("--out", required=True, help="the data folder")
    co.add_argument("--student", metavar="DIR", help="a checkpoint that drives while the expert labels (DAgger)")
    co.add_argument("--stride", type=_positive, default=2, help="sample every N-th 0.1 s step (default: 2)")
    co.add_argument("--no-noise", action="store_true", help="no control-noise bursts while the expert drives")
    co.add_argument("--max-steps", type=_positive, default=2000,
                    help="end a route after this many 0.1 s steps (default: 2000, the tick cap; DAgger: 600)")
    co.add_argument("--seed", type=int, default=0, help="run seed (default: 0)")
    co.add_argument("--jobs", type=int, default=DEFAULT_JOBS, help="worker processes")
    co.add_argument("--resume", action="store_true", help="continue a data folder")
    co.add_argument("--route-timeout", type=_seconds, default=ROUTE_TIMEOUT_S, metavar="SECONDS",
                    help=f"wall-clock limit of one route; a route past it gives no data (default: {ROUTE_TIMEOUT_S:g}; "
                         "0: no limit)")
    co.add_argument("--quiet", action="store_true", help="no progress bar")
    co.set_defaults(func=cmd_collect)

