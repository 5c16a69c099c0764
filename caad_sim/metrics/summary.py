"""Global scores over a route set: the leaderboard's global record and Bench2Drive's DS, SR,
Efficiency, Comfortness and abilities (merge_route_json.py, efficiency_smoothness_benchmark.py,
ability_benchmark.py)."""

from __future__ import annotations

import math
from collections import defaultdict

from caad_sim.core.vocab import Infraction
from caad_sim.metrics import events as ev
from caad_sim.metrics.comfort import route_smoothness
from caad_sim.metrics.record import SCORE_KEYS, RouteRecord, is_success, rep_of
from caad_sim.scenario.abilities import ability_scores

LABELS = [
    "Avg. driving score", "Avg. route completion", "Avg. infraction penalty", "Collisions with pedestrians",
    "Collisions with vehicles", "Collisions with layout", "Red lights infractions", "Stop sign infractions",
    "Off-road infractions", "Route deviations", "Route timeouts", "Agent blocked",
    "Yield emergency vehicles infractions", "Scenario timeouts", "Min speed infractions",
]
_VALUE_KEYS = [
    Infraction.COLLISIONS_PEDESTRIAN, Infraction.COLLISIONS_VEHICLE, Infraction.COLLISIONS_LAYOUT,
    Infraction.RED_LIGHT, Infraction.STOP_INFRACTION, Infraction.OUTSIDE_ROUTE_LANES, Infraction.ROUTE_DEV,
    Infraction.ROUTE_TIMEOUT, Infraction.VEHICLE_BLOCKED, Infraction.YIELD_EMERGENCY_VEHICLE_INFRACTIONS,
    Infraction.SCENARIO_TIMEOUTS, Infraction.MIN_SPEED_INFRACTIONS,
]


def event_numbers(info: dict, key: str, field: str = "value") -> list[float]:
    """The numbers of a route's events of one kind, from its route_info.json: the leaderboard's
    record keeps only their message strings."""
    return [float(e[field]) for e in info.get("events", ()) if e["key"] == key and e.get(field) is not None]


def route_efficiency(info: dict) -> float | None:
    """Mean min-speed percentage of a route; above 1000 % dropped, as Bench2Drive's script does."""
    values = [v for v in event_numbers(info, Infraction.MIN_SPEED_INFRACTIONS) if v <= 1000]
    return sum(values) / len(values) if values else None


def global_record(records: list[RouteRecord], total_routes: int, route_info: dict[str, dict]) -> dict:
    """The leaderboard's `global_record` (compute_global_statistics). route_info: each record's
    route_info.json, by record route_id."""
    n = max(total_routes, 1)
    means = {k: round(sum(r["scores"][k] for r in records) / n, 6) for k in SCORE_KEYS}
    std = {}
    for k in SCORE_KEYS:
        vals = [r["scores"][k] for r in records] + [0.0] * (total_routes - len(records))
        mu = sum(vals) / n
        std[k] = round(math.sqrt(sum((v - mu) ** 2 for v in vals) / (n - 1)), 6) if n > 1 else 0.0
    km = max(sum(r["meta"]["route_length"] / 1000.0 * r["scores"]["score_route"] / 100.0 for r in records), 0.001)
    infractions: dict[str, float] = {}
    for key in ev.INFRACTION_KEYS:
        if key == Infraction.OUTSIDE_ROUTE_LANES:
            metres = sum(m for r in records for m in event_numbers(route_info[r["route_id"]], key, "distance"))
            infractions[key] = round(metres / 1000.0, 3)
        else:
            infractions[key] = round(sum(len(r["infractions"][key]) for r in records) / km, 3)
    status = "Perfect"
    for r in records:
        if r["status"].startswith("Failed"):
            status = "Failed"
        elif r["status"] == "Completed" and status == "Perfect":
            status = "Completed"
    return {
        "index": -1, "route_id": -1, "status": status, "infractions": infractions,
        "scores_mean": means, "scores_std_dev": std,
        "meta": {
            "total_length": round(sum(r["meta"]["route_length"] for r in records), 3),
            "duration_game": round(sum(r["meta"]["duration_game"] for r in records), 3),
            "duration_system": round(sum(r["meta"]["duration_system"] for r in records), 3),
            "exceptions": [[r["route_id"], r["index"], r["status"]] for r in records if r["status"].startswith("Failed")],
        },
    }


def leaderboard_values(glob: dict) -> list[str]:
    s = glob["scores_mean"]
    vals = [s["score_composed"], s["score_route"], s["score_penalty"]] + [glob["infractions"][k] for k in _VALUE_KEYS]
    return [f"{v:.3f}" for v in vals]


def ability_row(record: RouteRecord, info: dict) -> dict:
    """What Bench2Drive's ability_benchmark.py reads of one route (see abilities.ability_successes)."""
    return {
        "scenario_type": info["scenario_type"], "success": is_success(record),
        "score_route": record["scores"]["score_route"], "red_light": record["infractions"][Infraction.RED_LIGHT],
        "stop": record["infractions"][Infraction.STOP_INFRACTION], "route_points": info["route_points"],
        "first_junction_index": info["first_junction_index"],
    }


def route_comfort(metric_infos: dict[str, dict]) -> dict[str, tuple[float, float]]:
    """Each route's smoothness (Bench2Drive-faithful, corrected), keyed like metric_infos."""
    return {k: (route_smoothness(m), route_smoothness(m, corrected=True)) for k, m in metric_infos.items()}


def summarize(records: list[RouteRecord], route_info: dict[str, dict], metric_infos: dict[str, dict], total_routes: int,
              comfort: dict[str, tuple[float, float]] | None = None) -> dict:
    """Bench2Drive's headline numbers. route_info / metric_infos / comfort (route_comfort, computed
    here when not given) are keyed by record route_id."""
    n = max(total_routes, 1)
    ds = sum(r["scores"]["score_composed"] for r in records) / n
    successes = {r["route_id"]: is_success(r) for r in records}
    sr = sum(successes.values()) / n
    eff = [e for e in (route_efficiency(route_info[r["route_id"]]) for r in records) if e is not None]
    if comfort is None:
        comfort = route_comfort({r["route_id"]: metric_infos.get(r["route_id"], {}) for r in records})
    comfort_b2d = [comfort.get(r["route_id"], (0.0, 0.0))[0] for r in records]
    comfort_fixed = [comfort.get(r["route_id"], (0.0, 0.0))[1] for r in records]
    rows = [ability_row(r, route_info[r["route_id"]]) for r in records]
    per_type: defaultdict[str, dict] = defaultdict(lambda: {"routes": 0, "ds_sum": 0.0, "successes": 0})
    for r in records:
        t = per_type[route_info[r["route_id"]]["scenario_type"]]
        t["routes"] += 1
        t["ds_sum"] += r["scores"]["score_composed"]
        t["successes"] += int(successes[r["route_id"]])
    return {
        "routes_total": total_routes,
        "routes_evaluated": len(records),
        "driving_score": round(ds, 4),
        "success_rate": round(100.0 * sr, 4),
        "efficiency": round(sum(eff) / len(eff), 4) if eff else None,
        "comfortness": round(100.0 * sum(comfort_b2d) / max(len(records), 1), 4),
        "comfortness_corrected": round(100.0 * sum(comfort_fixed) / max(len(records), 1), 4),
        "abilities": {k: (round(100.0 * v, 4) if v is not None else None) for k, v in ability_scores(rows).items()},
        "per_type": {
            k: {"routes": v["routes"], "driving_score": round(v["ds_sum"] / v["routes"], 4),
                "success_rate": round(100.0 * v["successes"] / v["routes"], 4)}
            for k, v in sorted(per_type.items())
        },
        "per_route": [
            {"route_id": r["route_id"], "scenario_type": route_info[r["route_id"]]["scenario_type"],
             "status": r["status"], "score_route": r["scores"]["score_route"],
             "score_penalty": r["scores"]["score_penalty"], "score_composed": r["scores"]["score_composed"],
             "success": successes[r["route_id"]], **route_infractions(route_info[r["route_id"]])}
            for r in records
        ],
    }


def route_infractions(info: dict) -> dict:
    """A route's infractions in the order they happened, each as its criterion key, step and the
    other actor's id (empty where none: a red light, a timeout). The min-speed checks are only
    counted, those where the ego was slower than the traffic (they would drown the rest)."""
    events = [e for e in info.get("events", []) if e.get("key") not in (None, "scenario")]
    return {"infractions": [{"key": e["key"], "step": int(e["step"]), "other": str(e.get("other_id") or "")}
                            for e in events if e["key"] != Infraction.MIN_SPEED_INFRACTIONS],
            Infraction.MIN_SPEED_INFRACTIONS: sum(e["key"] == Infraction.MIN_SPEED_INFRACTIONS and float(e.get("value", 100.0)) < 100.0
                                         for e in events)}


HEADLINE = ("driving_score", "success_rate", "efficiency", "comfortness", "comfortness_corrected")
HEADLINE_LABELS = {"driving_score": "Driving Score", "success_rate": "Success Rate (%)", "efficiency": "Efficiency",
                   "comfortness": "Comfortness (B2D)", "comfortness_corrected": "Comfortness (corrected)"}


def spread(values: list[float | None]) -> dict | None:
    """Mean, sample standard deviation, min and max of the values that exist."""
    vs = [v for v in values if v is not None]
    if not vs:
        return None
    mu = sum(vs) / len(vs)
    sd = math.sqrt(sum((v - mu) ** 2 for v in vs) / (len(vs) - 1)) if len(vs) > 1 else 0.0
    return {"mean": round(mu, 4), "std": round(sd, 4), "min": round(min(vs), 4), "max": round(max(vs), 4), "n": len(vs)}


def summarize_reps(records: list[RouteRecord], route_info: dict, comfort: dict, reps: int, routes: int) -> dict:
    """Each repetition scored on its own as a full run of the route set, and the spread of every
    headline number over the repetitions. comfort: route_comfort of every record."""
    per_rep = []
    for k in range(reps):
        mine = [r for r in records if rep_of(r) == k]
        s = summarize(mine, route_info, {}, routes, comfort=comfort)
        abilities = [v for v in s["abilities"].values() if v is not None]
        per_rep.append({"rep": k, "routes_evaluated": s["routes_evaluated"], **{h: s[h] for h in HEADLINE},
                        "abilities": s["abilities"],
                        "ability_mean": round(sum(abilities) / len(abilities), 4) if abilities else None})
    keys = (*HEADLINE, "ability_mean")
    out = {h: spread([p[h] for p in per_rep]) for h in keys}
    out["abilities"] = {a: spread([p["abilities"][a] for p in per_rep]) for a in per_rep[0]["abilities"]}
    return {"reps": reps, "per_rep": per_rep, "spread": out}
