"""Bench2Drive's five ability groups (tools/ability_benchmark.py, v0.0.4), Traffic_Signs partial
credit included."""

from __future__ import annotations

ABILITIES = {
    "Overtaking": [
        "Accident", "AccidentTwoWays", "ConstructionObstacle", "ConstructionObstacleTwoWays",
        "HazardAtSideLaneTwoWays", "HazardAtSideLane", "ParkedObstacleTwoWays", "ParkedObstacle",
        "VehicleOpensDoorTwoWays",
    ],
    "Merging": [
        "CrossingBicycleFlow", "EnterActorFlow", "HighwayExit", "InterurbanActorFlow", "HighwayCutIn",
        "InterurbanAdvancedActorFlow", "MergerIntoSlowTrafficV2", "MergerIntoSlowTraffic",
        "NonSignalizedJunctionLeftTurn", "NonSignalizedJunctionRightTurn", "NonSignalizedJunctionLeftTurnEnterFlow",
        "ParkingExit", "SequentialLaneChange", "SignalizedJunctionLeftTurn", "SignalizedJunctionRightTurn",
        "SignalizedJunctionLeftTurnEnterFlow",
    ],
    "Emergency_Brake": [
        "BlockedIntersection", "DynamicObjectCrossing", "HardBreakRoute", "OppositeVehicleTakingPriority",
        "OppositeVehicleRunningRedLight", "ParkingCutIn", "PedestrianCrossing", "ParkingCrossingPedestrian",
        "StaticCutIn", "VehicleTurningRoute", "VehicleTurningRoutePedestrian", "ControlLoss",
    ],
    "Give_Way": ["InvadingTurn", "YieldToEmergencyVehicle"],
    "Traffic_Signs": [  # as written upstream, duplicates included; membership is what counts
        "BlockedIntersection", "OppositeVehicleTakingPriority", "OppositeVehicleRunningRedLight", "PedestrianCrossing",
        "VehicleTurningRoute", "VehicleTurningRoutePedestrian", "EnterActorFlow", "CrossingBicycleFlow",
        "NonSignalizedJunctionLeftTurn", "NonSignalizedJunctionRightTurn", "NonSignalizedJunctionLeftTurnEnterFlow",
        "OppositeVehicleTakingPriority", "OppositeVehicleRunningRedLight", "PedestrianCrossing",
        "SignalizedJunctionLeftTurn", "SignalizedJunctionRightTurn", "SignalizedJunctionLeftTurnEnterFlow",
        "T_Junction", "VanillaNonSignalizedTurn", "VanillaSignalizedTurnEncounterGreenLight",
        "VanillaSignalizedTurnEncounterRedLight", "VanillaNonSignalizedTurnEncounterStopsign",
        "VehicleTurningRoute", "VehicleTurningRoutePedestrian",
    ],
}
SCENARIO_TYPES = sorted({t for types in ABILITIES.values() for t in types})  # the 44 types


def abilities_of(scenario_type: str) -> list[str]:
    return [a for a, types in ABILITIES.items() if scenario_type in types]


def type_filter(types: str | None, abilities: str | None):
    """The scenario-type test of `--types T1,T2` and `--abilities A1,A2` (both must hold), or None
    when neither is given. An unknown name is bad input naming its option."""
    if not (types or abilities):
        return None
    from caad_sim.core.errors import SpecError

    want_t = {t.strip() for t in types.split(",") if t.strip()} if types else set()
    want_a = {a.strip() for a in abilities.split(",") if a.strip()} if abilities else set()
    for flag, given, known in (("--types", want_t, SCENARIO_TYPES), ("--abilities", want_a, list(ABILITIES))):
        bad = sorted(given - set(known))
        if bad:
            raise SpecError(flag, flag, f"comma-separated names from {', '.join(known[:6])}, ... "
                            f"(`caad-sim list scenarios`)", bad[0])
    return lambda t: (not want_t or t in want_t) and (not want_a or bool(set(abilities_of(t)) & want_a))


def ability_successes(row: dict) -> dict[str, bool]:
    """Whether one route counts as a success for each of its abilities (Bench2Drive's
    ability_benchmark.py). row: scenario_type, success, score_route, red_light, stop, route_points,
    first_junction_index (0-based or None). A Traffic_Signs route that failed later still counts if
    it got through its first junction without a red light or stop infraction."""
    out = {}
    for a in abilities_of(row["scenario_type"]):
        ok = bool(row["success"])
        if not ok and a == "Traffic_Signs" and row["first_junction_index"] is not None:
            count = row["first_junction_index"] + 1  # upstream's 1-based index
            junction_completion = (count + 8) / row["route_points"]
            ok = row["score_route"] / 100.0 > junction_completion and not row["red_light"] and not row["stop"]
        out[a] = ok
    return out


def ability_scores(rows: list[dict]) -> dict[str, float | None]:
    """rows: one per route with a record (see ability_successes). Returns succ/total per ability
    (None when an ability has no route) and their mean over the abilities that have routes."""
    succ = dict.fromkeys(ABILITIES, 0)
    total = dict.fromkeys(ABILITIES, 0)
    for r in rows:
        for a, ok in ability_successes(r).items():
            total[a] += 1
            succ[a] += int(ok)
    scores = {a: (succ[a] / total[a] if total[a] else None) for a in ABILITIES}
    present = [v for v in scores.values() if v is not None]
    scores["mean"] = sum(present) / len(present) if present else None
    return scores
