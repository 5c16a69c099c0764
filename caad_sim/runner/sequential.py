"""`caad-sim gate BASE --policy P`: run a new policy on a baseline's routes and gate it, at once or
one repetition at a time until the verdict is decided (`--until-decided`).

Repetition k of a run plays traffic seed `seed + k` (runner/executor.py), so NEW is run as one
single-repetition folder per repetition (`OUT/rep<k>`, seed `seed + k`), each an ordinary results
folder that `--resume` continues; look k gates BASE's first k repetitions against NEW's first k.

The sequential procedure is Bonferroni over the planned looks: with at most K looks, each look's
interval has level 1 - (1 - confidence) / K and each ability test level ability_alpha / K. The
chance of a wrong verdict at some look is then at most the sum over the looks, the nominal rate,
whatever the correlation between looks (and they are strongly correlated: each look holds the
last). It is the simplest procedure whose guarantee needs no model of the DS differences (they are
bounded, skewed and mostly zero); group-sequential boundaries (Pocock, O'Brien-Fleming) would be
narrower at the same rate but rest on a normal approximation of ΔDS that 7 to 54 routes do not
give, and an always-valid confidence sequence for bounded differences is wider than Bonferroni at
the K <= 10 a CI job can afford."""

from __future__ import annotations

from pathlib import Path

from caad_sim.core.errors import SpecError
from caad_sim.runner.gate import GateConfig, RunFolder, ds_decision, gate


def rep_folder(out: Path, k: int) -> Path:
    return out / f"rep{k}"


def run_gate(base_folder: str | Path, policy: str, out: str | Path, *, checkpoint: str | None = None,
             max_reps: int | None = None, until_decided: bool = False, config: GateConfig | None = None,
             jobs: int = 1, routes: str | None = None, progress: bool = True, on_look=None) -> dict:
    """Run `policy` on BASE's routes, seed, engine and controller, and gate it against BASE. With
    `until_decided`, after every repetition, stopping at the first decided verdict; the returned
    report is the last look's, with every look's verdict under "sequence"."""
    from caad_sim.runner.executor import run_routes
    from caad_sim.scenario.spec import load_route_set

    base = RunFolder(base_folder)
    s = base.settings
    have = int(s.get("reps") or 1)
    reps = have if max_reps is None else max_reps
    if not 1 <= reps <= have:
        raise SpecError("--max-reps", "max_reps", f"1 to BASE's {have} repetition(s) ({base.folder})", reps)
    route_set = load_route_set(routes or s["route_set"])
    route_ids = list(dict.fromkeys(s["route_ids"]))
    out = Path(out)
    looks = reps if until_decided else 1
    sequence: list[dict] = []
    g: dict = {}
    for k in range(reps):
        folder = rep_folder(out, k)
        run_routes(route_set, policy, str(folder), jobs=jobs, seed=s["seed"] + k, backend=s["backend"],
                   route_ids=route_ids, progress=progress, checkpoint=checkpoint, reps=1,
                   controller=s["controller"], resume=(folder / "checkpoint.json").exists())
        if not until_decided and k < reps - 1:
            continue
        new = RunFolder.stacked([rep_folder(out, j) for j in range(k + 1)])
        g = gate(base.first_reps(k + 1), new, config, looks=looks)
        g["new"]["folder"] = str(out)
        if until_decided:
            g["look"] = k + 1
        d = g["driving_score"]
        sequence.append({"reps": k + 1, "verdict": g["verdict"], "delta": d["delta"], "ci_low": d["ci_low"],
                         "ci_high": d["ci_high"]})
        if on_look:
            on_look(g)
        if g["verdict"] != "inconclusive":
            break
    g["sequence"] = sequence
    return g


def sequential_ds(deltas, config: GateConfig, max_reps: int | None = None) -> tuple[int, str]:
    """(repetitions used, verdict) of the Driving Score's sequential test on paired differences
    `deltas[route][rep]` as they would arrive one repetition at a time: the same looks as
    run_gate's, for studying the procedure on data (tools/gate_power.py, the tests)."""
    reps = max_reps or min(len(row) for row in deltas)
    for k in range(1, reps + 1):
        _, _, verdict = ds_decision([list(row[:k]) for row in deltas], config, looks=reps)
        if verdict != "inconclusive":
            return k, verdict
    return reps, "inconclusive"
