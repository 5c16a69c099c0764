"""`caad-sim run`: every route of a set, closed-loop, scored with Bench2Drive's metrics."""

from __future__ import annotations

from caad_sim import ROUTE_TIMEOUT_S
from caad_sim.cli.common import DEFAULT_JOBS, MAX_REPS, _at_most, _error, _seconds, _selection_options, format_summary


def _recording(rerun: bool):
    """--rerun: the Rerun recorder the runner is handed (it sits below the viewer, so it imports none)."""
    if not rerun:
        return None
    from caad_sim.viz.recorder import RERUN

    return RERUN


def cmd_run(args) -> int:
    from caad_sim.runner.executor import default_out, run_routes, selected_route_ids
    from caad_sim.scenario.spec import load_route_set

    route_set = load_route_set(args.routes)
    args.route_ids = selected_route_ids(route_set, args.route_ids, args.types, args.abilities)
    if args.out is not None and not args.out.strip():
        return _error("--out: expected a folder path, got ''")
    if args.address and args.executor != "ray":
        return _error("--address: expected --executor ray with it (the local pool has no cluster address)")
    out = args.out or str(default_out(route_set.name, args.policy, args.seed))
    summary = run_routes(route_set, args.policy, out, jobs=args.jobs, seed=args.seed, backend=args.backend,
                         resume=args.resume, route_ids=args.route_ids, progress=not args.quiet,
                         rerun=_recording(args.rerun), route_timeout=args.route_timeout or None, checkpoint=args.checkpoint,
                         reps=args.reps, executor=args.executor, address=args.address, controller=args.controller,
                         roads=args.roads)
    print(format_summary(summary, out))
    return 0


def add(sub) -> None:
    from caad_sim.backends.registry import DEFAULT_ENGINE, ENGINES
    from caad_sim.scenario.towns import ROAD_SOURCES
    from caad_sim.vehicle.controller import CONTROLLERS, DEFAULT_CONTROLLER

    run = sub.add_parser("run", help="evaluate a policy on a route set",
                         description="Run every route of a set closed-loop and score it with Bench2Drive's metrics. "
                                     "Writes checkpoint.json (leaderboard format), one metric_info.json per route, "
                                     "summary.json and summary.md to the results folder.")
    run.add_argument("--routes", required=True, metavar="NAME|FILE",
                     help="a shipped route set (see `caad-sim list routes`) or a route-set YAML file")
    run.add_argument("--policy", default="expert", metavar="REF",
                     help="a policy: a name (see `caad-sim list policies`), module:factory (any importable callable "
                          "returning a Policy), or an entry point of the group caad_sim.policies (default: expert)")
    run.add_argument("--checkpoint", metavar="DIR",
                     help="a checkpoint folder (config.json + model.safetensors) handed to the policy's factory; "
                          "`--policy caad` without it runs the shipped CaAD checkpoint")
    run.add_argument("--backend", default=DEFAULT_ENGINE, choices=list(ENGINES),
                     help="traffic engine: " + ", ".join(f"{e.name} ({e.summary})" for e in ENGINES.values()))
    run.add_argument("--roads", default="template", choices=list(ROAD_SOURCES),
                     help="what each route is laid on: template (default), caad-sim's road templates built from the "
                          "route's length, turn and parameters; carla, its CARLA town's own roads from the route's "
                          "waypoints (public towns only: Town01-07, Town10HD; the set bench220-towns holds their 55 "
                          "routes; docs/roads.md)")
    run.add_argument("--controller", default=DEFAULT_CONTROLLER, choices=list(CONTROLLERS),
                     help="how a policy's Plan becomes the ego's acceleration and steering: tracker (default) executes "
                          "it as planned; hipad is HiP-AD's Bench2Drive PID, which trails plans that change speed "
                          "(docs/policies.md). A policy that returns a Control is not affected")
    run.add_argument("--jobs", type=int, default=DEFAULT_JOBS,
                     help="worker processes, one simulation each (default: one per CPU this process may use); results do not "
                          "depend on it")
    run.add_argument("--executor", default="local", choices=["local", "ray"],
                     help="local: a pool of --jobs worker processes; ray: one Ray task per route run, on a local "
                          "Ray of --jobs CPUs or the cluster at --address (pip install \"caad-sim[ray]\"; docs/scale.md)")
    run.add_argument("--address", metavar="ADDR", help="with --executor ray: a running cluster (ray start --head), "
                     "e.g. 10.0.0.1:6379 or auto")
    run.add_argument("--out", help="results folder (default: results/<routes>_<policy>_seed<seed>)")
    run.add_argument("--resume", action="store_true", help="continue a results folder, skipping routes already scored")
    run.add_argument("--seed", type=int, default=0, help="run seed, combined with each route's own seed (default: 0)")
    run.add_argument("--route-ids", nargs="+", metavar="ID", help="run only these route ids of the set")
    _selection_options(run, "run only the routes of these scenario types", "run only the routes that test these abilities")
    run.add_argument("--reps", type=_at_most(MAX_REPS), default=1, metavar="K",
                     help="run every route K times, repetition k with traffic seed --seed + k, recorded as the "
                          "leaderboard's RouteScenario_<id>_rep<k>; summaries give the mean and spread (default: 1)")
    run.add_argument("--route-timeout", type=_seconds, default=ROUTE_TIMEOUT_S, metavar="SECONDS",
                     help="wall-clock limit of one route; a route past it ends 'Failed - Agent timed out' and the run "
                          f"goes on (default: {ROUTE_TIMEOUT_S:g}; 0: no limit)")
    run.add_argument("--quiet", action="store_true", help="no progress bar")
    run.add_argument("--rerun", action="store_true",
                     help="write a Rerun recording per route (RouteScenario_<id>_rep<k>.rrd) and one of the run's "
                          "scores (summary.rrd); see `caad-sim replay`")
    run.set_defaults(func=cmd_run)

