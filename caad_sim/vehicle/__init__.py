"""The ego's kinematic bicycle model and the controllers that turn a Plan into its commands."""

from caad_sim.vehicle.bicycle import BicycleModel, BicycleParams, BicycleState
from caad_sim.vehicle.controller import (
           CONTROLLERS,
           DEFAULT_CONTROLLER,
           HipadController,
           TrackingController,
           make_controller,
)

__all__ = ["CONTROLLERS", "DEFAULT_CONTROLLER", "BicycleModel", "BicycleParams", "BicycleState", "HipadController",
           "TrackingController", "make_controller"]
