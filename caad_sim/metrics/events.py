"""Infraction events, their leaderboard keys, penalty factors and message strings.

Constants from Bench2Drive's statistics manager and criteria (research bench2drive.md §1)."""

from __future__ import annotations

from dataclasses import dataclass

from caad_sim.core.vocab import Infraction

INFRACTION_KEYS = tuple(Infraction)  # the leaderboard's infraction lists, in the order it writes them
PENALTY_FACTOR: dict[str, float] = {
    Infraction.COLLISIONS_PEDESTRIAN: 0.50,
    Infraction.COLLISIONS_VEHICLE: 0.60,
    Infraction.COLLISIONS_LAYOUT: 0.65,
    Infraction.RED_LIGHT: 0.70,
    Infraction.STOP_INFRACTION: 0.80,
    Infraction.SCENARIO_TIMEOUTS: 0.70,
    Infraction.YIELD_EMERGENCY_VEHICLE_INFRACTIONS: 0.70,
}
# Events that end the route, and the failure message each leaves in the status.
FAILURE_MESSAGE = {
    Infraction.ROUTE_DEV: "Agent deviated from the route",
    Infraction.VEHICLE_BLOCKED: "Agent got blocked",
    Infraction.ROUTE_TIMEOUT: "Agent timed out",
}
TICK_RUNTIME = "TickRuntime"
AGENT_CRASHED = "Agent crashed"
SIMULATION_CRASHED = "Simulation crashed"
AGENT_SETUP_FAILED = "Agent couldn't be set up"  # the policy's constructor raised
AGENT_TIMED_OUT = "Agent timed out"  # the route ran past --route-timeout (wall clock)


def _loc(x: float, y: float) -> str:
    return f"(x={round(float(x), 3)}, y={round(float(y), 3)}, z={0.0})"


@dataclass(frozen=True)
class Event:
    key: str  # one of INFRACTION_KEYS, or "scenario" for script events that only go to the log
    step: int
    time: float
    message: str
    x: float = 0.0
    y: float = 0.0
    value: float | None = None  # outside_route_lanes: percentage; min speed: percentage
    other_id: str = ""
    terminal: bool = False
    distance: float | None = None  # outside_route_lanes: metres driven outside, as its message rounds them

    def to_dict(self) -> dict:
        d = {
            "key": self.key, "step": self.step, "time": round(self.time, 3), "message": self.message,
            "x": round(self.x, 3), "y": round(self.y, 3), "value": self.value, "other_id": self.other_id,
            "terminal": self.terminal,
        }
        if self.distance is not None:
            d["distance"] = self.distance
        return d


def collision_message(type_id: str, other_id: str, x: float, y: float) -> str:
    return f"Agent collided against object with type={type_id} and id={other_id} at {_loc(x, y)}"


def red_light_message(light_id: str, x: float, y: float) -> str:
    return f"Agent ran a red light {light_id} at {_loc(x, y)}"


def stop_message(stop_id: str, x: float, y: float) -> str:
    return f"Agent ran a stop with id={stop_id} at {_loc(x, y)}"


def outside_lanes_message(metres: float, percentage: float) -> str:
    """metres as the caller rounds them (Event.distance carries the same number)."""
    return (f"Agent went outside its route lanes for about {metres} meters "
            f"({round(percentage, 2)}% of the completed route)")


def min_speed_message(percentage: float) -> str:
    return f"Average speed is {percentage}% of the surrounding traffic's one"


def route_deviation_message(x: float, y: float) -> str:
    return f"Agent deviated from the route at {_loc(x, y)}"


def blocked_message(x: float, y: float) -> str:
    return f"Agent got blocked at {_loc(x, y)}"


YIELD_EMERGENCY_MESSAGE = "Agent failed to yield to an emergency vehicle"
SCENARIO_TIMEOUT_MESSAGE = "Agent timed out a scenario"
