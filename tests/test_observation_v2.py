"""Observation v2 (layout 2, caad-obs-3), field by field against the privileged Scene, MapData and
Route of real engine routes driven by the expert; layout 1 still built for a policy that asks for
it; the hidden agent kept as last seen on a hand-built road."""

import math
from functools import cache

import numpy as np
import pytest
from scenes import agents, straight_map, straight_route
from shapely.geometry import Point, Polygon

from caad_sim.core import observation as ob
from caad_sim.core.types import LINK_PRIORITIES, EgoState, Scene
from caad_sim.geometry.frames import to_ego_frame


def on_engine(test):
    """A closed-loop field test: a real route in SUMO, in the slow tier (a minute in all)."""
    return pytest.mark.engine(pytest.mark.slow(test))


class Probe:
    """The expert drives; every step's Observation and privileged world are kept."""

    name, privileged = "probe", True

    def __init__(self, version=None):
        from caad_sim.policies.registry import make_policy

        self.expert, self.steps = make_policy("expert"), []
        if version:
            self.observation_version = version

    def reset(self, episode):
        self.expert.reset(episode)

    def act(self, obs, world):
        self.steps.append((obs, world))
        return self.expert.act(obs, world)


@cache
def drive(route_id: str, max_steps: int, version: str | None = None):
    from caad_sim.backends.sumo import SumoBackend
    from caad_sim.runner.episode import run_episode
    from caad_sim.scenario.spec import load_route_set

    entry = next(e for e in load_route_set("mini54").routes if e.id == route_id)
    probe = Probe(version)
    run_episode(entry, probe, SumoBackend(), max_steps=max_steps)
    return probe.steps


def slot_agents(obs, world):
    """Scene row of each present slot (-1 where none), matched by its position back in the world."""
    ego, sc = world.scene.ego, world.scene.agents
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    rows = np.full(ob.MAX_AGENTS, -1)
    for j in np.flatnonzero(obs.agents_mask[:, -1]):
        x, y = obs.agents[j, -1, :2]
        wx, wy = ego.x + c * x - s * y, ego.y + s * x + c * y
        d = np.hypot(sc.x - wx, sc.y - wy)
        rows[j] = int(np.argmin(d)) if d.min() < 1e-6 else -1
    return rows


def slot_lanes(obs, world, builder_pts):
    """Lane id of each filled polyline slot, matched point for point."""
    ego, ids = world.scene.ego, list(world.map.lanes)
    out = []
    for i in np.flatnonzero(obs.map_mask.any(-1)):
        world_pts = to_ego_frame(builder_pts, ego.x, ego.y, ego.yaw)  # (lanes, P, 2)
        err = np.abs(world_pts - obs.map_polylines[i]).max(axis=(1, 2))
        out.append(ids[int(np.argmin(err))] if err.min() < 1e-6 else None)
    return out


def lane_points(m):
    return np.stack([lane.polyline.interpolate(np.linspace(0.0, lane.polyline.length, ob.POLYLINE_POINTS))[0]
                     for lane in m.lanes.values()])


@on_engine
def test_agent_acceleration_is_the_change_of_the_tracked_speed():
    steps = drive("2084", 160)  # a left turn across a flow: cars brake and pull away
    checked, moving = 0, 0
    for k in range(ob.ACC_WINDOW, len(steps)):
        obs, world = steps[k]
        assert obs.version == ob.OBSERVATION_VERSION
        rows = slot_agents(obs, world)
        for j in np.flatnonzero(rows >= 0):
            aid = world.scene.agents.ids[rows[j]]
            past = steps[k - ob.ACC_WINDOW][1].scene.agents
            if aid not in past.ids:
                continue
            v_then = past.speed[list(past.ids).index(aid)]
            want = (world.scene.agents.speed[rows[j]] - v_then) / (ob.ACC_WINDOW * 0.1)
            assert obs.agents_attr[j, 0] == pytest.approx(want, abs=1e-9)
            checked += 1
            moving += abs(want) > 0.5
    assert checked > 200 and moving > 20  # agents were there and some of them changed speed


@on_engine
@pytest.mark.parametrize(("route_id", "flag", "steps"), [
    ("3464", "door_open", 700), ("3364", "emergency_lights", 700), ("1773", "parked", 700),
    ("2050", "turn_signal", 400),  # SUMO's turning cars blink at the junction
])
def test_the_agents_flags_and_blinkers_are_what_the_scene_shows(route_id, flag, steps):
    steps = drive(route_id, steps)
    column = ob.AGENT_ATTRS.index(flag)
    raised = 0
    for obs, world in steps:
        sc = world.scene.agents
        rows = slot_agents(obs, world)
        for j in np.flatnonzero(rows >= 0):
            r = rows[j]
            assert obs.agents_attr[j, ob.AGENT_ATTRS.index("turn_signal")] == sc.turn_signal[r]
            assert obs.agents_attr[j, ob.AGENT_ATTRS.index("parked")] == (sc.role[r] == "parked")
            assert obs.agents_attr[j, ob.AGENT_ATTRS.index("emergency_lights")] == sc.emergency_lights[r]
            assert obs.agents_attr[j, ob.AGENT_ATTRS.index("door_open")] == sc.door_open[r]
            assert obs.agents_attr[j, ob.AGENT_ATTRS.index("visible")] == 1.0
        empty = ~obs.agents_mask.any(-1)
        assert not obs.agents_attr[empty].any()
        raised += int(np.abs(obs.agents_attr[:, column]).sum() > 0)
    assert raised > 5  # the scenario's actor showed it for a while


@on_engine
@pytest.mark.parametrize("route_id", ["2050", "2416"])  # a signalised right turn; a turn at a stop sign
def test_lane_attributes_lights_and_successors_match_the_map(route_id):
    steps = drive(route_id, 400)
    m, route = steps[0][1].map, steps[0][1].route
    pts = lane_points(m)
    link_of = {v: link for link in m.links for v in link.via}
    stop_of = {sl.lane_id: sl for sl in m.stop_lines}
    states, successors, priorities = set(), 0, set()
    for obs, world in steps[::10]:
        lanes = slot_lanes(obs, world, pts)
        assert None not in lanes
        for i, lid in enumerate(lanes):
            lane = m.lanes[lid]
            in_j, on_route, limit, stop, prio = obs.map_attr[i]
            assert (in_j, on_route, limit) == (lane.in_junction, lid in route.lane_ids, lane.speed_limit)
            sl = stop_of.get(lid)
            want_stop = -1 if sl is None else ob.STOP_STATES.index(
                "stop" if sl.kind == "stop_sign" else world.scene.signals.get(sl.id, "green"))
            assert stop == want_stop
            states.add(int(stop))
            link = link_of.get(lid)
            assert prio == (LINK_PRIORITIES.index(link.priority) if link else -1)
            priorities.add(int(prio))
            for j, other in enumerate(lanes):
                assert obs.map_successors[i, j] == (other in lane.successors)
            successors += int(obs.map_successors[i].sum())
        n = len(lanes)
        assert not obs.map_successors[n:].any() and not obs.map_successors[:, n:].any()
        assert (obs.map_attr[n:, 3:] == -1).all() and not obs.map_attr[n:, :3].any()
    assert successors > 20 and len(priorities) >= 2
    assert len(states - {-1}) >= 1  # a stop line's light or sign was read


@on_engine
def test_the_junction_outlines_hold_the_ego_in_a_junction_and_the_next_right_of_way():
    steps = drive("2115", 400)  # a right turn at a junction without lights, 31 m ahead of the start
    m, route = steps[0][1].map, steps[0][1].route
    inside_checked, approach, after = 0, [], []
    entry, last = int(np.flatnonzero(route.in_junction)[0]), int(np.flatnonzero(route.in_junction)[-1])
    link = m.link_via(route.lane_ids[entry])
    for obs, world in steps:
        ego = world.scene.ego
        i = int(np.argmin(np.hypot(route.points[:, 0] - ego.x, route.points[:, 1] - ego.y)))
        outlines = [Polygon(obs.junctions[k]) for k in np.flatnonzero(obs.junctions_mask)]
        if route.in_junction[i] and 0 < i < len(route.points) - 1 and route.in_junction[i - 1] and route.in_junction[i + 1]:
            assert any(p.buffer(0.5).contains(Point(0.0, 0.0)) for p in outlines)
            inside_checked += 1
        if i < entry - 3:
            approach.append((route.s[entry] - route.s[i], obs.junction_distance, obs.route_priority))
        if i > last + 3:
            after.append((obs.junction_distance, obs.route_priority))
    assert inside_checked > 10 and len(approach) > 20 and len(after) > 10
    for want, got, prio in approach:  # the tracker's s and the nearest point's differ by under a point (1 m)
        assert got == pytest.approx(want, abs=1.5) and prio == LINK_PRIORITIES.index(link.priority)
    assert set(after) == {(-1.0, -1)}  # the route's one junction is behind it


@on_engine
def test_layout_1_is_built_for_a_policy_that_asks_for_it():
    v1, v2 = drive("2084", 120, ob.V1), drive("2084", 120)
    assert len(v1) == len(v2) > 100
    from caad_sim.model.features import OBS_FIELDS_V1, OBS_FIELDS_V2

    for (a, _), (b, _) in zip(v1, v2):
        assert a.version == ob.V1 and b.version == ob.V2
        assert all(getattr(a, f) is None for f in OBS_FIELDS_V2)
        for f in OBS_FIELDS_V1:  # no occluder on this route: the same agents, the same values
            assert np.array_equal(np.asarray(getattr(a, f)), np.asarray(getattr(b, f))), f


def at(step, ego_x, rows):
    return Scene(step, round(step * 0.1, 6), EgoState(ego_x, 0.0, 0.0, 5.0), agents(rows), {})


@pytest.mark.parametrize("version", [ob.V1, ob.V2])
def test_an_agent_that_goes_behind_a_parked_car_is_kept_as_last_seen_in_layout_2(version):
    b = ob.ObservationBuilder(straight_map(), straight_route(), version)
    parked = {"id": "p", "role": "parked", "x": 30.0, "y": -3.0}
    walker = lambda y: {"id": "w", "kind": "pedestrian", "role": "scenario", "x": 33.0, "y": y,  # noqa: E731
                        "length": 0.5, "width": 0.5, "speed": 1.0}
    for k, y in enumerate((-1.0, -2.0, -3.5, -3.5)):  # it walks back behind the parked car
        o = b.build(at(k, 10.0, [parked, walker(y)]))
    if version == ob.V1:
        assert b.slot_ids == ["p"] and o.agents_attr is None
        return
    assert b.slot_ids == ["p", "w"]
    w = b.slot_ids.index("w")
    assert o.agents_mask[w, -4:].tolist() == [True, True, False, False]  # seen twice, hidden now
    assert o.agents[w, -3, :2].tolist() == pytest.approx([23.0, -2.0])  # where it was last seen
    assert o.agents_attr[w, ob.AGENT_ATTRS.index("visible")] == 0.0
    assert o.agents_attr[b.slot_ids.index("p"), ob.AGENT_ATTRS.index("visible")] == 1.0
    assert o.agents_kind[w] == ob.AGENT_KINDS.index("pedestrian")
    for k in range(ob.HISTORY_STEPS):  # forgotten once its last sighting leaves the 2 s history
        o = b.build(at(4 + k, 10.0, [parked, walker(-3.5)]))
    assert b.slot_ids == ["p"]
