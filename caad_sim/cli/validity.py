"""`caad-sim validity`: the expert without one skill at a time."""

from __future__ import annotations

from caad_sim.cli.common import DEFAULT_JOBS, _error


def cmd_validity(args) -> int:
    from caad_sim.runner.validity import LADDER, markdown, run_ladder
    from caad_sim.scenario.spec import load_route_set

    unknown = [v for v in args.variants or () if v not in LADDER]
    if unknown:
        return _error(f"--variants: expected some of {', '.join(LADDER)}, got {unknown[0]!r}")
    route_set = load_route_set(args.routes)
    result = run_ladder(route_set, args.out, variants=args.variants, jobs=args.jobs, seed=args.seed,
                        progress=not args.quiet, resume=args.resume)
    print(markdown(result))
    return 0


def add(sub) -> None:
    va = sub.add_parser("validity", help="the expert without one skill at a time: do the scores fall where they should?",
                        description="Run the full expert and each validity variant (an expert config in policies/ "
                                    "that lacks one skill) on a route set, and check that each variant loses the "
                                    "abilities and types it is expected to (docs/validity.md). Writes one results "
                                    "folder per policy, validity.json and validity.md into --out.")
    va.add_argument("--routes", default="mini54", metavar="NAME|FILE", help="a route set (default: mini54)")
    va.add_argument("--out", required=True, help="the folder for the results")
    va.add_argument("--variants", nargs="+", metavar="NAME", help="only these variants (default: all)")
    va.add_argument("--jobs", type=int, default=DEFAULT_JOBS, help="worker processes (default: one per CPU)")
    va.add_argument("--seed", type=int, default=0, help="run seed (default: 0)")
    va.add_argument("--resume", action="store_true", help="continue the folders already there")
    va.add_argument("--quiet", action="store_true", help="no progress bars")
    va.set_defaults(func=cmd_validity)

