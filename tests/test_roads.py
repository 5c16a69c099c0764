"""The road templates, without an engine: every route entry of bench220 lays out a road whose
ego path exists, is connected, is long enough for the route, and turns the way and by the
angle its route entry says; and a road block a template cannot lay out names the scenario file."""

import math

import numpy as np
import pytest

from caad_sim.core.errors import SpecError
from caad_sim.scenario import roads
from caad_sim.scenario.builder import build_scenario
from caad_sim.scenario.spec import load_route_set

BENCH = load_route_set("bench220")
BUILT = {e.id: build_scenario(e) for e in BENCH.routes}


def edge_length(edge) -> float:
    return float(np.sum(np.hypot(*np.diff(edge.shape, axis=0).T)))


@pytest.mark.parametrize("template", sorted(roads.TEMPLATES))
def test_every_layout_has_a_connected_ego_path_long_enough_for_its_route(template):
    built = [b for b in BUILT.values() if b.layout.template == template]
    assert built, f"no bench220 route uses the {template} template"
    for b in built:
        lay = b.layout
        legs = lay.ego_legs
        assert legs and all(leg.edge in lay.edges for leg in legs), b.entry.id
        for leg in legs:
            assert 0 <= leg.lane < len(lay.edges[leg.edge].lanes), (b.entry.id, leg)
        for prev, nxt in zip(legs, legs[1:]):  # consecutive legs: a lane change on one edge, or edge to edge
            assert prev.edge == nxt.edge or lay.edges[prev.edge].to_node == lay.edges[nxt.edge].from_node, b.entry.id
        # the ego's edges, from its start, hold the whole route
        edges = list(dict.fromkeys(leg.edge for leg in legs))
        start = lay.ego_start if lay.ego_start >= 0 else edge_length(lay.edges[edges[0]]) + lay.ego_start
        room = sum(edge_length(lay.edges[e]) for e in edges) - start
        assert room >= b.entry.length_m - 1.0, (b.entry.id, room, b.entry.length_m)
        assert all(e in lay.edges for flow in lay.traffic_edges for e in flow)


def test_a_bent_road_turns_by_the_routes_angle():
    checked = 0
    for b in BUILT.values():
        lay = b.layout
        if lay.template != "road" or getattr(b.spec.road, "curve", "route") != "route":
            continue
        shape = lay.edges["road_fwd"].shape
        d = np.diff(shape, axis=0)
        turned = math.degrees(np.unwrap(np.arctan2(d[:, 1], d[:, 0]))[-1] - math.atan2(d[0, 1], d[0, 0]))
        # the arc is laid in 2 m steps, so it may overshoot by one step's turn (2 m / radius)
        radius, theta = float(b.spec.road.curve_radius), math.radians(abs(b.entry.turn_deg))
        if theta * radius > 0.6 * b.entry.length_m:  # the template tightens a bend that would not fit
            radius = max(0.6 * b.entry.length_m / theta, 12.0)
        step_turn = math.degrees(2.0 / radius)
        assert abs(turned - b.entry.turn_deg) <= step_turn + 1e-6, (b.entry.id, turned)
        if abs(b.entry.turn_deg) > step_turn:
            assert np.sign(turned) == np.sign(b.entry.turn_deg), b.entry.id
        checked += 1
    assert checked > 50


def _heading(shape, end: int) -> float:
    d = shape[1] - shape[0] if end == 0 else shape[-1] - shape[-2]
    return math.atan2(d[1], d[0])


def test_a_junction_exit_follows_the_turn_and_its_angle():
    checked = 0
    for b in BUILT.values():
        lay = b.layout
        if lay.template != "junction":
            continue
        m = lay.meta
        want = {"left": roads.LEFT_OF, "right": roads.RIGHT_OF, "straight": roads.OPPOSITE}[m["turn"]][m["ego_from"]]
        assert m["ego_to"] == want and lay.ego_legs[-1].edge == f"{want}_out", b.entry.id
        # the ego's road, from its approach arm's far end to its exit arm's, turns by the route's angle
        first, last = lay.edges[lay.ego_legs[0].edge].shape, lay.edges[lay.ego_legs[-1].edge].shape
        turned = math.degrees((_heading(last, -1) - _heading(first, 0) + math.pi) % (2 * math.pi) - math.pi)
        assert turned == pytest.approx(b.entry.turn_deg, abs=0.5), b.entry.id
        # and the turn at the junction itself has the sign of its kind (a left turn goes left)
        at = math.degrees((_heading(last, 0) - _heading(first, -1) + math.pi) % (2 * math.pi) - math.pi)
        assert {"left": at >= 59, "right": at <= -59, "straight": abs(at) <= 31}[m["turn"]], (b.entry.id, at)
        checked += 1
    assert checked > 80


def test_role_named_arms_become_the_arms_of_the_egos_turn():
    """`exit_out`, `opposite_in`, ... name an arm as the ego sees it; each route resolves them to the
    compass arms of its own turn, so a flow that must cross or join the ego's path does on every route."""
    by_type = {}
    for b in BUILT.values():
        by_type.setdefault(b.entry.scenario_type, []).append(b)
    for b in by_type["EnterActorFlow"]:  # left, straight and right: the flow always ends in the ego's exit
        flow = next(a for a in b.spec.actors if a.behaviour == "actor_flow")
        assert flow.edges[-1] == lay_exit(b) and flow.edges[0] != f"{b.layout.meta['ego_from']}_in", b.entry.id
    for b in by_type["SignalizedJunctionLeftTurn"] + by_type["CrossingBicycleFlow"]:  # oncoming: across the turn
        flow = next(a for a in b.spec.actors if a.behaviour == "actor_flow")
        m = b.layout.meta
        assert flow.edges == [f"{roads.OPPOSITE[m['ego_from']]}_in", f"{m['ego_from']}_out"], b.entry.id
    layout = next(iter(by_type["T_Junction"])).layout
    assert roads.resolve_edge("W_in", layout) == "W_in" and roads.resolve_edge("nothing_in", layout) == "nothing_in"


def lay_exit(b) -> str:
    return f"{b.layout.meta['ego_to']}_out"


def test_a_road_block_a_template_cannot_lay_out_names_the_scenario_file():
    from dataclasses import replace

    b = next(b for b in BUILT.values() if b.layout.template == "junction")
    arms = ["N", "S"] if b.layout.meta["ego_from"] not in ("N", "S") else ["E", "W"]
    spec = replace(b.spec, road=b.spec.road.model_copy(update={"arms": arms}))
    with pytest.raises(SpecError) as e:
        roads.build_layout(spec, b.entry)
    assert str(e.value).startswith(spec.path) and "road.arms" in str(e.value)
