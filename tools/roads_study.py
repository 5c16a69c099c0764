"""The tables of docs/roads.md: each policy on the 55 bench220-towns routes, on caad-sim's road
templates and on the routes' own CARLA towns (`--roads carla`), from one results folder each.

    python tools/roads_study.py RESULTS   # RESULTS/{template,carla}_{expert,idm,cruise,caad}

Per policy: DS, SR and the five abilities on both road sources; the route-level agreement (mean
|ΔDS|, the share of routes whose success flips); over the policies, the rank correlation of their
DS (Spearman) on the two; and the routes that differ most, with what the two roads are made of
(the ego's driving lanes where the route starts, the junction's arms, the sharpest bend)."""

from __future__ import annotations

import dataclasses
import json
import statistics
import sys
from pathlib import Path

import numpy as np

from caad_sim.metrics.record import is_success
from caad_sim.runner.compare import _load
from caad_sim.scenario.builder import build_scenario
from caad_sim.scenario.spec import load_route_set

POLICIES = ("expert", "idm", "cruise", "caad")
ABILITIES = ("Overtaking", "Merging", "Emergency_Brake", "Give_Way", "Traffic_Signs")


def _ranks(values: list[float]) -> np.ndarray:
    order = np.argsort(values, kind="stable")
    r = np.empty(len(values))
    r[order] = np.arange(len(values))
    return r


def spearman(a: list[float], b: list[float]) -> float:
    ra, rb = _ranks(a), _ranks(b)
    return float(np.corrcoef(ra, rb)[0, 1])


def road_facts(entry, roads: str) -> str:
    """What the route's road is made of: driving lanes at its start, the junction's arms, the
    sharpest bend over 10 m of the ego's path."""
    layout = build_scenario(dataclasses.replace(entry, roads=roads)).layout
    first = layout.edges[layout.ego_legs[0].edge]
    lanes = len(first.driving_lanes)
    arms = ""
    if roads == "carla":
        roles = layout.meta.get("edge_roles", {})
        arms = ", ".join(sorted({k.rsplit("_", 1)[0] for k in roles if k.endswith(("_in", "_out"))} - {"feeder"}))
    elif layout.meta.get("roles"):
        arms = ", ".join(sorted(layout.meta["roles"]))
    return f"{lanes} lane(s)" + (f"; arms: {arms}" if arms else "")


def main(root: str, out: str = "docs/reports/roads-study.md") -> None:
    base = Path(root)
    runs = {(r, p): _load(base / f"{r}_{p}")[1] for r in ("template", "carla") for p in POLICIES}
    summaries = {(r, p): json.loads((base / f"{r}_{p}" / "summary.json").read_text())
                 for r in ("template", "carla") for p in POLICIES}
    entries = {e.id: e for e in load_route_set("bench220-towns").routes}
    lines = ["| policy | roads | DS | SR (%) | " + " | ".join(ABILITIES) + " |",
             "|---|---|---:|---:|" + "---:|" * len(ABILITIES)]
    for p in POLICIES:
        for r in ("template", "carla"):
            s = summaries[(r, p)]
            ab = " | ".join(f"{s['abilities'].get(a, float('nan')):.1f}" for a in ABILITIES)
            lines.append(f"| `{p}` | {r} | {s['driving_score']:.2f} | {s['success_rate']:.2f} | {ab} |")
    agree = ["| policy | mean \\|ΔDS\\| | routes whose success flips | succeed on templates only | on the town only |",
             "|---|---:|---:|---:|---:|"]
    deltas: dict[str, dict[str, float]] = {}
    for p in POLICIES:
        t, c = runs[("template", p)], runs[("carla", p)]
        keys = sorted(set(t) & set(c))
        d = {k: c[k]["scores"]["score_composed"] - t[k]["scores"]["score_composed"] for k in keys}
        deltas[p] = d
        flips = [k for k in keys if is_success(t[k]) != is_success(c[k])]
        only_t = sum(1 for k in flips if is_success(t[k]))
        agree.append(f"| `{p}` | {statistics.mean(abs(v) for v in d.values()):.2f} | {len(flips)} of {len(keys)} "
                     f"({100.0 * len(flips) / len(keys):.0f} %) | {only_t} | {len(flips) - only_t} |")
    rho = spearman([summaries[("template", p)]["driving_score"] for p in POLICIES],
                   [summaries[("carla", p)]["driving_score"] for p in POLICIES])
    per_route = [spearman([runs[("template", p)][k]["scores"]["score_composed"] for p in POLICIES],
                          [runs[("carla", p)][k]["scores"]["score_composed"] for p in POLICIES])
                 for k in sorted(deltas["expert"])
                 if len({runs[("template", p)][k]["scores"]["score_composed"] for p in POLICIES}) > 1
                 and len({runs[("carla", p)][k]["scores"]["score_composed"] for p in POLICIES}) > 1]
    worst = sorted(deltas["expert"], key=lambda k: -statistics.mean(abs(deltas[p][k]) for p in POLICIES))[:15]
    most = ["| route | type | town | expert | idm | cruise | caad | road: template / town |",
            "|---|---|---|---:|---:|---:|---:|---|"]
    for k in worst:
        e = entries[k.split(" ")[0]]
        cells = " | ".join(f"{runs[('template', p)][k]['scores']['score_composed']:.0f} → "
                           f"{runs[('carla', p)][k]['scores']['score_composed']:.0f}" for p in POLICIES)
        most.append(f"| {e.id} | {e.scenario_type} | {e.town} | {cells} | "
                    f"{road_facts(e, 'template')} / {road_facts(e, 'carla')} |")
    text = "\n".join([
        "# Templates against the real roads: the measured tables", "",
        "Generated by `python tools/roads_study.py RESULTS` from eight runs of "
        "`caad-sim run --routes bench220-towns --roads {template,carla} --policy P --jobs 2` (run seed 0, one "
        "run each; the shipped checkpoint for `caad`). [roads.md](../roads.md) says what it means.", "",
        "## Scores", "", *lines, "",
        "## Route-level agreement", "", *agree, "",
        f"Rank correlation (Spearman) of the four policies' DS, templates against towns: **{rho:.2f}**. "
        f"Per route, over the {len(per_route)} routes where the four policies do not all score alike on "
        f"either road: median {statistics.median(per_route):.2f}.", "",
        "## The routes whose scores move most", "",
        "The 15 routes with the largest mean |ΔDS| over the four policies; each cell is DS on the template → "
        "on the town. Lanes: the ego's driving lanes where the route starts; arms: the junction's arms "
        "by their role (the town's as `scenario/towns.py` names them).", "",
        *most, "",
    ])
    Path(out).write_text(text)
    print(text)


if __name__ == "__main__":
    main(*sys.argv[1:3])
