"""Global scores over a route set: the leaderboard's global record and Bench2Drive's DS, SR,
Efficiency, Comfortness and abilities (merge_route_json.py, efficiency_smoothness_benchmark.py,
ability_benchmark.py)."""

from __future__ import annotations

import math
import re
from collections import defaultdict

from caad_sim.metrics import events as ev
from caad_sim.metrics.abilities import ability_scores
from caad_sim.metrics.comfort import route_smoothness
from caad_sim.metrics.record import is_success

PERCENT_RE = re.compile(r"\b\d+\.?\d*%")
LABELS = [
    "Avg. driving score", "Avg. route completion", "Avg. infraction penalty", "Collisions with pedestrians",
    "Collisions with vehicles", "Collisions with layout", "Red lights infractions", "Stop sign infractions",
    "Off-road infractions", "Route deviations", "Route timeouts", "Agent blocked",
    "Yield emergency vehicles infractions", "Scenario timeouts", "Min speed infractions",
]
_VALUE_KEYS = [
    "collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light", "stop_infraction",
    "outside_route_lanes", "route_dev", "route_timeout", "vehicle_blocked", "yield_emergency_vehicle_infractions",
    "scenario_timeouts", "min_speed_infractions",
]


def route_efficiency(record: dict) -> float | None:
    values = [float(m[:-1]) for msg in record["infractions"]["min_speed_infractions"] for m in PERCENT_RE.findall(msg)]
    values = [v for v in values if v <= 1000]
    return sum(values) / len(values) if values else None


def global_record(records: list[dict], total_routes: int) -> dict:
    """The leaderboard's `global_record` (compute_global_statistics)."""
    n = max(total_routes, 1)
    keys = ("score_composed", "score_route", "score_penalty")
    means = {k: round(sum(r["scores"][k] for r in records) / n, 6) for k in keys}
    std = {}
    for k in keys:
        vals = [r["scores"][k] for r in records] + [0.0] * (total_routes - len(records))
        mu = sum(vals) / n
        std[k] = round(math.sqrt(sum((v - mu) ** 2 for v in vals) / (n - 1)), 6) if n > 1 else 0.0
    km = max(sum(r["meta"]["route_length"] / 1000.0 * r["scores"]["score_route"] / 100.0 for r in records), 0.001)
    infractions = {}
    for key in ev.INFRACTION_KEYS:
        if key == "outside_route_lanes":
            metres = sum(float(m.split()[8]) for r in records for m in r["infractions"][key])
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


def summarize(records: list[dict], route_info: dict[str, dict], metric_infos: dict[str, dict], total_routes: int) -> dict:
    """Bench2Drive's headline numbers. route_info / metric_infos are keyed by record route_id."""
    n = max(total_routes, 1)
    ds = sum(r["scores"]["score_composed"] for r in records) / n
    successes = {r["route_id"]: is_success(r) for r in records}
    sr = sum(successes.values()) / n
    eff = [e for e in (route_efficiency(r) for r in records) if e is not None]
    comfort = [route_smoothness(metric_infos.get(r["route_id"], {})) for r in records]
    comfort_fixed = [route_smoothness(metric_infos.get(r["route_id"], {}), corrected=True) for r in records]
    rows = []
    for r in records:
        info = route_info[r["route_id"]]
        rows.append({
            "scenario_type": info["scenario_type"], "success": successes[r["route_id"]],
            "score_route": r["scores"]["score_route"], "red_light": r["infractions"]["red_light"],
            "stop": r["infractions"]["stop_infraction"], "route_points": info["route_points"],
            "first_junction_index": info["first_junction_index"],
        })
    per_type = defaultdict(lambda: {"routes": 0, "ds_sum": 0.0, "successes": 0})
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
        "comfortness": round(100.0 * sum(comfort) / max(len(records), 1), 4),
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
             "success": successes[r["route_id"]]}
            for r in records
        ],
    }
