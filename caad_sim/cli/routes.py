"""`caad-sim routes`: procedural training routes apart from the evaluation routes, and how far apart."""

from __future__ import annotations

import sys

from caad_sim.cli.common import _at_most, _error


def cmd_routes(args) -> int:
    from caad_sim.scenario.abilities import SCENARIO_TYPES
    from caad_sim.scenario.generate import distance_table, generate, route_set_yaml
    from caad_sim.scenario.spec import load_route_set

    reference = list(load_route_set(args.against).routes)
    if args.action == "distance":
        print(distance_table(list(load_route_set(args.routes).routes), reference))
        return 0
    types = SCENARIO_TYPES if args.type == "all" else args.type.split(",")
    unknown = [t for t in types if t not in SCENARIO_TYPES]
    if unknown:
        return _error(f"--type: expected 'all' or scenario types from `caad-sim list scenarios`, got {unknown[0]!r}")
    routes = [e for k, t in enumerate(types) for e in generate(t, args.n, args.seed, reference, prefix=args.prefix,
                                                               seed_offset=args.n * k)]
    sys.stdout.write(route_set_yaml(args.prefix, f"{args.n} generated routes per type (seed {args.seed}), outside the "
                                    f"exclusion zone of every {args.against} route of the type.", routes))
    return 0


def add(sub) -> None:
    ro = sub.add_parser("routes", help="procedural training routes apart from the evaluation routes, and how far apart",
                        description="generate: N routes per scenario type drawn from the type's whole range, each "
                        "outside the exclusion zone (10 %% on every number, 10 degrees of turn) of every route of "
                        "its type in --against; the route set's YAML goes to stdout. distance: for each route of "
                        "--against, the nearest route of ROUTES in units of that zone (<= 1: a twin).")
    ro.add_argument("action", choices=["generate", "distance"])
    ro.add_argument("routes", nargs="?", default="train", help="distance: the training route set (default: train)")
    ro.add_argument("--type", default="all", help="generate: 'all' or scenario types, comma-separated")
    ro.add_argument("--n", type=_at_most(1000), default=6, help="generate: routes per type (default: 6)")
    ro.add_argument("--seed", type=int, default=0, help="generate: the draw's seed (default: 0, as routes/train.yaml)")
    ro.add_argument("--prefix", default="train", help="generate: route ids are PREFIX_TYPE_I (default: train)")
    ro.add_argument("--against", default="bench220", help="the evaluation routes kept apart (default: bench220)")
    ro.set_defaults(func=cmd_routes)

