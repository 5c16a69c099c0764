"""The regression gate: is NEW worse than BASE on the same routes, repetitions and traffic seeds?

Every (route, repetition) is played with the same traffic seed in both folders, so the runs are
paired. The gate asks three questions, each with a threshold a team can set:

- Driving Score: the mean paired difference ΔDS with a bootstrap confidence interval that resamples
  routes (the repetitions of one route move together: they share its geometry). A regression when
  the interval's lower bound is below −ds_margin.
- Each ability: Bench2Drive's ability success per route, averaged over repetitions, compared route
  by route with an exact one-sided sign test (McNemar's exact test when there is one repetition).
  A regression when p < ability_alpha.
- Routes: every (route, repetition) whose status got worse (Perfect > Completed > Failed) or that
  lost its success, with its infractions and its recording; a regression only past max_worse_routes.
"""

from __future__ import annotations

import math
from collections import defaultdict
from pathlib import Path
from xml.etree import ElementTree as ET

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from caad_sim.metrics.abilities import ABILITIES, ability_successes
from caad_sim.metrics.record import is_success, rep_of, route_id_of
from caad_sim.metrics.summary import ability_row
from caad_sim.runner.readback import CHECKPOINT, RUN, read_results
from caad_sim.runner.results import RUN_DEFAULTS
from caad_sim.scenario.errors import SpecError

EXIT_PASS, EXIT_REGRESSION = 0, 1
# Settings both runs must share for their routes to pair; --policy and --checkpoint are what differs
# (a change of --controller is the harness's, not the planner's).
PAIRED_KEYS = ("route_set", "route_ids", "seed", "reps", "backend", "controller")
MARKDOWN_WORSE_ROWS = 40  # a pull-request comment stays readable; JSON and JUnit hold them all


class GateConfig(BaseModel):
    """The gate's thresholds; a team keeps its own in a YAML file (`--gate-config`)."""
    model_config = ConfigDict(extra="forbid")

    confidence: float = Field(0.95, gt=0.5, lt=1.0, description="two-sided level of the ΔDS interval")
    # 3 DS: an equal policy that only met other traffic (mini54, 5 reps) falls below -3 in 6 % of draws (docs/ci.md)
    ds_margin: float = Field(3.0, ge=0.0, description="a regression when the ΔDS lower bound < -ds_margin")
    ability_alpha: float = Field(0.05, gt=0.0, lt=1.0, description="a regression when an ability's p < this")
    max_worse_routes: int | None = Field(None, ge=0, description="a regression past this many worse route "
                                         "runs (default: listed, never failing on their own)")
    bootstrap_resamples: int = Field(10_000, ge=100, le=1_000_000)
    bootstrap_seed: int = 0


def load_config(path: str | Path | None, overrides: dict) -> GateConfig:
    from caad_sim.scenario.models import validated
    from caad_sim.scenario.spec import load_yaml

    doc = {}
    if path is not None:
        doc = load_yaml(Path(path)) or {}
    doc = {**(doc if isinstance(doc, dict) else {"<root>": doc}), **{k: v for k, v in overrides.items() if v is not None}}
    return validated(GateConfig, doc, path or "--gate options")


# ------------------------------------------------------------------------------------------ inputs
class RunFolder:
    """A finished results folder: its settings, its records by name, what each record's abilities scored."""

    def __init__(self, folder: str | Path):
        self.folder = Path(folder)
        run, records, infos, (done, total) = read_results(self.folder, lambda r: self.folder / r["save_name"]
                                                          / "route_info.json")
        self.settings = {k: run.get(k, RUN_DEFAULTS.get(k)) for k in (*PAIRED_KEYS, "policy", "checkpoint")}
        if not records or done < total:
            raise SpecError(self.folder / CHECKPOINT, "_checkpoint.progress",
                            "a finished run (finish it with `caad-sim run ... --resume`)", f"{done} of {total}")
        self.records = {r["route_id"]: r for r in sorted(records, key=lambda r: r["index"])}
        self.abilities = {name: ability_successes(ability_row(r, infos[name])) for name, r in self.records.items()}

    @property
    def label(self) -> str:
        s = self.settings
        ckpt = f" @ {s['checkpoint']['sha256'][:8]}" if isinstance(s.get("checkpoint"), dict) else ""
        return f"{s.get('policy') or '?'}{ckpt}"

    def recording(self, name: str) -> str | None:
        path = self.folder / f"{name}.rrd"
        return str(path) if path.exists() else None


def check_paired(base: RunFolder, new: RunFolder, keys=PAIRED_KEYS) -> None:
    """Refuse two runs whose route runs do not pair, in one line that says what differs."""
    for key in keys:
        a, b = base.settings.get(key), new.settings.get(key)
        if a != b:
            if key == "route_ids" and isinstance(a, list) and isinstance(b, list):
                only_a, only_b = sorted(set(a) - set(b)), sorted(set(b) - set(a))
                detail = f"{len(only_a)} only in BASE ({', '.join(only_a[:3])}), {len(only_b)} only in NEW " \
                         f"({', '.join(only_b[:3])})"
                raise SpecError(new.folder / RUN, key, f"the same routes as {base.folder}: {detail}")
            raise SpecError(new.folder / RUN, key, f"the same {key} as {base.folder} ({a!r}) for paired runs", b)
    if set(base.records) != set(new.records):
        only = sorted(set(base.records) ^ set(new.records))
        raise SpecError(new.folder / CHECKPOINT, "_checkpoint.records", f"the same route runs as {base.folder}", only[0])


# ------------------------------------------------------------------------------------------ statistics
def bootstrap_mean_ci(groups: list[list[float]], confidence: float, resamples: int, seed: int) -> tuple[float, float]:
    """Percentile interval of the mean over all values, resampling whole groups (routes) with
    replacement. Deterministic for a seed."""
    sums = np.array([sum(g) for g in groups], dtype=float)
    sizes = np.array([len(g) for g in groups], dtype=float)
    rng = np.random.default_rng(seed)
    picks = rng.integers(0, len(groups), size=(resamples, len(groups)))
    means = sums[picks].sum(axis=1) / sizes[picks].sum(axis=1)
    tail = (1.0 - confidence) / 2.0
    lo, hi = np.quantile(means, [tail, 1.0 - tail])
    return float(lo), float(hi)


def sign_test_drop(worse: int, better: int) -> float:
    """One-sided exact p of at least `worse` drops among the `worse + better` routes that changed,
    if a drop and a gain were equally likely (McNemar's exact test for paired successes)."""
    n = worse + better
    if n == 0:
        return 1.0
    return min(1.0, sum(math.comb(n, i) for i in range(worse, n + 1)) / 2.0 ** n)


STATUS_RANK = {"Perfect": 0, "Completed": 1}  # any "Failed - ..." ranks 2


def _rank(status: str) -> int:
    return STATUS_RANK.get(status, 2)


def gate(base_folder: str | Path, new_folder: str | Path, config: GateConfig | None = None,
         paired_keys=PAIRED_KEYS) -> dict:
    """The gate's verdict and every number behind it, as plain data (the JSON report).
    `paired_keys` without "seed" pairs runs of different traffic seeds: the noise-floor study
    (tools/noise_floor.py) does that on purpose; the CLI never does."""
    cfg = config or GateConfig()
    base, new = RunFolder(base_folder), RunFolder(new_folder)
    check_paired(base, new, paired_keys)
    names = list(base.records)
    ds = {n: (base.records[n]["scores"]["score_composed"], new.records[n]["scores"]["score_composed"]) for n in names}
    by_route: dict[str, list[str]] = defaultdict(list)
    for n in names:
        by_route[route_id_of(n)].append(n)
    deltas = [[ds[n][1] - ds[n][0] for n in runs] for runs in by_route.values()]
    lo, hi = bootstrap_mean_ci(deltas, cfg.confidence, cfg.bootstrap_resamples, cfg.bootstrap_seed)
    mean = lambda xs: sum(xs) / len(xs)  # noqa: E731
    ds_base, ds_new = mean([v[0] for v in ds.values()]), mean([v[1] for v in ds.values()])
    ok = {n: (is_success(base.records[n]), is_success(new.records[n])) for n in names}  # once per route run
    sr_base = 100.0 * mean([ok[n][0] for n in names])
    sr_new = 100.0 * mean([ok[n][1] for n in names])

    abilities = {}
    for ability in ABILITIES:
        routes = [rid for rid, runs in by_route.items() if ability in base.abilities[runs[0]]]
        if not routes:
            continue
        pairs = [(mean([base.abilities[n][ability] for n in by_route[r]]),
                  mean([new.abilities[n][ability] for n in by_route[r]])) for r in routes]
        worse = [r for r, (a, b) in zip(routes, pairs) if b < a]
        better = [r for r, (a, b) in zip(routes, pairs) if b > a]
        p = sign_test_drop(len(worse), len(better))
        abilities[ability] = {
            "routes": len(routes), "success_base": round(100.0 * mean([a for a, _ in pairs]), 4),
            "success_new": round(100.0 * mean([b for _, b in pairs]), 4),
            "routes_worse": worse, "routes_better": better, "p_drop": round(p, 6),
            "regression": p < cfg.ability_alpha,
        }

    worse_runs, better_runs = [], 0
    for n in names:
        a, b = base.records[n], new.records[n]
        got_worse = _rank(b["status"]) > _rank(a["status"]) or (ok[n][0] and not ok[n][1])
        if got_worse:
            worse_runs.append({
                "route_id": route_id_of(n), "rep": rep_of(b), "record": n,
                "scenario_type": b["scenario_name"].rsplit("_", 1)[0],
                "status_base": a["status"], "status_new": b["status"],
                "ds_base": a["scores"]["score_composed"], "ds_new": b["scores"]["score_composed"],
                "infractions_new": {k: v for k, v in b["infractions"].items() if v},
                "recording_new": new.recording(n), "recording_base": base.recording(n),
            })
        elif _rank(b["status"]) < _rank(a["status"]) or (ok[n][1] and not ok[n][0]):
            better_runs += 1

    reasons = []
    if lo < -cfg.ds_margin:
        reasons.append(f"ΔDS {cfg.confidence:.0%} lower bound {lo:+.2f} is below -{cfg.ds_margin:g}: a drop of more "
                       f"than {cfg.ds_margin:g} DS is not ruled out")
    for name, a in abilities.items():
        if a["regression"]:
            reasons.append(f"{name} success {a['success_base']:.1f}% -> {a['success_new']:.1f}% "
                           f"(p = {a['p_drop']:.4f} < {cfg.ability_alpha:g})")
    if cfg.max_worse_routes is not None and len(worse_runs) > cfg.max_worse_routes:
        reasons.append(f"{len(worse_runs)} route runs got worse (more than {cfg.max_worse_routes})")
    return {
        "verdict": "regression" if reasons else "pass", "reasons": reasons,
        "base": {"folder": str(base.folder), "label": base.label, **base.settings},
        "new": {"folder": str(new.folder), "label": new.label, **new.settings},
        "config": cfg.model_dump(),
        "route_runs": len(names), "routes": len(by_route), "reps": base.settings.get("reps", 1),
        "driving_score": {"base": round(ds_base, 4), "new": round(ds_new, 4), "delta": round(ds_new - ds_base, 4),
                          "ci_low": round(lo, 4), "ci_high": round(hi, 4)},
        "success_rate": {"base": round(sr_base, 4), "new": round(sr_new, 4), "delta": round(sr_new - sr_base, 4)},
        "abilities": abilities,
        "worse": worse_runs, "better": better_runs,
        "per_route": [{"route_id": rid, "ds_base": round(mean([ds[n][0] for n in runs]), 4),
                       "ds_new": round(mean([ds[n][1] for n in runs]), 4),
                       "worse_runs": [w["rep"] for w in worse_runs if w["route_id"] == rid]}
                      for rid, runs in by_route.items()],
    }


# ------------------------------------------------------------------------------------------ reports
def gate_markdown(g: dict) -> str:
    """A report fit for a pull-request comment."""
    d, s, cfg = g["driving_score"], g["success_rate"], g["config"]
    mark = "✅ pass" if g["verdict"] == "pass" else "❌ regression"
    lines = [f"## caad-sim gate: {mark}", "",
             f"`{g['new']['label']}` (NEW, `{g['new']['folder']}`) against `{g['base']['label']}` "
             f"(BASE, `{g['base']['folder']}`) on {g['routes']} routes of {g['base']['route_set']}"
             f" × {g['reps']} repetition(s), seed {g['base']['seed']}, {g['base']['backend']}.", ""]
    lines += [f"- {r}" for r in g["reasons"]] + ([""] if g["reasons"] else [])
    lines += ["| | BASE | NEW | Δ | " + f"{cfg['confidence']:.0%} interval |", "|---|---:|---:|---:|---|",
              f"| Driving Score | {d['base']:.2f} | {d['new']:.2f} | {d['delta']:+.2f} "
              f"| [{d['ci_low']:+.2f}, {d['ci_high']:+.2f}] |",
              f"| Success Rate (%) | {s['base']:.2f} | {s['new']:.2f} | {s['delta']:+.2f} | |", "",
              "| ability | routes | BASE (%) | NEW (%) | routes worse / better | p (drop) | |",
              "|---|---:|---:|---:|---:|---:|---|"]
    for name, a in g["abilities"].items():
        lines.append(f"| {name} | {a['routes']} | {a['success_base']:.1f} | {a['success_new']:.1f} "
                     f"| {len(a['routes_worse'])} / {len(a['routes_better'])} | {a['p_drop']:.4f} "
                     f"| {'❌' if a['regression'] else ''} |")
    lines += ["", f"{len(g['worse'])} route run(s) got worse, {g['better']} got better."]
    if g["worse"]:
        lines += ["", "| route | rep | type | status BASE → NEW | DS | infractions (NEW) | recording |",
                  "|---|---:|---|---|---|---|---|"]
        for w in g["worse"][:MARKDOWN_WORSE_ROWS]:
            inf = "; ".join(f"{k}: {len(v)}" for k, v in w["infractions_new"].items()) or "-"
            rec = f"`{w['recording_new']}`" if w["recording_new"] else "-"
            lines.append(f"| {w['route_id']} | {w['rep']} | {w['scenario_type']} | {w['status_base']} → "
                         f"{w['status_new']} | {w['ds_base']:.1f} → {w['ds_new']:.1f} | {inf} | {rec} |")
        if len(g["worse"]) > MARKDOWN_WORSE_ROWS:
            lines.append(f"\n… and {len(g['worse']) - MARKDOWN_WORSE_ROWS} more (the JSON and JUnit reports list every one).")
    lines += ["", f"Thresholds: ΔDS lower bound ≥ -{cfg['ds_margin']:g}, ability p ≥ {cfg['ability_alpha']:g}"
              + ("" if cfg["max_worse_routes"] is None else f", at most {cfg['max_worse_routes']} worse route runs")
              + f"; {cfg['bootstrap_resamples']} bootstrap resamples of routes (seed {cfg['bootstrap_seed']})."]
    return "\n".join(lines) + "\n"


def gate_junit(g: dict) -> str:
    """JUnit XML: one test case for the Driving Score, one per ability and one per route."""
    suite = ET.Element("testsuite", name="caad-sim gate")
    cases = []

    def case(classname: str, name: str, failure: str | None, detail: str = "") -> None:
        tc = ET.SubElement(suite, "testcase", classname=classname, name=name, time="0")
        if failure:
            ET.SubElement(tc, "failure", message=failure, type="regression").text = detail or failure
        cases.append(failure)

    d = g["driving_score"]
    ds_fail = next((r for r in g["reasons"] if r.startswith("ΔDS")), None)
    case("caad_sim.gate", "driving_score", ds_fail,
         f"DS {d['base']:.2f} -> {d['new']:.2f}, Δ {d['delta']:+.2f} [{d['ci_low']:+.2f}, {d['ci_high']:+.2f}]")
    for name, a in g["abilities"].items():
        msg = (f"{name} success {a['success_base']:.1f}% -> {a['success_new']:.1f}% (p = {a['p_drop']:.4f}); "
               f"worse on {', '.join(a['routes_worse'])}") if a["regression"] else None
        case("caad_sim.gate.ability", name, msg)
    strict = g["config"]["max_worse_routes"] is not None and len(g["worse"]) > g["config"]["max_worse_routes"]
    for r in g["per_route"]:
        runs = [w for w in g["worse"] if w["route_id"] == r["route_id"]]
        msg = None
        if runs:
            msg = "; ".join(f"rep {w['rep']}: {w['status_base']} -> {w['status_new']}, "
                            + ", ".join(f"{k} {len(v)}" for k, v in w["infractions_new"].items())
                            + (f" ({w['recording_new']})" if w["recording_new"] else "") for w in runs)
        tc_fail = msg if msg and strict else None
        case("caad_sim.gate.route", r["route_id"], tc_fail)
        if msg and not strict:  # listed, not failing: a JUnit reader shows it as the case's output
            ET.SubElement(suite[-1], "system-out").text = f"got worse (not failing: max_worse_routes unset): {msg}"
    suite.set("tests", str(len(cases)))
    suite.set("failures", str(sum(1 for c in cases if c)))
    suite.set("errors", "0")
    ET.indent(suite)
    return ET.tostring(suite, encoding="unicode", xml_declaration=True) + "\n"
