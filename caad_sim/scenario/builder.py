"""A route entry made concrete, once, above the engines: its validated scenario file and the road
its template lays out. Each backend turns this into its own world (SUMO: netconvert, then libsumo;
highway-env: the same network read into its road graph)."""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

from caad_sim.core.errors import SpecError
from caad_sim.scenario.models import InvadingFlowSpec
from caad_sim.scenario.roads import RoadLayout, build_layout, resolve_actors
from caad_sim.scenario.spec import RouteEntry, ScenarioSpec, load_scenario
from caad_sim.scenario.validation import param_refs, resolve_refs


@dataclass(frozen=True)
class Scenario:
    entry: RouteEntry
    spec: ScenarioSpec
    layout: RoadLayout


def route_spec(spec: ScenarioSpec, entry: RouteEntry, layout: RoadLayout, where: str = "route") -> ScenarioSpec:
    """The scenario as this route plays it: role-named junction arms (`exit_out`) made this
    layout's compass names (`W_out`), and every '$name' the route's value, validated against the
    field it fills. A value out of the field's range names the route's parameter (`where`: the
    entry, for example "routes[3]")."""
    name = Path(spec.path).name

    def resolved(model, field: str):
        try:
            return resolve_refs(model, entry.params, spec.path, field)
        except SpecError as e:
            raise SpecError(entry.source, f"{where}.params", f"values {name} can use: its {e.field} must be "
                            f"{e.expected}", e.got) from None

    actors = tuple(resolved(a, f"actors[{i}]") for i, a in enumerate(resolve_actors(spec.actors, layout)))
    return replace(spec, actors=actors, background=resolved(spec.background, "background"))


def build_scenario(entry: RouteEntry) -> Scenario:
    spec = load_scenario(entry.scenario_type, entry.source)
    layout = build_layout(spec, entry)
    return Scenario(entry, route_spec(spec, entry, layout), layout)


def check_entry(entry: RouteEntry, spec: ScenarioSpec, where: str) -> None:
    """What only the pair (route entry, scenario file) can show, before the route runs: every
    '$param' the scenario reads is in the entry and fits the field it fills, and every edge it
    names is on its road."""
    refs = param_refs({"road": spec.road.model_dump(), "actors": [a.model_dump(by_alias=True, exclude_unset=True) for a in spec.actors]})
    for name, field_path in refs:
        if name not in entry.params:
            raise SpecError(entry.source, f"{where}.params.{name}",
                            f"a value: {Path(spec.path).name} reads ${name} at {field_path}")
    layout = build_layout(spec, entry)
    for i, a in enumerate(route_spec(spec, entry, layout, where).actors):
        named = [("edges", e) for e in getattr(a, "edges", None) or []] \
            + [("green_with", e) for e in getattr(a, "green_with", None) or []]
        if isinstance(a, InvadingFlowSpec):
            named.append(("lane", a.lane.rsplit("_", 1)[0]))
        for key, edge in named:
            if edge not in layout.edges:
                raise SpecError(spec.path, f"actors[{i}].{key}", f"edges of the {spec.road.template} road "
                                f"({', '.join(sorted(layout.edges))})", edge)
