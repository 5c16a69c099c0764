"""Procedural training routes: each scenario type's parameters drawn from the type's whole range
(as Bench2Drive's 220 routes span it, widened), with an exclusion zone round every evaluation route
of the type, so that a checkpoint trained on them is tested on roads and parameters it never saw.

Nearness of two routes of one type: the largest of |turn difference| / 10 degrees and, for every
numeric parameter (length, trigger distance, each numeric or interval parameter),
|difference| / (10 % of the evaluation route's value); a categorical parameter that differs makes
them far. A distance of 1 or less is inside the zone: "within 10 % on every numeric parameter and
10 degrees of turn". A generated route is redrawn until it lies outside every zone of its type.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass

import numpy as np

from caad_sim.scenario.spec import RouteEntry

TURN_ZONE_DEG = 10.0
NUMERIC_ZONE = 0.10
WIDEN = 0.25  # numeric ranges widened by a quarter of their value at each end
TURN_WIDEN_DEG = 15.0
STRAIGHT_DEG = 30.0  # |turn| below this is a straight route; left and right turns are separate classes
MAX_DRAWS = 10_000
SEED_BASE = 900_000  # training seeds: far above every Bench2Drive route id
WEATHERS = 27
# Actor positions in CARLA's frame: meaningless on a template road, never drawn
LOCATION_PARAMS = ("start_actor_flow", "end_actor_flow", "other_actor_location", "end_location")


def _number(v) -> float | None:
    if isinstance(v, bool):
        return None
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


def numeric_features(e: RouteEntry) -> dict[str, float]:
    """Every numeric quantity of a route but its turn, by name (an interval gives two)."""
    out = {"length_m": float(e.length_m), "trigger_at_m": float(e.trigger_at_m)}
    for k, v in sorted(e.params.items()):
        if k in LOCATION_PARAMS:
            continue
        if isinstance(v, dict) and set(v) == {"from", "to"}:
            out[f"{k}.from"], out[f"{k}.to"] = float(v["from"]), float(v["to"])
        elif (x := _number(v)) is not None:
            out[k] = x
    return out


def categorical_features(e: RouteEntry) -> dict[str, str]:
    return {k: str(v) for k, v in sorted(e.params.items())
            if k not in LOCATION_PARAMS and not isinstance(v, dict) and _number(v) is None}


def route_distance(train: RouteEntry, ref: RouteEntry) -> float:
    """How far `train` lies from `ref` in units of ref's exclusion zone (<= 1: inside it)."""
    if train.scenario_type != ref.scenario_type or categorical_features(train) != categorical_features(ref):
        return math.inf
    d = abs(train.turn_deg - ref.turn_deg) / TURN_ZONE_DEG
    a, b = numeric_features(train), numeric_features(ref)
    for k in b.keys() | a.keys():
        if k not in a or k not in b:
            return math.inf
        scale = NUMERIC_ZONE * abs(b[k])
        d = max(d, abs(a[k] - b[k]) / scale if scale > 0 else (0.0 if a[k] == b[k] else math.inf))
    return d


def nearest(entry: RouteEntry, others: list[RouteEntry]) -> tuple[float, str | None]:
    """The distance of `entry` from the nearest zone of `others` (each zone scaled by its own
    route), and that route's id (inf, None if none shares the type)."""
    best, rid = math.inf, None
    for o in others:
        d = route_distance(entry, o)
        if d < best:
            best, rid = d, o.id
    return best, rid


def _turn_class(turn: float) -> str:
    return "straight" if abs(turn) < STRAIGHT_DEG else "left" if turn > 0 else "right"


@dataclass(frozen=True)
class TypeRange:
    """What a type's evaluation routes span: drawn from, widened."""

    turns: dict[str, tuple[float, float]]  # class -> (lo, hi)
    numeric: dict[str, tuple[float, float, bool]]  # name -> (lo, hi, integer)
    categorical: dict[str, tuple[str, ...]]
    intervals: tuple[str, ...]
    has_params: tuple[str, ...]  # params keys in the type's routes

    @classmethod
    def of(cls, refs: list[RouteEntry]) -> TypeRange:
        turns: dict[str, list[float]] = {}
        for r in refs:
            turns.setdefault(_turn_class(r.turn_deg), []).append(r.turn_deg)
        numeric: dict[str, list[float]] = {}
        integer: dict[str, bool] = {}
        for r in refs:
            for k, v in numeric_features(r).items():
                numeric.setdefault(k, []).append(v)
                raw = r.params.get(k.split(".")[0]) if k not in ("length_m", "trigger_at_m") else None
                text = raw.get(k.split(".")[1]) if isinstance(raw, dict) else raw
                integer[k] = integer.get(k, True) and (text is not None and "." not in str(text))
        cats: dict[str, set[str]] = {}
        for r in refs:
            for k, c in categorical_features(r).items():
                cats.setdefault(k, set()).add(c)
        keys = sorted({k for r in refs for k in r.params if k not in LOCATION_PARAMS})
        intervals = tuple(k for k in keys if any(isinstance(r.params.get(k), dict) for r in refs))
        return cls({c: (min(v), max(v)) for c, v in sorted(turns.items())},
                   {k: (min(v), max(v), integer[k]) for k, v in sorted(numeric.items())},
                   {k: tuple(sorted(v)) for k, v in sorted(cats.items())}, intervals, tuple(keys))

    def draw(self, rng: np.random.Generator) -> tuple[float, dict[str, float], dict[str, str]]:
        classes = list(self.turns)
        c = classes[int(rng.integers(len(classes)))]
        lo, hi = self.turns[c]
        lo, hi = lo - TURN_WIDEN_DEG, hi + TURN_WIDEN_DEG
        if c == "straight":
            lo, hi = max(lo, -STRAIGHT_DEG + 1), min(hi, STRAIGHT_DEG - 1)
        elif c == "left":
            lo, hi = max(lo, STRAIGHT_DEG), min(hi, 175.0)
        else:
            lo, hi = max(lo, -175.0), min(hi, -STRAIGHT_DEG)
        turn = round(float(rng.uniform(lo, hi)), 1)
        nums = {}
        for k, (a, b, integer) in self.numeric.items():
            x = float(rng.uniform(a * (1 - WIDEN), b * (1 + WIDEN)))
            nums[k] = float(round(x)) if integer else round(x, 2)
        for k in self.intervals:  # an interval stays ordered and at least 1 wide
            f, t = sorted((nums[f"{k}.from"], nums[f"{k}.to"]))
            nums[f"{k}.from"], nums[f"{k}.to"] = f, max(t, f + 1)
        cats = {k: v[int(rng.integers(len(v)))] for k, v in self.categorical.items()}
        return turn, nums, cats


def _text(x: float) -> str:
    return f"{x:.0f}" if float(x).is_integer() else f"{x:g}"


def _entry(rid: str, stype: str, town: str, weather: int, seed: int, turn: float, nums: dict, cats: dict,
           span: TypeRange) -> RouteEntry:
    params: dict = {}
    for k in span.has_params:
        if k in span.intervals:
            params[k] = {"from": _text(nums[f"{k}.from"]), "to": _text(nums[f"{k}.to"])}
        elif k in cats:
            params[k] = cats[k]
        else:
            params[k] = _text(nums[k])
    return RouteEntry(id=rid, scenario_type=stype, town=town, weather_id=weather,
                      length_m=round(nums["length_m"], 1), turn_deg=turn,
                      trigger_at_m=round(nums["trigger_at_m"], 1), params=params, seed=seed)


def generate(stype: str, n: int, seed: int, reference: list[RouteEntry], *, prefix: str = "train",
             seed_offset: int = 0) -> list[RouteEntry]:
    """n routes of type `stype`, drawn with `seed`, each outside the exclusion zone of every route
    of that type in `reference` (the evaluation routes). Their traffic seeds are SEED_BASE +
    seed_offset + i. Same arguments, same routes."""
    refs = [r for r in reference if r.scenario_type == stype]
    if not refs:
        raise ValueError(f"no reference route of type {stype!r} to draw its range from")
    span = TypeRange.of(refs)
    towns = sorted({r.town for r in refs})
    rng = np.random.default_rng([seed, *stype.encode()])  # one stream per type: a type's routes do not move when another's do
    out: list[RouteEntry] = []
    for i in range(n):
        for _ in range(MAX_DRAWS):
            turn, nums, cats = span.draw(rng)
            e = _entry(f"{prefix}_{stype}_{i}", stype, towns[int(rng.integers(len(towns)))],
                       int(rng.integers(WEATHERS)), SEED_BASE + seed_offset + i, turn, nums, cats, span)
            if nearest(e, refs)[0] > 1.0:
                break
        else:
            raise RuntimeError(f"{stype}: no draw outside the exclusion zone in {MAX_DRAWS} tries")
        out.append(e)
    return out


def entry_yaml(e: RouteEntry) -> list[str]:
    """One route entry as route-set YAML lines (params in flow style, keys sorted)."""
    return [
        f'  - id: "{e.id}"',
        f"    scenario_type: {e.scenario_type}",
        f"    town: {e.town}",
        f"    weather_id: {e.weather_id}",
        f"    length_m: {float(e.length_m)}",
        f"    turn_deg: {float(e.turn_deg)}",
        f"    trigger_at_m: {float(e.trigger_at_m)}",
        f"    params: {json.dumps(e.params, sort_keys=True)}",
        f"    seed: {e.seed}",
    ]


def route_set_yaml(name: str, description: str, entries: list[RouteEntry]) -> str:
    lines = [f"name: {name}", "description: >", *(f"  {ln}" for ln in description.splitlines()), "routes:"]
    for e in entries:
        lines += entry_yaml(e)
    return "\n".join(lines) + "\n"


def distance_table(train: list[RouteEntry], reference: list[RouteEntry]) -> str:
    """Markdown: per scenario type, the distance from each reference route to its nearest route
    of `train` (in zone units; <= 1 is a twin): the smallest, the median, and how many are twins."""
    rows = ["| type | routes | nearest: min | median | twins (<= 1) |", "|---|---:|---:|---:|---:|"]
    every = []
    for t in sorted({r.scenario_type for r in reference}):
        own = [e for e in train if e.scenario_type == t]
        d = [min((route_distance(e, r) for e in own), default=math.inf) for r in reference if r.scenario_type == t]
        every += d
        rows.append(f"| {t} | {len(d)} | {min(d):.2f} | {float(np.median(d)):.2f} | {sum(x <= 1.0 for x in d)} |")
    rows.append(f"| **all** | {len(every)} | {min(every):.2f} | {float(np.median(every)):.2f} | "
                f"{sum(x <= 1.0 for x in every)} |")
    return "\n".join(rows)
