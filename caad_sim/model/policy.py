"""The CaAD reference planner as a Policy: a checkpoint folder (default: the shipped one) read
without unpickling, traced once per process with TorchScript, run on one thread per worker process."""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np

from caad_sim.core.policy import TEMPORAL_STEPS, EpisodeInfo, Plan
from caad_sim.paths import data_dir

log = logging.getLogger("caad_sim.model")

SHIPPED = "caad"  # policies/caad/: config.json + model.safetensors


def shipped_checkpoint() -> Path:
    return data_dir("policies") / SHIPPED


class _Loaded:
    """One checkpoint in one process: its config, and how its plan runs: the folder's plan.onnx
    in ONNX Runtime where it is current (`caad-sim export`, about twice as fast), else the
    network traced with TorchScript. A current export was made from these very bytes of config
    and weights (its digest says so), so a process that runs it never imports torch (about 2 s
    a worker); the network is loaded, and torch imported, only for the trace or when `model`
    is asked for. A worker builds a policy per route; loading once per checkpoint instead
    saves about 0.35 s a route (docs/performance.md). The traced graph does not depend on the
    example it was traced on (no data-dependent branch in the network), so which route traced
    it does not matter."""

    def __init__(self, folder: Path, digest: str):
        from caad_sim.model.checkpoint import read_config
        from caad_sim.model.export import PLAN_ONNX, UnusableExport, load_exported

        self.folder, self.config = folder, read_config(folder)
        self._model = self._traced = None
        try:
            self._onnx = load_exported(folder, digest, self.config.model.observation)
        except UnusableExport as e:
            log.warning("%s: %s; the plan runs as a TorchScript trace", folder / PLAN_ONNX, e)
            self._onnx = None
        if self._onnx is None:
            self.model  # noqa: B018  (loaded now: a bad checkpoint is refused before any route)
        self.runtime = "onnxruntime" if self._onnx is not None else "torchscript"

    @property
    def model(self):
        """The network (eval mode), loaded on first use."""
        if self._model is None:
            import torch

            from caad_sim.model.checkpoint import load

            torch.set_num_threads(1)  # one process per core is faster than threads under load
            self._model, _ = load(self.folder)
        return self._model

    def traced(self, x):
        """The frozen TorchScript plan module (traced on its first input), applied to x (tensors)."""
        if self._traced is None:  # TorchScript halves the per-step cost of many small ops
            import warnings

            import torch

            from caad_sim.model.export import plan_module

            with warnings.catch_warnings():  # torch 2.13 marks TorchScript deprecated; it is still the fastest here
                warnings.simplefilter("ignore")
                self._traced = torch.jit.freeze(torch.jit.trace(plan_module(self.model), (x,), strict=False,
                                                                check_trace=False))
        return self._traced(x)

    def plan(self, x: dict[str, np.ndarray]) -> list[np.ndarray]:
        """The plan module's outputs (export.OUTPUTS) for a batch of arrays, by either runtime."""
        if self._onnx is not None:
            return self._onnx(x)
        import torch

        with torch.no_grad():
            return [t.numpy() for t in self.traced({k: torch.from_numpy(v) for k, v in x.items()})]


def occupied_slots(x: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """A batch of one cut after its last valid agent and map slot (at least one of each). Empty
    slots are masked out of every attention the ego's plan reads, so the plan is the same to
    float rounding (the tests hold it to 1e-5 m); a step with 4 of 16 agents and 5 of 24
    polylines costs about a third less (docs/performance.md)."""
    def last(valid):
        idx = np.flatnonzero(valid[0])
        return int(idx[-1]) + 1 if len(idx) else 1

    na, nm = last(x["agent_valid"]), last(x["map_valid"])
    out = dict(x)
    for k in ("agents", "agent_kind", "agent_valid", "agent_attr"):
        if k in x:
            out[k] = x[k][:, :na]
    for k in ("map", "map_kind", "map_valid", "map_attr"):
        if k in x:
            out[k] = x[k][:, :nm]
    return out


_LOADED: dict[tuple[str, str | None], _Loaded] = {}  # (content digest, plan.onnx's) -> the loaded checkpoint, per process
_KEEP = 2  # checkpoints kept per process (a comparison holds two)


def _loaded(folder: Path) -> _Loaded:
    from caad_sim.atomic import file_hash
    from caad_sim.model.checkpoint import content_digest
    from caad_sim.model.export import PLAN_ONNX

    digest = content_digest(folder)
    onnx = folder / PLAN_ONNX
    key = (digest, file_hash(onnx) if onnx.is_file() else None)  # an export added or replaced is loaded anew
    if key not in _LOADED:
        while len(_LOADED) >= _KEEP:
            _LOADED.pop(next(iter(_LOADED)))
        _LOADED[key] = _Loaded(folder, digest)
    return _LOADED[key]


class CaADPolicy:
    """CaAD reference planner (joint-causal, imitation-trained); --checkpoint DIR for your own."""

    name = "caad"
    privileged = False

    def __init__(self, checkpoint: str | None = None):
        from caad_sim.model.features import model_inputs, observation_columns

        self.checkpoint = Path(checkpoint) if checkpoint else shipped_checkpoint()
        self._loaded = _loaded(self.checkpoint)
        self.config = self._loaded.config
        self.observation_version = self.config.observation_version  # the Observation it was trained on
        self._inputs, self._columns = model_inputs, observation_columns

    @property
    def model(self):
        """The network itself (loaded, with torch, on first use where the plan runs in ONNX Runtime)."""
        return self._loaded.model

    def _arrays(self, obs, trim: bool = True) -> dict[str, np.ndarray]:
        x = self._inputs(self._columns(obs), self.config.model)
        return occupied_slots(x) if trim else x

    def _tensors(self, obs, trim: bool = True):
        import torch

        return {k: torch.from_numpy(v) for k, v in self._arrays(obs, trim).items()}

    def raw_outputs(self, obs):
        """The network's every head for one Observation, every slot included (for tests and analysis)."""
        import torch

        with torch.inference_mode():
            return self.model(self._tensors(obs, trim=False))

    def reset(self, episode: EpisodeInfo) -> None:
        pass

    def act(self, obs, world=None) -> Plan:
        temporal, spatial, modes, scores, mode, futures = self._loaded.plan(self._arrays(obs))
        valid = np.asarray(obs.agents_mask)[: futures.shape[1], -1]
        f64 = np.float64
        return Plan(temporal=temporal[0, :TEMPORAL_STEPS].astype(f64), spatial=spatial[0].astype(f64),
                    modes=modes[0].astype(f64), mode_scores=scores[0].astype(f64), selected_mode=int(mode[0]),
                    agent_futures=futures[0].astype(f64)[valid], agent_ids=np.flatnonzero(valid))
