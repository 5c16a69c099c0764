"""The Observation a learned policy sees, on a hand-built road: history order and masks, the ego
frame, slot choice, the map and route features, the stop line ahead; and the vectorised builder
against a plain per-step reference on real engine scenes."""

import math

import numpy as np
import pytest
from scenes import agents, straight_map, straight_route

from caad_sim.core import observation as ob
from caad_sim.core.types import AGENT_KINDS, EgoState, Scene
from caad_sim.geometry.frames import to_ego_frame, wrap_angle


def at(step, ego_x, rows, ego_y=0.0, ego_yaw=0.0, signals=None):
    return Scene(step, round(step * 0.1, 6), EgoState(ego_x, ego_y, ego_yaw, 5.0), agents(rows), signals or {})


def test_history_is_oldest_first_masked_where_missing_and_in_the_present_ego_frame():
    b = ob.ObservationBuilder(straight_map(), straight_route())
    for k in range(5):  # 'a' drives east at 10 m/s; 'b' appears at step 3
        rows = [{"id": "a", "x": 20.0 + k, "y": 0.0, "speed": 10.0}]
        if k >= 3:
            rows.append({"id": "b", "kind": "bicycle", "x": 30.0, "y": 3.5, "yaw": math.pi})
        o = b.build(at(k, 10.0 + 0.5 * k, rows))
    assert o.version == ob.OBSERVATION_VERSION
    a_slot, b_slot = 0, 1  # nearest first
    assert o.agents_kind[a_slot] == AGENT_KINDS.index("car") and o.agents_kind[b_slot] == AGENT_KINDS.index("bicycle")
    assert (o.agents_kind[2:] == -1).all() and not o.agents_mask[2:].any()
    # five steps kept of 21: the first 16 slots of the history are empty
    assert not o.agents_mask[a_slot, :16].any() and o.agents_mask[a_slot, 16:].all()
    assert o.agents_mask[b_slot, -2:].all() and not o.agents_mask[b_slot, :-2].any()
    # positions in the present ego frame (ego at x = 12), oldest first
    assert o.agents[a_slot, 16:, 0].tolist() == pytest.approx([8.0, 9.0, 10.0, 11.0, 12.0])
    assert o.agents[b_slot, -1, :4].tolist() == pytest.approx([18.0, 3.5, -1.0, 0.0], abs=1e-12)  # facing us
    assert o.agents[a_slot, -1, 4:].tolist() == pytest.approx([10.0, 4.6, 1.85])


def test_the_ego_frame_turns_with_the_ego():
    b = ob.ObservationBuilder(straight_map(), straight_route())
    o = b.build(at(0, 10.0, [{"id": "a", "x": 10.0, "y": 5.0, "yaw": math.pi / 2}], ego_yaw=math.pi / 2))
    assert o.agents[0, -1, :4].tolist() == pytest.approx([5.0, 0.0, 1.0, 0.0], abs=1e-12)  # straight ahead, same way
    # the route (east) is to the ego's right when it faces north
    assert o.route[1].tolist() == pytest.approx([0.0, -2.0], abs=1e-9)


def test_slots_go_to_the_nearest_within_the_radius():
    b = ob.ObservationBuilder(straight_map(), straight_route())
    rows = [{"id": f"c{k}", "x": 10.0 + 3.0 * k} for k in range(40)]  # 40 cars, 3 m apart
    o = b.build(at(0, 10.0, rows))
    inside = [r for r in rows if abs(r["x"] - 10.0) <= ob.AGENT_RADIUS]
    assert b.slot_ids == [r["id"] for r in inside][: ob.MAX_AGENTS]
    assert o.agents_mask[:, -1].sum() == min(len(inside), ob.MAX_AGENTS)


def test_map_route_target_and_the_stop_line_ahead():
    b = ob.ObservationBuilder(straight_map("traffic_light"), straight_route())
    for k, x in enumerate((10.0, 25.0, 45.0)):  # the route progress is tracked forward, step by step
        o = b.build(at(k, x, [], signals={"J:e_0": "red"}))
    assert o.map_mask[:2].all() and not o.map_mask[2:].any()  # both lanes of the road, nothing else
    assert sorted(o.map_kind[:2].tolist()) == [0, 0]
    assert o.route_mask.all() and o.route[:, 0].tolist() == pytest.approx(list(np.arange(25) * 2.0))
    assert o.target_point.tolist() == pytest.approx([105.0, 0.0])  # the route's end, 150 m
    assert ob.LIGHT_STATES[o.traffic_light] == "red" and ob.STOP_KINDS[o.stop_kind] == "traffic_light"
    assert o.stop_distance == pytest.approx(55.0)
    far = ob.ObservationBuilder(straight_map("traffic_light"), straight_route()).build(at(0, 10.0, []))
    assert far.stop_kind == 0 and far.stop_distance == -1.0  # 90 m ahead: beyond the look-ahead


def reference_agents(history, scene):
    """The per-step reference: agents within the radius, nearest first, take the slots; each kept
    step's rows of those agents go to their slot, in the present ego frame."""
    ego, now = scene.ego, scene.agents
    out = np.zeros((ob.MAX_AGENTS, ob.HISTORY_STEPS, 7))
    mask = np.zeros((ob.MAX_AGENTS, ob.HISTORY_STEPS), dtype=bool)
    d = np.hypot(now.x - ego.x, now.y - ego.y)
    chosen = [i for i in np.argsort(d, kind="stable") if d[i] <= ob.AGENT_RADIUS][: ob.MAX_AGENTS]
    slot = {now.ids[i]: j for j, i in enumerate(chosen)}
    offset = ob.HISTORY_STEPS - len(history)
    for t, past in enumerate(history):
        for i, aid in enumerate(past.ids):
            if aid in slot:
                xy = to_ego_frame(np.array([past.x[i], past.y[i]]), ego.x, ego.y, ego.yaw)
                yaw = wrap_angle(past.yaw[i] - ego.yaw)
                out[slot[aid], offset + t] = [xy[0], xy[1], np.cos(yaw), np.sin(yaw), past.speed[i],
                                              past.length[i], past.width[i]]
                mask[slot[aid], offset + t] = True
    return out, mask


def test_the_vectorised_history_equals_the_per_step_reference_on_engine_scenes():
    from caad_sim.backends.sumo import SumoBackend
    from caad_sim.scenario.builder import build_scenario
    from caad_sim.scenario.spec import load_route_set

    entry = next(e for e in load_route_set("smoke").routes if e.id == "2084")  # a junction with a flow
    backend = SumoBackend()
    try:
        m, r, scene = backend.reset(build_scenario(entry), 3)
        b = ob.ObservationBuilder(m, r)
        history, checked = [], 0
        for k in range(120):
            o = b.build(scene)
            history = (history + [scene.agents])[-ob.HISTORY_STEPS:]
            if k % 10 == 9:
                want, want_mask = reference_agents(history, scene)
                assert np.array_equal(o.agents_mask, want_mask)
                np.testing.assert_allclose(o.agents, want, rtol=0, atol=1e-9)
                checked += int(want_mask.sum())
            e = scene.ego
            scene = backend.step(EgoState(e.x + 0.6 * math.cos(e.yaw), e.y + 0.6 * math.sin(e.yaw), e.yaw, 6.0))
        assert checked > 100  # agents were there to compare
    finally:
        backend.close()


def test_an_agent_hidden_behind_a_parked_car_is_left_out_until_it_emerges():
    b = ob.ObservationBuilder(straight_map(), straight_route())
    parked = {"id": "p", "role": "parked", "x": 30.0, "y": -3.0}
    cone = {"id": "c", "role": "parked", "kind": "static", "type_id": "static.prop.cone", "x": 40.0, "y": -1.0,
            "length": 0.4, "width": 0.4}
    walker = lambda y: {"id": "w", "kind": "pedestrian", "role": "scenario", "x": 33.0, "y": y,  # noqa: E731
                        "length": 0.5, "width": 0.5}
    behind_cone = {"id": "k", "kind": "pedestrian", "role": "scenario", "x": 45.0, "y": -1.25, "length": 0.5, "width": 0.5}
    seen = []
    for k, y in enumerate((-3.5, -3.5, -3.5, -2.0, -1.0)):  # the walker steps out from behind the parked car
        o = b.build(at(k, 10.0, [parked, cone, walker(y), behind_cone]))
        seen.append("w" in b.slot_ids)
        assert {"p", "c", "k"} <= set(b.slot_ids)  # the occluder itself and what a cone stands before are seen
    assert seen == [False, False, False, True, True]
    w = b.slot_ids.index("w")
    # its history starts when it emerged: a camera had no track of it before
    assert o.agents_mask[w, -2:].all() and not o.agents_mask[w, :-2].any()
    # the privileged Scene is not touched: the hidden walker is there
    hidden = ob.occluded_agents(agents([parked, walker(-3.5)]), EgoState(10.0, 0.0, 0.0, 5.0))
    assert hidden.tolist() == [False, True]


@pytest.mark.engine
@pytest.mark.parametrize("route_id", ["17752", "3248"])  # DynamicObjectCrossing, ParkingCrossingPedestrian
def test_the_occluded_walker_is_absent_from_the_observation_until_it_emerges(route_id):
    """Closed loop on the real route: the walker that upstream hides behind an advertisement or a
    parked car is in the privileged Scene from the start but in the expert's Observation only
    once it has come out, and then before it is in the ego's lane."""
    from caad_sim.backends.sumo import SumoBackend
    from caad_sim.policies.registry import make_policy
    from caad_sim.runner.episode import run_episode
    from caad_sim.scenario.spec import load_route_set

    class Probe:
        name, privileged = "probe", True

        def __init__(self):
            self.expert, self.rows = make_policy("expert"), []

        def reset(self, episode):
            self.expert.reset(episode)

        def act(self, obs, world):
            sc = world.scene
            walkers = np.flatnonzero(sc.agents.kind == "pedestrian")
            if len(walkers) == 0:  # it has crossed and left
                return self.expert.act(obs, world)
            k = int(walkers[0])
            lateral = float(world.route.polyline.project(np.array([[sc.agents.x[k], sc.agents.y[k]]]))[1][0])
            near = math.hypot(sc.agents.x[k] - sc.ego.x, sc.agents.y[k] - sc.ego.y) <= ob.AGENT_RADIUS
            in_obs = bool((obs.agents_kind == AGENT_KINDS.index("pedestrian")).any())
            self.rows.append((near, in_obs, abs(lateral), sc.agents.speed[k] > 0))
            return self.expert.act(obs, world)

    probe = Probe()
    entry = next(e for e in load_route_set("mini54").routes if e.id == route_id)
    res = run_episode(entry, probe, SumoBackend())
    assert res.failure is None and res.route_completion == 100.0, res.error
    assert not [e for e in res.events if e.key.startswith("collisions")]
    rows = probe.rows
    hidden_near = [r for r in rows if r[0] and not r[1]]
    assert len(hidden_near) > 20  # in the Scene within the Observation's radius, not in the Observation
    first_seen = next(i for i, r in enumerate(rows) if r[1])
    assert all(r[0] and not r[1] for r in rows[:first_seen] if r[0])
    assert rows[first_seen][3] and rows[first_seen][2] > 1.75  # it emerged walking, before reaching the ego's lane
