"""`caad-sim gate`: run a policy on a baseline's routes and gate it (sequentially with --until-decided);
the gate's options and reports, which `compare --gate` shares."""

from __future__ import annotations

import sys
from pathlib import Path

from caad_sim.cli.common import DEFAULT_JOBS, MAX_REPS, _at_most


def _gate_config(args):
    from caad_sim.runner.gate import load_config

    return load_config(args.gate_config, {"ds_margin": args.ds_margin, "ability_alpha": args.ability_alpha,
                                          "confidence": args.confidence, "max_worse_routes": args.max_worse_routes})


def _report_paths(args) -> dict:
    from caad_sim.runner.compare import check_report_path

    return {k: check_report_path(v) for k, v in (("md", args.out), ("junit", args.junit), ("json", args.json)) if v}


def _write_gate_reports(g: dict, outs: dict, rerun: str | None) -> None:
    """The gate's reports where they were asked for, and the markdown on stdout."""
    from caad_sim.atomic import write_json_atomic, write_text_atomic
    from caad_sim.runner.gate import gate_junit, gate_markdown

    report = gate_markdown(g)
    for kind, path in outs.items():
        path.parent.mkdir(parents=True, exist_ok=True)
        if kind == "json":
            write_json_atomic(path, g)
        else:
            write_text_atomic(path, gate_junit(g) if kind == "junit" else report)
    if rerun:
        from caad_sim.viz.scores import log_comparison

        log_comparison(g, rerun)
    print(report)


def cmd_gate(args) -> int:
    from caad_sim.runner.gate import EXIT_PASS, VERDICT_EXIT, gate

    cfg, outs = _gate_config(args), _report_paths(args)
    g = gate(args.a, args.b, cfg)
    _write_gate_reports(g, outs, args.rerun)
    return VERDICT_EXIT[g["verdict"]] if args.gate else EXIT_PASS


def cmd_sequential_gate(args) -> int:
    from caad_sim.runner.executor import policy_slug
    from caad_sim.runner.gate import VERDICT_EXIT
    from caad_sim.runner.sequential import run_gate

    cfg = _gate_config(args)
    if args.results is None:
        args.results = str(Path("results") / f"gate_{policy_slug(args.policy)}")
    for key in ("out", "junit", "json"):  # reports go into the gate's folder unless asked elsewhere
        if getattr(args, key) is None:
            setattr(args, key, str(Path(args.results) / {"out": "gate.md", "junit": "gate.xml", "json": "gate.json"}[key]))
    outs = _report_paths(args)

    def on_look(g):
        if args.until_decided and not args.quiet:
            d = g["driving_score"]
            print(f"look {g['look']}: {g['verdict']} (ΔDS {d['delta']:+.2f} [{d['ci_low']:+.2f}, {d['ci_high']:+.2f}])",
                  file=sys.stderr)

    g = run_gate(args.base, args.policy, args.results, checkpoint=args.checkpoint, max_reps=args.max_reps,
                 until_decided=args.until_decided, config=cfg, jobs=args.jobs, routes=args.routes,
                 progress=not args.quiet, on_look=on_look)
    _write_gate_reports(g, outs, args.rerun)
    return VERDICT_EXIT[g["verdict"]]


def _gate_options(parser) -> None:
    g = parser.add_argument_group("gate thresholds and reports")
    g.add_argument("--gate-config", metavar="FILE.yaml", help="thresholds (GateConfig fields); options below win")
    g.add_argument("--ds-margin", type=float, metavar="DS",
                   help="pass when the whole ΔDS interval lies above -DS, a regression when it lies below, "
                        "inconclusive when it straddles it (default: 3.0, see docs/ci.md)")
    g.add_argument("--confidence", type=float, metavar="P", help="two-sided level of the ΔDS interval (default: 0.95)")
    g.add_argument("--ability-alpha", type=float, metavar="P",
                   help="a regression when an ability's success drops with one-sided exact p below P (default: 0.05)")
    g.add_argument("--max-worse-routes", type=int, metavar="N",
                   help="a regression when more than N route runs got worse (default: list them, do not fail on them)")
    g.add_argument("--junit", metavar="FILE.xml", help="write JUnit XML: one case for DS, one per ability and per route")
    g.add_argument("--json", metavar="FILE.json", help="write every number behind the verdict as JSON")
    g.add_argument("--rerun", metavar="FILE.rrd", help="write a Rerun recording of the two runs side by side "
                   "(per ability and per route, the regressions highlighted)")


def add(sub) -> None:
    gt = sub.add_parser("gate", help="run a policy on a baseline's routes and gate it; --until-decided: one "
                        "repetition at a time",
                        description="Run POLICY on BASE's routes, seed, engine and controller (repetition k, traffic "
                                    "seed + k, in RESULTS/rep<k>) and gate it against BASE, as `compare --gate` does. "
                                    "With --until-decided, gate after every repetition and stop at the first pass or "
                                    "regression; each look spends 1/K of the error rates (Bonferroni over at most K "
                                    "looks, docs/ci.md). Exit 0 pass, 1 regression, 3 inconclusive, 2 bad input.")
    gt.add_argument("base", metavar="BASE", help="the baseline results folder (`caad-sim run --reps K` output)")
    gt.add_argument("--policy", required=True, metavar="REF", help="the policy to gate (as `caad-sim run --policy`)")
    gt.add_argument("--checkpoint", metavar="DIR", help="its checkpoint folder (as `caad-sim run --checkpoint`)")
    gt.add_argument("--results", metavar="DIR",
                    help="the folder for the new runs (one per repetition) and the reports; run again to resume "
                         "(default: results/gate_<policy>)")
    gt.add_argument("--routes", metavar="NAME|FILE", help="BASE's route set, where its name is not a shipped set")
    gt.add_argument("--until-decided", action="store_true", help="gate after every repetition, stop when decided")
    gt.add_argument("--max-reps", type=_at_most(MAX_REPS), metavar="K",
                    help="at most K repetitions (default and most: BASE's)")
    gt.add_argument("--jobs", type=int, default=DEFAULT_JOBS, help="worker processes (default: one per CPU)")
    gt.add_argument("--out", metavar="FILE.md", help="the markdown report (default: RESULTS/gate.md)")
    gt.add_argument("--quiet", action="store_true", help="no progress bars")
    _gate_options(gt)
    gt.set_defaults(func=cmd_sequential_gate)

