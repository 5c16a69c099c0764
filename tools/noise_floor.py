"""The noise floor behind the gate's default thresholds (docs/ci.md).

Given results folders of `caad-sim run --reps K`, prints for each the spread of the headline
scores over the repetitions, how much single routes move between traffic seeds, and, for pairs
of folders of the same policy on disjoint seeds (`--null A:B`), what the gate says when nothing
but the traffic differs: its false-alarm check.

    python tools/noise_floor.py results/mini54_idm_seed0_reps5 ... --null results/idm_s0:results/idm_s5
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from collections import defaultdict
from pathlib import Path

from caad_sim.metrics.record import route_id_of


def spread_row(folder: Path) -> str:
    s = json.loads((folder / "summary.json").read_text())
    run = json.loads((folder / "run.json").read_text())
    reps = s["repetitions"]
    sp = reps["spread"]
    doc = json.loads((folder / "checkpoint.json").read_text())
    by_route = defaultdict(list)
    for r in doc["_checkpoint"]["records"]:
        by_route[route_id_of(r["route_id"])].append((r["scores"]["score_composed"], r["status"]))
    route_sd = statistics.mean(statistics.stdev(d for d, _ in v) for v in by_route.values())
    moving = sum(1 for v in by_route.values() if len({st for _, st in v}) > 1 or len({d for d, _ in v}) > 1)
    f = lambda k: f"{sp[k]['mean']:.2f} ± {sp[k]['std']:.2f} ({sp[k]['min']:.2f}–{sp[k]['max']:.2f})"  # noqa: E731
    return (f"| {run['policy']} | {run['seed']}–{run['seed'] + reps['reps'] - 1} | {f('driving_score')} "
            f"| {f('success_rate')} | {f('ability_mean')} | {route_sd:.2f} | {moving} of {len(by_route)} |")


def null_row(a: Path, b: Path) -> str:
    from caad_sim.runner.gate import PAIRED_KEYS, gate

    g = gate(a, b, paired_keys=tuple(k for k in PAIRED_KEYS if k != "seed"))
    d = g["driving_score"]
    pmin = min((x["p_drop"] for x in g["abilities"].values()), default=1.0)
    return (f"| {g['base']['policy']} | seeds {g['base']['seed']}… vs {g['new']['seed']}… | {d['delta']:+.2f} "
            f"| [{d['ci_low']:+.2f}, {d['ci_high']:+.2f}] | {pmin:.3f} | {len(g['worse'])} | {g['verdict']} |")


def seed_table(folders: list[Path]) -> dict[str, dict[int, float]]:
    """{route id: {traffic seed: DS}} over folders of one policy (seed = the run's seed + rep)."""
    table: dict[str, dict[int, float]] = defaultdict(dict)
    for folder in folders:
        seed = json.loads((folder / "run.json").read_text())["seed"]
        for r in json.loads((folder / "checkpoint.json").read_text())["_checkpoint"]["records"]:
            rid, rep = r["route_id"].rsplit("_rep", 1)
            table[rid][seed + int(rep)] = r["scores"]["score_composed"]
    return table


def split_rows(policy: str, folders: list[Path], k: int, draws: int, margins=(1.5, 2.0, 3.0)) -> str:
    """Draw `draws` random pairs of disjoint k-seed sets from the seeds the folders hold, gate one
    against the other on ΔDS (the CLI's bootstrap) and report the lower bounds: the false alarms
    a margin would raise for a policy that only met other traffic."""
    import numpy as np

    from caad_sim.runner.gate import GateConfig, bootstrap_mean_ci

    table = seed_table(folders)
    seeds = sorted(set.intersection(*(set(v) for v in table.values())))
    if len(seeds) < 2 * k:
        raise SystemExit(f"{policy}: {len(seeds)} seeds, need {2 * k} for k = {k}")
    rng, cfg, lows = np.random.default_rng(0), GateConfig(), []
    for _ in range(draws):
        pick = rng.permutation(seeds)
        a, b = pick[:k], pick[k:2 * k]
        groups = [[v[int(sb)] - v[int(sa)] for sa, sb in zip(a, b)] for v in table.values()]
        lo, _ = bootstrap_mean_ci(groups, cfg.confidence, 2000, int(rng.integers(1 << 31)))
        lows.append(lo)
    lows = np.array(lows)
    alarms = " | ".join(f"{100.0 * np.mean(lows < -m):.0f} %" for m in margins)
    return (f"| {policy} | {len(seeds)} | {k} | {draws} | {np.median(lows):+.2f} | {np.quantile(lows, 0.05):+.2f} "
            f"| {alarms} |")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("folders", nargs="+", type=Path, help="results folders of runs with --reps")
    p.add_argument("--null", nargs="*", default=[], metavar="A:B",
                   help="two folders of one policy on disjoint seeds, gated against each other")
    p.add_argument("--splits", nargs="*", default=[], metavar="POLICY=A[,B]:K",
                   help="folders of one policy; random disjoint K-seed sets gated against each other")
    p.add_argument("--draws", type=int, default=200)
    args = p.parse_args(argv)
    print("| policy | traffic seeds | DS | SR (%) | ability mean | per-route DS std | routes that move |")
    print("|---|---|---|---|---|---:|---:|")
    for folder in args.folders:
        print(spread_row(folder))
    if args.null:
        print("\n| policy | pairs | ΔDS | 95% interval | min ability p | route runs worse | verdict (defaults) |")
        print("|---|---|---:|---|---:|---:|---|")
        for pair in args.null:
            a, b = pair.split(":")
            print(null_row(Path(a), Path(b)))
    if args.splits:
        print("\n| policy | seeds | K | draws | median lower bound | 5th percentile | false alarms at margin 1.5 "
              "| at 2.0 | at 3.0 |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
        for spec in args.splits:
            head, k = spec.rsplit(":", 1)
            policy, folders = head.split("=", 1)
            print(split_rows(policy, [Path(f) for f in folders.split(",")], int(k), args.draws))
    return 0


if __name__ == "__main__":
    sys.exit(main())
