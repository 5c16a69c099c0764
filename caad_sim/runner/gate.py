"""The regression gate: is NEW worse than BASE on the same routes, repetitions and traffic seeds?

Every (route, repetition) is played with the same traffic seed in both folders, so the runs are
paired. The gate asks three questions, each with a threshold a team can set, and answers one of
three verdicts: pass, regression, or inconclusive (the evidence cannot tell).

- Driving Score: the mean paired difference ΔDS with a bootstrap confidence interval that resamples
  routes (the repetitions of one route move together: they share its geometry). Pass when the whole
  interval lies above −ds_margin, regression when the whole interval lies below it, inconclusive
  when it straddles it (with how many repetitions would settle it at the observed effect).
- Each ability: Bench2Drive's ability success per route, averaged over repetitions, compared route
  by route with an exact one-sided sign test (McNemar's exact test when there is one repetition).
  A regression when p < ability_alpha.
- Routes: every (route, repetition) whose status got worse (Perfect > Completed > Failed) or that
  lost its success, with its infractions and its recording; a regression only past max_worse_routes.
"""

from __future__ import annotations

import copy
import math
from collections import defaultdict
from pathlib import Path
from xml.etree import ElementTree as ET

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from caad_sim.core.errors import SpecError
from caad_sim.metrics.record import is_success, record_name, rep_of, route_id_of
from caad_sim.metrics.summary import ability_row
from caad_sim.runner.readback import CHECKPOINT, RUN, read_results
from caad_sim.runner.results import RUN_DEFAULTS
from caad_sim.scenario.abilities import ABILITIES, ability_successes

EXIT_PASS, EXIT_REGRESSION, EXIT_INCONCLUSIVE = 0, 1, 3  # 2 is bad input, as everywhere in the CLI
VERDICT_EXIT = {"pass": EXIT_PASS, "regression": EXIT_REGRESSION, "inconclusive": EXIT_INCONCLUSIVE}
VERDICT_MARK = {"pass": "✅ pass", "regression": "❌ regression", "inconclusive": "⚠️ inconclusive"}
MAX_SETTLE_REPS = 1000  # the repetitions beyond which "more repetitions would settle it" is not said
# Settings both runs must share for their routes to pair; --policy and --checkpoint are what differs
# (a change of --controller is the harness's, not the planner's).
PAIRED_KEYS = ("route_set", "route_ids", "seed", "reps", "backend", "controller", "controller_revision")
MARKDOWN_WORSE_ROWS = 40  # a pull-request comment stays readable; JSON and JUnit hold them all


class GateConfig(BaseModel):
    """The gate's thresholds; a team keeps its own in a YAML file (`--gate-config`)."""
    model_config = ConfigDict(extra="forbid")

    confidence: float = Field(0.95, gt=0.5, lt=1.0, description="two-sided level of the ΔDS interval")
    # 3 DS: an equal policy that only met other traffic (mini54, 5 reps) falls below -3 in 6 % of draws (docs/ci.md)
    ds_margin: float = Field(3.0, ge=0.0, description="pass when the ΔDS interval lies above -ds_margin, a "
                             "regression when it lies below, inconclusive when it straddles it")
    ability_alpha: float = Field(0.05, gt=0.0, lt=1.0, description="a regression when an ability's p < this")
    max_worse_routes: int | None = Field(None, ge=0, description="a regression past this many worse route "
                                         "runs (default: listed, never failing on their own)")
    bootstrap_resamples: int = Field(10_000, ge=100, le=1_000_000)
    bootstrap_seed: int = 0
    stratify: bool = Field(False, description="resample routes within their scenario type (types with one "
                           "route pooled); valid, and narrower where types differ in how much they move")


def load_config(path: str | Path | None, overrides: dict) -> GateConfig:
    from caad_sim.scenario.spec import load_yaml
    from caad_sim.scenario.validation import validated

    doc: dict = {}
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
        self.origin = {name: (self.folder, name) for name in self.records}  # where each record's recording is, by what name

    def first_reps(self, k: int) -> RunFolder:
        """This run as if it had been run with --reps k: its repetitions 0 .. k-1."""
        return self.select_reps(range(k))

    def select_reps(self, reps) -> RunFolder:
        """Repetitions `reps` of this run, renumbered 0, 1, ... in that order (as a run of
        --reps len(reps) would number them; the power study draws them, tools/gate_power.py)."""
        out = copy.copy(self)
        number = {int(r): j for j, r in enumerate(reps)}
        out.settings = {**self.settings, "reps": len(number)}
        out.records, out.abilities, out.origin = {}, {}, {}
        for name, r in self.records.items():
            if rep_of(r) in number:
                renamed = record_name(route_id_of(name), number[rep_of(r)])
                out.records[renamed] = {**r, "route_id": renamed}
                out.abilities[renamed], out.origin[renamed] = self.abilities[name], self.origin[name]
        out.records = dict(sorted(out.records.items(), key=lambda kv: (kv[1]["index"], rep_of(kv[1]))))
        return out

    @classmethod
    def stacked(cls, folders: list[str | Path]) -> RunFolder:
        """Single-repetition runs of seeds s, s+1, ... as one run of --seed s --reps K: repetition k
        of a run plays traffic seed s + k, so folder k's routes are its repetition k."""
        runs = [cls(f) for f in folders]
        out = copy.copy(runs[0])
        out.settings = {**runs[0].settings, "reps": len(runs)}
        out.records, out.abilities, out.origin = {}, {}, {}
        for k, run in enumerate(runs):
            want = {**runs[0].settings, "seed": runs[0].settings["seed"] + k, "reps": 1}
            for key in (*PAIRED_KEYS, "policy", "checkpoint"):
                if run.settings.get(key) != want.get(key):
                    raise SpecError(run.folder / RUN, key, f"{want.get(key)!r}, as repetition {k} of "
                                    f"{runs[0].folder}", run.settings.get(key))
            for name, r in run.records.items():
                stacked = record_name(route_id_of(name), k)
                out.records[stacked] = {**r, "route_id": stacked}
                out.abilities[stacked], out.origin[stacked] = run.abilities[name], run.origin[name]
        out.records = dict(sorted(out.records.items(), key=lambda kv: (kv[1]["index"], rep_of(kv[1]))))
        return out

    @property
    def label(self) -> str:
        s = self.settings
        ckpt = f" @ {s['checkpoint']['sha256'][:8]}" if isinstance(s.get("checkpoint"), dict) else ""
        return f"{s.get('policy') or '?'}{ckpt}"

    def recording(self, name: str) -> str | None:
        folder, own = self.origin[name]
        path = folder / f"{own}.rrd"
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
def bootstrap_mean_ci(groups: list[list[float]], confidence: float, resamples: int, seed: int,
                      strata: list[str] | None = None) -> tuple[float, float]:
    """Percentile interval of the mean over all values, resampling whole groups (routes) with
    replacement; with `strata` (one label per group), within each stratum, so that every resample
    keeps the route set's mix of types (labels held by one group are pooled into one stratum).
    Deterministic for a seed."""
    sums = np.array([sum(g) for g in groups], dtype=float)
    sizes = np.array([len(g) for g in groups], dtype=float)
    rng = np.random.default_rng(seed)
    if strata is None:
        picks = rng.integers(0, len(groups), size=(resamples, len(groups)))
        means = sums[picks].sum(axis=1) / sizes[picks].sum(axis=1)
    else:
        count: defaultdict[str, int] = defaultdict(int)
        for label in strata:
            count[label] += 1
        pooled = np.array([label if count[label] > 1 else "" for label in strata])
        total = np.zeros(resamples)
        for label in sorted(set(pooled)):
            members = np.flatnonzero(pooled == label)
            n = len(members)
            picks = members[rng.integers(0, n, size=(resamples, n))]
            own = sums[members].sum() / sizes[members].sum()
            # resampling n routes with replacement spreads their mean by (n - 1) / n of its variance:
            # rescaled, so that a type of two routes does not make the interval look narrower than it is
            spread = sums[picks].sum(axis=1) / sizes[picks].sum(axis=1) - own
            total += (own + np.sqrt(n / (n - 1)) * spread if n > 1 else own + spread) * sizes[members].sum()
        means = total / sizes.sum()
    tail = (1.0 - confidence) / 2.0
    lo, hi = np.quantile(means, [tail, 1.0 - tail])
    return float(lo), float(hi)


def ds_verdict(lo: float, hi: float, margin: float) -> str:
    """The Driving Score's verdict on its interval: above -margin, below it, or straddling it."""
    if hi < -margin:
        return "regression"
    if lo > -margin:
        return "pass"
    return "inconclusive"


def look_levels(cfg: GateConfig, looks: int) -> tuple[float, float]:
    """(interval confidence, ability alpha) of one of `looks` looks: 1/looks of each error rate."""
    return 1.0 - (1.0 - cfg.confidence) / looks, cfg.ability_alpha / looks


def ds_decision(deltas: list[list[float]], cfg: GateConfig, looks: int = 1,
                types: list[str] | None = None) -> tuple[float, float, str]:
    """(interval low, high, verdict) of the mean paired ΔDS over routes' repetitions, at the level
    one of `looks` looks may spend."""
    confidence, _ = look_levels(cfg, looks)
    lo, hi = bootstrap_mean_ci(deltas, confidence, cfg.bootstrap_resamples, cfg.bootstrap_seed,
                               types if cfg.stratify else None)
    return lo, hi, ds_verdict(lo, hi, cfg.ds_margin)


def reps_to_settle(deltas: list[list[float]], lo: float, hi: float, margin: float) -> int | None:
    """About how many repetitions would move an interval that straddles -margin off it, if the mean
    stayed where it is. The interval's width is split into what more repetitions shrink (the spread
    of a route's repetitions) and what they do not (how far routes differ from each other), each
    estimated from the runs (a random-effects decomposition); with one repetition per route the two
    cannot be told apart and the whole width is taken to shrink as 1/sqrt(reps), an optimistic
    estimate. None when no number up to MAX_SETTLE_REPS would do, or the mean sits on the margin."""
    k = min(len(g) for g in deltas)
    mean = sum(map(sum, deltas)) / sum(map(len, deltas))
    half = mean - lo if mean > -margin else hi - mean  # the side of the interval that must clear the margin
    if abs(mean + margin) < 1e-9 or half <= 0.0:
        return None
    room = abs(mean + margin) / half  # the fraction of its present width the interval must shrink to
    if k >= 2:
        within = float(np.mean([np.var(g, ddof=1) for g in deltas]))
        route_means = [float(np.mean(g)) for g in deltas]
        between = max(float(np.var(route_means, ddof=1)) - within / k, 0.0) if len(deltas) > 1 else 0.0
    else:
        within, between = 1.0, 0.0
    now = between + within / k
    if now <= 0.0:
        return None
    for reps in range(k + 1, MAX_SETTLE_REPS + 1):
        if np.sqrt((between + within / reps) / now) < room:
            return reps
    return None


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


def gate(base_folder: str | Path | RunFolder, new_folder: str | Path | RunFolder, config: GateConfig | None = None,
         paired_keys=PAIRED_KEYS, looks: int = 1) -> dict:
    """The gate's verdict and every number behind it, as plain data (the JSON report).
    `paired_keys` without "seed" pairs runs of different traffic seeds: the noise-floor study
    (tools/noise_floor.py) does that on purpose; the CLI never does. `looks` > 1 is one look of a
    sequential gate that may look that many times (caad_sim.runner.sequential): each look spends
    1/looks of the error rates (Bonferroni), so the whole sequence keeps them."""
    cfg = config or GateConfig()
    base = base_folder if isinstance(base_folder, RunFolder) else RunFolder(base_folder)
    new = new_folder if isinstance(new_folder, RunFolder) else RunFolder(new_folder)
    check_paired(base, new, paired_keys)
    confidence, ability_alpha = look_levels(cfg, looks)
    names = list(base.records)
    ds = {n: (base.records[n]["scores"]["score_composed"], new.records[n]["scores"]["score_composed"]) for n in names}
    by_route: dict[str, list[str]] = defaultdict(list)
    for n in names:
        by_route[route_id_of(n)].append(n)
    deltas = [[ds[n][1] - ds[n][0] for n in runs] for runs in by_route.values()]
    types = [base.records[runs[0]]["scenario_name"].rsplit("_", 1)[0] for runs in by_route.values()]
    lo, hi, ds_says = ds_decision(deltas, cfg, looks, types)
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
            "regression": p < ability_alpha,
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

    reasons, doubts = [], []
    level = f"{confidence:.4g}".rstrip("0") if looks > 1 else f"{confidence:.0%}"
    if ds_says == "regression":
        reasons.append(f"ΔDS {level} interval [{lo:+.2f}, {hi:+.2f}] lies below -{cfg.ds_margin:g}: NEW drives "
                       f"worse by more than {cfg.ds_margin:g} DS")
    settle = None
    if ds_says == "inconclusive":
        settle = reps_to_settle(deltas, lo, hi, cfg.ds_margin)
        reps = len(deltas[0]) if deltas else 1
        more = (f"about {settle} repetitions (now {reps}) would settle it at the observed ΔDS {ds_new - ds_base:+.2f}"
                if settle else "more repetitions alone would not settle it at the observed ΔDS "
                f"{ds_new - ds_base:+.2f} (the routes differ from each other; more routes would narrow it)")
        doubts.append(f"ΔDS {level} interval [{lo:+.2f}, {hi:+.2f}] straddles -{cfg.ds_margin:g}: not enough evidence "
                      f"either way; {more}")
    for name, ab in abilities.items():
        if ab["regression"]:
            reasons.append(f"{name} success {ab['success_base']:.1f}% -> {ab['success_new']:.1f}% "
                           f"(p = {ab['p_drop']:.4f} < {ability_alpha:g})")
    if cfg.max_worse_routes is not None and len(worse_runs) > cfg.max_worse_routes:
        reasons.append(f"{len(worse_runs)} route runs got worse (more than {cfg.max_worse_routes})")
    verdict = "regression" if reasons else "inconclusive" if doubts else "pass"
    return {
        "verdict": verdict, "reasons": reasons + doubts,
        "looks": looks, "confidence": confidence, "ability_alpha": ability_alpha,
        "base": {"folder": str(base.folder), "label": base.label, **base.settings},
        "new": {"folder": str(new.folder), "label": new.label, **new.settings},
        "config": cfg.model_dump(),
        "route_runs": len(names), "routes": len(by_route), "reps": base.settings.get("reps", 1),
        "driving_score": {"base": round(ds_base, 4), "new": round(ds_new, 4), "delta": round(ds_new - ds_base, 4),
                          "ci_low": round(lo, 4), "ci_high": round(hi, 4), "verdict": ds_says,
                          "reps_to_settle": settle},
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
    level = f"{g['confidence']:.0%}" if g["looks"] == 1 else f"{g['confidence']:.4g}"
    look = f" (look {g['look']} of at most {g['looks']})" if g.get("look") else ""
    lines = [f"## caad-sim gate: {VERDICT_MARK[g['verdict']]}{look}", "",
             f"`{g['new']['label']}` (NEW, `{g['new']['folder']}`) against `{g['base']['label']}` "
             f"(BASE, `{g['base']['folder']}`) on {g['routes']} routes of {g['base']['route_set']}"
             f" × {g['reps']} repetition(s), seed {g['base']['seed']}, {g['base']['backend']}.", ""]
    lines += [f"- {r}" for r in g["reasons"]] + ([""] if g["reasons"] else [])
    lines += [f"| | BASE | NEW | Δ | {level} interval |", "|---|---:|---:|---:|---|",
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
    sequential = (f" Each of at most {g['looks']} looks spends 1/{g['looks']} of the error rates (Bonferroni): "
                  f"interval level {level}, ability α {g['ability_alpha']:.4g}." if g["looks"] > 1 else "")
    lines += ["", f"Pass: the ΔDS interval lies above -{cfg['ds_margin']:g} and no ability's p < {g['ability_alpha']:.4g}"
              + ("" if cfg["max_worse_routes"] is None else f" and at most {cfg['max_worse_routes']} route runs got worse")
              + f"; regression: it lies below -{cfg['ds_margin']:g}, or an ability (or the route count) fails; "
              f"otherwise inconclusive. {cfg['bootstrap_resamples']} bootstrap resamples of routes"
              + (" within their scenario types" if cfg.get("stratify") else "")
              + f" (seed {cfg['bootstrap_seed']}).{sequential}"]
    return "\n".join(lines) + "\n"


def gate_junit(g: dict) -> str:
    """JUnit XML: one test case for the Driving Score, one per ability and one per route."""
    suite = ET.Element("testsuite", name="caad-sim gate")
    props = ET.SubElement(suite, "properties")
    ET.SubElement(props, "property", name="verdict", value=g["verdict"])
    ET.SubElement(props, "property", name="exit_code", value=str(VERDICT_EXIT[g["verdict"]]))
    cases = []

    def case(classname: str, name: str, failure: str | None, detail: str = "", kind: str = "regression") -> None:
        tc = ET.SubElement(suite, "testcase", classname=classname, name=name, time="0")
        if failure:  # an inconclusive Driving Score fails too (type "inconclusive"): a gate must not pass on no evidence
            ET.SubElement(tc, "failure", message=failure, type=kind).text = detail or failure
        cases.append(failure)

    d = g["driving_score"]
    ds_fail = next((r for r in g["reasons"] if r.startswith("ΔDS")), None)
    case("caad_sim.gate", "driving_score", ds_fail,
         f"DS {d['base']:.2f} -> {d['new']:.2f}, Δ {d['delta']:+.2f} [{d['ci_low']:+.2f}, {d['ci_high']:+.2f}]",
         d["verdict"])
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
