"""The `caad-sim` command."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from caad_sim import ROUTE_TIMEOUT_S, __version__, logs, usable_cpus

EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130  # Ctrl-C
EXIT_TERMINATED = 143  # SIGTERM


def _seconds(text: str) -> float:
    import math

    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None
    if not math.isfinite(v) or v < 0 or v > MAX_TIMEOUT_S:
        raise argparse.ArgumentTypeError(f"expected a number of seconds from 0 to {MAX_TIMEOUT_S:g}, got {text!r}")
    return v


MAX_TIMEOUT_S = 7 * 24 * 3600.0  # a week: past ~24.8 days the OS's poll timeout overflows


def _positive(text: str, most: int | None = None) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 1, got {text!r}") from None
    if v < 1 or (most is not None and v > most):
        span = f"from 1 to {most}" if most is not None else ">= 1"
        raise argparse.ArgumentTypeError(f"expected a whole number {span}, got {text!r}")
    return v


def _at_most(most: int):
    def parse(text: str) -> int:
        return _positive(text, most)
    return parse


MAX_REPS = 1000
DEFAULT_JOBS = usable_cpus()


def _error(msg: str) -> int:
    print(f"caad-sim: error: {msg}", file=sys.stderr)
    return EXIT_BAD_INPUT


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
                         reps=args.reps, executor=args.executor, address=args.address, controller=args.controller)
    print(format_summary(summary, out))
    return 0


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


def cmd_train(args) -> int:
    if args.stage == "rl":
        from caad_sim.train.grpo import load_rl_config, train_rl

        if not args.init:
            return _error("--init: expected the imitation checkpoint that GRPO post-trains (--stage rl)")
        cfg = load_rl_config(args.rl_config)
        cfg = cfg.model_copy(update={k: v for k, v in (("seed", args.seed), ("steps", args.steps),
                                                       ("futures", args.futures)) if v is not None})
        result = train_rl(args.data, args.init, args.out, cfg, progress=not args.quiet)
        print(result["report"])
        return 0
    from caad_sim.train.imitation import train

    result = train(args.data, args.config, args.out, progress=not args.quiet, seed=args.seed, epochs=args.epochs,
                   init=args.init)
    print(result["report"])
    return 0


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


def format_summary(s: dict, out: str) -> str:
    fmt = lambda v: "  n/a" if v is None else f"{v:6.2f}"  # noqa: E731
    spread = (s.get("repetitions") or {}).get("spread", {})

    def sd(key: str | None, ability: str | None = None) -> str:  # "± std over repetitions", when there are several
        v = spread.get("abilities", {}).get(ability) if ability else spread.get(key)
        return f"  ± {v['std']:.2f}" if v else ""

    reps = s.get("repetitions", {}).get("reps")
    rows = [
        f"\nResults in {out}  ({s['routes_evaluated']}/{s['routes_total']} route runs"
        + (f", {reps} repetitions: mean ± std over them)" if reps else ")"),
        f"  Driving Score        {fmt(s['driving_score'])}{sd('driving_score')}",
        f"  Success Rate (%)     {fmt(s['success_rate'])}{sd('success_rate')}",
        f"  Efficiency           {fmt(s['efficiency'])}{sd('efficiency')}",
        f"  Comfortness (B2D)    {fmt(s['comfortness'])}{sd('comfortness')}",
        f"  Comfortness (corr.)  {fmt(s['comfortness_corrected'])}{sd('comfortness_corrected')}",
    ]
    rows += [f"  {k:<20} {fmt(v)}{sd(None, k)}" for k, v in s["abilities"].items()]
    rows.append("\n  per type                                      routes     DS     SR")
    for t, v in s["per_type"].items():
        rows.append(f"  {t:<44} {v['routes']:>4} {fmt(v['driving_score'])} {fmt(v['success_rate'])}")
    return "\n".join(rows)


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


def cmd_replay(args) -> int:
    from caad_sim.core.errors import SpecError
    from caad_sim.viz import replay

    paths = replay.find_recordings(args.result_dir, args.route, args.rep)
    if args.screenshot or args.video:
        if args.screenshot and args.video:
            raise SpecError(args.result_dir, "--screenshot/--video", "one of the two per call")
        paths = [p for p in paths if p.name != replay.SUMMARY_RRD]
        if args.route is not None and len(paths) > 1:
            raise SpecError(args.result_dir, "--rep", f"one repetition of route {args.route} "
                            f"({len(paths)} recordings match: --rep 0 to {len(paths) - 1})")
        path = paths[0] if args.route is not None else replay.pick_route_recording(paths)
        if args.video:
            return replay.video(path, args.video, every=args.every, fps=args.fps, size=args.size or "640x640",
                                progress=not args.quiet)
        return replay.screenshot(path, args.screenshot, step=args.step, size=args.size or "1280x720",
                                 renderer=args.renderer)
    return replay.open_viewer(paths, web=args.web)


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


def cmd_report(args) -> int:
    from caad_sim.viz.report import build_report

    out = args.out or str(Path(args.results[0]) / "report.html")
    got = build_report(args.results, out, types=args.types, abilities=args.abilities,
                       thumbnails=not args.no_thumbnails, progress=not args.quiet)
    verdict = f", gate: {got['gate_verdict']}" if got["gate_verdict"] else ""
    print(f"caad-sim: {got['out']} ({len(got['runs'])} run(s), {got['failed_routes']} failed route(s), "
          f"{got['thumbnails']} thumbnail(s){verdict})", file=sys.stderr)
    return 0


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


def _selection_options(parser, types_help: str, abilities_help: str) -> None:
    parser.add_argument("--types", metavar="T1,T2", help=f"{types_help} (`caad-sim list scenarios`)")
    parser.add_argument("--abilities", metavar="A1,A2", help=f"{abilities_help} (Overtaking, Merging, "
                        "Emergency_Brake, Give_Way, Traffic_Signs)")


def build_parser() -> argparse.ArgumentParser:
    from caad_sim.backends.registry import DEFAULT_ENGINE, ENGINES
    from caad_sim.vehicle.controller import CONTROLLERS, DEFAULT_CONTROLLER

    p = argparse.ArgumentParser(
        prog="caad-sim",
        description="Closed-loop Bench2Drive-protocol evaluation of driving planners on SUMO, on a CPU.",
        epilog="Example: caad-sim run --routes smoke --policy expert --jobs 2",
    )
    p.add_argument("--version", action="version", version=f"caad-sim {__version__}")
    sub = p.add_subparsers(dest="command", required=True)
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
    tr = sub.add_parser("train", help="train the CaAD reference planner by imitation",
                        description="Train on one or more data folders from `caad-sim collect`, selecting the epoch "
                                    "on a held-out part of their routes; writes a checkpoint folder (config.json, "
                                    "model.safetensors), the loss curves (PNG and Rerun) and the held-out errors. "
                                    "--stage rl post-trains --init with GRPO, selecting the step by the held-out "
                                    "reward.")
    tr.add_argument("--data", required=True, nargs="+", metavar="DIR", help="data folder(s)")
    tr.add_argument("--config", default="caad-small", metavar="NAME|FILE",
                    help="a named configuration (caad-small, base, temporal-selection, no-ego-centric, tiny) or a "
                         "YAML file of TrainConfig fields (default: caad-small)")
    tr.add_argument("--out", required=True, help="the checkpoint folder to write")
    tr.add_argument("--seed", type=int, help="training seed (default: the config's)")
    tr.add_argument("--epochs", type=_positive, help="epochs (default: the config's)")
    tr.add_argument("--init", metavar="DIR", help="start from this checkpoint's weights (same model config); "
                    "with --stage rl, the checkpoint GRPO post-trains")
    tr.add_argument("--stage", choices=["il", "rl"], default="il",
                    help="il: imitation (default); rl: GRPO post-training of --init's ego policy with CaAD's reward "
                         "(docs/training.md, \"GRPO\")")
    tr.add_argument("--rl-config", metavar="FILE.yaml", help="--stage rl: a YAML file of RLConfig fields")
    tr.add_argument("--steps", type=_positive, help="--stage rl: GRPO steps (default: the RL config's)")
    tr.add_argument("--futures", choices=["predicted", "logged"],
                    help="--stage rl: score each mode's rollouts against the joint head's agent futures of that "
                         "mode (predicted, the paper's appendix) or the logged ones (its NAVSIM section)")
    tr.add_argument("--quiet", action="store_true", help="no progress bar")
    tr.set_defaults(func=cmd_train)
    rp = sub.add_parser("replay", help="open the Rerun recordings of a results folder",
                        description="Open the recordings written by `caad-sim run ... --rerun` in the Rerun viewer: "
                                    "the run's scores (summary.rrd) first, then every route run's; native, in the "
                                    "browser (--web, bound to 127.0.0.1), one route's frame as a PNG (--screenshot) or its video (--video).")
    rp.add_argument("result_dir", metavar="RESULT_DIR", help="a results folder")
    rp.add_argument("--route", metavar="ID", help="only this route id (default: every recording in the folder)")
    rp.add_argument("--rep", type=int, metavar="K", help="only this repetition of --route (default: all of them)")
    rp.add_argument("--web", action="store_true", help="serve the web viewer on http://127.0.0.1:9090 instead")
    rp.add_argument("--screenshot", metavar="FILE.png",
                    help="render one frame headless to FILE.png and exit; without --route, of the first route "
                         "run with an infraction")
    rp.add_argument("--step", type=int, help="the step --screenshot renders (default: the first infraction, else the last)")
    rp.add_argument("--renderer", choices=("auto", "rerun", "topdown"), default="auto",
                    help="--screenshot through the Rerun viewer (needs a Vulkan driver) or the matplotlib top-down "
                         "frame; auto: the viewer where it can render, else top-down")
    rp.add_argument("--video", metavar="FILE.mp4",
                    help="write the route run as an H.264 video from the top-down renderer and exit; without "
                         "--route, of the first route run with an infraction")
    rp.add_argument("--every", type=int, default=1, metavar="N", help="--video: every N-th step (default 1)")
    rp.add_argument("--fps", type=int, default=10, help="--video: frames per second (default 10: real time at --every 1)")
    rp.add_argument("--size", metavar="WxH", help="picture size in pixels (default 1280x720 for --screenshot, "
                                                   "640x640 for --video)")
    rp.add_argument("--quiet", action="store_true", help="no progress bar")
    rp.set_defaults(func=cmd_replay)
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
    rep = sub.add_parser("report", help="one self-contained HTML page of one or more results folders",
                         description="Write one self-contained HTML page (no network, no files beside it) for a run "
                                     "or a comparison of runs: the headline numbers, DS/SR and the five abilities as "
                                     "charts, per-type and per-route tables with each route's infractions, the gate "
                                     "verdict of two runs (the second against the first), links to the recordings and "
                                     "a top-down thumbnail of each failed route at its first infraction (from the "
                                     "recordings of `caad-sim run --rerun`).")
    rep.add_argument("results", nargs="+", metavar="RESULTS", help="results folders; with two, the second is gated "
                                                                    "against the first")
    rep.add_argument("--out", metavar="FILE.html", help="where to write the page (default: RESULTS/report.html of "
                                                         "the first folder)")
    _selection_options(rep, "show only the routes of these scenario types, scored as a run of their own",
                       "show only the routes that test these abilities")
    rep.add_argument("--no-thumbnails", action="store_true", help="no top-down pictures (faster on large runs)")
    rep.add_argument("--quiet", action="store_true", help="no progress bar")
    rep.set_defaults(func=cmd_report)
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
    ls = sub.add_parser("list", help="list route sets, scenario types or policies")
    ls.add_argument("what", choices=["routes", "scenarios", "policies"])
    ls.set_defaults(func=cmd_list)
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
