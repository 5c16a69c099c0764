"""The highway-env backend."""

from caad_sim.backends.highway.engine import SUPPORTED_TYPES, HighwayBackend, refuse

__all__ = ["HighwayBackend", "SUPPORTED_TYPES", "refuse"]
