"""A route entry made concrete, once, above the engines: its validated scenario file and the road
its template lays out. Each backend turns this into its own world (SUMO: netconvert, then libsumo;
highway-env: the same network read into its road graph)."""

from __future__ import annotations

from dataclasses import dataclass, replace

from caad_sim.scenario.roads import RoadLayout, build_layout, resolve_actors
from caad_sim.scenario.spec import RouteEntry, ScenarioSpec, load_scenario


@dataclass(frozen=True)
class Scenario:
    entry: RouteEntry
    spec: ScenarioSpec
    layout: RoadLayout


def build_scenario(entry: RouteEntry) -> Scenario:
    spec = load_scenario(entry.scenario_type, entry.source)
    layout = build_layout(spec, entry)
    # role-named junction arms (`exit_out`) become this layout's compass names (`W_out`)
    return Scenario(entry, replace(spec, actors=resolve_actors(spec.actors, layout)), layout)
