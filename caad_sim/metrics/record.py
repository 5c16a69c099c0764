"""Per-route scores, status and the leaderboard-format record (statistics_manager's rules)."""

from __future__ import annotations

import re
from typing import Literal, TypedDict

from caad_sim.core.vocab import Infraction
from caad_sim.metrics import events as ev

ROUND_SCORES = 6
ROUND_META = 3


def score_penalty(events: list[ev.Event]) -> float:
    """Product of the fixed factors, times (1 - pct/100) for outside-route-lanes; min speed unused."""
    penalty = 1.0
    for e in events:
        if e.key in ev.PENALTY_FACTOR:
            penalty *= ev.PENALTY_FACTOR[e.key]
        elif e.key == Infraction.OUTSIDE_ROUTE_LANES:
            penalty *= 1.0 - float(e.value or 0.0) / 100.0
    return penalty


def infractions_dict(events: list[ev.Event]) -> dict[str, list[str]]:
    out: dict[str, list[str]] = {k: [] for k in ev.INFRACTION_KEYS}
    for e in events:
        if e.key in out:
            out[e.key].append(e.message)
    return out


def route_status(route_completion: float, infractions: dict, failure: str | None) -> str:
    """`failure` is a crash message (Agent crashed, Simulation crashed, TickRuntime) or None."""
    if failure:
        return f"Failed - {failure}"
    if route_completion >= 100.0:
        return "Completed" if sum(len(v) for v in infractions.values()) > 0 else "Perfect"
    for key, message in ev.FAILURE_MESSAGE.items():
        if infractions[key]:
            return f"Failed - {message}"
    return "Failed"


def is_success(record: RouteRecord) -> bool:
    """Bench2Drive's success: Completed or Perfect, and no infraction but min speed."""
    if record["status"] not in ("Completed", "Perfect"):
        return False
    return all(not v for k, v in record["infractions"].items() if k != Infraction.MIN_SPEED_INFRACTIONS)


def record_name(route_id: str, rep: int = 0) -> str:
    """The leaderboard's name of one repetition of a route."""
    return f"RouteScenario_{route_id}_rep{rep}"


_NAME_RE = re.compile(r"RouteScenario_(.+?)_rep(\d+)")


def route_id_of(name: str) -> str:
    """The route id in a leaderboard name `RouteScenario_<id>_rep<k>[...]` (ids may hold '_')."""
    m = _NAME_RE.match(name)
    return m.group(1) if m else name


def rep_of(record: RouteRecord) -> int:
    """The repetition index of a record (`RouteScenario_<id>_rep<k>`)."""
    m = _NAME_RE.match(record["route_id"])
    return int(m.group(2)) if m else 0


ScoreKey = Literal["score_route", "score_penalty", "score_composed"]
SCORE_KEYS: tuple[ScoreKey, ...] = ("score_composed", "score_route", "score_penalty")  # the leaderboard's order


class RouteScores(TypedDict):
    score_route: float  # route completion, %
    score_penalty: float  # the product of the infractions' penalty factors
    score_composed: float  # the route's Driving Score


class RouteMeta(TypedDict):
    route_length: float  # m
    duration_game: float  # s simulated
    duration_system: float  # s wall clock


class RouteRecord(TypedDict):
    """One route's entry of `_checkpoint.records`, in Bench2Drive's format (research bench2drive.md)."""
    index: int
    route_id: str  # RouteScenario_<id>_rep<k>
    scenario_name: str
    weather_id: str
    save_name: str
    status: str
    num_infractions: int
    infractions: dict[str, list[str]]  # infraction key -> its messages
    scores: RouteScores
    meta: RouteMeta
    town_name: str


def build_record(
    *, index: int, route_id: str, rep: int = 0, scenario_name: str, weather_id: str, save_name: str, town: str,
    route_completion: float, events: list[ev.Event], failure: str | None, route_length: float,
    duration_game: float, duration_system: float,
) -> RouteRecord:
    infractions = infractions_dict(events)
    penalty = score_penalty(events)
    score_route = round(route_completion, ROUND_SCORES)
    return {
        "index": index,
        "route_id": record_name(route_id, rep),
        "scenario_name": scenario_name,
        "weather_id": str(weather_id),
        "save_name": save_name,
        "status": route_status(route_completion, infractions, failure),
        "num_infractions": sum(len(v) for v in infractions.values()),
        "infractions": infractions,
        "scores": {
            "score_route": score_route,
            "score_penalty": round(penalty, ROUND_SCORES),
            "score_composed": round(max(score_route * penalty, 0.0), ROUND_SCORES),
        },
        "meta": {
            "route_length": round(route_length, ROUND_META),
            "duration_game": round(duration_game, ROUND_META),
            "duration_system": round(duration_system, ROUND_META),
        },
        "town_name": town,
    }
