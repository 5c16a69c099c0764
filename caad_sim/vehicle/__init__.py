"""The ego's kinematic bicycle model and the HiP-AD-style plan-following controller."""

from caad_sim.vehicle.bicycle import BicycleModel, BicycleParams, BicycleState
from caad_sim.vehicle.controller import PlanController

__all__ = ["BicycleModel", "BicycleParams", "BicycleState", "PlanController"]
