"""The validity ladder (`caad-sim validity`, docs/validity.md): the full expert and variants of it
that each lack one skill, on the same routes and run seed, and whether each variant lost the
abilities and scenario types it was expected to lose. The expectations are stated here and in
docs/validity.md before any run; the run only marks them met or not."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from caad_sim.atomic import write_json_atomic, write_text_atomic
from caad_sim.scenario.abilities import ABILITIES

FULL = "expert"
FALL = 5.0  # points below the full expert: an ability's success rate, or a type's mean DS
DS_FALL = 1.0  # points of Driving Score every variant must lose


@dataclass(frozen=True)
class Expectation:
    abilities: tuple[str, ...]  # must fall by FALL
    types: tuple[str, ...] = ()  # must fall by FALL, where the route set has them


LADDER = {
    "expert-late-0.5": Expectation(("Emergency_Brake",)),
    "expert-late-1.0": Expectation(("Emergency_Brake", "Merging"), ("ParkingCutIn", "StaticCutIn", "HardBreakRoute")),
    "expert-near-15": Expectation(("Merging",), ("EnterActorFlow", "InterurbanActorFlow", "HighwayExit")),
    "expert-no-vulnerable": Expectation(("Emergency_Brake",), (
        "PedestrianCrossing", "DynamicObjectCrossing", "ParkingCrossingPedestrian", "VehicleTurningRoutePedestrian",
        "CrossingBicycleFlow")),
    # not VanillaNonSignalizedTurnEncounterStopsign: its route starts at the stop line, from a
    # standstill that counts as the stop (as upstream's), so ignoring the sign costs nothing there
    "expert-no-signals": Expectation(("Traffic_Signs",), ("VanillaSignalizedTurnEncounterRedLight",)),
    "expert-no-lane-change": Expectation(("Overtaking",), (
        "Accident", "ConstructionObstacle", "ParkedObstacle", "HazardAtSideLane", "AccidentTwoWays",
        "ConstructionObstacleTwoWays", "ParkedObstacleTwoWays", "VehicleOpensDoorTwoWays")),
    "expert-no-yield": Expectation(("Emergency_Brake",), ("OppositeVehicleTakingPriority", "OppositeVehicleRunningRedLight")),
    "expert-no-gaps": Expectation(("Merging",), (
        "NonSignalizedJunctionLeftTurn", "SignalizedJunctionLeftTurn", "EnterActorFlow", "InterurbanActorFlow")),
}


def run_ladder(route_set, out: str | Path, *, variants: list[str] | None = None, jobs: int = 1, seed: int = 0,
               progress: bool = True, resume: bool = False) -> dict:
    """Run the full expert and each variant into out/<name>/, then judge them (out/validity.json, .md).
    With `resume`, a folder already there is continued (a finished one is read back as it is)."""
    from caad_sim.runner.executor import run_routes

    out = Path(out)
    names = [FULL, *(variants or LADDER)]
    for name in names:
        folder = out / name
        run_routes(route_set, name, str(folder), jobs=jobs, seed=seed, progress=progress,
                   resume=resume and (folder / "checkpoint.json").exists())
    result = judge({n: json.loads((out / n / "summary.json").read_text()) for n in names})
    write_json_atomic(out / "validity.json", result)
    write_text_atomic(out / "validity.md", markdown(result))
    return result


def _ability(summary: dict, name: str) -> float | None:
    return summary["abilities"].get(name)


def _type_ds(summary: dict, name: str) -> float | None:
    row = summary["per_type"].get(name)
    return None if row is None else row["driving_score"]


def judge(summaries: dict[str, dict]) -> dict:
    """Each variant's scores beside the full expert's and each expectation met or not; and the
    types present that no variant moves by FALL (not discriminating)."""
    full = summaries[FULL]
    rows, moved = [], set()
    for name, s in summaries.items():
        if name == FULL:
            continue
        exp = LADDER[name]
        checks = [{"what": "Driving Score", "full": full["driving_score"], "variant": s["driving_score"],
                   "met": s["driving_score"] <= full["driving_score"] - DS_FALL}]
        for what, value in [*((a, _ability) for a in exp.abilities), *((t, _type_ds) for t in exp.types)]:
            f, v = value(full, what), value(s, what)
            if f is None or v is None:  # the route set has no route of it
                continue
            checks.append({"what": what, "full": f, "variant": v, "met": v <= f - FALL})
        for t in full["per_type"]:
            now, was = _type_ds(s, t), _type_ds(full, t)
            if now is not None and was is not None and now <= was - FALL:
                moved.add(t)
        rows.append({"variant": name, "driving_score": s["driving_score"], "success_rate": s["success_rate"],
                     "abilities": {a: _ability(s, a) for a in ABILITIES}, "checks": checks,
                     "met": all(c["met"] for c in checks)})
    return {"full": {"driving_score": full["driving_score"], "success_rate": full["success_rate"],
                     "abilities": {a: _ability(full, a) for a in ABILITIES}},
            "variants": rows, "not_discriminating": sorted(set(full["per_type"]) - moved),
            "fall": FALL, "ds_fall": DS_FALL}


def _num(v) -> str:
    return "n/a" if v is None else f"{v:.1f}"


def markdown(result: dict) -> str:
    head = "| policy | DS | SR (%) | " + " | ".join(ABILITIES) + " |"
    lines = [head, "|---|" + "---:|" * (2 + len(ABILITIES))]
    f = result["full"]
    lines.append(f"| expert (full) | {_num(f['driving_score'])} | {_num(f['success_rate'])} | "
                 + " | ".join(_num(f["abilities"][a]) for a in ABILITIES) + " |")
    for r in result["variants"]:
        lines.append(f"| {r['variant']} | {_num(r['driving_score'])} | {_num(r['success_rate'])} | "
                     + " | ".join(_num(r["abilities"][a]) for a in ABILITIES) + " |")
    lines += ["", f"Expected falls (at least {result['fall']:g} points; Driving Score {result['ds_fall']:g}), "
              "full expert → variant:", "", "| variant | expected to fall | met |", "|---|---|---|"]
    for r in result["variants"]:
        for c in r["checks"]:
            lines.append(f"| {r['variant']} | {c['what']}: {_num(c['full'])} → {_num(c['variant'])} | "
                         f"{'met' if c['met'] else 'NOT met'} |")
    met = sum(c["met"] for r in result["variants"] for c in r["checks"])
    total = sum(len(r["checks"]) for r in result["variants"])
    lines += ["", f"{met} of {total} expectations met.", "",
              "Types no variant moves by that much (not discriminating here): "
              + (", ".join(result["not_discriminating"]) or "none") + "."]
    return "\n".join(lines) + "\n"
