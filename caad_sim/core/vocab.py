"""The closed vocabularies the contracts share: lane and agent kinds, agent roles, and the
leaderboard's infraction keys. Each is a StrEnum, so a member is the very string it names: it
compares, hashes and serialises as that string (results files stay byte-identical), while code
that misspells one fails at import, not in a comparison that is silently never true."""

from __future__ import annotations

import sys
from enum import Enum

if sys.version_info >= (3, 11):
    from enum import StrEnum
else:  # Python 3.10: the same behaviour by hand

    class StrEnum(str, Enum):
        __str__ = str.__str__
        __format__ = str.__format__


class LaneKind(StrEnum):
    DRIVING = "driving"
    PARKING = "parking"
    BIKE = "bike"
    SIDEWALK = "sidewalk"


class AgentKind(StrEnum):
    CAR = "car"
    TRUCK = "truck"
    BUS = "bus"
    BICYCLE = "bicycle"
    PEDESTRIAN = "pedestrian"
    EMERGENCY = "emergency"
    STATIC = "static"  # cones, barriers, debris: things, not road users


class AgentRole(StrEnum):
    BACKGROUND = "background"  # the traffic around the ego
    SCENARIO = "scenario"  # a scenario's own actor
    PARKED = "parked"  # a parked or crashed vehicle
    FLOW = "flow"  # a blind actor flow's vehicle: it ignores the ego


class Infraction(StrEnum):
    """Bench2Drive's infraction lists, in the order its leaderboard writes them."""
    COLLISIONS_LAYOUT = "collisions_layout"
    COLLISIONS_PEDESTRIAN = "collisions_pedestrian"
    COLLISIONS_VEHICLE = "collisions_vehicle"
    RED_LIGHT = "red_light"
    STOP_INFRACTION = "stop_infraction"
    OUTSIDE_ROUTE_LANES = "outside_route_lanes"
    MIN_SPEED_INFRACTIONS = "min_speed_infractions"
    YIELD_EMERGENCY_VEHICLE_INFRACTIONS = "yield_emergency_vehicle_infractions"
    SCENARIO_TIMEOUTS = "scenario_timeouts"
    ROUTE_DEV = "route_dev"
    VEHICLE_BLOCKED = "vehicle_blocked"
    ROUTE_TIMEOUT = "route_timeout"
