"""Scenario types in closed loop: the defining event really happens in the episode, measured on
the Scenes, and the expert passes the route."""

import numpy as np
import pytest

from caad_sim.backends.sumo import SumoBackend
from caad_sim.metrics.record import build_record, is_success
from caad_sim.policies.registry import make_policy
from caad_sim.runner.episode import EpisodeObserver, run_episode
from caad_sim.scenario.spec import load_route_set

MINI = {e.id: e for e in load_route_set("mini54").routes}


class Recorder(EpisodeObserver):
    def on_reset(self, entry, map_data, route, scene):
        self.map, self.route, self.scenes = map_data, route, [scene]

    def on_step(self, scene, plan, events, completion, penalty):
        self.scenes.append(scene)


def play(route_id, policy="expert"):
    rec = Recorder()
    res = run_episode(MINI[route_id], make_policy(policy), SumoBackend(), observer=rec)
    record = build_record(index=0, route_id=route_id, scenario_name="x", weather_id="0", save_name="x", town="x",
                          route_completion=res.route_completion, events=res.events, failure=res.failure,
                          route_length=res.route_length, duration_game=res.duration_game, duration_system=0.0)
    return rec, res, record


def route_coords(route, x, y):
    s, lat = route.polyline.project(np.stack([np.atleast_1d(x), np.atleast_1d(y)], -1))
    return s, lat


def assert_expert_passes(record):
    assert is_success(record), (record["status"], {k: v for k, v in record["infractions"].items() if v})


def test_hard_brake_leader_stops_just_ahead_of_the_ego():
    rec, _, record = play("3540")
    gaps = []
    for sc in rec.scenes:
        a = sc.agents
        for k in np.flatnonzero(a.role == "scenario"):
            if a.speed[k] < 0.1:
                s_a, lat = route_coords(rec.route, a.x[k], a.y[k])
                s_e, _ = route_coords(rec.route, sc.ego.x, sc.ego.y)
                if abs(lat[0]) < 1.0 and s_a[0] > s_e[0]:
                    gaps.append(s_a[0] - s_e[0])
    assert gaps and min(gaps) < 30.0  # the leader stood still in our lane, close ahead
    assert_expert_passes(record)


@pytest.mark.parametrize("route_id", ["1773", "2534", "2509"])  # ParkedObstacle, Accident, ConstructionObstacle
def test_obstacle_blocks_the_ego_lane_and_is_passed(route_id):
    rec, res, record = play(route_id)
    first = rec.scenes[0].agents
    blockers = np.flatnonzero(first.role == "parked")
    s_b, lat_b = route_coords(rec.route, first.x[blockers], first.y[blockers])
    assert np.any(np.abs(lat_b) < 1.0)  # standing in the ego's lane
    final_s, _ = route_coords(rec.route, rec.scenes[-1].ego.x, rec.scenes[-1].ego.y)
    assert final_s[0] > s_b.max()  # and the ego got past it
    assert_expert_passes(record)


def test_light_is_red_when_the_ego_reaches_the_stop_line():
    rec, _, record = play("2373")
    sl = next(sl for sl in rec.map.stop_lines if sl.lane_id in rec.route.lane_ids)
    s_line, _ = route_coords(rec.route, *sl.position)
    waiting = []
    for sc in rec.scenes:
        s_e, _ = route_coords(rec.route, sc.ego.x, sc.ego.y)
        if 0.0 < s_line[0] - (s_e[0] + 0.5 * sc.ego.length) < 6.0 and sc.ego.speed < 0.1:
            waiting.append(sc.signals[sl.id])
    assert waiting and "red" in waiting  # it stood at the line on red
    assert_expert_passes(record)


def test_stop_sign_means_a_full_stop_at_the_line():
    rec, _, record = play("2416")
    sl = next(sl for sl in rec.map.stop_lines if sl.lane_id in rec.route.lane_ids)
    assert sl.kind == "stop_sign"
    s_line, _ = route_coords(rec.route, *sl.position)
    stops = [sc for sc in rec.scenes if sc.ego.speed < 0.1
             and 0.0 < s_line[0] - (route_coords(rec.route, sc.ego.x, sc.ego.y)[0][0] + 0.5 * sc.ego.length) < 4.0]
    assert stops
    assert_expert_passes(record)


@pytest.mark.parametrize("route_id", ["2084", "2086"])  # NonSignalizedJunctionLeftTurn
def test_left_turn_meets_the_oncoming_flow(route_id):
    rec, _, record = play(route_id)
    i0 = rec.route.first_junction_index
    entry = rec.route.points[i0]
    # while the ego waited near the junction, flow vehicles drove through it
    seen = False
    for sc in rec.scenes:
        a = sc.agents
        flow = a.role == "scenario"
        near_ego = np.hypot(sc.ego.x - entry[0], sc.ego.y - entry[1]) < 12.0
        if near_ego and np.any(flow & (np.hypot(a.x - entry[0], a.y - entry[1]) < 15.0) & (a.speed > 2.0)):
            seen = True
    assert seen
    assert_expert_passes(record)


def test_invading_vehicles_cut_into_the_ego_lane():
    rec, _, record = play("2790")
    intrusion = 0.0
    for sc in rec.scenes:
        a = sc.agents
        for k in np.flatnonzero(a.role == "scenario"):
            _, lat = route_coords(rec.route, a.x[k], a.y[k])
            # body edge relative to the ego lane's left boundary (half a lane, 1.75 m, from the route)
            intrusion = max(intrusion, 1.75 - (abs(lat[0]) - 0.5 * a.width[k]))
    assert intrusion > 0.3
    assert_expert_passes(record)


def test_merge_into_a_slow_flow():
    rec, _, record = play("2273")
    speeds = [sc.agents.speed[k] for sc in rec.scenes for k in np.flatnonzero(sc.agents.role == "scenario")]
    assert speeds and np.median(speeds) < 10.0  # the flow is slow (9 m/s on this route)
    assert_expert_passes(record)


def test_cruise_runs_the_red_light():
    _, _, record = play("2373", policy="cruise")
    assert record["infractions"]["red_light"]
