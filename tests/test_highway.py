"""The highway-env engine: supported routes complete, refusals name the engine that can, the
results do not depend on what else ran in the process, and the gymnasium environment works on
both engines."""

import json

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from caad_sim.backends.highway import HighwayBackend
from caad_sim.backends.registry import HIGHWAY_TYPES
from caad_sim.backends.sumo import SumoBackend
from caad_sim.cli.main import main
from caad_sim.core.errors import SpecError
from caad_sim.core.policy import EpisodeInfo
from caad_sim.metrics.record import is_success
from caad_sim.policies.registry import make_policy
from caad_sim.runner.episode import run_episode
from caad_sim.runner.executor import run_routes
from caad_sim.scenario.builder import build_scenario
from caad_sim.scenario.spec import load_route_set

pytestmark = [pytest.mark.slow, pytest.mark.engine]  # tiers: docs/testing.md

MINI = load_route_set("mini54")
ENV = "caad_sim.envs:caad_sim/Route-v0"


def test_every_supported_type_is_in_mini54_or_bench220():
    types = {e.scenario_type for e in load_route_set("bench220").routes}
    assert set(HIGHWAY_TYPES) <= types and len(HIGHWAY_TYPES) >= 13


@pytest.fixture(scope="module")
def highway_mini(tmp_path_factory):
    out = tmp_path_factory.mktemp("hw") / "res"
    summary = run_routes(MINI, "expert", str(out), jobs=2, backend="highway", progress=False)
    return out, summary


def test_expert_completes_the_supported_mini54_routes_on_highway_env(highway_mini):
    out, summary = highway_mini
    recs = json.loads((out / "checkpoint.json").read_text())["_checkpoint"]["records"]
    supported = [e for e in MINI.routes if e.scenario_type in HIGHWAY_TYPES]
    assert len(recs) == len(supported) >= 13
    failed = {r["route_id"].split("_")[1] for r in recs if not is_success(r)}
    # HighwayExit 23658: from standstill beside the blind flow the expert finds no gap before the
    # route's lane change on highway-env (docs/scenarios.md); every other route it completes
    assert failed <= {"23658"}, failed
    run = json.loads((out / "run.json").read_text())
    assert len(run["left_out"]) == len(MINI.routes) - len(supported)
    assert all("--backend sumo" in why for why in run["left_out"].values())


def test_cli_names_what_highway_leaves_out(tmp_path, capsys):
    rc = main(["run", "--routes", "mini54", "--backend", "highway", "--route-ids", "1773", "2373", "--out",
               str(tmp_path / "o"), "--quiet"])
    assert rc == 0
    err = capsys.readouterr().err
    assert "caad-sim: --backend highway leaves out 1 route(s)" in err and "VanillaSignalizedTurnEncounterRedLight" in err


def test_cross_engine_report_pairs_each_route(highway_mini, tmp_path, capsys):
    out, _ = highway_mini
    ids = [e.id for e in MINI.routes if e.scenario_type in HIGHWAY_TYPES][:3]
    sumo = tmp_path / "sumo"
    run_routes(MINI, "expert", str(sumo), jobs=2, route_ids=ids, progress=False)
    assert main(["compare", str(sumo), str(out), "--out", str(tmp_path / "report.json")]) == 0
    report = json.loads((tmp_path / "report.json").read_text())
    assert [r["route_id"] for r in report["routes"]] == ids
    assert report["a"]["label"] == "sumo (expert on sumo)"
    assert report["b"]["label"] == f"{out.name} (expert on highway)"  # columns by folder: two runs of one policy differ
    assert f"| {ids[0]} | " in capsys.readouterr().out


def test_a_junction_type_is_refused_with_the_engine_that_plays_it():
    entry = next(e for e in MINI.routes if e.scenario_type == "SignalizedJunctionLeftTurn")
    with pytest.raises(SpecError, match="--backend sumo"):
        HighwayBackend().reset(build_scenario(entry), 0)


def test_global_idm_mutation_does_not_change_our_traffic():
    """highway-env's intersection env writes IDMVehicle class attributes; our vehicles re-declare them."""
    from highway_env.vehicle.behavior import IDMVehicle

    entry = next(e for e in MINI.routes if e.id == "3540")
    before = run_episode(entry, make_policy("idm"), HighwayBackend()).metric_info
    saved = IDMVehicle.DISTANCE_WANTED, IDMVehicle.COMFORT_ACC_MAX, IDMVehicle.COMFORT_ACC_MIN
    try:
        IDMVehicle.DISTANCE_WANTED, IDMVehicle.COMFORT_ACC_MAX, IDMVehicle.COMFORT_ACC_MIN = 7, 6, -3
        after = run_episode(entry, make_policy("idm"), HighwayBackend()).metric_info
    finally:
        IDMVehicle.DISTANCE_WANTED, IDMVehicle.COMFORT_ACC_MAX, IDMVehicle.COMFORT_ACC_MIN = saved
    assert before == after


def test_same_seed_same_episode_on_highway_env():
    entry = next(e for e in MINI.routes if e.id == "2273")
    a = run_episode(entry, make_policy("expert"), HighwayBackend(), run_seed=3)
    b = run_episode(entry, make_policy("expert"), HighwayBackend(), run_seed=3)
    c = run_episode(entry, make_policy("expert"), HighwayBackend(), run_seed=4)
    assert a.metric_info == b.metric_info and a.route_info == b.route_info
    assert a.metric_info != c.metric_info


@pytest.mark.filterwarnings("ignore:.*symmetric and normalized")  # physical units, documented in docs/gym.md
@pytest.mark.parametrize("backend", ["sumo", "highway"])
def test_gymnasium_check_env_and_random_rollout(backend):
    env = gym.make(ENV, routes="mini54", route_id="1773", backend=backend)
    check_env(env.unwrapped, skip_render_check=True)
    obs, info = env.reset(seed=1)
    assert env.observation_space.contains(obs) and info["route_id"] == "1773"
    for _ in range(20):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs) and np.isfinite(reward)
        if terminated or truncated:
            break
    env.close()


@pytest.mark.parametrize("backend", ["sumo", "highway"])
def test_expert_episode_through_gymnasium_make(backend):
    env = gym.make(ENV, routes="mini54", route_id="1711", backend=backend)
    obs, info = env.reset(seed=0)
    expert = make_policy("expert")
    expert.reset(EpisodeInfo(info["route_id"], info["scenario_type"], 0))
    total, terminated, truncated, steps = 0.0, False, False, 0
    while not (terminated or truncated):
        out = expert.act(env.unwrapped.observation(), env.unwrapped.world())
        obs, reward, terminated, truncated, info = env.step(out)
        total += reward
        steps += 1
    record = info["record"]
    assert terminated and not truncated and record["status"] in ("Completed", "Perfect")
    assert total == pytest.approx(record["scores"]["score_composed"] / 100.0, abs=1e-9)
    assert len(info["route_info"]["events"]) >= 1 and steps > 50
    env.close()


def test_plan_actions_through_gymnasium():
    env = gym.make(ENV, routes="mini54", route_id="1773", backend="sumo", action_type="plan")
    env.reset(seed=0)
    plan = {"temporal": np.outer(np.arange(1, 7), [2.0, 0.0]), "spatial": np.outer(np.arange(1, 11), [2.0, 0.0])}
    for _ in range(30):
        obs, reward, terminated, truncated, info = env.step(plan)
    assert obs["ego_status"][0] > 1.0  # the controller tracked the plan forward
    env.close()


def test_importing_caad_sim_registers_nothing():
    import subprocess
    import sys

    code = "import gymnasium as gym, caad_sim, caad_sim.runner.executor; print('caad_sim/Route-v0' in gym.registry)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "False"


def test_list_scenarios_names_the_engines(capsys):
    assert main(["list", "scenarios"]) == 0
    lines = {ln.split()[0]: ln.split()[1] for ln in capsys.readouterr().out.splitlines() if ln.strip()}
    assert {t for t, engines in lines.items() if engines == "sumo+highway"} == set(HIGHWAY_TYPES)
    assert len(lines) == 44 and set(lines.values()) == {"sumo", "sumo+highway"}


def test_a_second_sumo_env_in_one_process_is_refused_and_a_bad_route_named():
    first = gym.make(ENV, routes="mini54", route_id="1773", backend="sumo")
    second = gym.make(ENV, routes="mini54", route_id="1711", backend="sumo")
    try:
        first.reset(seed=0)
        first.step(np.zeros(2))
        second.reset(seed=0)  # libsumo now runs the second's simulation: the first must not step on in it
        with pytest.raises(RuntimeError, match="one SUMO env per process"):
            first.step(np.zeros(2))
        second.step(np.zeros(2))
        with pytest.raises(SpecError, match=r"options\['route_id'\].*no_such_route"):
            first.reset(seed=0, options={"route_id": "no_such_route"})
    finally:
        first.close()
        second.close()


@pytest.mark.filterwarnings("ignore:.*symmetric and normalized")
@pytest.mark.parametrize("backend", ["sumo", "highway"])
def test_rgb_array_render_follows_the_ego(backend):
    """render_mode="rgb_array" draws the top-down frame around the ego (the renderer of
    `caad-sim replay --video`): gymnasium's render check passes, RenderCollection gathers one
    frame per step, the ego is at the centre in its colour and the picture moves with it."""
    from gymnasium.wrappers import RenderCollection

    from caad_sim.viz.frames import KIND_COLOURS

    check_env(gym.make(ENV, routes="mini54", route_id="1773", backend=backend, render_mode="rgb_array").unwrapped)
    env = RenderCollection(gym.make(ENV, routes="mini54", route_id="1773", backend=backend, render_mode="rgb_array"))
    env.reset(seed=0)
    for _ in range(40):
        env.step(np.array([2.0, 0.0]))
    frames = env.render()
    assert len(frames) == 41 and frames[0].shape == (640, 640, 3) and frames[0].dtype == np.uint8
    assert np.abs(frames[-1][318:322, 318:322].astype(int) - KIND_COLOURS["ego"]).max() < 40
    body = slice(60, 580)  # between the time written at the top and the notes at the bottom
    assert not np.array_equal(frames[0][body], frames[-1][body])  # the scene moved under the ego
    env.close()
    from caad_sim.envs.route_env import RouteEnv

    with pytest.raises(ValueError, match="render_mode"):
        RouteEnv(routes="mini54", route_id="1773", backend=backend, render_mode="human")


def test_reset_seed_plays_the_traffic_of_run_seed():
    """env.reset(seed=s) and `caad-sim run --seed s` are the same episode: the same expert drives
    both to the same record and the same route_info."""
    entry = next(e for e in load_route_set("mini54").routes if e.id == "1711")
    want = run_episode(entry, make_policy("expert"), SumoBackend(), run_seed=5)
    env = gym.make(ENV, routes="mini54", route_id="1711", backend="sumo")
    obs, info = env.reset(seed=5)
    expert = make_policy("expert")
    expert.reset(EpisodeInfo(info["route_id"], info["scenario_type"], 5))
    done = False
    while not done:
        obs, reward, terminated, truncated, info = env.step(expert.act(env.unwrapped.observation(), env.unwrapped.world()))
        done = terminated or truncated
    env.close()
    assert info["route_info"] == want.route_info
