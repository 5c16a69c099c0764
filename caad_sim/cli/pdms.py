"""`caad-sim pdms`: NAVSIM-style open-loop PDM Score on logged expert drives."""

from __future__ import annotations

from pathlib import Path

from caad_sim import ROUTE_TIMEOUT_S
from caad_sim.cli.common import DEFAULT_JOBS, _seconds


def cmd_pdms(args) -> int:
    from caad_sim.runner.openloop import default_paths, run_pdms
    from caad_sim.scenario.spec import load_route_set

    route_set = load_route_set(args.routes)
    if args.route_ids:
        route_set = route_set.subset(args.route_ids)
    out, frames = default_paths(route_set.name, args.policy, args.seed)
    out, frames = Path(args.out or out), Path(args.frames or frames)
    s = run_pdms(route_set, args.policy, out, frames, checkpoint=args.checkpoint, jobs=args.jobs, run_seed=args.seed,
                 progress=not args.quiet, route_timeout=args.route_timeout or None)
    o = s["overall"]
    print(f"\nPDMS {100 * o['score']:.2f} over {o['frames']} frames of {s['routes_logged']} routes "
          f"(NC {100 * o['nc']:.1f}, DAC {100 * o['dac']:.1f}, EP {100 * o['ep']:.1f}, TTC {100 * o['ttc']:.1f}, "
          f"C {100 * o['comfort']:.1f}); {out / 'pdms.md'}")
    return 0


def add(sub) -> None:
    pd = sub.add_parser("pdms", help="NAVSIM-style open-loop PDM Score on logged expert drives",
                        description="Score a policy open loop as NAVSIM does: the expert drives every route once "
                                    "(logged in --frames, reused by later calls); at each 0.5 s frame the policy "
                                    "plans once, its 4 s trajectory is driven by caad-sim's controller and bicycle "
                                    "model, and NAVSIM v1.1's PDMS scores it against the logged agents. Writes "
                                    "pdms.json and pdms.md (overall and per scenario type) to --out (docs/pdms.md).")
    pd.add_argument("--routes", required=True, metavar="NAME|FILE", help="a route set (e.g. bench220, mini54)")
    pd.add_argument("--policy", default="expert", metavar="REF", help="a policy, as for `run` (default: expert, "
                    "scored on the plans it logged)")
    pd.add_argument("--checkpoint", metavar="DIR", help="a checkpoint folder handed to the policy, as for `run`")
    pd.add_argument("--frames", metavar="DIR",
                    help="the logged frames (default: results/pdms_frames/<routes>_seed<seed>)")
    pd.add_argument("--out", help="results folder (default: results/pdms_<routes>_<policy>_seed<seed>)")
    pd.add_argument("--route-ids", nargs="+", metavar="ID", help="only these route ids of the set")
    pd.add_argument("--seed", type=int, default=0, help="run seed of the expert's logged drives (default: 0)")
    pd.add_argument("--jobs", type=int, default=DEFAULT_JOBS, help="worker processes")
    pd.add_argument("--route-timeout", type=_seconds, default=ROUTE_TIMEOUT_S, metavar="SECONDS",
                    help=f"wall-clock limit of one route's logging or scoring; past it the route's frames score 0 "
                         f"(default: {ROUTE_TIMEOUT_S:g}; 0: no limit)")
    pd.add_argument("--quiet", action="store_true", help="no progress bar")
    pd.set_defaults(func=cmd_pdms)

