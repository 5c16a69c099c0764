"""Scenario specs and route sets (validated YAML) and the road templates they build on."""

from caad_sim.core.errors import SpecError
from caad_sim.scenario.spec import RouteEntry, RouteSet, ScenarioSpec, load_route_set, load_scenario

__all__ = ["SpecError", "RouteEntry", "RouteSet", "ScenarioSpec", "load_route_set", "load_scenario"]
