"""The gate's three verdicts (pass, regression, inconclusive) and its sequential procedure, on
results folders constructed with caad-sim's own writers: route r's repetition k completes a given
share of its route with no infraction, so its Driving Score is exactly that share and every paired
difference is known. The sequential procedure's error rate is measured on simulated differences."""

import json

import numpy as np
import pytest
from procs import cli

from caad_sim.metrics.record import build_record
from caad_sim.runner.gate import GateConfig, RunFolder, bootstrap_mean_ci, ds_decision, gate, reps_to_settle
from caad_sim.runner.results import ResultsFolder
from caad_sim.runner.sequential import sequential_ds
from caad_sim.scenario.spec import load_route_set

MINI = load_route_set("mini54").routes


def constructed(folder, ds: dict[str, list[float]], policy: str = "p", seed: int = 0):
    """A finished results folder of `caad-sim run --routes mini54 --reps K`, written by ResultsFolder,
    where repetition k of route r scored ds[r][k] (its route completion, no infraction)."""
    entries = [e for e in MINI if e.id in ds]
    reps = len(next(iter(ds.values())))
    rf = ResultsFolder(folder)
    run = {"route_set": "mini54", "route_ids": [e.id for e in entries], "policy": policy, "seed": seed,
           "backend": "sumo", "controller": "tracker", "checkpoint": None, "reps": reps, "results_format": 2,
           "started": "0"}
    rf.open(run, resume=False)
    records, infos = [], {}
    for i, e in enumerate(entries):
        for k in range(reps):
            save = f"RouteScenario_{e.id}_rep{k}_0"
            rec = build_record(index=i * reps + k, route_id=e.id, rep=k, scenario_name=e.scenario_name,
                               weather_id="0", save_name=save, town=e.town, route_completion=ds[e.id][k], events=[],
                               failure=None if ds[e.id][k] >= 100.0 else "Agent got blocked", route_length=100.0,
                               duration_game=10.0, duration_system=0.0)
            info = {"route_id": e.id, "scenario_type": e.scenario_type, "abilities": [], "events": [],
                    "route_points": 100, "first_junction_index": None}
            rf.write_route(save, {}, info)
            records.append(rec)
            infos[rec["route_id"]] = info
    rf.write_checkpoint(records, len(records), finished=True, route_info=infos)
    rf.close()
    return folder


IDS = [e.id for e in MINI[:20]]


def plus(base: dict, delta) -> dict:
    """`base` with each route's scores moved by delta(route index, rep), kept in 0..100."""
    return {r: [float(np.clip(v + delta(i, k), 0.0, 100.0)) for k, v in enumerate(vs)] for i, (r, vs) in
            enumerate(base.items())}


BASE = {r: [80.0 + (i % 5), 82.0 + (i % 3)] for i, r in enumerate(IDS)}  # two repetitions, room either way


@pytest.fixture(scope="module")
def base_folder(tmp_path_factory):
    return constructed(tmp_path_factory.mktemp("g") / "base", BASE)


def verdict_of(base, new, **cfg):
    return gate(base, new, GateConfig(**cfg))


def test_pass_regression_and_inconclusive(base_folder, tmp_path):
    same = constructed(tmp_path / "same", plus(BASE, lambda i, k: 0.5 * ((i + k) % 3 - 1)))  # ±0.5 DS noise
    worse = constructed(tmp_path / "worse", plus(BASE, lambda i, k: -10.0 + ((i + k) % 3 - 1)))
    mixed = constructed(tmp_path / "mixed", plus(BASE, lambda i, k: -3.0 + 6.0 * ((i * 7 + k) % 5 - 2)))
    g = verdict_of(base_folder, same)
    assert g["verdict"] == "pass" and g["driving_score"]["ci_low"] > -3.0
    g = verdict_of(base_folder, worse)
    assert g["verdict"] == "regression" and g["driving_score"]["ci_high"] < -3.0
    g = verdict_of(base_folder, mixed)
    d = g["driving_score"]
    assert g["verdict"] == "inconclusive" and d["ci_low"] < -3.0 < d["ci_high"]
    assert any("not enough evidence" in r for r in g["reasons"])
    # the same differences, wider margin: decided
    assert verdict_of(base_folder, mixed, ds_margin=30.0)["verdict"] == "pass"


def test_a_difference_that_goes_both_ways_is_inconclusive_both_ways_with_exit_3(tmp_path):
    """Two policies, each far better on half the routes (as idm against a heuristic on a few
    routes): neither is shown worse, nor shown not worse, whichever is BASE."""
    a = {r: [100.0 if i % 2 else 40.0] * 2 for i, r in enumerate(IDS)}
    b = {r: [45.0 if i % 2 else 100.0] * 2 for i, r in enumerate(IDS)}
    fa, fb = constructed(tmp_path / "a", a), constructed(tmp_path / "b", b)
    for x, y in ((fa, fb), (fb, fa)):
        p = cli("compare", x, y, "--gate", "--json", tmp_path / "g.json", "--junit", tmp_path / "g.xml")
        assert p.returncode == 3, p.stdout + p.stderr
        g = json.loads((tmp_path / "g.json").read_text())
        assert g["verdict"] == "inconclusive" and "⚠️ inconclusive" in p.stdout
        assert 'type="inconclusive"' in (tmp_path / "g.xml").read_text()  # fails closed in JUnit too
    assert cli("compare", fa, fb).returncode == 0  # without --gate: a report, no verdict


def test_exit_codes_pass_0_regression_1(base_folder, tmp_path):
    same = constructed(tmp_path / "same", BASE)
    worse = constructed(tmp_path / "worse", plus(BASE, lambda i, k: -20.0))
    assert cli("compare", base_folder, same, "--gate").returncode == 0
    p = cli("compare", base_folder, worse, "--gate")
    assert p.returncode == 1 and "❌ regression" in p.stdout


def test_how_many_repetitions_would_settle_it():
    """Differences that only the repetitions' noise hides are settled by more repetitions, the
    more of them the nearer the margin; routes that truly differ from each other are not (that
    needs more routes)."""
    rng = np.random.default_rng(0)
    noisy = [list(-1.5 + rng.normal(0.0, 8.0, 3)) for _ in range(40)]  # every route the same, noisy repetitions
    spread = [[v, v, v] for v in -1.5 + rng.normal(0.0, 5.0, 40)]  # routes differ; repetitions agree
    for deltas, margin in ((noisy, 2.0), (noisy, 1.5), (spread, 3.0)):
        lo, hi = _interval(deltas)
        assert lo < -margin < hi  # inconclusive at 3 repetitions
    settle = reps_to_settle(noisy, *_interval(noisy), 2.0)
    assert settle is not None and settle > 3
    assert reps_to_settle(noisy, *_interval(noisy), 1.5) > settle
    assert reps_to_settle(spread, *_interval(spread), 3.0) is None


def _interval(deltas):
    return bootstrap_mean_ci(deltas, 0.95, 4000, 0)


def test_a_stacked_run_is_the_multi_rep_run(tmp_path):
    """NEW run one repetition at a time (seed s + k, one folder each) gates as the run of --reps K."""
    multi = {r: [70.0, 90.0, 60.0] for r in IDS[:5]}
    whole = constructed(tmp_path / "whole", multi)
    parts = [constructed(tmp_path / f"rep{k}", {r: [v[k]] for r, v in multi.items()}, seed=k) for k in range(3)]
    stacked = RunFolder.stacked(parts)
    assert {n: r["scores"] for n, r in stacked.records.items()} == \
        {n: r["scores"] for n, r in RunFolder(whole).records.items()}
    base = constructed(tmp_path / "base", {r: [80.0] * 3 for r in IDS[:5]})
    assert gate(base, stacked)["driving_score"] == gate(base, whole)["driving_score"]
    assert gate(RunFolder(base).first_reps(2), RunFolder.stacked(parts[:2]))["reps"] == 2
    with pytest.raises(Exception, match="seed"):
        RunFolder.stacked([parts[0], parts[2]])  # repetition 1 must be seed + 1


# ------------------------------------------------------------------------------------ sequential
CFG = GateConfig(bootstrap_resamples=1000)


def test_the_sequential_test_stops_at_the_first_look_on_a_clear_case():
    rng = np.random.default_rng(1)
    clear_drop = -12.0 + rng.normal(0.0, 3.0, (30, 5))
    clear_same = rng.normal(0.0, 0.5, (30, 5))
    assert sequential_ds(clear_drop, CFG) == (1, "regression")
    assert sequential_ds(clear_same, CFG) == (1, "pass")
    # a drop on the margin's edge needs more looks than a clear one, and may stay undecided
    edge = -3.0 + rng.normal(0.0, 6.0, (30, 5))
    assert sequential_ds(edge, CFG)[0] > 1


def test_the_sequential_false_alarm_rate_stays_within_its_level():
    """Simulated paired differences whose true mean sits exactly on -margin (the hardest null):
    the share of sequences that end in "regression" stays within (1 - confidence) / 2, where
    gating every look at the full level goes past it."""
    rng = np.random.default_rng(2)
    sims, reps, routes = 300, 5, 40
    wrong = naive = 0
    for i in range(sims):
        deltas = -3.0 + rng.normal(0.0, 2.0, (routes, 1)) + rng.normal(0.0, 6.0, (routes, reps))
        cfg = CFG.model_copy(update={"bootstrap_seed": i})
        wrong += sequential_ds(deltas, cfg)[1] == "regression"
        for k in range(1, reps + 1):  # every look at the full level
            verdict = ds_decision([list(row[:k]) for row in deltas], cfg)[2]
            if verdict != "inconclusive":
                naive += verdict == "regression"
                break
    nominal = (1.0 - CFG.confidence) / 2.0
    tolerance = 2.0 * np.sqrt(nominal * (1 - nominal) / sims)
    assert wrong / sims <= nominal + tolerance, wrong
    assert naive / sims > nominal, naive  # the looks' correction is what keeps it there


def test_stratifying_by_type_narrows_only_where_types_differ():
    """Resampling routes within their types keeps every resample's mix of types: where types
    differ far more than their routes do, the interval narrows; where they do not, it does not
    look narrower than it is (types of two routes would, unrescaled)."""
    rng = np.random.default_rng(3)
    types = [f"t{i // 2}" for i in range(40)]  # 20 types of two routes
    by_type = [[-20.0 if int(t[1:]) % 2 else 10.0] for t in types]
    differ = [[v[0] + rng.normal(0.0, 1.0)] for v in by_type]
    alike = [[rng.normal(0.0, 10.0)] for _ in types]
    width = lambda groups, strata: np.subtract(*bootstrap_mean_ci(groups, 0.95, 4000, 0, strata)[::-1])  # noqa: E731
    assert width(differ, types) < 0.5 * width(differ, None)
    assert width(alike, types) > 0.85 * width(alike, None)
