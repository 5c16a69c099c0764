"""The SUMO engine (libsumo in-process): networks from plain XML through netconvert, cached by
content hash; background traffic; scenario actors; the ego placed each step with moveToXY."""

from caad_sim.backends.sumo.engine import SumoBackend

__all__ = ["SumoBackend"]
