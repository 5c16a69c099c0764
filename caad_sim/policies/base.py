"""The policy contract's old home: it lives in `caad_sim.core.policy` now (the layers of
docs/architecture.md). A planner written against caad-sim 0.2 that imports from here keeps working."""

from caad_sim.core.policy import (
    SPATIAL_POINTS,
    SPATIAL_STEP,
    TEMPORAL_DT,
    TEMPORAL_STEPS,
    TRAJECTORY_STEPS,
    Control,
    EpisodeInfo,
    Plan,
    Policy,
    WorldView,
    spatial_points,
)

__all__ = ["SPATIAL_POINTS", "SPATIAL_STEP", "TEMPORAL_DT", "TEMPORAL_STEPS", "TRAJECTORY_STEPS", "Control",
           "EpisodeInfo", "Plan", "Policy", "WorldView", "spatial_points"]
