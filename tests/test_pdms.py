"""The batched PDM scorer (caad_sim/metrics/pdms/): hand-computed cases for every sub-score and
every collision type, CaAD's continuous reward, and agreement with a plain shapely scorer on
random scenes."""

import numpy as np
import pytest
import shapely
from pdms_reference import ReferenceScorer, random_scene

from caad_sim.metrics.pdms import (
    AgentFutures,
    EgoTrajectories,
    PDMMap,
    PDMParams,
    caad_reward,
    lane_polygon,
    pdm_score,
)

T, TA, DT, W = 41, 51, 0.1, 3.5
L_EGO, W_EGO = EgoTrajectories.length, EgoTrajectories.width


def road(intersection=None):
    """Two eastbound lanes (y in [-7, 0]) and one westbound (y in [0, 3.5]), 300 m long; the ego
    drives the inner eastbound lane, centre y = -1.75; a junction box where asked."""
    lanes = [lane_polygon([(-50, -W / 2), (250, -W / 2)], W), lane_polygon([(-50, -1.5 * W), (250, -1.5 * W)], W),
             lane_polygon([(250, W / 2), (-50, W / 2)], W)]
    junctions = [shapely.box(*intersection)] if intersection else []
    return PDMMap.from_polygons(lanes, [True, False, False], shapely.union_all(lanes), junctions,
                                np.array([(-50.0, -W / 2), (250.0, -W / 2)]))


def drive(v0, accel=0.0, y=-W / 2, x0=0.0, yaw_rate=0.0, steps=T):
    """One trajectory of constant acceleration (speed floored at 0) and yaw rate, as (1, T) arrays."""
    t = np.arange(steps) * DT
    v = np.maximum(v0 + accel * t, 0.0)
    a = np.where(v > 0.0, accel, 0.0) if accel < 0 else np.full(steps, accel)
    yaw = yaw_rate * t
    x = x0 + np.concatenate([[0.0], np.cumsum(v[:-1] * np.cos(yaw[:-1]) * DT)])
    yy = y + np.concatenate([[0.0], np.cumsum(v[:-1] * np.sin(yaw[:-1]) * DT)])
    return x, yy, yaw, v, a


def ego_of(*trajs):
    cols = list(zip(*trajs))
    return EgoTrajectories(*(np.stack(c) for c in cols))


def agents_of(*rows):
    """rows: (x0, y0, yaw, speed, is_agent[, length, width]) moving straight at constant speed."""
    t = np.arange(TA) * DT
    x = np.stack([r[0] + r[3] * np.cos(r[2]) * t for r in rows])
    y = np.stack([r[1] + r[3] * np.sin(r[2]) * t for r in rows])
    yaw = np.stack([np.full(TA, r[2]) for r in rows])
    speed = np.stack([np.full(TA, r[3]) for r in rows])
    length = np.array([r[5] if len(r) > 5 else L_EGO for r in rows])
    width = np.array([r[6] if len(r) > 6 else W_EGO for r in rows])
    return AgentFutures(x, y, yaw, speed, length, width, np.array([r[4] for r in rows]))


NONE = AgentFutures.empty(TA)


def test_free_driving_scores_one_on_every_term():
    r = pdm_score(ego_of(drive(10.0)), NONE, road())
    assert r.as_dict(0) == {"score": 1.0, "nc": 1.0, "dac": 1.0, "ddc": 1.0, "ep": 1.0, "ttc": 1.0, "comfort": 1.0}
    assert r.progress[0] == pytest.approx(40.0)


def test_front_collision_with_a_slower_car_is_at_fault_at_the_first_overlap():
    # centres 20 m apart closing at 8 m/s: boxes 4.89 m long meet when the gap is under 4.89 m, at 1.9 s
    r = pdm_score(ego_of(drive(10.0)), agents_of((20.0, -W / 2, 0.0, 2.0, True)), road())
    assert r.nc[0] == 0.0 and r.score[0] == 0.0
    assert r.collision_step[0] == 19
    assert r.ttc[0] == 0.0


def test_static_object_costs_half_and_a_stopped_car_all():
    obstacle = pdm_score(ego_of(drive(10.0)), agents_of((20.0, -W / 2, 0.0, 0.0, False, 1.0, 1.0)), road())
    assert obstacle.nc[0] == 0.5
    assert obstacle.score[0] == pytest.approx(0.5 * (5 * 0.0 + 5 * 1.0 + 2 * 1.0) / 12)  # TTC 0: it is ahead
    parked = pdm_score(ego_of(drive(10.0)), agents_of((20.0, -W / 2, 0.0, 0.0, True)), road())
    assert parked.nc[0] == 0.0


def test_a_car_running_into_us_from_behind_is_not_our_fault():
    r = pdm_score(ego_of(drive(5.0)), agents_of((-15.0, -W / 2, 0.0, 15.0, True)), road())
    assert r.collision_step[0] == T  # no at-fault collision recorded
    assert r.nc[0] == 1.0
    # TTC, as NAVSIM: the projected box meets the car where it will be in 0.9 s, which is ahead of
    # our rear axle now, so it counts (the angle is taken from the present pose)
    assert r.ttc[0] == 0.0
    assert r.score[0] == pytest.approx((5 * 0.0 + 5 * 1.0 + 2 * 1.0) / 12)
    # still not ours while we straddle two lanes (a hit from the side there would be)
    straddling = pdm_score(ego_of(drive(5.0, y=-3.0)), agents_of((-15.0, -3.0, 0.0, 15.0, True)), road())
    assert straddling.areas.multiple_lanes[0].all() and straddling.nc[0] == 1.0


@pytest.mark.parametrize(("go_step", "car_x0"), [(15, 12.0), (14, 13.05)])  # met at steps 11 and 12
def test_a_stopped_ego_is_never_at_fault_and_then_ignores_that_track(go_step, car_x0):
    # a wrong-way car reaches the standing ego; the ego then pulls away into it, which alone would
    # be a front collision, but the track went on the ignore list at the first contact
    v = np.where(np.arange(T) >= go_step, 2.0, 0.0)
    x = np.concatenate([[0.0], np.cumsum(v[:-1] * DT)])
    stand_then_go = ego_of((x, np.full(T, -W / 2), np.zeros(T), v, np.zeros(T)))
    r = pdm_score(stand_then_go, agents_of((car_x0, -W / 2, np.pi, 7.0, True)), road())
    assert r.nc[0] == 1.0
    # the same pull-away into a car that was not met while standing is at fault
    late = pdm_score(stand_then_go, agents_of((7.0, -W / 2, 0.0, 0.0, True)), road())
    assert late.nc[0] == 0.0


def test_a_lateral_collision_is_at_fault_only_when_we_straddle_lanes():
    # a car 1 m back in the next lane drifts into our side: not behind, not at the front bumper
    def drifter(y):
        return agents_of((-1.0, y - 2.7, 0.1, 10.0, True))

    side = pdm_score(ego_of(drive(10.0)), drifter(-W / 2), road())
    assert side.collision_step[0] == T and side.nc[0] == 1.0
    assert not side.areas.multiple_lanes[0].any()
    straddling = pdm_score(ego_of(drive(10.0, y=-3.0)), drifter(-3.0), road())
    assert straddling.areas.multiple_lanes[0].all()
    assert straddling.nc[0] == 0.0


def test_leaving_the_road_fails_drivable_area():
    r = pdm_score(ego_of(drive(10.0, yaw_rate=-0.3)), NONE, road())
    assert r.areas.non_drivable[0, -1] and not r.areas.non_drivable[0, 0]
    assert r.dac[0] == 0.0 and r.score[0] == 0.0


@pytest.mark.parametrize(("speed", "oncoming_m", "ddc"), [(1.0, 1.1, 1.0), (4.0, 4.4, 0.5), (10.0, 11.0, 0.0)])
def test_driving_direction_sums_oncoming_travel_over_one_second(speed, oncoming_m, ddc):
    r = pdm_score(ego_of(drive(speed, y=W / 2)), NONE, road())
    assert r.areas.oncoming[0].all()
    assert r.oncoming_progress[0] == pytest.approx(oncoming_m)
    assert r.ddc[0] == ddc
    assert r.score[0] == 1.0  # v1.1 weighs DDC 0


def test_progress_is_normalised_by_the_best_safe_trajectory_of_the_group():
    r = pdm_score(ego_of(drive(5.0), drive(10.0)), NONE, road())
    assert r.ep.tolist() == pytest.approx([0.5, 1.0])
    slow = pdm_score(ego_of(drive(0.5), drive(1.0)), NONE, road())  # best under 5 m: everyone gets 1
    assert slow.ep.tolist() == [1.0, 1.0]
    # the faster one hits a car: the slower one is now the best that passes the multipliers
    crash = pdm_score(ego_of(drive(5.0), drive(10.0)), agents_of((40.0, -W / 2, 0.0, 0.0, True)), road())
    assert crash.nc.tolist() == [1.0, 0.0]
    assert crash.ep.tolist() == [1.0, 0.0]
    groups = pdm_score(ego_of(drive(5.0), drive(10.0)), NONE, road(), groups=np.array([0, 1]))
    assert groups.ep.tolist() == [1.0, 1.0]


def test_time_to_collision_flags_a_leader_too_close_at_our_speed():
    # 2.5 m behind a leader at 7 m/s, we brake at 2 m/s^2 from 10: the gap shrinks to 0.25 m and we
    # never touch, but at t0 our box pushed 0.9 s ahead at 10 m/s reaches where it will be then
    r = pdm_score(ego_of(drive(10.0, accel=-2.0)), agents_of((2.5 + L_EGO, -W / 2, 0.0, 7.0, True)), road())
    assert r.nc[0] == 1.0 and r.ttc[0] == 0.0 and r.ttc_step[0] == 0
    assert r.score[0] == pytest.approx((5 * 0.0 + 5 * 1.0 + 2 * 1.0) / 12)
    far = pdm_score(ego_of(drive(10.0, accel=-2.0)), agents_of((4.0 + L_EGO, -W / 2, 0.0, 7.0, True)), road())
    assert far.ttc[0] == 1.0


def test_time_to_collision_counts_a_car_at_our_side_only_inside_an_intersection():
    # at 4 m/s we meet a car from the right that reaches our side at 2 s: our projected boxes first
    # touch it beside us (not ahead, not behind), so only an exposed ego (here: in a junction) counts it
    crossing = (8.0, -W / 2 - W_EGO / 2 - L_EGO / 2 - 3.0 * 2.0, np.pi / 2, 3.0, True)
    plain = pdm_score(ego_of(drive(4.0)), agents_of(crossing), road())
    junction = pdm_score(ego_of(drive(4.0)), agents_of(crossing), road(intersection=(-10, -8, 40, 5)))
    assert junction.areas.in_intersection[0].all() and not plain.areas.in_intersection[0].any()
    assert plain.ttc[0] == 1.0 and junction.ttc[0] == 0.0
    assert plain.nc[0] == junction.nc[0] == 1.0  # a lateral hit in one lane: not ours, junction or not


@pytest.mark.parametrize(("traj", "ok"), [
    (drive(15.0, accel=-3.0), True), (drive(15.0, accel=-6.0), False),
    (drive(8.0, yaw_rate=0.5), True), (drive(8.0, yaw_rate=1.2), False), (drive(5.0, accel=2.6), False),
])
def test_comfort_holds_every_signal_within_its_bounds(traj, ok):
    big = PDMMap.from_polygons([shapely.box(-200, -200, 200, 200)], [True], shapely.box(-200, -200, 200, 200), [],
                               np.array([(-200.0, 0.0), (200.0, 0.0)]))
    assert pdm_score(ego_of(traj), NONE, big).comfort[0] == float(ok)


def test_caad_reward_makes_the_discrete_terms_continuous():
    # DD: 4.4 m in the oncoming lane -> 1 - (4.4 - 2) / 4
    assert caad_reward(ego_of(drive(4.0, y=W / 2)), NONE, road()).ddc[0] == pytest.approx(0.4)
    # DAC: the fraction of steps 1..40 with the box inside the drivable area
    off = caad_reward(ego_of(drive(10.0, yaw_rate=-0.3)), NONE, road())
    outside = off.areas.non_drivable[0, 1:].sum()
    assert 0 < outside < T - 1 and off.dac[0] == pytest.approx(1 - outside / (T - 1))
    # TTC: the first infraction step over the horizon. At 12 m/s 3.5 m behind a leader at 10, we
    # brake to 10 from t = 1 s: the gap closes to 0.5 m, and under 1.8 m (0.9 s of closing) at 0.9 s
    t = np.arange(T) * DT
    v = np.clip(12.0 - 2.0 * (t - 1.0), 10.0, 12.0)
    x = np.concatenate([[0.0], np.cumsum(v[:-1] * DT)])
    brake = (x, np.full(T, -W / 2), np.zeros(T), v, np.where((t >= 1.0) & (t < 2.0), -2.0, 0.0))
    leader = caad_reward(ego_of(brake), agents_of((3.5 + L_EGO, -W / 2, 0.0, 10.0, True)), road())
    assert leader.nc[0] == 1.0
    assert 0 < leader.ttc_step[0] < T - 1 and leader.ttc[0] == pytest.approx(leader.ttc_step[0] / (T - 1))
    # comfort: braking at 1.5 times the bound, held: exp(-(6.075 - 4.05) / 4.05)
    hard = caad_reward(ego_of(drive(30.0, accel=-6.075)), NONE, road())
    assert hard.comfort[0] == pytest.approx(np.exp(-0.5))
    # NC stays discrete, and binary: a static object costs everything
    obstacle = caad_reward(ego_of(drive(10.0)), agents_of((20.0, -W / 2, 0.0, 0.0, False, 1.0, 1.0)), road())
    assert obstacle.nc[0] == 0.0 and obstacle.score[0] == 0.0
    # the aggregate: NC·DAC·DD times (5·EP + 5·TTC + 2·C) / 12
    r = leader
    assert r.score[0] == pytest.approx(r.nc[0] * r.dac[0] * r.ddc[0] * (5 * r.ep[0] + 5 * r.ttc[0] + 2 * r.comfort[0]) / 12)


@pytest.mark.parametrize("seed", [0, 1])
def test_batched_scorer_agrees_with_the_plain_shapely_one_on_random_scenes(seed):
    rng = np.random.default_rng(seed)
    parts, ego, agents = random_scene(rng, trajectories=16, agents=32)
    p = PDMParams()
    batched = pdm_score(ego, agents, PDMMap.from_polygons(*parts), p)
    rows = ReferenceScorer(*parts, p).score(ego, agents)
    for key in ("nc", "dac", "ddc", "ttc", "ep", "comfort", "score", "progress", "collision_step", "ttc_step",
                "oncoming_progress"):
        want = np.array([row[key] for row in rows])
        np.testing.assert_allclose(getattr(batched, key), want, atol=1e-9, err_msg=key)
    # the scenes exercise the terms: some trajectories pass each, some fail it
    for key in ("nc", "dac", "ttc"):
        assert 0 < getattr(batched, key).mean() < 1, key


def test_an_agent_absent_from_the_log_never_collides():
    leader = agents_of((20.0, -W / 2, 0.0, 2.0, True))  # hit at 1.9 s when present throughout
    present = np.arange(TA)[None] < 15  # logged for 1.5 s only
    gone = AgentFutures(leader.x, leader.y, leader.yaw, leader.speed, leader.length, leader.width, leader.is_agent,
                        present)
    assert pdm_score(ego_of(drive(10.0)), leader, road()).nc[0] == 0.0
    assert pdm_score(ego_of(drive(10.0)), gone, road()).nc[0] == 1.0
