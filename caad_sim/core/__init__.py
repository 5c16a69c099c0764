"""The contracts between stages: MapData and Route (static per route), Scene (each step)."""

from caad_sim.core.types import (
    AGENT_KINDS,
    COMMAND_INDEX,
    COMMANDS,
    LANE_KINDS,
    LINK_PRIORITIES,
    Agents,
    EgoState,
    Lane,
    LaneLink,
    MapData,
    Route,
    Scene,
    StopLine,
)

__all__ = [
    "AGENT_KINDS", "COMMANDS", "COMMAND_INDEX", "LANE_KINDS", "LINK_PRIORITIES",
    "Agents", "EgoState", "Lane", "LaneLink", "MapData", "Route", "Scene", "StopLine",
]
