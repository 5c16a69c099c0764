"""Your own torch planner in caad-sim, complete: `caad-sim run --routes smoke --policy
torch_planner:make_policy [--checkpoint DIR]` with this folder on PYTHONPATH (docs/policies.md).

The planner here is deliberately small (it drives the route ahead at a learned cruise speed and
stops for a red light); replace `RouteSpeedNet` with your network, keep the adapter below."""

import numpy as np
import torch
from safetensors.torch import load_file

from caad_sim.core.policy import SPATIAL_POINTS, SPATIAL_STEP, TEMPORAL_DT, TEMPORAL_STEPS, Plan


class RouteSpeedNet(torch.nn.Module):
    """Distance travelled at each 0.5 s waypoint from (speed, red light ahead within 20 m)."""

    def __init__(self):
        super().__init__()
        self.cruise = torch.nn.Parameter(torch.tensor(7.0))  # m/s

    def forward(self, speed: torch.Tensor, red_ahead: torch.Tensor) -> torch.Tensor:
        t = torch.arange(1, TEMPORAL_STEPS + 1) * TEMPORAL_DT
        v = torch.where(red_ahead, torch.zeros_like(speed), self.cruise.clamp(0.0, 15.0))
        return v[:, None] * t  # (B, 6)


class TorchPlanner:
    """The adapter: Observation in, Plan out."""

    name, privileged = "torch_planner", False

    def __init__(self, checkpoint=None):
        torch.set_num_threads(1)  # caad-sim runs one worker process per core
        self.net = RouteSpeedNet().eval()
        if checkpoint:  # weights only: safetensors never runs code
            self.net.load_state_dict(load_file(f"{checkpoint}/model.safetensors"))

    def reset(self, episode):
        pass

    def act(self, obs, world=None):
        red = obs.traffic_light == 3 and 0.0 <= obs.stop_distance < 20.0  # LIGHT_STATES[3] == "red"
        with torch.no_grad():
            dist = self.net(torch.tensor([obs.ego_status[0]]), torch.tensor([red]))[0].numpy()
        path = np.vstack([[0.0, 0.0], obs.route[obs.route_mask]])  # the route ahead, ego frame, every 2 m
        if len(path) < 2:
            path = np.array([[0.0, 0.0], [SPATIAL_STEP * SPATIAL_POINTS, 0.0]])
        return Plan.along_path(path, dist)  # temporal: these distances along the path; spatial: every 2 m


def make_policy(checkpoint=None):
    return TorchPlanner(checkpoint)
