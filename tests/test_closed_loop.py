"""Real routes in the real engine: the expert, the baselines, determinism, resume, crashes."""

import copy
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from caad_sim.backends.sumo import SumoBackend
from caad_sim.core.engine import EngineError
from caad_sim.core.policy import Plan
from caad_sim.metrics import events as ev
from caad_sim.metrics.record import is_success
from caad_sim.policies.registry import make_policy
from caad_sim.runner.episode import run_episode
from caad_sim.runner.executor import run_routes
from caad_sim.scenario.spec import load_route_set

pytestmark = [pytest.mark.slow, pytest.mark.engine]  # tiers: docs/testing.md

SMOKE = load_route_set("smoke")


def records(out):
    return json.loads((Path(out) / "checkpoint.json").read_text())["_checkpoint"]["records"]


@pytest.fixture(scope="session")
def expert_smoke(tmp_path_factory):
    out = tmp_path_factory.mktemp("expert") / "res"
    summary = run_routes(SMOKE, "expert", str(out), jobs=2, progress=False)
    return out, summary


@pytest.fixture(scope="session")
def cruise_smoke(tmp_path_factory):
    out = tmp_path_factory.mktemp("cruise") / "res"
    summary = run_routes(SMOKE, "cruise", str(out), jobs=2, progress=False)
    return out, summary


def test_smoke_set_touches_all_five_abilities():
    from caad_sim.scenario.abilities import abilities_of

    touched = {a for e in SMOKE.routes for a in abilities_of(e.scenario_type)}
    assert touched == {"Overtaking", "Merging", "Emergency_Brake", "Give_Way", "Traffic_Signs"}
    assert len({e.scenario_type for e in SMOKE.routes}) >= 6


def test_expert_completes_every_smoke_route(expert_smoke):
    """2084's blind oncoming flow included: the gap plan also plans against the background cars
    that cross its route (gaps.py), so it stops at its waiting line instead of braking hard past
    it, and takes a gap in the flow from there without touching it."""
    out, summary = expert_smoke
    recs = records(out)
    assert len(recs) == len(SMOKE.routes)
    for r in recs:
        assert r["status"] in ("Completed", "Perfect"), (r["route_id"], r["status"])
        assert r["scores"]["score_route"] == 100.0
        assert not r["infractions"]["collisions_vehicle"], r["route_id"]
    assert summary["driving_score"] >= 90.0


def test_summary_follows_the_bench2drive_rules(expert_smoke, cruise_smoke):
    for out, summary in (expert_smoke, cruise_smoke):
        recs = records(out)
        assert summary["driving_score"] == pytest.approx(sum(r["scores"]["score_composed"] for r in recs) / len(recs), abs=1e-4)
        assert summary["success_rate"] == pytest.approx(100.0 * sum(is_success(r) for r in recs) / len(recs), abs=1e-4)
        ckpt = json.loads((Path(out) / "checkpoint.json").read_text())
        assert ckpt["entry_status"] == "Finished" and ckpt["_checkpoint"]["progress"] == [len(recs), len(recs)]
        for r in recs:
            folder = Path(out) / r["save_name"]
            frames = json.loads((folder / "metric_info.json").read_text())
            assert len(frames) >= 2 and {"acceleration", "angular_velocity", "forward_vector"} <= set(frames["0"])
        assert (Path(out) / "summary.md").read_text().startswith("# caad-sim results")


def test_cruise_scores_clearly_lower_with_infractions_recorded(expert_smoke, cruise_smoke):
    """A blind driver at 8 m/s completes every smoke route with the tracker and takes one penalty on
    several (x0.6 a collision, x0.7 a red light): Bench2Drive's formula keeps its DS near 80, so
    the success rate is what tells it from the expert (docs/validity.md shows the same). It runs no
    stop: the stop-sign route starts 5 m before the line, from a standstill that counts as the
    stop, as upstream's VanillaNonSignalizedTurnEncounterStopsign routes do."""
    _, expert = expert_smoke
    out, cruise = cruise_smoke
    assert cruise["driving_score"] < expert["driving_score"] - 5.0
    # 2 routes fewer (the summaries round to 4 decimals)
    assert cruise["success_rate"] <= expert["success_rate"] - 2 * 100.0 / len(SMOKE.routes) + 1e-3
    msgs = {k: [m for r in records(out) for m in r["infractions"][k]] for k in ("collisions_vehicle", "red_light")}
    assert any(m.startswith("Agent collided against object with type=vehicle.") for m in msgs["collisions_vehicle"])
    assert any(m.startswith("Agent ran a red light ") for m in msgs["red_light"])


def test_idm_cannot_pass_a_parked_obstacle():
    out_rec = run_episode(next(e for e in SMOKE.routes if e.scenario_type == "ParkedObstacle"), make_policy("idm"),
                          SumoBackend())
    assert out_rec.failure == ev.TICK_RUNTIME and out_rec.route_completion < 60.0


def _strip_wall_clock(doc):
    doc = copy.deepcopy(doc)
    ck = doc["_checkpoint"]
    ck["global_record"]["meta"].pop("duration_system")
    for r in ck["records"]:
        r["meta"].pop("duration_system")
        r["save_name"] = r["save_name"].rsplit("_", 5)[0]  # the run's start time
    doc["values"] = None
    return doc


SUBSET = ["2416", "2790", "1773"]


@pytest.fixture(scope="session")
def reference_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("ref") / "res"
    run_routes(SMOKE, "expert", str(out), jobs=2, route_ids=SUBSET, progress=False)
    return out


def test_same_seed_same_results_whatever_jobs(reference_run, tmp_path):
    other = tmp_path / "again"
    run_routes(SMOKE, "expert", str(other), jobs=1, route_ids=SUBSET, progress=False)
    a = json.loads((reference_run / "checkpoint.json").read_text())
    b = json.loads((other / "checkpoint.json").read_text())
    assert _strip_wall_clock(a) == _strip_wall_clock(b)
    for ra, rb in zip(a["_checkpoint"]["records"], b["_checkpoint"]["records"]):
        assert (reference_run / ra["save_name"] / "metric_info.json").read_bytes() == \
               (other / rb["save_name"] / "metric_info.json").read_bytes()


def test_other_seed_changes_the_traffic(tmp_path):
    entry = next(e for e in SMOKE.routes if e.id == "2084")
    # the first 30 s: the flow's gaps are drawn from the seed (the whole route runs to the 200 s cap)
    a = run_episode(entry, make_policy("expert"), SumoBackend(), run_seed=0, max_steps=300)
    b = run_episode(entry, make_policy("expert"), SumoBackend(), run_seed=1, max_steps=300)
    assert a.metric_info != b.metric_info


def test_killed_run_resumes_to_the_same_records(reference_run, tmp_path):
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "caad_sim.cli.main", "run", "--routes", "smoke", "--route-ids", *SUBSET,
           "--out", str(out), "--jobs", "1", "--quiet"]
    proc = subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 300
    try:
        while time.time() < deadline:
            ck = out / "checkpoint.json"
            if ck.exists():
                try:
                    if json.loads(ck.read_text())["_checkpoint"]["progress"][0] >= 2:
                        break
                except (json.JSONDecodeError, KeyError):
                    pass
            time.sleep(0.05)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    killed = json.loads((out / "checkpoint.json").read_text())
    assert killed["_checkpoint"]["progress"][0] == 2 and killed["entry_status"] == "Started"
    rc = subprocess.run(cmd + ["--resume"], capture_output=True, text=True)
    assert rc.returncode == 0, rc.stderr
    a = _strip_wall_clock(json.loads((reference_run / "checkpoint.json").read_text()))
    b = _strip_wall_clock(json.loads((out / "checkpoint.json").read_text()))
    assert a == b


class RaisingPolicy:
    name, privileged = "raising", False

    def __init__(self, fail_at=5, nan=False):
        self.fail_at, self.nan, self.n = fail_at, nan, 0

    def reset(self, episode):
        self.n = 0

    def act(self, obs, world=None):
        self.n += 1
        if self.n >= self.fail_at:
            if self.nan:
                return Plan(np.full((6, 2), np.nan), np.zeros((10, 2)))
            raise RuntimeError("checkpoint exploded")
        return Plan(np.outer(np.arange(1, 7), [1.0, 0.0]), np.outer(np.arange(1, 11), [2.0, 0.0]))


class FaultyEngine(SumoBackend):
    """The real engine with a fault injected: its 5th step fails."""

    def step(self, ego):
        if self.step_count == 5:
            raise EngineError("injected engine fault")
        return super().step(ego)


@pytest.mark.parametrize("nan", [False, True])
def test_policy_crash_ends_the_route_as_agent_crashed(nan):
    from caad_sim.metrics.record import route_status

    entry = SMOKE.routes[0]
    res = run_episode(entry, RaisingPolicy(nan=nan), SumoBackend())
    assert res.failure == ev.AGENT_CRASHED and res.route_completion < 100.0
    assert route_status(res.route_completion, {k: [] for k in ev.INFRACTION_KEYS}, res.failure) == "Failed - Agent crashed"
    assert ("NaN" in res.error) if nan else ("checkpoint exploded" in res.error)


def test_engine_error_ends_the_route_as_simulation_crashed():
    res = run_episode(SMOKE.routes[0], make_policy("cruise"), FaultyEngine())
    assert res.failure == ev.SIMULATION_CRASHED and "injected" in res.error
