"""The highway-env backend."""

from caad_sim.backends.highway.engine import HighwayBackend

__all__ = ["HighwayBackend"]
