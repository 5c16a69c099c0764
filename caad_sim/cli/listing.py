"""`caad-sim list`: route sets, scenario types or policies."""

from __future__ import annotations


def cmd_list(args) -> int:
    if args.what == "routes":
        from caad_sim.scenario.spec import available_route_sets, load_route_set

        for name in available_route_sets():
            rs = load_route_set(name)
            print(f"{name:<12} {len(rs.routes):>4} routes  {rs.description.strip().splitlines()[0] if rs.description else ''}")
    elif args.what == "scenarios":
        from caad_sim.backends.registry import engines_playing
        from caad_sim.scenario.abilities import SCENARIO_TYPES, abilities_of
        from caad_sim.scenario.spec import available_scenarios, load_scenario

        have = set(available_scenarios())
        for t in SCENARIO_TYPES:
            mark = "+".join(engines_playing(t)) if t in have else "-"
            summary = load_scenario(t).summary.strip().split(".")[0] if t in have else "(not yet recreated)"
            print(f"{t:<44} {mark:<12}  {', '.join(abilities_of(t)):<30} {summary}")
    else:
        from caad_sim.policies.registry import available_policies

        policies = available_policies()
        width = max(map(len, policies))
        for name, desc in policies.items():
            print(f"{name:<{width}}  {desc}")
    return 0


def add(sub) -> None:
    ls = sub.add_parser("list", help="list route sets, scenario types or policies")
    ls.add_argument("what", choices=["routes", "scenarios", "policies"])
    ls.set_defaults(func=cmd_list)

