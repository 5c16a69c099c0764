"""Unit tests of the ego's motion: the kinematic bicycle model, the plan controller, and IDM."""

import math

import numpy as np
import pytest

from caad_sim import STEP_S
from caad_sim.core.policy import Plan
from caad_sim.policies.idm import IDMParams, idm_accel
from caad_sim.vehicle import BicycleModel, BicycleParams, BicycleState, HipadController


def state(speed=0.0, steer=0.0, accel=0.0, yaw=0.0):
    return BicycleState(0.0, 0.0, yaw, speed, steer, accel)


def run(model, st, accel, steer, steps):
    for _ in range(steps):
        st = model.step(st, accel, steer, STEP_S)
    return st


def test_a_braking_car_stops_and_does_not_roll_back():
    model = BicycleModel()
    st = run(model, state(speed=5.0), -8.0, 0.0, 30)
    assert float(st.speed) == 0.0 and float(st.accel) == 0.0  # no residual deceleration at rest
    x_stop = float(st.x)
    st = run(model, st, -8.0, 0.0, 20)  # braking on at standstill
    assert float(st.speed) == 0.0 and float(st.x) == pytest.approx(x_stop)


def test_acceleration_follows_its_command_with_a_first_order_lag():
    p = BicycleParams()
    model = BicycleModel(p)
    st = model.step(state(speed=10.0), 2.0, 0.0, STEP_S)
    alpha = 1.0 - math.exp(-STEP_S / p.accel_tau)
    assert float(st.accel) == pytest.approx(2.0 * alpha)  # about 0.79 after one 0.1 s step, not 2
    st = run(model, st, 2.0, 0.0, 9)  # one second: 1 - e^-5
    assert float(st.accel) == pytest.approx(2.0 * (1.0 - math.exp(-5.0)), rel=1e-6)
    assert float(run(model, state(speed=10.0), 50.0, 0.0, 50).accel) == pytest.approx(p.max_accel)  # clipped


def test_steering_is_rate_limited_and_bounded():
    p = BicycleParams()
    model = BicycleModel(p)
    st = model.step(state(speed=5.0), 0.0, 0.6, STEP_S)
    assert float(st.steer) == pytest.approx(p.max_steer_rate * STEP_S)  # 0.07 rad, not 0.6
    st = run(model, st, 0.0, 5.0, 30)
    assert float(st.steer) == pytest.approx(p.max_steer)


def test_a_steady_turn_has_the_kinematic_yaw_rate():
    p = BicycleParams()
    model = BicycleModel(p)
    st = run(model, state(speed=8.0, steer=0.2), 0.0, 0.2, 20)
    beta = math.atan(0.5 * math.tan(0.2))
    assert float(st.yaw_rate) == pytest.approx(8.0 * math.cos(beta) * math.tan(0.2) / p.wheelbase)
    assert float(st.yaw) > 0 and float(st.y) > 0  # positive steer turns left


def test_the_batched_step_equals_the_scalar_step():
    model = BicycleModel()
    rng = np.random.default_rng(0)
    speed, steer, acc = rng.uniform(0, 15, 8), rng.uniform(-0.5, 0.5, 8), rng.uniform(-3, 3, 8)
    cmd_a, cmd_s = rng.uniform(-8, 3, 8), rng.uniform(-0.7, 0.7, 8)
    batch = model.step(BicycleState(np.zeros(8), np.zeros(8), np.zeros(8), speed, steer, acc), cmd_a, cmd_s, STEP_S)
    for i in range(8):
        one = model.step(BicycleState(0.0, 0.0, 0.0, speed[i], steer[i], acc[i]), cmd_a[i], cmd_s[i], STEP_S)
        assert float(one.x) == batch.x[i] and float(one.yaw) == batch.yaw[i] and float(one.speed) == batch.speed[i]


def straight_plan(speed: float) -> Plan:
    """Waypoints every 0.5 s at a constant speed along the ego's x axis."""
    t = np.arange(1, 7) * 0.5
    return Plan(np.stack([speed * t, np.zeros(6)], -1), np.stack([np.arange(1, 11) * 2.0, np.zeros(10)], -1))


def test_the_controller_reaches_and_holds_the_plans_speed():
    ctrl, model = HipadController(), BicycleModel()
    st = state()
    for _ in range(300):
        plan = straight_plan(8.0)
        st = model.step(st, *ctrl.control(plan.temporal, plan.spatial, float(st.speed)), STEP_S)
    assert float(st.speed) == pytest.approx(8.0, abs=0.4)
    assert abs(float(st.y)) < 1e-9  # a straight plan is followed straight


def test_the_controller_brakes_for_a_plan_that_stops():
    ctrl = HipadController()
    stop = Plan(np.zeros((6, 2)), np.stack([np.arange(1, 11) * 2.0, np.zeros(10)], -1))
    accel, _ = ctrl.control(stop.temporal, stop.spatial, 10.0)
    assert accel == -BicycleParams().max_decel  # HiP-AD's brake is a boolean: a full brake, as in CARLA
    assert HipadController().control(stop.temporal, stop.spatial, 0.0)[0] == 0.0  # at rest: no brake to roll back on


def test_the_controller_steers_towards_the_path():
    left = Plan(np.stack([np.arange(1, 7) * 2.0, np.zeros(6)], -1),
                np.stack([np.arange(1, 11) * 2.0, 0.3 * np.arange(1, 11) ** 1.5], -1))
    _, steer = HipadController().control(left.temporal, left.spatial, 5.0)
    _, steer_right = HipadController().control(left.temporal, left.spatial * [1.0, -1.0], 5.0)
    assert steer > 0 and steer_right == pytest.approx(-steer)


def test_idm_free_road_follower_and_standstill():
    p = IDMParams()
    assert float(idm_accel(0.0, 10.0, np.inf, 0.0, p)) == pytest.approx(p.accel)  # free road from rest
    assert float(idm_accel(10.0, 10.0, np.inf, 0.0, p)) == pytest.approx(0.0, abs=1e-9)  # at its desired speed
    # a stopped leader close ahead: strong braking, bounded at three times the comfortable deceleration
    assert float(idm_accel(10.0, 10.0, 5.0, 10.0, p)) == pytest.approx(-3.0 * p.decel)
    # following at the equilibrium gap s* (min gap + v T) keeps the speed, short of the free term
    v = 8.0
    a = float(idm_accel(v, 20.0, p.min_gap + v * p.headway, 0.0, p))
    assert a == pytest.approx(p.accel * (1.0 - (v / 20.0) ** p.exponent - 1.0), abs=1e-9)


def test_idm_is_vectorised():
    p = IDMParams()
    v = np.array([0.0, 5.0, 10.0])
    batch = idm_accel(v, 10.0, np.array([np.inf, 20.0, 3.0]), np.array([0.0, 1.0, 5.0]), p)
    single = [float(idm_accel(v[i], 10.0, [np.inf, 20.0, 3.0][i], [0.0, 1.0, 5.0][i], p)) for i in range(3)]
    assert batch.tolist() == single


def test_scalar_idm_is_the_vectorised_one_to_the_last_bit():
    """The gap plan's waiting profile calls IDM once per sample on floats (gaps._profiles): it must
    give the vectorised model's number for that one sample exactly, or the expert's plans would move
    with the speed-up. (On whole arrays numpy may take a SIMD power that rounds differently.)"""
    import math

    from caad_sim.policies.idm import IDMParams, idm_accel, idm_accel_scalar

    rng = np.random.default_rng(5)
    for p in (IDMParams(), IDMParams(min_gap=0.3, headway=0.5, accel=2.0, decel=3.5)):
        v = rng.uniform(0.0, 20.0, 20000) * rng.choice([1.0, 0.0, 1e-3], 20000)
        v0, gap, dv = rng.uniform(0.0, 20.0, 20000), rng.uniform(-1.0, 60.0, 20000), rng.uniform(-5.0, 5.0, 20000)
        for k in range(len(v)):
            one = float(idm_accel(v[k], v0[k], gap[k], dv[k], p))
            got = idm_accel_scalar(float(v[k]), float(v0[k]), float(gap[k]), float(dv[k]), p)
            assert got == one or (math.isnan(got) and math.isnan(one)), k
