"""The CaAD plan as an ONNX graph, run by ONNX Runtime.

At a batch of one the network's cost is in dispatching its ~900 small operations, not in
arithmetic; ONNX Runtime runs the same graph in about half the time of the TorchScript trace
(docs/performance.md). `caad-sim export DIR` writes DIR/plan.onnx from DIR's config and weights
(torch.export with the agent and map slots dynamic, then onnxscript's graph optimiser: 10-20 s,
once per checkpoint). `CaADPolicy` runs it when it is there and was exported from that very
config and weights (its metadata holds their digest); otherwise it traces the network with
TorchScript as before. The two agree to float rounding (about 1e-5 m).

A plan.onnx holds its weights inline. One that points at external data is refused, so the file
cannot make caad-sim read other files; ONNX Runtime runs only ONNX operators (no custom-op
library is registered), so it cannot make caad-sim run code either."""

from __future__ import annotations

import logging
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from caad_sim.core.errors import SpecError

PLAN_ONNX = "plan.onnx"
EXPORT_VERSION = "1"  # raised when the plan's inputs, outputs or meaning change: older files are then stale
MAX_ONNX = 64 * 1024 ** 2  # a CaAD plan is a few MB
INPUTS = ("ego", "route", "route_prior", "agents", "agent_kind", "agent_valid", "map", "map_kind", "map_valid")
INPUTS_V2 = ("agent_attr", "map_attr", "junctions", "junction_valid")  # layout 2's own
OUTPUTS = ("temporal", "spatial", "modes", "scores", "mode", "agent_futures")
AGENT_SLOTS, MAP_SLOTS = ("agents", "agent_kind", "agent_valid", "agent_attr"), ("map", "map_kind", "map_valid", "map_attr")
TOLERANCE_M = 1e-4  # the export is checked against the network before it is written
META_DIGEST, META_VERSION = "caad_sim.content_sha256", "caad_sim.export_version"

log = logging.getLogger("caad_sim.model")


def plan_module(model):
    """The network and the plan a policy follows (`chosen_plan`) as one module: what is traced
    and exported. Its outputs are OUTPUTS, in order."""
    import torch

    from caad_sim.model.network import chosen_plan

    class _Plan(torch.nn.Module):
        def __init__(self, net):
            super().__init__()
            self.net = net

        def forward(self, x: dict[str, torch.Tensor]):
            p = chosen_plan(self.net(x), self.net.cfg)
            return p["temporal"], p["spatial"], p["modes"], p["scores"], p["mode"], p["agent_futures"]

    return _Plan(model).eval()


def input_names(observation: int) -> tuple[str, ...]:
    return INPUTS + (INPUTS_V2 if observation == 2 else ())


def example_inputs(cfg, agents: int, polylines: int, seed: int = 0) -> dict[str, np.ndarray]:
    """A batch of one with `agents` and `polylines` occupied slots, random but shaped as
    `features.model_inputs` makes them: what the export traces and what it is checked on."""
    from caad_sim.core.observation import JUNCTION_POINTS, MAX_JUNCTIONS, POLYLINE_POINTS, ROUTE_POINTS
    from caad_sim.model.features import (
        AGENT_ATTR_FEATURES,
        AGENT_FRAME_FEATURES,
        FRAMES,
        MAP_ATTR_FEATURES,
        N_AGENT_KINDS,
        N_LANE_KINDS,
        PRIOR_POINTS,
        ego_features,
    )

    rng = np.random.default_rng(seed)

    def f(*shape):
        return rng.normal(0.0, 0.3, (1, *shape)).astype(np.float32)

    x = {"ego": f(ego_features(cfg.observation)), "route": f(ROUTE_POINTS * 3), "route_prior": f(PRIOR_POINTS, 2) * 30,
         "agents": f(agents, len(FRAMES), AGENT_FRAME_FEATURES), "agent_kind": rng.integers(0, N_AGENT_KINDS, (1, agents)),
         "agent_valid": np.ones((1, agents), bool), "map": f(polylines, POLYLINE_POINTS, 3),
         "map_kind": rng.integers(0, N_LANE_KINDS, (1, polylines)), "map_valid": np.ones((1, polylines), bool)}
    x["agents"][..., -1] = 1.0  # present in every frame
    x["map"][..., -1] = 1.0
    if cfg.observation == 2:
        x.update({"agent_attr": f(agents, AGENT_ATTR_FEATURES), "map_attr": f(polylines, MAP_ATTR_FEATURES),
                  "junctions": f(MAX_JUNCTIONS, JUNCTION_POINTS, 3), "junction_valid": np.ones((1, MAX_JUNCTIONS), bool)})
    return {k: x[k] for k in input_names(cfg.observation)}


def _strip_metadata(message) -> None:
    """Clear every doc string and metadata entry of an ONNX message and the messages in it.
    torch.onnx writes each node's Python stack there: absolute paths of the exporting machine,
    and bytes that depend on who called the export."""
    for field, value in message.ListFields():
        if field.name == "metadata_props":
            del value[:]
        elif field.name == "doc_string":
            message.ClearField("doc_string")
        elif field.message_type is not None:
            for m in value if isinstance(value, Sequence) else (value,):
                _strip_metadata(m)


def export(folder) -> Path:
    """Write folder/plan.onnx from the checkpoint in `folder`; checked against the network on
    two slot counts before it is written (atomically). Needs the `export` extra."""
    import warnings

    from caad_sim.atomic import write_bytes_atomic
    from caad_sim.model.checkpoint import CONFIG, content_digest, load

    folder = Path(folder)
    model, config = load(folder)  # every SpecError of a bad checkpoint first
    try:
        import onnx
        import onnxscript  # noqa: F401  (torch.onnx's exporter needs it)
        import torch
        from torch.export import Dim
    except ImportError as e:
        raise SpecError(folder, "export", "the export extra installed: pip install 'caad-sim[export]'", str(e)) from None
    cfg = config.model
    names = input_names(cfg.observation)
    a, p = Dim("agents", min=1, max=cfg.max_agents), Dim("polylines", min=1, max=cfg.max_polylines)
    dynamic = {k: {1: a} if k in AGENT_SLOTS else {1: p} if k in MAP_SLOTS else None for k in names}
    # traced on 3 agents and 5 polylines (or fewer slots where the model has fewer): a size of 1
    # would be taken for a broadcast and fixed in the graph
    x = {k: torch.from_numpy(v) for k, v in example_inputs(cfg, min(3, cfg.max_agents), min(5, cfg.max_polylines)).items()}
    module = plan_module(model)
    # torch.onnx logs a line for each torchvision operator it cannot register, and onnxscript's
    # optimiser one for each node it leaves unfolded: nothing a user acts on
    loggers = [logging.getLogger(name) for name in ("torch.onnx", "onnxscript")]
    levels = [lg.level for lg in loggers]
    for lg in loggers:
        lg.setLevel(logging.ERROR)
    with warnings.catch_warnings(), torch.no_grad():
        warnings.simplefilter("ignore")
        try:
            program = torch.onnx.export(module, (), kwargs={"x": x}, dynamo=True, dynamic_shapes={"x": dynamic},
                                        input_names=list(names), output_names=list(OUTPUTS), optimize=True, verbose=False)
        except Exception as e:  # torch.onnx's report is pages long; its first line names the failing part
            raise SpecError(folder / CONFIG, "model", "a model torch.onnx can export (the TorchScript trace still runs "
                            f"it): {str(e).strip().splitlines()[0][:300]}") from None
        finally:
            for lg, lv in zip(loggers, levels):
                lg.setLevel(lv)
    assert program is not None  # dynamo=True returns the program
    proto = program.model_proto
    _strip_metadata(proto)
    digest = content_digest(folder)
    onnx.helper.set_model_props(proto, {META_DIGEST: digest, META_VERSION: EXPORT_VERSION})
    data = proto.SerializeToString()
    plan = OnnxPlan(data, PLAN_ONNX)
    for agents, polylines, seed in ((1, 1, 1), (cfg.max_agents, cfg.max_polylines, 2),
                                    (min(4, cfg.max_agents), min(9, cfg.max_polylines), 3)):
        xe = example_inputs(cfg, agents, polylines, seed)
        with torch.no_grad():
            want = [t.numpy() for t in module({k: torch.from_numpy(v) for k, v in xe.items()})]
        got = plan(xe)
        dev = max(float(np.abs(g.astype(np.float64) - w.astype(np.float64)).max()) for g, w in zip(got, want))
        if not dev <= TOLERANCE_M:
            raise RuntimeError(f"the ONNX export of {folder} does not reproduce the network ({dev:.2g} m apart on "
                               f"{agents} agents and {polylines} polylines); nothing was written")
    write_bytes_atomic(folder / PLAN_ONNX, data)
    log.info("%s: the plan exported (%d kB), checked to %.0e m against the network", folder / PLAN_ONNX,
             len(data) >> 10, TOLERANCE_M)
    return folder / PLAN_ONNX


class UnusableExport(Exception):
    """A plan.onnx that is not this checkpoint's (other weights, or an older export), or one that
    cannot run here (no onnxruntime): the network is traced instead."""


class OnnxPlan:
    """An exported plan in ONNX Runtime, on one thread: `plan(x)` -> OUTPUTS as arrays."""

    def __init__(self, data: bytes, where: str | Path):
        import onnxruntime as ort

        opts = ort.SessionOptions()
        opts.intra_op_num_threads = opts.inter_op_num_threads = 1  # one process per core, as the TorchScript path
        opts.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
        opts.log_severity_level = 3
        ort.set_default_logger_severity(4)  # a refused graph is reported once, as a SpecError, not also on stderr
        try:
            self._session = ort.InferenceSession(data, opts, providers=["CPUExecutionProvider"])
        except Exception as e:  # ONNX Runtime's own message says what is wrong with the graph
            raise SpecError(where, "<file>", "an ONNX graph written by caad-sim export, its weights inline "
                            f"({str(e).splitlines()[0][:200]})") from None
        self.metadata = dict(self._session.get_modelmeta().custom_metadata_map)
        self.inputs = tuple(i.name for i in self._session.get_inputs())

    def __call__(self, x: dict[str, np.ndarray]) -> list[np.ndarray]:
        return self._session.run(None, {k: x[k] for k in self.inputs})


def load_exported(folder: Path, digest: str, observation: int) -> OnnxPlan | None:
    """folder/plan.onnx in ONNX Runtime, or None when there is none; UnusableExport when it was
    exported from other weights or by another export version, or onnxruntime is missing;
    SpecError for a file that is not an exported plan."""
    path = folder / PLAN_ONNX
    if not path.is_file():
        return None
    size = path.stat().st_size
    if size > MAX_ONNX:
        raise SpecError(path, "<file>", f"an exported plan of at most {MAX_ONNX >> 20} MiB", f"{size} bytes")
    try:
        import onnxruntime  # noqa: F401
    except ImportError:  # installed without caad-sim's dependencies (pip --no-deps)
        raise UnusableExport("onnxruntime is not installed (pip install onnxruntime)") from None
    plan = OnnxPlan(path.read_bytes(), path)  # from bytes: an external-data reference has nothing to resolve against
    if plan.metadata.get(META_VERSION) != EXPORT_VERSION:
        raise UnusableExport(f"exported by another caad-sim (export version {plan.metadata.get(META_VERSION)}, "
                             f"this one reads {EXPORT_VERSION}; caad-sim export {folder} writes a current one)")
    if plan.metadata.get(META_DIGEST) != digest:
        raise UnusableExport(f"exported from another config or weights than the folder's (caad-sim export {folder} "
                             "writes a current one)")
    if plan.inputs != input_names(observation):
        raise SpecError(path, "<inputs>", f"the inputs {list(input_names(observation))}", list(plan.inputs))
    return plan
