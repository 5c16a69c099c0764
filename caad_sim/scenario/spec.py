"""Route sets and scenario specs: YAML, validated, with errors that name the file and the field."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from caad_sim.metrics.abilities import SCENARIO_TYPES
from caad_sim.paths import data_dir
from caad_sim.scenario.errors import SpecError

TEMPLATES = ("road", "junction", "highway", "highway_exit")


@dataclass(frozen=True)
class RouteEntry:
    id: str
    scenario_type: str
    town: str
    weather_id: int
    length_m: float
    turn_deg: float
    trigger_at_m: float
    params: dict
    seed: int
    source: str = ""  # the route-set file it came from

    @property
    def scenario_name(self) -> str:
        return f"{self.scenario_type}_1"


@dataclass(frozen=True)
class RouteSet:
    name: str
    description: str
    routes: tuple[RouteEntry, ...]
    path: str


@dataclass(frozen=True)
class ScenarioSpec:
    type: str
    summary: str
    road: dict
    ego: dict = field(default_factory=dict)
    background: dict = field(default_factory=dict)
    actors: tuple[dict, ...] = ()
    signal: dict = field(default_factory=dict)
    flags: dict = field(default_factory=dict)
    engines: tuple[str, ...] = ("sumo",)
    path: str = ""


def _load_yaml(path: Path) -> Any:
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise SpecError(path, "<file>", "an existing YAML file") from None
    except OSError as e:
        raise SpecError(path, "<file>", f"a readable file ({e.strerror})") from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        raise SpecError(path, "<file>", f"valid YAML{where}: {getattr(e, 'problem', e)}") from None


def _need(d: dict, key: str, types, path, prefix: str, expected: str):
    if key not in d:
        raise SpecError(path, prefix + key, expected + " (missing)")
    v = d[key]
    if isinstance(v, bool) and bool not in (types if isinstance(types, tuple) else (types,)):
        raise SpecError(path, prefix + key, expected, v)
    if not isinstance(v, types):
        raise SpecError(path, prefix + key, expected, v)
    return v


def available_route_sets() -> list[str]:
    return sorted(p.stem for p in data_dir("routes").glob("*.yaml"))


def resolve_route_set(name_or_file: str) -> Path:
    p = Path(name_or_file)
    if p.suffix in (".yaml", ".yml") or p.exists():
        if not p.exists():
            raise SpecError(p, "<file>", "an existing route-set YAML file")
        return p
    candidate = data_dir("routes") / f"{name_or_file}.yaml"
    if not candidate.exists():
        raise SpecError(name_or_file, "--routes", f"a route-set name ({', '.join(available_route_sets())}) or a YAML file")
    return candidate


def load_route_set(name_or_file: str) -> RouteSet:
    path = resolve_route_set(name_or_file)
    doc = _load_yaml(path)
    if not isinstance(doc, dict):
        raise SpecError(path, "<root>", "a mapping with 'name' and 'routes'", type(doc).__name__)
    name = str(doc.get("name", path.stem))
    routes_raw = _need(doc, "routes", list, path, "", "a list of route entries")
    if not routes_raw:
        raise SpecError(path, "routes", "at least one route entry", [])
    entries, seen = [], set()
    for i, r in enumerate(routes_raw):
        pre = f"routes[{i}]."
        if not isinstance(r, dict):
            raise SpecError(path, f"routes[{i}]", "a mapping", r)
        rid = str(_need(r, "id", (str, int), path, pre, "a route id"))
        if rid in seen:
            raise SpecError(path, pre + "id", "a route id that appears once", rid)
        seen.add(rid)
        stype = _need(r, "scenario_type", str, path, pre, "a Bench2Drive scenario type")
        if stype not in SCENARIO_TYPES:
            raise SpecError(path, pre + "scenario_type", "one of the 44 Bench2Drive scenario types "
                            "(see `caad-sim list scenarios`)", stype)
        length = float(_need(r, "length_m", (int, float), path, pre, "a route length in metres"))
        if not 20.0 <= length <= 1000.0:
            raise SpecError(path, pre + "length_m", "a length between 20 and 1000 m", length)
        params = r.get("params", {}) or {}
        if not isinstance(params, dict):
            raise SpecError(path, pre + "params", "a mapping of scenario parameters", params)
        entries.append(RouteEntry(
            id=rid, scenario_type=stype, town=str(r.get("town", "Town12")),
            weather_id=int(_need(r, "weather_id", int, path, pre, "an integer weather id")) if "weather_id" in r else 0,
            length_m=length,
            turn_deg=float(_need(r, "turn_deg", (int, float), path, pre, "a net turn angle in degrees")) if "turn_deg" in r else 0.0,
            trigger_at_m=float(_need(r, "trigger_at_m", (int, float), path, pre, "a trigger distance in metres")) if "trigger_at_m" in r else 10.0,
            params=params,
            seed=int(_need(r, "seed", int, path, pre, "an integer seed")) if "seed" in r else int(rid) if rid.isdigit() else 0,
            source=str(path),
        ))
    return RouteSet(name, str(doc.get("description", "")), tuple(entries), str(path))


def scenario_path(scenario_type: str) -> Path:
    return data_dir("scenarios") / f"{scenario_type}.yaml"


def available_scenarios() -> list[str]:
    return sorted(p.stem for p in data_dir("scenarios").glob("*.yaml"))


def load_scenario(scenario_type: str, source: str = "") -> ScenarioSpec:
    path = scenario_path(scenario_type)
    if not path.exists():
        where = source or "route set"
        raise SpecError(where, "scenario_type", f"a scenario type with a file in scenarios/ "
                        f"(have: {', '.join(available_scenarios())})", scenario_type)
    doc = _load_yaml(path)
    if not isinstance(doc, dict):
        raise SpecError(path, "<root>", "a mapping", type(doc).__name__)
    stype = _need(doc, "type", str, path, "", "the scenario type name")
    if stype != scenario_type:
        raise SpecError(path, "type", f"'{scenario_type}' (the file's name)", stype)
    road = _need(doc, "road", dict, path, "", "a road block with a template")
    template = _need(road, "template", str, path, "road.", f"one of {TEMPLATES}")
    if template not in TEMPLATES:
        raise SpecError(path, "road.template", f"one of {TEMPLATES}", template)
    actors = doc.get("actors", []) or []
    if not isinstance(actors, list):
        raise SpecError(path, "actors", "a list of actors", actors)
    for i, a in enumerate(actors):
        if not isinstance(a, dict) or "behaviour" not in a:
            raise SpecError(path, f"actors[{i}]", "a mapping with a 'behaviour'", a)
    for key in ("ego", "background", "signal", "flags"):
        if not isinstance(doc.get(key, {}) or {}, dict):
            raise SpecError(path, key, "a mapping", doc.get(key))
    return ScenarioSpec(
        type=stype, summary=str(doc.get("summary", "")), road={**road, "_file": str(path)},
        ego=doc.get("ego", {}) or {}, background=doc.get("background", {}) or {}, actors=tuple(actors),
        signal=doc.get("signal", {}) or {}, flags=doc.get("flags", {}) or {},
        engines=tuple(doc.get("engines", ["sumo"])), path=str(path),
    )


def param(entry: RouteEntry, value, default=None):
    """Resolve a spec value: '$name' reads the route entry's parameter `name`."""
    if isinstance(value, str) and value.startswith("$"):
        key = value[1:]
        return entry.params.get(key, default)
    return value if value is not None else default
