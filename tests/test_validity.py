"""The validity ladder (docs/validity.md): the expert's skill switches change what it perceives and
plans, and `caad-sim validity` marks an expected fall met only where the score fell."""

import pytest
from scenes import scene

from caad_sim.policies.expert.skills import ExpertSkills, Perception
from caad_sim.policies.registry import make_policy
from caad_sim.runner.validity import FALL, LADDER, judge

ROWS = [{"id": "car", "x": 30.0, "speed": 10.0}, {"id": "ped", "kind": "pedestrian", "x": 10.0, "y": 3.0},
        {"id": "bike", "kind": "bicycle", "x": 12.0, "speed": 4.0}]


def test_every_ladder_variant_is_a_shipped_expert_with_one_skill_off():
    full = ExpertSkills()
    for name in LADDER:
        p = make_policy(name)
        changed = [k for k in ExpertSkills.model_fields if getattr(p.skills, k) != getattr(full, k)]
        assert len(changed) == 1, (name, changed)


def test_delay_shows_the_others_as_they_were():
    see = Perception(ExpertSkills(reaction_delay=0.5)).see
    shown = []
    for step in range(12):
        rows = [{**ROWS[0], "x": 30.0 + step}]  # 10 m/s: a metre a step
        shown.append(float(see(scene(step, 0.0, agent_rows=rows)).agents.x[0]))
    assert shown[:6] == [30.0] * 6  # nothing older than the start to show
    assert shown[11] == 36.0  # five steps (0.5 s) late
    out = see(scene(12, 4.0, agent_rows=[{**ROWS[0], "x": 42.0}]))
    assert out.ego.x == 4.0  # its own state stays current


def test_range_and_vulnerable_filters():
    sc = scene(0, 0.0, agent_rows=ROWS)
    assert list(Perception(ExpertSkills(perception_range=15.0)).see(sc).agents.ids) == ["ped", "bike"]
    assert list(Perception(ExpertSkills(sees_vulnerable=False)).see(sc).agents.ids) == ["car"]
    assert Perception(ExpertSkills()).see(sc) is sc


def summary(ds, abilities, types):
    return {"driving_score": ds, "success_rate": ds, "abilities": abilities,
            "per_type": {t: {"driving_score": v} for t, v in types.items()}}


def test_an_expected_fall_is_met_only_where_the_score_fell():
    abilities = {"Overtaking": 100.0, "Merging": 80.0, "Emergency_Brake": 90.0, "Give_Way": 100.0,
                 "Traffic_Signs": 100.0}
    full = summary(95.0, abilities, {"ParkedObstacle": 100.0, "Accident": 100.0, "HardBreakRoute": 100.0})
    fell = summary(90.0, {**abilities, "Overtaking": 100.0 - FALL}, {"ParkedObstacle": 30.0, "Accident": 100.0,
                                                                    "HardBreakRoute": 100.0})
    out = judge({"expert": full, "expert-no-lane-change": fell, "expert-no-signals": full})
    lane, signals = out["variants"]
    checks = {c["what"]: c["met"] for c in lane["checks"]}
    assert checks == {"Driving Score": True, "Overtaking": True, "ParkedObstacle": True, "Accident": False}
    assert not lane["met"]
    assert not any(c["met"] for c in signals["checks"])  # the same scores as the full expert: nothing fell
    assert out["not_discriminating"] == ["Accident", "HardBreakRoute"]


@pytest.mark.slow
@pytest.mark.engine
def test_the_ladder_on_real_routes_loses_what_each_variant_must(tmp_path):
    """Closed loop in SUMO: without lights and stop signs the expert loses Traffic_Signs on the red
    light and stop sign routes; never leaving its lane, it loses Overtaking on the parked obstacle."""
    from caad_sim.runner.validity import run_ladder
    from caad_sim.scenario.spec import load_route_set

    routes = load_route_set("smoke").subset(["1773", "2373", "2416"])
    out = run_ladder(routes, tmp_path, variants=["expert-no-signals", "expert-no-lane-change"], jobs=2, progress=False)
    for row in out["variants"]:
        assert row["met"], row["checks"]
    md = (tmp_path / "validity.md").read_text()
    assert "NOT met" not in md and md.count(" | met |\n") == 1 + sum(len(r["checks"]) for r in out["variants"])  # + header


def test_the_experts_tunables_come_from_its_config_and_drive_it():
    """ExpertConfig is what the expert plans with: one speed fraction instead of five leaves a
    fifth of the modes on a real route in SUMO, and a tuned config reaches the route context.
    An unknown tunable in a policy config file is refused with the file and the field."""
    import gymnasium as gym

    from caad_sim.core.errors import SpecError
    from caad_sim.core.policy import EpisodeInfo
    from caad_sim.policies.expert import ExpertPolicy
    from caad_sim.policies.expert.config import ExpertParams
    from caad_sim.scenario.validation import validated

    env = gym.make("caad_sim.envs:caad_sim/Route-v0", routes="mini54", route_id="1711")
    try:
        _, info = env.reset(seed=0)
        modes = {}
        for fractions in [(1.0, 0.8, 0.6, 0.4, 0.2), (1.0,)]:
            expert = ExpertPolicy(config={"proposals": {"speed_fractions": fractions}, "gaps": {"box_margin": 0.5}})
            expert.reset(EpisodeInfo(info["route_id"], info["scenario_type"], 0))
            plan = expert.act(None, env.unwrapped.world()).plan
            modes[len(fractions)] = len(plan.modes)
            assert expert.ctx.cfg.gaps.box_margin == 0.5 and expert.predictor.p is expert.cfg.prediction
        assert modes[5] == 5 * modes[1] and modes[1] >= 1
    finally:
        env.close()
    with pytest.raises(SpecError, match=r"params\.config\.gaps\.box_margn.*known key"):
        validated(ExpertParams, {"config": {"gaps": {"box_margn": 0.5}}}, "my-expert.yaml", "params")
