"""Route sets and scenario specs: YAML, validated, with errors that name the file and the field."""

from __future__ import annotations

import stat
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from caad_sim.core.errors import SpecError
from caad_sim.paths import data_dir
from caad_sim.scenario.models import (
    ActorSpec,
    Background,
    Flags,
    RoadBlock,
    RouteEntryModel,
    RouteSetModel,
    ScenarioFile,
)
from caad_sim.scenario.validation import validated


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
    roads: str = "template"  # what the route is laid on: caad-sim's road templates, or "carla" (its town's net)

    @property
    def scenario_name(self) -> str:
        return f"{self.scenario_type}_1"


@dataclass(frozen=True)
class RouteSet:
    name: str
    description: str
    routes: tuple[RouteEntry, ...]
    path: str

    def subset(self, ids) -> RouteSet:
        """The routes with these ids (--route-ids), in the set's order; an unknown id is bad input."""
        known = {e.id for e in self.routes}
        missing = [r for r in ids if r not in known]
        if missing:
            raise SpecError(self.path, "--route-ids", "ids of routes in this set", ", ".join(missing))
        keep = set(ids)
        return RouteSet(self.name, self.description, tuple(e for e in self.routes if e.id in keep), self.path)


@dataclass(frozen=True)
class ScenarioSpec:
    """A scenario file, validated once: its road block, actors, background and flags are the typed
    models of models.py (after `Scenario` is built for a route, with every '$name' resolved)."""
    type: str
    summary: str
    road: RoadBlock
    background: Background = field(default_factory=Background)
    actors: tuple[ActorSpec, ...] = ()
    flags: Flags = field(default_factory=Flags)
    path: str = ""


MAX_FILE_BYTES = 16 * 2**20  # bench220.yaml is 120 kB
MAX_NODES = 2_000_000  # YAML nodes once aliases are expanded: a billion-laughs file stops here


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader that refuses duplicate keys (YAML would keep the last one silently)."""

    def construct_mapping(self, node, deep=False):
        if isinstance(node, yaml.MappingNode):
            seen = set()
            for key_node, _ in node.value:
                key = self.construct_object(key_node, deep=True)
                try:
                    dup = key in seen
                except TypeError:  # an unhashable key: SafeLoader's own error follows
                    dup = False
                if dup:
                    raise yaml.constructor.ConstructorError(
                        None, None, f"duplicate key {key!r}", key_node.start_mark)
                seen.add(key)
        return super().construct_mapping(node, deep)


def _expanded_size(node, budget: int) -> int:
    """Nodes in the document with every alias expanded, counted up to `budget` (aliases share the
    anchored node, so a small file can stand for an exponential tree)."""
    count, stack = 0, [node]
    while stack:
        n = stack.pop()
        count += 1
        if count > budget:
            return count
        if isinstance(n, yaml.SequenceNode):
            stack.extend(n.value)
        elif isinstance(n, yaml.MappingNode):
            for k, v in n.value:
                stack.extend((k, v))
    return count


def load_yaml(path: Path) -> Any:
    try:
        st = path.stat()
        size = st.st_size
        if stat.S_ISDIR(st.st_mode):
            raise IsADirectoryError
        if not stat.S_ISREG(st.st_mode):  # /dev/zero, a FIFO, <(yes): no size to trust, maybe no end
            raise SpecError(path, "<file>", "a regular YAML file (not a device, pipe or socket)")
        if size > MAX_FILE_BYTES:
            raise SpecError(path, "<file>", f"a YAML file of at most {MAX_FILE_BYTES // 2**20} MiB", f"{size} bytes")
        with open(path, "rb") as f:
            raw = f.read(MAX_FILE_BYTES + 1)  # it may have grown since the stat
        if len(raw) > MAX_FILE_BYTES:
            raise SpecError(path, "<file>", f"a YAML file of at most {MAX_FILE_BYTES // 2**20} MiB")
    except FileNotFoundError:
        raise SpecError(path, "<file>", "an existing YAML file") from None
    except IsADirectoryError:
        raise SpecError(path, "<file>", "a YAML file, not a folder") from None
    except OSError as e:
        raise SpecError(path, "<file>", f"a readable file ({e.strerror})") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SpecError(path, "<file>", f"a UTF-8 text file (byte {e.start} is not UTF-8)") from None
    if "\x00" in text:
        raise SpecError(path, "<file>", "a text file (it holds NUL bytes)")
    try:
        loader = _StrictLoader(text)
        try:
            node = loader.get_single_node()
            if node is None:
                return None
            if _expanded_size(node, MAX_NODES) > MAX_NODES:
                raise SpecError(path, "<file>", f"a YAML document of at most {MAX_NODES} nodes once its aliases "
                                "are expanded")
            return loader.construct_document(node)
        finally:
            loader.dispose()
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None) or getattr(e, "context_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        raise SpecError(path, "<file>", f"valid YAML{where}: {getattr(e, 'problem', None) or e}") from None
    except RecursionError:
        raise SpecError(path, "<file>", "YAML nested at most a few hundred levels deep") from None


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
    doc = load_yaml(path)
    if not isinstance(doc, dict):
        raise SpecError(path, "<root>", "a mapping with 'name' and 'routes'", type(doc).__name__)
    top = validated(RouteSetModel, doc, path)
    entries, seen = [], set()
    for i, r in enumerate(top.routes):
        m = validated(RouteEntryModel, r, path, f"routes[{i}]")
        if m.id in seen:
            raise SpecError(path, f"routes[{i}].id", "a route id that appears once", m.id)
        seen.add(m.id)
        entries.append(RouteEntry(
            id=m.id, scenario_type=m.scenario_type, town=m.town, weather_id=m.weather_id, length_m=m.length_m,
            turn_deg=m.turn_deg, trigger_at_m=m.trigger_at_m,
            params=dict(r.get("params") or {}),  # as written: the builders read Bench2Drive's own strings
            seed=m.seed if m.seed is not None else int(m.id) if m.id.isdigit() and int(m.id) < 2**31 else 0,
            source=str(path),
        ))
    return RouteSet(top.name or path.stem, top.description, tuple(entries), str(path))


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
    doc = load_yaml(path)
    if not isinstance(doc, dict):
        raise SpecError(path, "<root>", "a mapping", type(doc).__name__)
    model = validated(ScenarioFile, doc, path)
    if model.type != scenario_type:
        raise SpecError(path, "type", f"'{scenario_type}' (the file's name)", model.type)
    return ScenarioSpec(type=model.type, summary=model.summary, road=model.road, background=model.background,
                        actors=tuple(model.actors), flags=model.flags, path=str(path))
