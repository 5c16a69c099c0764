"""Draws docs/img/scenarios/<Type>.png: one real expert episode per scenario type (its first
mini54 route, else its first bench220 route), top-down, with the scenario's events marked, and
writes each drawn type's paragraph in docs/gallery.md (what the expert did there).

    python tools/draw_scenarios.py [--jobs 2] [--types ParkingCutIn ...]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "img" / "scenarios"
DOC = ROOT / "docs" / "scenarios.md"
GALLERY_DOC = ROOT / "docs" / "gallery.md"
GALLERY = "# Gallery: every scenario type, driven by the expert"
TABLE_HEAD = "| type | abilities | road | actors | what happens |"


def route_for(scenario_type: str):
    from caad_sim.scenario.spec import load_route_set

    for name in ("mini54", "bench220"):
        for e in load_route_set(name).routes:
            if e.scenario_type == scenario_type:
                return name, e
    raise KeyError(scenario_type)


def draw_type(scenario_type: str) -> dict:
    from caad_sim.backends.sumo import SumoBackend
    from caad_sim.policies.registry import make_policy
    from caad_sim.runner.episode import run_episode
    from caad_sim.viz.topdown import TrackRecorder, draw

    set_name, entry = route_for(scenario_type)
    rec = TrackRecorder()
    res = run_episode(entry, make_policy("expert"), SumoBackend(), observer=rec)
    draw(rec, OUT / f"{scenario_type}.png", title=f"{scenario_type}: route {entry.id} ({set_name}), expert, "
                                                  f"RC {res.route_completion:.0f} %")
    return {"type": scenario_type, "route": entry.id, "set": set_name, "completion": res.route_completion,
            "failure": res.failure, "infractions": sorted({e.key for e in res.events if e.key != "min_speed_infractions"})}


def main():
    from caad_sim.scenario.abilities import SCENARIO_TYPES

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--types", nargs="*", default=list(SCENARIO_TYPES))
    args = ap.parse_args()
    write_table()
    OUT.mkdir(parents=True, exist_ok=True)
    with mp.get_context("spawn").Pool(args.jobs) as pool:
        rows = pool.map(draw_type, args.types, chunksize=1)
    for r in rows:
        print(json.dumps(r))
    write_gallery(rows)


def road_label(road: dict) -> str:
    if road["template"] == "junction":
        return f"junction {road.get('control', 'priority')}"
    if road["template"] == "road":
        return f"road {road.get('lanes', 1)}+{road.get('opposite_lanes', 1)} lanes"
    return road["template"]


def type_table() -> list[str]:
    """The overview table of docs/scenarios.md, from the scenario files."""
    from caad_sim.scenario.abilities import SCENARIO_TYPES, abilities_of
    from caad_sim.scenario.spec import load_scenario

    lines = [TABLE_HEAD, "|---|---|---|---|---|"]
    for t in SCENARIO_TYPES:
        spec = load_scenario(t)
        actors = ", ".join(a.behaviour for a in spec.actors) or "-"
        lines.append(f"| {t} | {', '.join(abilities_of(t))} | {road_label(spec.road)} | {actors} | {' '.join(spec.summary.split())} |")
    return lines


def write_table() -> None:
    text = DOC.read_text()
    head, rest = text.split(TABLE_HEAD, 1)
    tail = rest.split("\n\n", 1)[1]
    DOC.write_text(head + "\n".join(type_table()) + "\n\n" + tail)


def write_gallery(rows: list[dict]) -> None:
    """docs/gallery.md: a paragraph and the picture per type, in SCENARIO_TYPES order; the types
    drawn this time are written anew, the others kept as they were."""
    from caad_sim.backends.registry import HIGHWAY_TYPES
    from caad_sim.scenario.abilities import SCENARIO_TYPES, abilities_of
    from caad_sim.scenario.spec import load_scenario

    kept = {}
    if GALLERY_DOC.exists():
        for part in GALLERY_DOC.read_text().split("\n### ")[1:]:
            kept[part.split("\n", 1)[0].strip()] = "### " + part.rstrip() + "\n"
    for r in rows:
        spec = load_scenario(r["type"])
        engines = "SUMO and highway-env" if r["type"] in HIGHWAY_TYPES else "SUMO"
        outcome = "the expert completes it without infraction" if not r["failure"] and not r["infractions"] \
            and r["completion"] >= 100 else (f"the expert does not pass it here ({r['failure'] or ', '.join(r['infractions'])}, "
                                             f"route completion {r['completion']:.0f} %)")
        kept[r["type"]] = "\n".join([f"### {r['type']}", "",
                                     f"{' '.join(spec.summary.split())} Abilities: {', '.join(abilities_of(r['type']))}. "
                                     f"Engines: {engines}. Drawn from route {r['route']} ({r['set']}); {outcome}.", "",
                                     f"![{r['type']}](img/scenarios/{r['type']}.png)", ""])
    lines = [GALLERY, "",
             "Each picture is one real expert episode on SUMO, drawn by `tools/draw_scenarios.py` with",
             "`caad_sim.viz.topdown`: the drivable area and lanes (grey), the route (pale green), the ego's",
             "path (blue, from the dot), the scenario actors (red, boxes where they started), the background",
             "traffic (pale blue), and numbered stars where the scenario's events happened (listed under the",
             "picture).", ""]
    lines += [kept[t] for t in SCENARIO_TYPES if t in kept]
    GALLERY_DOC.write_text("\n".join(lines).rstrip() + "\n")


if __name__ == "__main__":
    main()
