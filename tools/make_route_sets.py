"""Writes routes/mini54.yaml, routes/bench220.yaml and routes/train.yaml from the Bench2Drive-220
reference table (a maintainer tool: the product only ships the YAML it writes).

    python tools/make_route_sets.py ../shared/reference/bench2drive220_routes.csv ../shared/research/bench2drive.md

The second file gives each route's weather id (its appendix table); routes without one get 0.
`train` holds procedurally drawn routes, outside an exclusion zone round every evaluation route
(caad_sim/scenario/generate.py); `train-twins` keeps the old ±20 % variations of evaluation routes,
named as such, for comparison. Neither reuses an evaluation seed.
"""

from __future__ import annotations

import csv
import json
import re
import sys
from pathlib import Path

import numpy as np

from caad_sim.scenario.generate import generate, route_set_yaml
from caad_sim.scenario.spec import RouteEntry, load_route_set
from caad_sim.scenario.towns import PUBLIC_TOWNS

OUT = Path(__file__).resolve().parent.parent / "routes"
TRAIN_PER_TYPE = 6
TWINS_PER_TYPE = 5
TRAIN_SEED = 0
TWIN_SEED_BASE = 900_000  # far above every Bench2Drive route id


def weather_ids(md_path: str | None) -> dict[str, int]:
    if not md_path:
        return {}
    out = {}
    for line in Path(md_path).read_text().splitlines():
        m = re.match(r"\|\s*\d+\s*\|\s*(\d+)\s*\|\s*Town\w+\s*\|\s*\w+\s*\|\s*(-?\d+)\s*\|", line)
        if m:
            out[m.group(1)] = int(m.group(2))
    return out


def entry_of(r: dict, weather: int, seed: int, rid: str | None = None, params=None) -> RouteEntry:
    """A reference-table row as a route entry (the YAML is caad_sim.scenario.generate's)."""
    return RouteEntry(id=rid or r["route_id"], scenario_type=r["scenario_type"], town=r["town"], weather_id=weather,
                      length_m=float(r["length_m"]), turn_deg=float(r["turn_deg"]),
                      trigger_at_m=float(r["trigger_at_m"]), params=json.loads(r["params"]) if params is None else params,
                      seed=seed)


def write(name: str, description: str, entries: list[RouteEntry]) -> None:
    (OUT / f"{name}.yaml").write_text(route_set_yaml(name, description, entries))


def vary(params: dict, rng) -> dict:
    """Scale every numeric parameter by up to +-20 % (gaps stay ordered)."""
    def f(v):
        if isinstance(v, dict) and set(v) == {"from", "to"}:
            a, b = sorted((float(v["from"]) * rng.uniform(0.8, 1.2), float(v["to"]) * rng.uniform(0.8, 1.2)))
            return {"from": f"{a:.0f}", "to": f"{max(b, a + 1):.0f}"}
        try:
            x = float(v)
        except (TypeError, ValueError):
            return v
        return f"{x * rng.uniform(0.8, 1.2):.2f}" if "." in str(v) else f"{max(round(x * rng.uniform(0.8, 1.2)), 1)}"
    return {k: f(v) for k, v in params.items() if k not in ("start_actor_flow", "end_actor_flow", "other_actor_location", "end_location")}


def main(csv_path: str, md_path: str | None = None) -> None:
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    weather = weather_ids(md_path)
    bench = [entry_of(r, weather.get(r["route_id"], 0), int(r["route_id"])) for r in rows]
    write("bench220", "All 220 Bench2Drive evaluation routes (leaderboard/data/bench2drive220.xml), in file order;\n"
          "each entry carries its route's type, length, turn, trigger distance and parameters.", bench)
    mini = sorted((r for r in rows if r["in_mini54"] == "True"), key=lambda r: int(r["mini54_order"]))
    write("mini54", "The 54 routes of the CaAD paper's Bench2Drive-mini split (table A1), in that order.",
          [entry_of(r, weather.get(r["route_id"], 0), int(r["route_id"])) for r in mini])
    towns = [entry_of(r, weather.get(r["route_id"], 0), int(r["route_id"])) for r in rows if r["town"] in PUBLIC_TOWNS]
    write("bench220-towns", f"The {len(towns)} Bench2Drive-220 routes in the CARLA towns whose maps are public\n"
          f"({', '.join(PUBLIC_TOWNS)}), in file order: run them on their towns' own roads\n"
          "with --roads carla, or on the templates as every other set (docs/roads.md).", towns)
    rng = np.random.default_rng(2026)
    train, k = [], 0
    by_type = {}
    for r in rows:
        by_type.setdefault(r["scenario_type"], []).append(r)
    for t in sorted(by_type):
        for i in range(TWINS_PER_TYPE):
            base = by_type[t][i % len(by_type[t])]
            p = vary(json.loads(base["params"]), rng)
            r = dict(base)
            r["length_m"] = f"{float(base['length_m']) * rng.uniform(0.9, 1.1):.1f}"
            r["trigger_at_m"] = f"{float(base['trigger_at_m']) * rng.uniform(0.8, 1.2):.1f}"
            seed = TWIN_SEED_BASE + k
            train.append(entry_of(r, int(rng.integers(0, 27)), seed, rid=f"twin_{t}_{i}", params=p))
            k += 1
    write("train-twins", f"Twins of evaluation routes, for comparison only: {TWINS_PER_TYPE} per scenario type, each an\n"
          "evaluation route with its numbers scaled by up to 20 %. A model trained on these is tested on\n"
          "near-copies of its training routes.", train)
    reference = list(load_route_set(str(OUT / "bench220.yaml")).routes)
    drawn = [e for k, t in enumerate(sorted(by_type))
             for e in generate(t, TRAIN_PER_TYPE, TRAIN_SEED, reference, seed_offset=TRAIN_PER_TYPE * k)]
    write("train", f"Training routes: {TRAIN_PER_TYPE} per scenario type, drawn from the type's whole range "
        f"(caad-sim routes generate, seed {TRAIN_SEED}),\n"
        "each outside the exclusion zone of every bench220 route of its type (no route within 10 % on\n"
        "every numeric parameter and 10 degrees of turn); seeds that no evaluation route uses.", drawn)


if __name__ == "__main__":
    main(*sys.argv[1:3])
