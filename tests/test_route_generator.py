"""Procedural training routes (caad_sim/scenario/generate.py): every drawn route lies outside the
exclusion zone of every evaluation route of its type, the shipped `train` set included, and the
draw is the same for a seed."""

import dataclasses

import pytest

from caad_sim.scenario.generate import generate, nearest, route_distance
from caad_sim.scenario.spec import load_route_set

BENCH = list(load_route_set("bench220").routes)
TYPES = sorted({r.scenario_type for r in BENCH})


def test_the_zone_is_ten_percent_on_every_number_and_ten_degrees_of_turn():
    ref = next(r for r in BENCH if r.scenario_type == "HazardAtSideLane")
    inside = dataclasses.replace(ref, turn_deg=ref.turn_deg + 9.0, length_m=ref.length_m * 1.09)
    assert route_distance(inside, ref) <= 1.0
    assert route_distance(dataclasses.replace(inside, turn_deg=ref.turn_deg + 11.0), ref) > 1.0
    far_param = dict(ref.params, bicycle_speed=str(round(float(ref.params["bicycle_speed"]) * 1.5)))
    assert route_distance(dataclasses.replace(ref, params=far_param), ref) > 1.0
    other_side = next(r for r in BENCH if r.scenario_type == "ParkingCutIn" and r.params["direction"] == "left")
    right = dataclasses.replace(other_side, params={"direction": "right"})
    assert route_distance(right, other_side) == float("inf")  # another category is another scenario


@pytest.mark.parametrize("seed", [0, 7])
def test_every_drawn_route_lies_outside_every_zone_of_its_type(seed):
    for t in TYPES:
        routes = generate(t, 4, seed, BENCH)
        assert [r.scenario_type for r in routes] == [t] * 4
        assert all(nearest(r, BENCH)[0] > 1.0 for r in routes), t
    assert generate("Accident", 3, seed, BENCH) == generate("Accident", 3, seed, BENCH)


def test_the_shipped_training_routes_are_not_twins_of_evaluation_routes():
    train = list(load_route_set("train").routes)
    assert sorted({r.scenario_type for r in train}) == TYPES
    assert min(nearest(r, BENCH)[0] for r in train) > 1.0
    assert not {r.seed for r in train} & {r.seed for r in BENCH}
    twins = list(load_route_set("train-twins").routes)  # kept for comparison: many lie inside a zone
    assert sum(nearest(r, BENCH)[0] <= 1.0 for r in twins) >= len(twins) / 10
