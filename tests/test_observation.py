"""The Observation a learned policy sees, on a hand-built road: history order and masks, the ego
frame, slot choice, the map and route features, the stop line ahead; and the vectorised builder
against a plain per-step reference on real engine scenes."""

import math

import numpy as np
import pytest
from scenes import agents, straight_map, straight_route

from caad_sim.geometry.frames import to_ego_frame, wrap_angle
from caad_sim.policies import observation as ob
from caad_sim.world.types import AGENT_KINDS, EgoState, Scene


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
