"""Repetitions, the regression gate (`caad-sim compare --gate`), its JUnit/JSON/markdown reports, the
pytest plugin and the scores in Rerun. Every run is the real CLI on real smoke routes in SUMO."""

import json
import shutil
from xml.etree import ElementTree as ET

import pytest
from procs import cli, one_error_line, without_clock

from caad_sim.runner.gate import GateConfig, bootstrap_mean_ci, gate, sign_test_drop

pytestmark = [pytest.mark.slow, pytest.mark.engine]  # tiers: docs/testing.md

ROUTES = ["2273", "3540", "2373"]  # in the set's order; idm completes all three (hit by the blind flow of 2273,
# as cruise is); cruise also rear-ends HardBreakRoute's braking leader on 3540 and runs the red light on 2373
REPS = 2


def run(out, policy="idm", *extra):
    p = cli("run", "--routes", "smoke", "--route-ids", *ROUTES, "--policy", policy, "--jobs", "2", "--reps", str(REPS),
            "--out", out, "--quiet", *extra)
    assert p.returncode == 0, p.stderr
    return out


def checkpoint(folder):
    return json.loads((folder / "checkpoint.json").read_text())


def records_without_clock(doc):
    return [without_clock(r) for r in doc["_checkpoint"]["records"]]


@pytest.fixture(scope="module")
def base(tmp_path_factory):
    return run(tmp_path_factory.mktemp("base") / "idm", "idm", "--rerun")


@pytest.fixture(scope="module")
def worse(tmp_path_factory):
    return run(tmp_path_factory.mktemp("worse") / "cruise", "cruise", "--rerun")


# -------------------------------------------------------------------------------------- repetitions
def test_reps_are_recorded_as_the_leaderboards_repetitions(base):
    doc = checkpoint(base)
    names = [r["route_id"] for r in doc["_checkpoint"]["records"]]
    assert names == [f"RouteScenario_{rid}_rep{k}" for rid in ROUTES for k in range(REPS)]
    assert [r["index"] for r in doc["_checkpoint"]["records"]] == list(range(len(ROUTES) * REPS))
    assert doc["_checkpoint"]["progress"] == [6, 6]
    for r in doc["_checkpoint"]["records"]:
        assert r["save_name"].startswith(r["route_id"] + "_Town")
        assert (base / r["save_name"] / "metric_info.json").is_file()
        assert (base / f"{r['route_id']}.rrd").is_file()
    summary = json.loads((base / "summary.json").read_text())
    reps = summary["repetitions"]
    assert reps["reps"] == REPS and [p["rep"] for p in reps["per_rep"]] == [0, 1]
    per_rep_ds = [p["driving_score"] for p in reps["per_rep"]]
    assert reps["spread"]["driving_score"]["mean"] == pytest.approx(sum(per_rep_ds) / REPS, abs=1e-3)
    assert summary["driving_score"] == pytest.approx(sum(per_rep_ds) / REPS, abs=1e-3)
    assert "Over 2 repetitions" in (base / "summary.md").read_text()


def test_rep_k_plays_traffic_seed_plus_k(base, tmp_path):
    one = tmp_path / "seed1"
    p = cli("run", "--routes", "smoke", "--route-ids", ROUTES[0], "--policy", "idm", "--jobs", "1", "--seed", "1",
            "--out", one, "--quiet")
    assert p.returncode == 0, p.stderr
    single = checkpoint(one)["_checkpoint"]["records"][0]
    rep1 = next(r for r in checkpoint(base)["_checkpoint"]["records"] if r["route_id"] == f"RouteScenario_{ROUTES[0]}_rep1")
    assert (one / single["save_name"] / "metric_info.json").read_bytes() == \
        (base / rep1["save_name"] / "metric_info.json").read_bytes()


def test_a_multi_rep_run_resumes_where_it_stopped(base, tmp_path):
    out = tmp_path / "res"
    shutil.copytree(base, out)
    doc = checkpoint(out)
    cut = doc["_checkpoint"]["records"][:3]  # as if the run had stopped after three route runs
    doc["_checkpoint"]["records"], doc["_checkpoint"]["progress"] = cut, [3, 6]
    (out / "checkpoint.json").write_text(json.dumps(doc))
    p = cli("run", "--routes", "smoke", "--route-ids", *ROUTES, "--policy", "idm", "--jobs", "2", "--reps", str(REPS),
            "--out", out, "--quiet", "--resume", "--rerun")
    assert p.returncode == 0, p.stderr
    assert "caad-sim: resuming: 3 of 6" in p.stderr
    assert records_without_clock(checkpoint(out)) == records_without_clock(checkpoint(base))
    p = cli("run", "--routes", "smoke", "--route-ids", *ROUTES, "--policy", "idm", "--reps", "3", "--out", out,
            "--quiet", "--resume")
    assert p.returncode == 2 and "reps" in one_error_line(p.stderr)
    # a folder written before route_info.json kept the events' numbers is not continued
    run = json.loads((out / "run.json").read_text())
    del run["results_format"]
    (out / "run.json").write_text(json.dumps(run))
    p = cli("run", "--routes", "smoke", "--route-ids", *ROUTES, "--policy", "idm", "--reps", str(REPS), "--out", out,
            "--quiet", "--resume")
    assert p.returncode == 2 and "'results_format'" in one_error_line(p.stderr)


# -------------------------------------------------------------------------------------- statistics
def test_sign_test_is_the_exact_binomial_tail():
    assert sign_test_drop(0, 0) == 1.0
    assert sign_test_drop(5, 0) == pytest.approx(1 / 32)
    assert sign_test_drop(4, 1) == pytest.approx(6 / 32)
    assert sign_test_drop(0, 3) == 1.0


def test_bootstrap_interval_resamples_routes_and_is_deterministic():
    groups = [[0.0, 0.0], [-40.0, -40.0], [0.0, 0.0], [0.0, 0.0]]
    lo, hi = bootstrap_mean_ci(groups, 0.95, 5000, 0)
    assert (lo, hi) == bootstrap_mean_ci(groups, 0.95, 5000, 0)
    assert lo < -10.0 < hi <= 0.0  # the mean is -10; a resample without route 2 gives 0
    assert bootstrap_mean_ci([[1.0], [1.0]], 0.95, 1000, 3) == (1.0, 1.0)


# -------------------------------------------------------------------------------------- the gate
def test_a_worse_policy_on_three_routes_is_inconclusive_and_named_route_by_route(base, worse, tmp_path):
    """cruise loses 30-40 DS on two of the three routes and nothing on 2273: three routes cannot
    show that it is worse on routes in general (a resample of 2273 alone is no drop), so the gate
    says so, fails closed (exit 3), and names the routes that got worse."""
    junit, report = tmp_path / "gate.xml", tmp_path / "gate.json"
    p = cli("compare", base, worse, "--gate", "--junit", junit, "--json", report, "--out", tmp_path / "gate.md")
    assert p.returncode == 3, p.stdout + p.stderr
    g = json.loads(report.read_text())
    d = g["driving_score"]
    assert g["verdict"] == "inconclusive" and d["ci_low"] < -GateConfig().ds_margin < d["ci_high"]
    assert d["delta"] < -GateConfig().ds_margin  # the mean drop is there; the evidence is not
    worse_routes = {w["route_id"] for w in g["worse"]}
    assert "2373" in worse_routes
    for w in g["worse"]:
        assert w["status_new"] != w["status_base"] or w["ds_new"] < w["ds_base"]
        assert w["infractions_new"] and w["recording_new"].endswith(f"RouteScenario_{w['route_id']}_rep{w['rep']}.rrd")
    md = (tmp_path / "gate.md").read_text()
    assert "⚠️ inconclusive" in md and "| 2373 |" in md and p.stdout.strip() == md.strip()
    suite = ET.parse(junit).getroot()
    cases = {(c.get("classname"), c.get("name")): c for c in suite.iter("testcase")}
    assert ("caad_sim.gate", "driving_score") in cases
    assert {n for c, n in cases if c == "caad_sim.gate.route"} == set(ROUTES)
    assert {n for c, n in cases if c == "caad_sim.gate.ability"} == set(g["abilities"])
    assert cases[("caad_sim.gate", "driving_score")].find("failure").get("type") == "inconclusive"
    assert int(suite.get("tests")) == len(cases) and int(suite.get("failures")) >= 1
    # the routes that got worse fail as test cases once a team sets a limit on them: a regression
    p = cli("compare", base, worse, "--gate", "--max-worse-routes", "0", "--junit", junit)
    assert p.returncode == 1
    failing = {c.get("name") for c in ET.parse(junit).getroot().iter("testcase")
               if c.get("classname") == "caad_sim.gate.route" and c.find("failure") is not None}
    assert failing == worse_routes


def test_the_same_results_against_themselves_pass(base, tmp_path):
    p = cli("compare", base, base, "--gate", "--json", tmp_path / "g.json")
    assert p.returncode == 0, p.stdout + p.stderr
    g = json.loads((tmp_path / "g.json").read_text())
    assert g["verdict"] == "pass" and g["driving_score"]["delta"] == 0 and not g["worse"]
    assert "✅ pass" in p.stdout


def test_the_better_run_as_new_passes(base, worse):
    assert cli("compare", worse, base, "--gate").returncode == 0


def test_thresholds_come_from_a_config_file_and_options_win(base, worse, tmp_path):
    cfg = tmp_path / "gate.yaml"
    cfg.write_text("ds_margin: 1000\nability_alpha: 0.000001\n")
    assert cli("compare", base, worse, "--gate", "--gate-config", cfg).returncode == 0
    assert cli("compare", base, worse, "--gate", "--gate-config", cfg, "--ds-margin", "1").returncode == 3
    cfg.write_text("ds_margin: 1\nconfidance: 0.9\n")
    p = cli("compare", base, worse, "--gate", "--gate-config", cfg)
    assert p.returncode == 2 and str(cfg) in one_error_line(p.stderr) and "confidance" in one_error_line(p.stderr)


def _edited_copy(base, dst, **run_changes):
    """A copy of `base` whose run.json says other settings (what a run with them would have written)."""
    shutil.copytree(base, dst)
    run_json = json.loads((dst / "run.json").read_text())
    run_json.update(run_changes)
    (dst / "run.json").write_text(json.dumps(run_json))
    return dst


def test_runs_that_do_not_pair_are_bad_input_in_one_line(base, tmp_path):
    other = _edited_copy(base, tmp_path / "one_rep", reps=1)
    p = cli("compare", base, other, "--gate")
    assert p.returncode == 2 and "reps" in one_error_line(p.stderr)
    fewer = _edited_copy(base, tmp_path / "fewer", route_ids=ROUTES[1:])
    p = cli("compare", base, fewer, "--gate")
    assert p.returncode == 2 and "route_ids" in one_error_line(p.stderr) and "2273" in one_error_line(p.stderr)
    reseeded = _edited_copy(base, tmp_path / "seed1", seed=1)
    p = cli("compare", base, reseeded, "--gate")
    assert p.returncode == 2 and "'seed'" in one_error_line(p.stderr)
    unfinished = _edited_copy(base, tmp_path / "unfinished")
    doc = checkpoint(unfinished)
    doc["_checkpoint"]["records"], doc["_checkpoint"]["progress"] = doc["_checkpoint"]["records"][:2], [2, 6]
    (unfinished / "checkpoint.json").write_text(json.dumps(doc))
    p = cli("compare", base, unfinished, "--gate")
    assert p.returncode == 2 and "finished run" in one_error_line(p.stderr)
    p = cli("compare", base, tmp_path / "nowhere", "--gate")
    assert p.returncode == 2 and "checkpoint.json" in one_error_line(p.stderr)


def test_gate_verdict_is_the_same_for_the_same_folders(base, worse):
    assert gate(base, worse, GateConfig()) == gate(base, worse, GateConfig())


# -------------------------------------------------------------------------------------- caad-sim gate
def test_the_gate_command_runs_the_baselines_routes_and_stops_when_decided(base, tmp_path):
    """The same policy on the same seeds is the baseline, byte for byte: decided at the first look,
    so the second repetition is never run."""
    out = tmp_path / "seq"
    p = cli("gate", base, "--policy", "idm", "--until-decided", "--results", out, "--jobs", "2", "--quiet")
    assert p.returncode == 0, p.stdout + p.stderr
    g = json.loads((out / "gate.json").read_text())
    assert g["verdict"] == "pass" and [s["reps"] for s in g["sequence"]] == [1] and g["looks"] == REPS
    assert (out / "rep0" / "checkpoint.json").is_file() and not (out / "rep1").exists()
    rep0 = [r for r in records_without_clock(checkpoint(base)) if r["route_id"].endswith("_rep0")]
    assert [r["scores"] for r in records_without_clock(checkpoint(out / "rep0"))] == [r["scores"] for r in rep0]
    assert "(look 1 of at most 2)" in (out / "gate.md").read_text()
    p = cli("gate", base, "--policy", "idm", "--max-reps", "3", "--results", tmp_path / "more")
    assert p.returncode == 2 and "max_reps" in one_error_line(p.stderr)


# -------------------------------------------------------------------------------------- pytest plugin
pytest_plugins = ["pytester"]


@pytest.mark.parametrize(("policy", "outcome"), [("cruise", "failed"), ("idm", "passed")])
def test_the_pytest_plugin_turns_the_gate_into_test_results(base, pytester, policy, outcome):
    # a team's own assert on the gated run, through the caad_run fixture (the same run the gate scores)
    pytester.makepyfile(test_team="""
def test_our_own_bar(caad_run):
    assert caad_run["summary"]["routes_evaluated"] >= caad_run["gate"]["routes"] > 0
    assert (caad_run["folder"] / "summary.md").is_file()
""")
    result = pytester.runpytest_subprocess("-p", "no:cacheprovider", "--caad-policy", policy, "--caad-baseline",
                                           str(base), "--caad-routes", "smoke", "--caad-jobs", "2",
                                           "--caad-out", str(pytester.path / "gated"), timeout=600)  # not under /tmp
    counts = result.parseoutcomes()
    n_cases = 1 + 3 + len(ROUTES) + 1  # DS, the abilities the routes test (Merging, Emergency_Brake, Traffic_Signs), each route, the team's
    assert sum(counts.get(k, 0) for k in ("passed", "failed")) == n_cases, result.stdout.str()
    if outcome == "failed":  # inconclusive on three routes (see above): the session ends as the CLI does, 3
        assert counts.get("failed", 0) == 1 and result.ret == 3
        result.stdout.fnmatch_lines(["*caad-gate::driving_score*", "*caad-sim gate: ΔDS*not enough evidence*"])
    else:
        assert counts.get("passed") == n_cases and not counts.get("failed")
    result.stdout.fnmatch_lines(["*caad-sim gate*"])


def test_the_pytest_plugin_says_once_that_a_policy_does_not_import(base, pytester):
    result = pytester.runpytest_subprocess("-p", "no:cacheprovider", "--caad-policy", "no_such_module:make",
                                           "--caad-baseline", str(base), "--caad-routes", "smoke", timeout=120)
    assert result.ret == pytest.ExitCode.USAGE_ERROR
    err = result.stderr.str()
    assert err.count("--caad-policy") == 1 and "no_such_module" in err and "PYTHONPATH" in err
    assert "caad-gate::" not in result.stdout.str()


# -------------------------------------------------------------------------------------- scores in Rerun
def _rrd(path, entity: str):
    import rerun as rr

    chunks = list(rr.chunk.RrdReader(path).stream().filter(content=entity).to_chunks())
    rows = []
    for chunk in chunks:
        rows += chunk.to_record_batch().to_pylist()
    return rows


def _bars(path, entity: str) -> list[float]:
    """The values of the bar chart logged at `entity`."""
    values = next(v for r in _rrd(path, entity) for k, v in r.items() if k.endswith("values") and v is not None)
    tensor = values[0] if isinstance(values, list) else values
    return [float(x) for x in tensor["buffer"]]


def test_the_run_recording_holds_the_scores_and_names_every_route_recording(base):
    summary = json.loads((base / "summary.json").read_text())
    values = _bars(base / "summary.rrd", "/scores/headline")
    assert values[0] == pytest.approx(summary["driving_score"]) and values[1] == pytest.approx(summary["success_rate"])
    abilities = _bars(base / "summary.rrd", "/scores/abilities")
    assert abilities[1] == pytest.approx(summary["abilities"]["Merging"])
    routes = [r for r in _rrd(base / "summary.rrd", "/routes") if any(k.endswith("recording") for k in r)]
    named = [next(v for k, v in r.items() if k.endswith("recording")) for r in routes]
    named = [n[0] if isinstance(n, list) else n for n in named]
    assert sorted(named) == sorted(f"RouteScenario_{rid}_rep{k}.rrd" for rid in ROUTES for k in range(REPS))
    assert all((base / n).is_file() for n in named)

    from caad_sim.viz.replay import find_recordings

    paths = find_recordings(base)
    assert paths[0].name == "summary.rrd" and len(paths) == 1 + len(named)
    assert [p.name for p in find_recordings(base, "3540")] == ["RouteScenario_3540_rep0.rrd", "RouteScenario_3540_rep1.rrd"]


def test_compare_rerun_shows_the_two_runs_and_highlights_the_regressions(base, worse, tmp_path):
    out = tmp_path / "cmp.rrd"
    assert cli("compare", base, worse, "--rerun", out).returncode == 0  # without --gate: a report, not a verdict
    g = gate(base, worse)
    red = _bars(out, "/scores/delta/worse")
    for value, route in zip(red, g["per_route"]):
        assert (value != 0) == bool(route["worse_runs"] and route["ds_new"] != route["ds_base"])
    new = _bars(out, "/scores/abilities/new")
    assert new[1] == pytest.approx(g["abilities"]["Merging"]["success_new"])
