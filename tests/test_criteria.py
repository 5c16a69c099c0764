"""Each criterion on constructed scenes; expected values worked out by hand from the definitions."""

import numpy as np
import pytest
from scenes import scene, straight_map, straight_route

from caad_sim.metrics import criteria as cr
from caad_sim.metrics.record import score_penalty


def run(criterion, scenes, map_data=None, route=None):
    criterion.reset(map_data or straight_map(), route or straight_route())
    out = []
    for sc in scenes:
        out += criterion.update(sc)
    return out + criterion.terminate(scenes[-1])


def test_collision_classes_dedup_and_speed_threshold():
    car = {"id": "c1", "x": 53.0}
    evs = run(cr.Collision(), [
        scene(0, 50.0, agent_rows=[car]),  # overlap: 3 m apart, half lengths 2.445 + 2.3
        scene(1, 50.2, agent_rows=[car]),  # same actor within 5 s: ignored
    ])
    assert [e.key for e in evs] == ["collisions_vehicle"]
    assert evs[0].message == "Agent collided against object with type=vehicle.car and id=c1 at (x=50.0, y=0.0, z=0.0)"
    # ego (almost) stopped: not the ego's fault
    assert run(cr.Collision(), [scene(0, 50.0, speed=0.05, agent_rows=[car])]) == []
    ped = {"id": "p", "kind": "pedestrian", "type_id": "walker.pedestrian", "x": 51.0, "length": 0.5, "width": 0.5}
    cone = {"id": "k", "kind": "static", "type_id": "static.prop.cone", "x": 51.0, "length": 0.5, "width": 0.5}
    assert [e.key for e in run(cr.Collision(), [scene(0, 50.0, agent_rows=[ped])])] == ["collisions_pedestrian"]
    assert [e.key for e in run(cr.Collision(), [scene(0, 50.0, agent_rows=[cone])])] == ["collisions_layout"]


def test_collision_radius_merges_nearby_hits_but_not_far_ones():
    evs = run(cr.Collision(), [
        scene(0, 50.0, agent_rows=[{"id": "a", "x": 53.0}]),
        scene(1, 53.0, agent_rows=[{"id": "b", "x": 56.0}]),  # other actor, 3 m from the first hit: merged
        scene(2, 56.0, agent_rows=[{"id": "c", "x": 59.0}]),  # 6 m from the first hit: a new collision
    ])
    assert [e.other_id for e in evs] == ["a", "c"]


def test_outside_lanes_percentage_of_travelled_route():
    # Ego at x = k + 0.5 passes route point k at step k; steps 20-25 are 3 m off the lane (> 1.75 + 0.5).
    scenes = [scene(k, k + 0.5, y=-3.0 if 20 <= k <= 25 else 0.0) for k in range(100)]
    evs = run(cr.OutsideRouteLanes(), scenes)
    assert len(evs) == 1
    pct = 6.0 / 99.0 * 100.0
    assert evs[0].value == round(pct, 2)
    assert evs[0].message == f"Agent went outside its route lanes for about 6.0 meters ({round(pct, 2)}% of the completed route)"
    assert score_penalty(evs) == pytest.approx(1 - round(pct, 2) / 100)


def test_wrong_direction_counts_unless_the_scenario_allows_it():
    scenes = [scene(k, k + 0.5, y=3.5 if 30 <= k <= 33 else 0.0) for k in range(100)]
    evs = run(cr.OutsideRouteLanes(), scenes)
    assert evs[0].message.startswith("Agent went outside its route lanes for about 4.0 meters")
    allowed = [scene(k, k + 0.5, y=3.5 if 30 <= k <= 33 else 0.0, wrong_direction_test=False)
               for k in range(100)]
    assert run(cr.OutsideRouteLanes(), allowed) == []


def test_penalty_example_from_the_issue():
    from caad_sim.metrics.events import Event

    evs = [Event("collisions_vehicle", 1, 0.1, "m"), Event("outside_route_lanes", 2, 0.2, "m", value=4.46)]
    assert score_penalty(evs) == pytest.approx(0.6 * (1 - 0.0446))
    assert score_penalty(evs + [Event("min_speed_infractions", 3, 0.3, "m", value=20.0)]) == pytest.approx(0.57324)


def test_red_light_fires_when_the_tail_crosses_the_line_once():
    m = straight_map("traffic_light")
    xs = np.arange(95.0, 110.0, 0.5)
    evs = run(cr.RunningRedLight(), [scene(i, x, signals={"J:e_0": "red"}) for i, x in enumerate(xs)], map_data=m)
    assert len(evs) == 1
    # the segment from 0.8 half-lengths to half-length + 1 m behind the centre first reaches x = 100 here
    first_x = xs[evs[0].step]
    assert first_x == 102.0 and first_x >= 100.0 + 0.8 * 4.89 / 2
    assert evs[0].message == "Agent ran a red light J:e_0 at (x=100.0, y=0.0, z=0.0)"
    assert run(cr.RunningRedLight(), [scene(i, x, signals={"J:e_0": "green"}) for i, x in enumerate(xs)], map_data=m) == []


def test_stop_sign_needs_a_full_stop_in_the_zone():
    m = straight_map("stop_sign")
    through = [scene(i, x, speed=5.0) for i, x in enumerate(np.arange(90.0, 112.0, 0.5))]
    evs = run(cr.RunningStop(), through, map_data=m)
    assert [e.key for e in evs] == ["stop_infraction"]
    assert evs[0].message == "Agent ran a stop with id=J:e_0 at (x=100.0, y=0.0, z=0.0)"
    stopping = [scene(i, x, speed=0.0 if x == 97.5 else 5.0) for i, x in enumerate(np.arange(90.0, 112.0, 0.5))]
    assert run(cr.RunningStop(), stopping, map_data=m) == []


def test_route_completion_reaches_100_within_10_m_of_the_end():
    c = cr.RouteCompletion()
    c.reset(straight_map(), straight_route(150))
    for k, x in enumerate(np.arange(0.5, 148.7, 0.5)):
        c.update(scene(k, x))
    assert c.value == round(148 / 150 * 100, 2) and not c.success  # ego at 148.6: passed point 148
    c.update(scene(999, 149.6))
    assert c.success and c.value == 100.0


def test_route_completion_window_does_not_jump_ahead():
    c = cr.RouteCompletion()
    c.reset(straight_map(), straight_route(150))
    c.update(scene(0, 120.0))  # teleported far ahead: only the window (4 points at 10 Hz) is searched
    assert c.value == round(4 / 150 * 100, 2)


def test_route_deviation_at_30_m():
    evs = run(cr.InRoute(), [scene(0, 10.0), scene(1, 11.0, y=29.0), scene(2, 12.0, y=31.0)])
    assert [e.key for e in evs] == ["route_dev"] and evs[0].terminal and evs[0].step == 2


def test_agent_blocked_after_60_s_unless_switched_off():
    stuck = [scene(k, 10.0, speed=0.0) for k in range(602)]
    evs = run(cr.ActorBlocked(), stuck)
    assert len(evs) == 1 and evs[0].step == 601 and evs[0].terminal
    off = [scene(k, 10.0, speed=0.0, actor_blocked_test=False) for k in range(700)]
    assert run(cr.ActorBlocked(), off) == []


def test_min_speed_ratio_at_checkpoints():
    bg = [{"id": "b", "x": 200.0, "speed": 10.0}]
    scenes = [scene(k, k * 0.5 + 0.25, speed=5.0, agent_rows=bg) for k in range(302)]
    evs = run(cr.MinimumSpeed(), scenes)
    assert len(evs) == 20
    assert all(e.message == "Average speed is 50.0% of the surrounding traffic's one" for e in evs)


def test_yield_to_emergency_vehicle():
    ev_behind = [{"id": "ev", "kind": "emergency", "x": 30.0, "speed": 12.0}]
    ev_ahead = [{"id": "ev", "kind": "emergency", "x": 70.0, "speed": 12.0}]
    failed = run(cr.YieldToEmergencyVehicle(), [scene(0, 50.0, agent_rows=ev_behind, emergency_vehicle="ev"),
                                               scene(1, 51.0, agent_rows=ev_behind)])
    assert [e.key for e in failed] == ["yield_emergency_vehicle_infractions"]
    ok = run(cr.YieldToEmergencyVehicle(), [scene(0, 50.0, agent_rows=ev_behind, emergency_vehicle="ev"),
                                           scene(1, 50.0, agent_rows=ev_ahead, emergency_vehicle="ev"), scene(2, 51.0)])
    assert ok == []
