"""The scenario actors: each is set up once after the warm-up and updated every step with the
ego's route progress. They drive their vehicles through the engine contract's TraCI calls
(core/engine.py), which libsumo answers and highway-env's engine answers for its types, so both
engines play the same actors; the harness's criteria never ask them anything."""

from caad_sim.actors import crossings, flows, obstacles, signals, vehicles  # noqa: F401 (each registers its actors)
from caad_sim.actors.base import BEHAVIOURS, BLIND_PREFIX, BrakeForEgo, SumoContext, behaviour, sumo_pose
from caad_sim.scenario import models

_missing = set(models.ACTOR_MODELS) - set(BEHAVIOURS)
if _missing:  # a schema the scenario files may use, with nothing that plays it
    raise ImportError(f"behaviours with a schema in scenario/models.py but no actor here: {sorted(_missing)}")

__all__ = ["BEHAVIOURS", "BLIND_PREFIX", "BrakeForEgo", "SumoContext", "behaviour", "sumo_pose"]
