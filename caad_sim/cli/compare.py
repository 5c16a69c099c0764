"""`caad-sim compare`: two results folders side by side, or (--gate) the gate's verdict on them."""

from __future__ import annotations

from caad_sim.cli.common import _selection_options
from caad_sim.cli.gate import _gate_options, cmd_gate


def cmd_compare(args) -> int:
    if args.gate or args.rerun or args.junit or args.json:
        if args.types or args.abilities:
            from caad_sim.core.errors import SpecError

            raise SpecError(args.b, "--types/--abilities", "no selection with --gate: the gate decides on every "
                            "route the two folders share (run the selection with `caad-sim run --types` instead)")
        return cmd_gate(args)
    from caad_sim.runner.compare import compare, compare_markdown, write_report
    from caad_sim.scenario.abilities import type_filter

    c = compare(args.a, args.b, wanted=type_filter(args.types, args.abilities))
    if args.out:
        write_report(c, args.out)
    print(compare_markdown(c))
    return 0


def add(sub) -> None:
    cp = sub.add_parser("compare", help="two results folders side by side; --gate: is NEW worse than BASE?",
                        description="Put each route's Driving Score from two results folders side by side: the same "
                                    "policy on --backend sumo and --backend highway (the cross-engine report), or two "
                                    "checkpoints on one engine. With --gate, a paired regression test of NEW against "
                                    "BASE on the same routes, repetitions and seed (docs/ci.md): exit 0 pass, "
                                    "1 regression, 3 inconclusive (not enough evidence either way), 2 bad input.")
    cp.add_argument("a", metavar="BASE")
    cp.add_argument("b", metavar="NEW")
    cp.add_argument("--out", metavar="FILE", help="also write the report (.md, or .json for the numbers)")
    cp.add_argument("--gate", action="store_true", help="decide: exit 0 pass, 1 regression, 3 inconclusive")
    _selection_options(cp, "compare only the routes of these scenario types", "compare only the routes that test "
                       "these abilities")
    _gate_options(cp)
    cp.set_defaults(func=cmd_compare)

