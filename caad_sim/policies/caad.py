"""The CaAD reference planner as a Policy: a checkpoint folder (default: the shipped one) read
without unpickling, traced once with TorchScript, run on one thread per worker process."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from caad_sim.paths import data_dir
from caad_sim.policies.base import TEMPORAL_STEPS, EpisodeInfo, Plan

SHIPPED = "caad"  # policies/caad/: config.json + model.safetensors


def shipped_checkpoint() -> Path:
    return data_dir("policies") / SHIPPED


class CaADPolicy:
    """CaAD reference planner (joint-causal, imitation-trained); --checkpoint DIR for your own."""

    name = "caad"
    privileged = False

    def __init__(self, checkpoint: str | None = None):
        import torch

        from caad_sim.model.checkpoint import load
        from caad_sim.model.features import model_inputs, observation_columns
        from caad_sim.model.network import chosen_plan

        torch.set_num_threads(1)  # one process per core is faster than threads under load
        self.checkpoint = Path(checkpoint) if checkpoint else shipped_checkpoint()
        self.model, self.config = load(self.checkpoint)
        self._inputs, self._columns, self._torch = model_inputs, observation_columns, torch
        joint = self.config.model.joint

        class _Plan(torch.nn.Module):
            def __init__(self, net):
                super().__init__()
                self.net = net

            def forward(self, x):
                p = chosen_plan(self.net(x), joint)
                return p["temporal"], p["spatial"], p["modes"], p["scores"], p["mode"], p["agent_futures"]

        self._plan = _Plan(self.model).eval()
        self._traced = None

    def _tensors(self, obs):
        x = self._inputs(self._columns(obs), self.config.model)
        return {k: self._torch.from_numpy(v) for k, v in x.items()}

    def raw_outputs(self, obs):
        """The network's every head for one Observation (for tests and analysis)."""
        with self._torch.inference_mode():
            return self.model(self._tensors(obs))

    def reset(self, episode: EpisodeInfo) -> None:
        pass

    def act(self, obs, world=None) -> Plan:
        torch = self._torch
        x = self._tensors(obs)
        with torch.no_grad():
            if self._traced is None:  # TorchScript halves the per-step cost of many small ops
                import warnings

                with warnings.catch_warnings():  # torch 2.13 marks TorchScript deprecated; it is still the fastest here
                    warnings.simplefilter("ignore")
                    self._traced = torch.jit.freeze(torch.jit.trace(self._plan, (x,), strict=False, check_trace=False))
            temporal, spatial, modes, scores, mode, futures = self._traced(x)
        valid = np.asarray(obs.agents_mask)[: futures.shape[1], -1]
        return Plan(temporal=temporal[0, :TEMPORAL_STEPS].double().numpy(), spatial=spatial[0].double().numpy(),
                    extras={"modes": modes[0].double().numpy(), "mode_scores": scores[0].double().numpy(),
                            "selected_mode": int(mode[0]), "agent_futures": futures[0].double().numpy()[valid],
                            "agent_ids": np.flatnonzero(valid)})
