"""A scenario file is parsed once: the actors play typed specs with every '$name' already the
route's value, and a route value the field cannot take is refused before the route runs."""

from dataclasses import replace
from typing import Literal

import pytest

from caad_sim.core.errors import SpecError
from caad_sim.scenario import models
from caad_sim.scenario.builder import build_scenario, check_entry
from caad_sim.scenario.spec import load_route_set, load_scenario
from caad_sim.scenario.validation import validated

BENCH = load_route_set("bench220")


def _strings(doc):
    if isinstance(doc, dict):
        for v in doc.values():
            yield from _strings(v)
    elif isinstance(doc, list):
        for v in doc:
            yield from _strings(v)
    elif isinstance(doc, str):
        yield doc


def test_every_route_plays_typed_actors_with_no_reference_left():
    for entry in BENCH.routes:
        spec = build_scenario(entry).spec
        for a in spec.actors:
            assert isinstance(a, models.ACTOR_MODELS[a.behaviour]), (entry.id, type(a))
            assert not [s for s in _strings(a.model_dump()) if s.startswith("$")], (entry.id, a)
        assert not [s for s in _strings(spec.background.model_dump()) if s.startswith("$")], entry.id


def test_a_reference_becomes_the_routes_value_as_a_number():
    entry = next(e for e in BENCH.routes if e.scenario_type == "InvadingTurn")
    flow = build_scenario(entry).spec.actors[0]
    assert isinstance(flow, models.InvadingFlowSpec)
    assert flow.distance == float(entry.params["distance"]) and flow.offset == float(entry.params["offset"])
    raw = load_scenario("InvadingTurn").actors[0]
    assert raw.distance == "$distance"  # the file's own model keeps the reference until a route resolves it


def test_a_route_value_out_of_the_fields_range_is_refused_naming_the_route():
    entry = next(e for e in BENCH.routes if e.scenario_type == "InvadingTurn")
    bad = replace(entry, params={**entry.params, "distance": "900"})  # the invading flow's field stops at 500 m
    with pytest.raises(SpecError) as e:
        check_entry(bad, load_scenario("InvadingTurn"), "routes[0]")
    assert e.value.file == entry.source and e.value.field == "routes[0].params"
    assert "actors[0].distance" in e.value.expected and e.value.got == "900"


def test_a_road_block_is_the_schema_of_its_template():
    """Each template has its own schema: a key another template reads is refused, naming the keys
    this one takes; a template registered without a schema stops the import."""
    from caad_sim.scenario import roads

    road = {"template": "junction", "curve": 30.0}
    with pytest.raises(SpecError) as e:
        validated(models.ScenarioFile, {"type": "ParkedObstacle", "road": road}, "x.yaml")
    assert e.value.field == "road.curve" and "ego_turn" in e.value.expected and "curve_radius" not in e.value.expected
    with pytest.raises(SpecError, match="road.template must be one of road, junction, highway, highway_exit"):
        validated(models.ScenarioFile, {"type": "ParkedObstacle", "road": {"template": "roundabout"}}, "x.yaml")
    assert set(roads.TEMPLATES) == set(models.ROAD_TEMPLATES)

    class Roundabout(models.Strict):
        template: Literal["roundabout"]

    with pytest.raises(ImportError, match="not a road schema"):
        roads.template(Roundabout)
    junction = load_scenario("NonSignalizedJunctionLeftTurn").road
    assert isinstance(junction, models.JunctionTemplate) and junction.arms == ["N", "E", "S", "W"]


def test_the_docs_list_every_key_of_every_road_template():
    from pathlib import Path

    text = (Path(__file__).parents[1] / "docs" / "scenarios.md").read_text()
    rows = {line.split("|")[1].strip().strip("`"): line for line in text.splitlines() if line.startswith("| `")}
    for name, schema in models.ROAD_TEMPLATES.items():
        keys = [k for k in schema.model_fields if k != "template"]
        assert name in rows and all(f"`{k}`" in rows[name] for k in keys), (name, keys)
