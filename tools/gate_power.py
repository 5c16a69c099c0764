"""The gate's power study (docs/ci.md): how often it says regression, pass or inconclusive for known
regressions and for null pairs, at K repetitions, and what the new run costs.

Given a BASE folder of `caad-sim run --reps R` (traffic seeds s .. s+R-1), folders of known
regressions run on the same seeds (`--new NAME=DIR`) and a folder of the BASE policy on disjoint
seeds (`--null DIR`), each draw picks K of the R repetitions and gates the paired Driving Score
differences as `caad-sim compare --gate` does at K repetitions (fixed K, the full level) and as
`caad-sim gate --until-decided --max-reps K` does (Bonferroni over K looks). A null draw pairs K
BASE repetitions with K repetitions of the null folder, as a new checkpoint of equal quality meets
other traffic. Draws of K out of R overlap, so the rates are those of this one set of runs: their
uncertainty is at least the binomial one over the draws printed beside them. Each draw is the whole
gate (the Driving Score's interval and the abilities' sign tests), as the CLI gives it.

    python tools/gate_power.py --base results/caad_s0 --null results/caad_s6 \\
        --new "-2 DS=results/caad_n0.1" --new "-5 DS=results/caad_n0.2" --ks 1 2 3 5 --margins 0.5 1 2 3
"""

from __future__ import annotations

import argparse
from collections import defaultdict
from pathlib import Path

import numpy as np

from caad_sim.runner.gate import PAIRED_KEYS, GateConfig, RunFolder, gate

UNPAIRED = tuple(k for k in PAIRED_KEYS if k != "seed")  # a null pair meets other traffic on purpose


def cost(run: RunFolder) -> float:
    """CPU seconds of one repetition: the route runs' process time, summed."""
    return sum(r["meta"]["duration_system"] for r in run.records.values()) / int(run.settings["reps"])


def truth(base: RunFolder, other: RunFolder) -> float:
    ds = lambda run: np.mean([r["scores"]["score_composed"] for r in run.records.values()])  # noqa: E731
    return float(ds(other) - ds(base))


def rates(base: RunFolder, other: RunFolder, k: int, draws: int, cfg: GateConfig, rng, paired: bool):
    """Shares of the three verdicts at fixed K and sequentially (at most K looks), and the mean
    repetitions the sequential gate used, over `draws` random choices of K repetitions."""
    R, R_other = int(base.settings["reps"]), int(other.settings["reps"])
    fixed, seq, used = defaultdict(int), defaultdict(int), []
    for d in range(draws):
        pick = rng.choice(R, size=k, replace=False)
        pick_other = pick if paired else rng.choice(R_other, size=k, replace=False)
        b, o = base.select_reps(pick), other.select_reps(pick_other)
        c = cfg.model_copy(update={"bootstrap_seed": d})
        fixed[gate(b, o, c, UNPAIRED)["verdict"]] += 1
        for look in range(1, k + 1):
            verdict = gate(b.first_reps(look), o.first_reps(look), c, UNPAIRED, looks=k)["verdict"]
            if verdict != "inconclusive" or look == k:
                break
        seq[verdict] += 1
        used.append(look)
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
    base = RunFolder(args.base)
    route_set = base.settings["route_set"]
    cases = [("null (other seeds)", args.null, False)] + [(n, Path(p), True) for n, p in
                                                           (x.split("=", 1) for x in args.new)]
    print("| route set | NEW | ΔDS over all R | margin | K | regression (K fixed) | pass | inconclusive "
          "| regression (sequential) | pass | mean reps used | CPU min of NEW at K |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    rng = np.random.default_rng(0)
    for name, folder, paired in cases:
        other = RunFolder(folder)
        for margin in args.margins:
            cfg = GateConfig(ds_margin=margin, bootstrap_resamples=args.resamples)
            for k in args.ks:
                share, fixed, seq, used = rates(base, other, k, args.draws, cfg, rng, paired)
                print(f"| {route_set} | {name} | {truth(base, other):+.2f} | {margin:g} | {k} "
                      f"| {share(fixed, 'regression'):.1f} % | {share(fixed, 'pass'):.1f} % "
                      f"| {share(fixed, 'inconclusive'):.1f} % | {share(seq, 'regression'):.1f} % "
                      f"| {share(seq, 'pass'):.1f} % | {used:.2f} | {k * cost(other) / 60.0:.1f} |")


if __name__ == "__main__":
    main()
