"""The shipped route sets: what they hold, checked against the Bench2Drive reference table where
this checkout has it, and every bench220 route building and running in SUMO."""

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from caad_sim.backends.sumo import SumoBackend
from caad_sim.core.types import EgoState
from caad_sim.scenario.abilities import SCENARIO_TYPES
from caad_sim.scenario.builder import build_scenario
from caad_sim.scenario.spec import available_scenarios, load_route_set

pytestmark = pytest.mark.engine  # tiers: docs/testing.md

# Bench2Drive-220's route table (type, length, turn, trigger and parameters of every route), kept with the
# tests so that every checkout, CI's included, checks the shipped route sets against it
REFERENCE = Path(__file__).resolve().parent / "reference" / "bench2drive220_routes.csv"


def test_every_type_has_a_scenario_file():
    assert set(available_scenarios()) == set(SCENARIO_TYPES)


def test_mini54_and_bench220_sizes_and_types():
    mini, bench = load_route_set("mini54"), load_route_set("bench220")
    assert len(mini.routes) == 54 and len(bench.routes) == 220
    assert {e.id for e in mini.routes} <= {e.id for e in bench.routes}
    counts = {}
    for e in bench.routes:
        counts[e.scenario_type] = counts.get(e.scenario_type, 0) + 1
    assert set(counts) == set(SCENARIO_TYPES) and set(counts.values()) == {5}


def test_training_routes_never_reuse_an_evaluation_seed():
    train, bench = load_route_set("train"), load_route_set("bench220")
    assert {e.scenario_type for e in train.routes} == set(SCENARIO_TYPES)
    assert not {e.seed for e in train.routes} & {e.seed for e in bench.routes}


def test_mini54_entries_equal_their_bench220_entries():
    bench = {e.id: e for e in load_route_set("bench220").routes}
    for e in load_route_set("mini54").routes:
        b = bench[e.id]
        assert (e.scenario_type, e.length_m, e.turn_deg, e.trigger_at_m, e.params, e.seed) == \
               (b.scenario_type, b.length_m, b.turn_deg, b.trigger_at_m, b.params, b.seed)


def test_route_sets_carry_the_reference_values():
    """Against the Bench2Drive-220 table, and mini54's order against the paper's (table A1)."""
    first = ["1711", "1773", "1790", "1825", "1852", "1956", "2050", "2082", "2084", "2115"]
    assert [e.id for e in load_route_set("mini54").routes][:10] == first
    rows = {r["route_id"]: r for r in csv.DictReader(REFERENCE.open())}
    mini = load_route_set("mini54")
    order = sorted((r for r in rows.values() if r["in_mini54"] == "True"), key=lambda r: int(r["mini54_order"]))
    assert [e.id for e in mini.routes] == [r["route_id"] for r in order]
    for e in load_route_set("bench220").routes:
        r = rows[e.id]
        assert e.scenario_type == r["scenario_type"] and e.length_m == float(r["length_m"])
        assert e.turn_deg == float(r["turn_deg"]) and e.trigger_at_m == float(r["trigger_at_m"])
        assert e.params == json.loads(r["params"])


def test_every_bench220_route_builds_turns_as_its_entry_says_and_runs_in_sumo():
    backend = SumoBackend()
    for e in load_route_set("bench220").routes:
        map_data, route, scene = backend.reset(build_scenario(e), e.seed)
        assert route.length > 0.95 * e.length_m - 1.0, e.id
        # the ego's lane-level route, as SUMO built it, turns the way and by the angle (15 degrees)
        # of the Bench2Drive route over the route's length
        end = min(int(np.searchsorted(route.s, e.length_m)), len(route.s) - 1)
        turned = float(np.degrees(np.unwrap(route.heading[: end + 1])[-1] - route.heading[0]))
        assert abs(turned - e.turn_deg) <= 15.0, (e.id, e.scenario_type, turned, e.turn_deg)
        for k in range(1, 16):  # drive the route's first metres, the actors set up and the traffic running
            x, y = route.points[min(k, len(route.points) - 1)]
            scene = backend.step(EgoState(x, y, float(route.heading[min(k, len(route.points) - 1)]), 5.0))
        assert scene.step == 15
    backend.close()


def carla_turn_and_junction(wps) -> tuple[float, float]:
    """(heading change, left positive, in degrees; metres from the start to the junction) of a
    Bench2Drive route's waypoints in CARLA's frame (y points right: a left turn's angle is negative
    there). The waypoints skip the junction, so it starts at the first gap over 5 m."""
    p = np.asarray(wps, dtype=float)
    step = np.hypot(*np.diff(p, axis=0).T)
    first, last = p[1] - p[0], p[-1] - p[-2]
    turned = -np.degrees(np.arctan2(first[0] * last[1] - first[1] * last[0], first @ last))
    gap = int(np.argmax(step > 5.0))
    return float(turned), float(step[:gap].sum())


def test_the_vanilla_routes_turn_and_meet_their_junction_where_the_route_xml_has_them():
    geometry = {g["id"]: g for g in json.loads((REFERENCE.parent / "bench2drive220_geometry.json").read_text())}
    vanilla = [e for e in load_route_set("bench220").routes if e.scenario_type.startswith("Vanilla")]
    assert len(vanilla) == 20
    backend = SumoBackend()
    for e in vanilla:
        want_turn, want_junction = carla_turn_and_junction(geometry[e.id]["wps"])
        map_data, route, _ = backend.reset(build_scenario(e), e.seed)
        turned = float(np.degrees(np.unwrap(route.heading)[-1] - route.heading[0]))
        inside = [i for i, lane in enumerate(route.lane_ids) if map_data.lanes[lane].in_junction]
        junction_at = float(route.s[inside[0]])
        assert abs(turned - want_turn) <= 10.0, (e.id, turned, want_turn)
        assert abs(junction_at - want_junction) <= 3.0, (e.id, junction_at, want_junction)
    backend.close()
