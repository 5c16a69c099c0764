"""The CaAD paper's ablation (table 3) in the harness: train Base and Models A-E on the same data
with the same budget, for each training seed, run each on mini54 for each run seed, and write the
table beside the paper's, with 95 % hierarchical bootstrap intervals (training seeds, run seeds,
routes) and a verdict on each of the paper's orderings.

    python tools/ablation.py --data data/train-expert --out results/ablation [--seeds 0 1] \
        [--more-seeds 2] [--run-seeds 0 1 2] [--epochs 5] [--rl-steps 100] [--jobs 2] [--doc docs/ablation.md]

Models (the paper's table 3): Base (no joint module), A (Base + GRPO on its marginal planning
head), B (joint module, temporal selection cue), C (joint module, all-agent winner-takes-all), D
(joint module, spatial cue, ego-centric assignment: imitation only), E (D + GRPO). Every step is
skipped when its output exists, so an interrupted ablation continues where it stopped."""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

IL = {"Base": "base", "B": "temporal-selection", "C": "no-ego-centric", "D": "caad-small"}
RL = {"A": "Base", "E": "D"}  # post-trained model -> the imitation model it starts from
ORDER = ["Base", "A", "B", "C", "D", "E"]
PAPER = {"Base": (83.12, 62.96, 63.83), "A": (87.43, 64.81, 66.38), "B": (86.90, 68.52, 66.92),
         "C": (84.76, 64.81, 56.29), "D": (88.61, 75.93, 72.66), "E": (91.05, 79.63, 76.51)}
# (lower, higher) in the paper: D - Base, D - C, D - B, E - D, E - A
CLAIMS = [("Base", "D"), ("C", "D"), ("B", "D"), ("D", "E"), ("A", "E")]


def caad_sim(*args) -> None:
    cmd = [sys.executable, "-m", "caad_sim", *map(str, args)]
    print("+", " ".join(cmd[2:]), flush=True)
    subprocess.run(cmd, check=True)


def timed(walls: dict, wall_file: Path, name: str, *args) -> None:
    """One caad-sim step, its wall time kept at once (an interrupted ablation keeps the rest)."""
    t = time.perf_counter()
    caad_sim(*args)
    walls[name] = round(time.perf_counter() - t, 1)
    wall_file.write_text(json.dumps(walls, indent=1))


def train_all(a, ckpt: Path, walls: dict, wall_file: Path) -> None:
    """Every imitation model of every seed first, then the post-trained ones (each from its seed's
    imitation model)."""
    steps = [(f"{name}_s{seed}", ["--config", preset, "--epochs", a.epochs])
             for name, preset in IL.items() for seed in seeds_of(a, name)]
    steps += [(f"{name}_s{seed}", ["--stage", "rl", "--init", ckpt / f"{start}_s{seed}", "--steps", a.rl_steps,
                                   *(["--rl-config", a.rl_config] if a.rl_config else [])])
              for name, start in RL.items() for seed in seeds_of(a, name)]
    for out_name, args in steps:
        out = ckpt / out_name
        if not (out / "config.json").exists():
            timed(walls, wall_file, out_name, "train", "--data", *a.data, *args, "--seed", out_name.rsplit("_s", 1)[1],
                  "--out", out, "--quiet")


def kept_its_init(checkpoint: Path) -> bool:
    """A GRPO checkpoint whose held-out selection kept step 0: the same weights as its init."""
    return json.loads((checkpoint / "config.json").read_text())["provenance"]["heldout"].get("step") == 0


def run_all(a, ckpt: Path, runs: Path, walls: dict, wall_file: Path) -> None:
    for name in ORDER:  # an imitation model comes before the GRPO model started from it
        for seed in seeds_of(a, name):
            for r in a.run_seeds:
                out = runs / f"{name}_s{seed}_r{r}"
                if (out / "summary.json").exists():
                    continue
                if name in RL and kept_its_init(ckpt / f"{name}_s{seed}"):
                    # the same weights and run seed give the same bytes: its init's run, not a rerun
                    shutil.copytree(runs / f"{RL[name]}_s{seed}_r{r}", out)
                else:
                    timed(walls, wall_file, out.name, "run", "--routes", "mini54", "--policy", "caad", "--checkpoint",
                              ckpt / f"{name}_s{seed}", "--seed", r, "--jobs", a.jobs, "--out", out, "--quiet")


def per_route(folder: Path) -> tuple[dict[str, float], dict[str, bool], float]:
    """Each route's DS and success, and the run's ability mean."""
    from caad_sim.metrics.record import is_success, route_id_of

    doc = json.loads((folder / "checkpoint.json").read_text())
    ds, ok = {}, {}
    for rec in doc["_checkpoint"]["records"]:
        rid = route_id_of(rec["route_id"])
        ds[rid], ok[rid] = float(rec["scores"]["score_composed"]), bool(is_success(rec))
    return ds, ok, float(json.loads((folder / "summary.json").read_text())["abilities"]["mean"])


def hierarchical_bootstrap(table: np.ndarray, n: int = 2000, seed: int = 0) -> tuple[float, float]:
    """95 % percentile interval of the mean of a (training seeds, run seeds, routes) table, resampled
    as the runs were made: training seeds with replacement, then run seeds within each drawn
    training seed, then routes (one draw of routes for the whole resample, since every run drives
    the same routes). A training seed that dominates then widens the interval as it should,
    where resampling the runs as exchangeable would not. Deterministic for a seed."""
    rng = np.random.default_rng(seed)
    S, R, N = table.shape
    means = np.empty(n)
    for k in range(n):
        s = rng.integers(S, size=S)
        r = rng.integers(R, size=(S, R))
        routes = rng.integers(N, size=N)
        means[k] = table[s[:, None], r][:, :, routes].mean()
    return float(np.percentile(means, 2.5)), float(np.percentile(means, 97.5))


def claim_verdict(diff: np.ndarray) -> dict:
    """A paired difference (training seeds, run seeds, routes) of the paper's higher model less its
    lower one: its mean, hierarchical interval and per-training-seed means, and the verdict.
    Supported: the interval lies above 0 and every training seed's mean difference is positive;
    contradicted: the interval lies below 0; inconclusive otherwise (the same plans included)."""
    mean = float(diff.mean())
    lo, hi = hierarchical_bootstrap(diff)
    per_seed = [float(d.mean()) for d in diff]
    if not diff.any():
        verdict = "inconclusive (the same plans)"
    elif lo > 0 and all(m > 0 for m in per_seed):
        verdict = "supported"
    elif hi < 0:
        verdict = "contradicted"
    else:
        verdict = "inconclusive"
    return {"mean": mean, "lo": lo, "hi": hi, "per_seed": per_seed, "verdict": verdict}


def plot(stats: dict, path: Path) -> None:
    """Each model's DS with its 95 % interval, beside the paper's."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    x = np.arange(len(ORDER))
    mean = np.array([stats[n][0] for n in ORDER])
    err = np.array([[stats[n][0] - stats[n][1], stats[n][2] - stats[n][0]] for n in ORDER]).T
    fig, ax = plt.subplots(figsize=(6.5, 3.6), dpi=110)
    ax.errorbar(x - 0.1, mean, yerr=err, fmt="o", capsize=4, label="caad-sim (95 % interval)")
    ax.plot(x + 0.1, [PAPER[n][0] for n in ORDER], "s", color="#7f7f7f", label="the paper (Bench2Drive, CARLA)")
    ax.set_xticks(x, ORDER)
    ax.set_ylabel("Driving Score, mini54")
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncols=2, frameon=False)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)


def seeds_of(a, name: str) -> list[int]:
    """The training seeds a model has: every seed, and --more-seeds for Base and D (and the GRPO
    models started from them)."""
    return list(a.seeds) + (list(a.more_seeds) if name in ("Base", "D") or RL.get(name) in ("Base", "D") else [])


def report(a, runs: Path, walls: dict) -> tuple[str, dict]:
    rows, tables, stats = [], {}, {}
    for name in ORDER:
        seeds = seeds_of(a, name)
        got = {(s, r): per_route(runs / f"{name}_s{s}_r{r}") for s in seeds for r in a.run_seeds}
        routes = sorted(next(iter(got.values()))[0])
        ds = np.array([[[got[s, r][0][x] for x in routes] for r in a.run_seeds] for s in seeds])
        sr = np.array([[[100.0 * got[s, r][1][x] for x in routes] for r in a.run_seeds] for s in seeds])
        ab = np.array([g[2] for g in got.values()])
        tables[name] = dict(zip(seeds, ds))
        lo, hi = hierarchical_bootstrap(ds)
        slo, shi = hierarchical_bootstrap(sr)
        stats[name] = (float(ds.mean()), lo, hi)
        p = PAPER[name]
        per_seed = ", ".join(f"{d.mean():.1f}" for d in ds)
        rows.append(f"| {name} | {ds.mean():.2f} [{lo:.2f}, {hi:.2f}] | {per_seed} | {sr.mean():.2f} [{slo:.2f}, {shi:.2f}] | "
                    f"{ab.mean():.2f} ± {ab.std(ddof=1) if len(ab) > 1 else 0.0:.2f} | {p[0]:.2f} | {p[1]:.2f} | {p[2]:.2f} |")
    claims = []
    for lo_name, hi_name in CLAIMS:
        common = [s for s in tables[hi_name] if s in tables[lo_name]]  # paired: the same seeds, runs and routes
        c = claim_verdict(np.array([tables[hi_name][s] - tables[lo_name][s] for s in common]))
        signs = ", ".join(f"s{s} {m:+.1f}" for s, m in zip(common, c["per_seed"]))
        claims.append(f"| {hi_name} − {lo_name} | {c['mean']:+.2f} [{c['lo']:+.2f}, {c['hi']:+.2f}] | {signs} | "
                      f"{c['verdict']} |")
    n = len(a.run_seeds)
    return "\n".join([
        f"Training seeds {a.seeds} for every model{f' and {a.more_seeds} for Base and D' if a.more_seeds else ''}, "
        f"run seeds {a.run_seeds}: {n} mini54 runs per model and training seed. Intervals are 95 % hierarchical "
        "bootstrap intervals (training seeds, then run seeds, then routes; 2000 resamples); the ability mean is the "
        "mean ± sample standard deviation over runs. A paper's ordering is **supported** when its interval lies above "
        "0 and every training seed agrees in sign, **contradicted** when it lies below 0, **inconclusive** otherwise.",
        "",
        "| model | DS (ours) | DS by training seed | SR % (ours) | ability mean (ours) | DS (paper) | SR % (paper) "
        "| ability mean (paper) |",
        "|---|---:|---:|---:|---:|---:|---:|---:|", *rows, "",
        "| the paper's ordering | ΔDS (ours), 95 % interval | by training seed | verdict |", "|---|---:|---|---|",
        *claims, "",
        f"Compute: {sum(walls.values()) / 3600:.2f} h on this machine's 2 cores "
        f"(training {sum(v for k, v in walls.items() if '_r' not in k) / 60:.0f} min, "
        f"mini54 runs {sum(v for k, v in walls.items() if '_r' in k) / 60:.0f} min). Wall minutes per model:", "",
        *compute_table(walls, sorted(set(a.seeds) | set(a.more_seeds))),
    ]), stats


def compute_table(walls: dict[str, float], seeds: list[int]) -> list[str]:
    """Minutes of training and of the mini54 runs per model and training seed, from the step
    names (`<model>_s<seed>` trains, `<model>_s<seed>_r<run seed>` runs)."""
    models = list(dict.fromkeys(k.split("_s")[0] for k in walls))
    head = ["model", *[f"train s{s}" for s in seeds], *[f"mini54 runs s{s}" for s in seeds]]
    rows = ["| " + " | ".join(head) + " |", "|---|" + "---:|" * (len(head) - 1)]
    for m in models:
        train = [walls.get(f"{m}_s{s}") for s in seeds]
        runs = [sum(v for k, v in walls.items() if k.startswith(f"{m}_s{s}_r")) or None for s in seeds]
        rows.append("| " + " | ".join([m, *(f"{v / 60:.1f}" if v else "" for v in train + runs)]) + " |")
    return rows


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--data", nargs="+", required=True, help="training data folders (caad-sim collect)")
    p.add_argument("--out", type=Path, default=Path("results/ablation"))
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1], help="training seeds of every model")
    p.add_argument("--more-seeds", type=int, nargs="*", default=[2],
                   help="training seeds for Base and D only (and A and E started from them): default 2, so that "
                        "the two models the paper's main claim compares have 3")
    p.add_argument("--run-seeds", type=int, nargs="+", default=[0, 1, 2])
    p.add_argument("--epochs", type=int, default=5, help="imitation epochs of every model (default: 5)")
    p.add_argument("--rl-steps", type=int, default=100, help="GRPO steps of A and E (default: 100)")
    p.add_argument("--rl-config", type=Path, help="a YAML file of GRPO settings for A and E")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--doc", type=Path, help="also write the table into this Markdown file")
    a = p.parse_args(argv)
    ckpt, runs = a.out / "checkpoints", a.out / "runs"
    a.out.mkdir(parents=True, exist_ok=True)
    wall_file = a.out / "walls.json"  # every step's wall time, over interrupted and resumed calls
    walls = json.loads(wall_file.read_text()) if wall_file.exists() else {}
    train_all(a, ckpt, walls, wall_file)
    run_all(a, ckpt, runs, walls, wall_file)
    text, stats = report(a, runs, walls)
    (a.out / "ablation.md").write_text(text + "\n")
    plot(stats, a.out / "ablation.png")
    if a.doc:  # the generated part goes between the markers; the text around it is kept
        begin, end = "<!-- ablation:begin -->", "<!-- ablation:end -->"
        doc = a.doc.read_text() if a.doc.exists() else f"# The CaAD ablation (table 3) in caad-sim\n\n{begin}\n{end}\n"
        head, _, rest = doc.partition(begin)
        _, _, tail = rest.partition(end)
        a.doc.write_text(f"{head}{begin}\n{text}\n\n![DS by model](img/ablation.png)\n{end}{tail}")
        plot(stats, a.doc.parent / "img" / "ablation.png")
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
