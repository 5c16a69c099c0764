"""Canonical plans, replanned every step as a policy replans, driven by each controller through the
ego's bicycle model: the default controller must execute them as planned (stated tolerances on
position and time); HiP-AD's controller is kept for comparison and fails some of them."""

from __future__ import annotations

import numpy as np
import pytest

from caad_sim import STEP_S
from caad_sim.backends.sumo import SumoBackend
from caad_sim.core.policy import SPATIAL_POINTS, SPATIAL_STEP, TEMPORAL_DT, TEMPORAL_STEPS
from caad_sim.geometry.frames import to_ego_frame
from caad_sim.geometry.polyline import Polyline
from caad_sim.policies.registry import make_policy
from caad_sim.runner.episode import run_episode
from caad_sim.scenario.spec import load_route_set
from caad_sim.vehicle import BicycleModel, BicycleState, make_controller


def drive(controller: str, path: Polyline, progress, seconds: float, speed0: float):
    """Follow the timed plan s = progress(t) along `path` from its start; returns (time, x, y, yaw,
    speed) of each step and the plan's own positions at those times."""
    ctrl, model = make_controller(controller), BicycleModel()
    p0, h0 = path.interpolate(0.0)
    st = BicycleState(float(p0[0]), float(p0[1]), float(h0), speed0, 0.0, 0.0)
    rows, planned = [], []
    for k in range(round(seconds / STEP_S) + 1):
        t = k * STEP_S
        rows.append((t, float(st.x), float(st.y), float(st.yaw), float(st.speed)))
        planned.append(path.interpolate(progress(t))[0])
        s_here, _ = path.project(np.array([float(st.x), float(st.y)]))
        temporal = path.interpolate([progress(t + TEMPORAL_DT * i) for i in range(1, TEMPORAL_STEPS + 1)])[0]
        spatial = path.interpolate(float(s_here) + SPATIAL_STEP * np.arange(1, SPATIAL_POINTS + 1))[0]
        accel, steer = ctrl.control(to_ego_frame(temporal, st.x, st.y, st.yaw), to_ego_frame(spatial, st.x, st.y, st.yaw),
                                    float(st.speed), float(st.accel))
        st = model.step(st, accel, steer, STEP_S)
    return np.array(rows), np.array(planned)


STRAIGHT = Polyline(np.stack([np.linspace(0.0, 200.0, 401), np.zeros(401)], -1))


def stopping(t):
    """From 15 m/s to a stop at 6 m/s^2: standing at 18.75 m after 2.5 s."""
    t = np.minimum(t, 2.5)
    return 15.0 * t - 3.0 * t * t


def test_a_plan_that_stops_from_15_m_s_is_stopped_where_and_when_it_says():
    rows, planned = drive("tracker", STRAIGHT, stopping, 5.0, 15.0)
    stopped = rows[rows[:, 4] < 0.05]
    assert abs(rows[-1, 1] - 18.75) < 0.5  # where the plan stands
    assert abs(stopped[0, 0] - 2.5) < 0.3  # when it stands
    assert np.max(np.abs(rows[:, 1] - planned[:, 0])) < 0.6  # on time all the way


def test_hipads_controller_misses_the_same_plan_by_over_a_metre():
    # its boolean brake is a full brake: it stands short of the plan, then creeps on
    rows, planned = drive("hipad", STRAIGHT, stopping, 5.0, 15.0)
    assert np.max(np.abs(rows[:, 1] - planned[:, 0])) > 1.0


def lane_change_path() -> Polyline:
    x = np.linspace(0.0, 200.0, 801)
    w = np.clip((x - 20.0) / 40.0, 0.0, 1.0)
    return Polyline(np.stack([x, 3.5 * w * w * (3.0 - 2.0 * w)], -1))


def test_a_lane_change_at_10_m_s_is_followed_within_a_quarter_metre():
    path = lane_change_path()
    rows, _ = drive("tracker", path, lambda t: 10.0 * t, 9.0, 10.0)
    _, lateral = path.project(rows[:, 1:3])
    assert np.max(np.abs(lateral)) < 0.25
    assert abs(rows[-1, 2] - 3.5) < 0.1  # in the new lane's centre


def turn_path(radius: float = 12.0) -> Polyline:
    arc = np.linspace(0.0, np.pi / 2, 60)
    lead = np.stack([np.linspace(-20.0, 0.0, 21), np.zeros(21)], -1)
    bend = np.stack([radius * np.sin(arc), radius * (1.0 - np.cos(arc))], -1)
    tail = np.stack([np.full(30, radius), radius + np.linspace(1.0, 30.0, 30)], -1)
    return Polyline(np.vstack([lead, bend[1:], tail]))


def test_a_90_degree_turn_at_6_m_s_stays_on_its_path():
    path = turn_path()
    rows, planned = drive("tracker", path, lambda t: 6.0 * t, 9.0, 6.0)
    _, lateral = path.project(rows[:, 1:3])
    assert np.max(np.abs(lateral)) < 0.1  # pursuit from the rear axle 3 m ahead cut it by 0.17 m
    assert abs(np.rad2deg(rows[-1, 3]) - 90.0) < 3.0  # leaves the turn on the new heading
    assert np.max(np.hypot(*(rows[:, 1:3] - planned).T)) < 0.8  # and on time


@pytest.mark.parametrize("creep", [0.5, 1.0])
def test_a_creeping_speed_from_rest_is_held(creep):
    rows, planned = drive("tracker", STRAIGHT, lambda t: creep * t, 8.0, 0.0)
    late = rows[:, 0] > 2.0
    assert np.all(np.abs(rows[late, 4] - creep) < 0.1)
    assert np.max(np.abs(rows[:, 1] - planned[:, 0])) < 0.3


def swerve_path(offset: float = 2.5, start: float = 10.0, length: float = 10.0) -> Polyline:
    """Out of the lane round a parked car, as a TwoWays pass starts: 2.5 m sideways in 10 m."""
    x = np.linspace(0.0, 200.0, 2001)
    w = np.clip((x - start) / length, 0.0, 1.0)
    return Polyline(np.stack([x, offset * w * w * (3.0 - 2.0 * w)], -1))


@pytest.mark.parametrize("speed", [2.0, 5.0])
def test_a_slow_swerve_round_an_obstacle_is_driven_as_deep_as_planned(speed):
    # pursuit 3 m ahead from the rear axle ran 0.24 m inside this swerve and 0.04 m past its end
    path = swerve_path()
    rows, _ = drive("tracker", path, lambda t: speed * t, 30.0 / speed, speed)
    _, lateral = path.project(rows[:, 1:3])
    assert np.max(np.abs(lateral)) < 0.12
    assert abs(rows[-1, 2] - 2.5) < 0.02


def test_a_pass_started_at_a_crawl_is_driven_as_deep_as_planned():
    # a TwoWays pass that starts from a crawl beside the obstacle: 2.5 m sideways in 5 m at 2 m/s.
    # Revision 2 of the tracker (at least 2 m ahead, on a natural spline, whose curvature is nil at
    # the car) ran 0.31 m inside it; the expert's own plan then stopped beside the parked car with
    # no way out that kept clear of it (bench220 20920, 25865)
    path = swerve_path(length=5.0)
    rows, _ = drive("tracker", path, lambda t: 2.0 * t, 15.0, 2.0)
    _, lateral = path.project(rows[:, 1:3])
    assert np.max(np.abs(lateral)) < 0.1


def test_the_steering_does_not_ring_from_step_to_step():
    # taking the slip angle from the present wheels instead of solving for it rings at two steps
    # a period (about 9 deg/s of yaw rate from step to step on this lane change)
    rows, _ = drive("tracker", lane_change_path(), lambda t: 10.0 * t, 9.0, 10.0)
    yaw_rate = np.diff(rows[:, 3]) / STEP_S
    assert np.rad2deg(np.mean(np.abs(np.diff(yaw_rate)))) < 1.0


@pytest.mark.parametrize("speed", [10.0, 2.5])
def test_a_jittering_plan_is_not_amplified_into_steering(speed):
    # a learned planner's path moves a little from one step to the next: 5 cm of lateral jitter on
    # every point of a straight plan. An aim of 0.2 s and at least 1 m turned it into 8 deg/s of yaw
    # rate from step to step at 10 m/s (the shipped checkpoint lost 7 DS on mini54 to it); the old
    # tracker 1.3. At 2.5 m/s the aim is its minimum, 1 m
    rng = np.random.default_rng(0)
    ctrl, model = make_controller("tracker"), BicycleModel()
    st = BicycleState(0.0, 0.0, 0.0, speed, 0.0, 0.0)
    yaws = []
    for _ in range(90):
        yaws.append(float(st.yaw))
        ahead = float(st.x) + SPATIAL_STEP * np.arange(1, SPATIAL_POINTS + 1)
        spatial = to_ego_frame(np.stack([ahead, np.zeros(SPATIAL_POINTS)], -1), st.x, st.y, st.yaw)
        spatial[:, 1] += rng.normal(0.0, 0.05, SPATIAL_POINTS)
        temporal = to_ego_frame(np.stack([float(st.x) + 0.5 * speed * np.arange(1, TEMPORAL_STEPS + 1), np.zeros(TEMPORAL_STEPS)], -1),
                                st.x, st.y, st.yaw)
        accel, steer = ctrl.control(temporal, spatial, float(st.speed), float(st.accel))
        st = model.step(st, accel, steer, STEP_S)
    yaw_rate = np.diff(yaws) / STEP_S
    assert np.rad2deg(np.mean(np.abs(np.diff(yaw_rate)))) < 4.0
    assert abs(float(st.y)) < 0.1


@pytest.mark.slow
@pytest.mark.engine
@pytest.mark.parametrize("route_id", ["1852", "2664", "1956"])
def test_the_experts_own_plan_through_the_tracker_does_what_the_expert_does(route_id):
    # two TwoWays passes and a ParkingExit that the expert drives and its Plan, through pursuit 3 m
    # ahead from the rear axle, did not: it waited at the accident to the cap, or left the parking
    # space into the passing car (docs/policies.md, "The controller's ceiling")
    entry = {e.id: e for e in load_route_set("mini54").routes}[route_id]
    result = run_episode(entry, make_policy("expert-plan"), SumoBackend(), controller="tracker")
    assert result.failure is None and result.route_completion == 100.0
    assert not [e for e in result.events if e.key.startswith("collisions")]
