"""Writes routes/mini54.yaml, routes/bench220.yaml and routes/train.yaml from the Bench2Drive-220
reference table (a maintainer tool: the product only ships the YAML it writes).

    python tools/make_route_sets.py ../shared/reference/bench2drive220_routes.csv ../shared/research/bench2drive.md

The second file gives each route's weather id (its appendix table); routes without one get 0.
Training routes vary every scenario type's parameters and never reuse an evaluation seed.
"""

from __future__ import annotations

import csv
import json
import re
import sys
from pathlib import Path

import numpy as np

OUT = Path(__file__).resolve().parent.parent / "routes"
TRAIN_PER_TYPE = 5
TRAIN_SEED_BASE = 900_000  # far above every Bench2Drive route id


def weather_ids(md_path: str | None) -> dict[str, int]:
    if not md_path:
        return {}
    out = {}
    for line in Path(md_path).read_text().splitlines():
        m = re.match(r"\|\s*\d+\s*\|\s*(\d+)\s*\|\s*Town\w+\s*\|\s*\w+\s*\|\s*(-?\d+)\s*\|", line)
        if m:
            out[m.group(1)] = int(m.group(2))
    return out


def entry_lines(r: dict, weather: int, seed: int, rid: str | None = None, params=None) -> list[str]:
    p = json.loads(r["params"]) if params is None else params
    return [
        f'  - id: "{rid or r["route_id"]}"',
        f"    scenario_type: {r['scenario_type']}",
        f"    town: {r['town']}",
        f"    weather_id: {weather}",
        f"    length_m: {float(r['length_m'])}",
        f"    turn_deg: {float(r['turn_deg'])}",
        f"    trigger_at_m: {float(r['trigger_at_m'])}",
        f"    params: {json.dumps(p, sort_keys=True)}",
        f"    seed: {seed}",
    ]


def write(name: str, description: str, blocks: list[list[str]]) -> None:
    lines = [f"name: {name}", "description: >", *(f"  {ln}" for ln in description.splitlines()), "routes:"]
    for b in blocks:
        lines += b
    (OUT / f"{name}.yaml").write_text("\n".join(lines) + "\n")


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
    rows = list(csv.DictReader(open(csv_path)))
    weather = weather_ids(md_path)
    bench = [entry_lines(r, weather.get(r["route_id"], 0), int(r["route_id"])) for r in rows]
    write("bench220", "All 220 Bench2Drive evaluation routes (leaderboard/data/bench2drive220.xml), in file order;\n"
          "each entry carries its route's type, length, turn, trigger distance and parameters.", bench)
    mini = sorted((r for r in rows if r["in_mini54"] == "True"), key=lambda r: int(r["mini54_order"]))
    write("mini54", "The 54 routes of the CaAD paper's Bench2Drive-mini split (table A1), in that order.",
          [entry_lines(r, weather.get(r["route_id"], 0), int(r["route_id"])) for r in mini])
    rng = np.random.default_rng(2026)
    train, k = [], 0
    by_type = {}
    for r in rows:
        by_type.setdefault(r["scenario_type"], []).append(r)
    for t in sorted(by_type):
        for i in range(TRAIN_PER_TYPE):
            base = by_type[t][i % len(by_type[t])]
            p = vary(json.loads(base["params"]), rng)
            r = dict(base)
            r["length_m"] = f"{float(base['length_m']) * rng.uniform(0.9, 1.1):.1f}"
            r["trigger_at_m"] = f"{float(base['trigger_at_m']) * rng.uniform(0.8, 1.2):.1f}"
            seed = TRAIN_SEED_BASE + k
            train.append(entry_lines(r, int(rng.integers(0, 27)), seed, rid=f"train_{t}_{i}", params=p))
            k += 1
    write("train", f"Training routes for data collection: {TRAIN_PER_TYPE} variations of every scenario type, parameters\n"
          "scaled by up to 20 % and seeds that no evaluation route uses.", train)


if __name__ == "__main__":
    main(*sys.argv[1:3])
