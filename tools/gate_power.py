"""The gate's power study (docs/ci.md): how often it says regression, pass or inconclusive for known
regressions and for null pairs, at K repetitions, and what the new run costs.

Given a BASE folder of `caad-sim run --reps R` (traffic seeds s .. s+R-1), folders of known
regressions run on the same seeds (`--new NAME=DIR`) and a folder of the BASE policy on disjoint
seeds (`--null DIR`), each draw picks K of the R repetitions and gates the paired Driving Score
differences as `caad-sim compare --gate` does at K repetitions (fixed K, the full level) and as
`caad-sim gate --until-decided --max-reps K` does (Bonferroni over K looks). A null draw pairs K
BASE repetitions with K repetitions of the null folder, as a new checkpoint of equal quality meets
other traffic. Draws of K out of R overlap, so the rates are those of this one set of runs: their
uncertainty is at least the binomial one over the draws printed beside them. The abilities' sign
tests are left out: this is the Driving Score's power.

    python tools/gate_power.py --base results/caad_s0 --null results/caad_s6 \\
        --new "-2 DS=results/caad_n0.1" --new "-5 DS=results/caad_n0.2" --ks 1 2 3 5 --margins 0.5 1 2 3
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from pathlib import Path

import numpy as np

from caad_sim.metrics.record import rep_of, route_id_of
from caad_sim.runner.gate import GateConfig, ds_decision
from caad_sim.runner.sequential import sequential_ds


def table(folder: Path) -> tuple[dict[str, list[float]], float, str]:
    """({route: [DS per repetition]}, CPU seconds of one repetition, route set) of a results folder."""
    doc = json.loads((folder / "checkpoint.json").read_text())
    run = json.loads((folder / "run.json").read_text())
    ds: dict[str, dict[int, float]] = defaultdict(dict)
    cpu = 0.0
    for r in doc["_checkpoint"]["records"]:
        ds[route_id_of(r["route_id"])][rep_of(r)] = r["scores"]["score_composed"]
        cpu += r["meta"]["duration_system"]
    reps = int(run.get("reps", 1))
    return {k: [v[j] for j in range(reps)] for k, v in ds.items()}, cpu / reps, run["route_set"]


def rates(base, other, k: int, draws: int, cfg: GateConfig, rng, paired: bool):
    routes = sorted(base)
    R = len(base[routes[0]])
    fixed, seq, used = defaultdict(int), defaultdict(int), []
    for d in range(draws):
        pick = np.sort(rng.choice(R, size=k, replace=False))
        pick_other = pick if paired else np.sort(rng.choice(len(other[routes[0]]), size=k, replace=False))
        deltas = [[other[r][j] - base[r][i] for i, j in zip(pick, pick_other)] for r in routes]
        c = cfg.model_copy(update={"bootstrap_seed": d})
        fixed[ds_decision(deltas, c)[2]] += 1
        n, verdict = sequential_ds(np.array(deltas), c, max_reps=k)
        seq[verdict] += 1
        used.append(n)
    share = lambda counts, v: 100.0 * counts[v] / draws  # noqa: E731
    return share, fixed, seq, float(np.mean(used))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--base", type=Path, required=True)
    ap.add_argument("--null", type=Path, required=True)
    ap.add_argument("--new", action="append", default=[], metavar="NAME=DIR")
    ap.add_argument("--ks", type=int, nargs="+", default=[1, 2, 3, 5])
    ap.add_argument("--margins", type=float, nargs="+", default=[1.0, 3.0])
    ap.add_argument("--draws", type=int, default=200)
    ap.add_argument("--resamples", type=int, default=2000)
    args = ap.parse_args()
    base, _, route_set = table(args.base)
    cases = [("null (other seeds)", args.null, False)] + [(n, Path(p), True) for n, p in
                                                           (x.split("=", 1) for x in args.new)]
    print("| route set | NEW | true ΔDS (all R) | margin | K | regression (K fixed) | pass | inconclusive "
          "| regression (sequential) | pass | mean reps used | CPU min of NEW at K |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    rng = np.random.default_rng(0)
    for name, folder, paired in cases:
        other, cpu, _ = table(folder)
        truth = float(np.mean([np.mean(other[r]) - np.mean(base[r]) for r in base]))
        for margin in args.margins:
            cfg = GateConfig(ds_margin=margin, bootstrap_resamples=args.resamples)
            for k in args.ks:
                share, fixed, seq, used = rates(base, other, k, args.draws, cfg, rng, paired)
                print(f"| {route_set} | {name} | {truth:+.2f} | {margin:g} | {k} | {share(fixed, 'regression'):.1f} % "
                      f"| {share(fixed, 'pass'):.1f} % | {share(fixed, 'inconclusive'):.1f} % "
                      f"| {share(seq, 'regression'):.1f} % | {share(seq, 'pass'):.1f} % | {used:.2f} "
                      f"| {k * cpu / 60.0:.1f} |")


if __name__ == "__main__":
    main()
