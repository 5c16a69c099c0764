"""What the CaAD reference planner costs on this CPU, measured in one run on one thread.

For one Observation of a real route (the ego's first steps on it): the network's forward pass
eager and traced (TorchScript), every slot and the occupied ones (as `CaADPolicy` runs it), and
in ONNX Runtime where the folder has a current plan.onnx (`caad-sim export`); the whole
`CaADPolicy.act` (features, forward, Plan) by each runtime, the Observation build that precedes it, a route's new
policy and first act with the checkpoint loaded and traced or taken from the worker's cache, each
the median of many calls; and
the training throughput (samples/s, batch 128, 2 threads) of the same config.

    python benchmarks/model_cost.py [--checkpoint DIR] [--route 2084]
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
import time

import numpy as np
import torch

from caad_sim import STEP_S
from caad_sim.backends.registry import make_backend
from caad_sim.core.observation import ObservationBuilder
from caad_sim.core.policy import Plan
from caad_sim.core.types import EgoState
from caad_sim.model import policy as caad_policy
from caad_sim.model.checkpoint import CONFIG, WEIGHTS
from caad_sim.model.config import ModelConfig
from caad_sim.model.losses import caad_loss
from caad_sim.model.network import CaADPlanner
from caad_sim.model.policy import CaADPolicy
from caad_sim.runner.episode import episode_seed
from caad_sim.scenario.builder import build_scenario
from caad_sim.scenario.spec import load_route_set
from caad_sim.vehicle import DEFAULT_CONTROLLER, BicycleModel, BicycleParams, BicycleState, make_controller


def median_ms(fn, n=300, warm=30) -> float:
    for _ in range(warm):
        fn()
    ts = []
    for _ in range(n):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return float(np.median(ts)) * 1e3


def observations(entry, policy, steps: int):
    """Observations of the route as the policy drives it, and the cost of building each."""
    backend = make_backend("sumo")
    p = BicycleParams()
    map_data, route, scene = backend.reset(build_scenario(entry), episode_seed(entry.seed, 0))
    builder, ctrl, model = ObservationBuilder(map_data, route), make_controller(DEFAULT_CONTROLLER), BicycleModel(p)
    st = BicycleState(scene.ego.x, scene.ego.y, scene.ego.yaw, 0.0, 0.0, 0.0)
    obs_list, build = [], []
    for _ in range(steps):
        t = time.perf_counter()
        obs = builder.build(scene)
        build.append(time.perf_counter() - t)
        obs_list.append(obs)
        plan: Plan = policy.act(obs)
        st = model.step(st, *ctrl.control(plan.temporal, plan.spatial, float(st.speed), float(st.accel)), STEP_S)
        scene = backend.step(EgoState(float(st.x), float(st.y), float(st.yaw), float(st.speed), float(st.accel),
                                      float(st.lat_accel), float(st.yaw_rate), float(st.steer), p.length, p.width))
    backend.close()
    return obs_list, float(np.median(build)) * 1e3


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--checkpoint", help="a checkpoint folder (default: the shipped one)")
    ap.add_argument("--routes", default="smoke")
    ap.add_argument("--route", default="2084")
    ap.add_argument("--steps", type=int, default=150)
    args = ap.parse_args()
    entry = next(e for e in load_route_set(args.routes).routes if e.id == args.route)
    policy = CaADPolicy(args.checkpoint)  # sets one thread
    obs_list, build_ms = observations(entry, policy, args.steps)
    obs = obs_list[-1]
    x = policy._tensors(obs, trim=False)
    xo = policy._tensors(obs)  # as act runs it: cut after the last occupied agent and map slot
    with torch.inference_mode():
        eager_ms = median_ms(lambda: policy.model(x))
    with torch.no_grad():
        traced_ms = median_ms(lambda: policy._loaded.traced(x))
        occupied_ms = median_ms(lambda: policy._loaded.traced(xo))
    # act over every Observation of the drive, by each runtime: the folder's plan.onnx in ONNX
    # Runtime where it has a current one, and the TorchScript trace of the same weights (a copy
    # of the folder without plan.onnx), interleaved
    with tempfile.TemporaryDirectory() as tmp:
        for name in (CONFIG, WEIGHTS):
            shutil.copy(policy.checkpoint / name, tmp)
        traced_policy = CaADPolicy(tmp)
        runtimes = {"torchscript": traced_policy, "onnxruntime": policy} if policy._loaded.runtime == "onnxruntime" \
            else {"torchscript": traced_policy}
        act = {k: [] for k in runtimes}
        for _ in range(3):
            for k, p in runtimes.items():
                for o in obs_list:
                    t = time.perf_counter()
                    p.act(o)
                    act[k].append(time.perf_counter() - t)
    act_ms = {k: float(np.median(v)) * 1e3 for k, v in act.items()}
    onnx_ms = None
    if policy._loaded.runtime == "onnxruntime":
        xn = {k: v.numpy() for k, v in xo.items()}
        onnx_ms = median_ms(lambda: policy._loaded.plan(xn))

    def new_route(cold: bool):  # a worker's next route: a new policy and its first step
        if cold:
            caad_policy._LOADED.clear()
        CaADPolicy(args.checkpoint).act(obs)

    cold_ms = median_ms(lambda: new_route(True), n=5, warm=1)
    warm_ms = median_ms(lambda: new_route(False), n=20, warm=2)
    cfg: ModelConfig = policy.config.model
    n_params = sum(p.numel() for p in policy.model.parameters())
    # training throughput of the same config on random-but-valid batches of real Observations
    torch.set_num_threads(2)
    torch.manual_seed(0)
    net = CaADPlanner(cfg)
    opt = torch.optim.AdamW(net.parameters(), lr=2e-4)
    xs = [policy._tensors(o, trim=False) for o in obs_list[:128]]
    batch = {k: torch.cat([b[k] for b in xs]) for k in xs[0]}
    B = len(xs)
    A = cfg.max_agents
    batch.update(gt_temporal=torch.randn(B, 8, 2), gt_spatial=torch.randn(B, 10, 2),
                 agent_future=torch.randn(B, A, 8, 2), agent_future_mask=torch.ones(B, A, 8, dtype=torch.bool))

    def step():
        loss, _ = caad_loss(net(batch), batch, cfg)
        opt.zero_grad()
        loss.backward()
        opt.step()

    train_ms = median_ms(step, n=20, warm=3)
    print(f"CaAD planner {n_params / 1e6:.2f} M parameters (d {cfg.d_model}, {cfg.encoder_layers} layers, "
          f"{cfg.max_agents} agents, {cfg.max_polylines} polylines, joint {cfg.joint}), route {entry.id}, one thread")
    print(f"  Observation build      {build_ms:7.3f} ms / step")
    print(f"  forward, eager         {eager_ms:7.3f} ms")
    print(f"  forward, traced        {traced_ms:7.3f} ms   (eager / traced = {eager_ms / traced_ms:.2f})")
    print(f"  forward, traced, occupied slots ({xo['agents'].shape[1]} agents, {xo['map'].shape[1]} polylines) "
          f"{occupied_ms:7.3f} ms   (traced / occupied = {traced_ms / occupied_ms:.2f})")
    if onnx_ms is not None:
        print(f"  forward, ONNX Runtime, occupied slots {onnx_ms:7.3f} ms   (traced / ONNX Runtime = {occupied_ms / onnx_ms:.2f})")
    for k, v in act_ms.items():
        print(f"  CaADPolicy.act, {k:12s} {v:7.3f} ms   (features + forward + Plan; median over the drive's "
              f"{len(obs_list)} Observations, three passes)")
    print(f"  a route's policy and first act: {cold_ms:7.1f} ms loading and tracing the checkpoint, "
          f"{warm_ms:7.1f} ms from the worker's cache")
    if "onnxruntime" in act_ms:
        print(f"  act, torchscript / onnxruntime {act_ms['torchscript'] / act_ms['onnxruntime']:6.2f}")
    print(f"  act / Observation build {min(act_ms.values()) / build_ms:6.2f}")
    print(f"  training, batch {B}, 2 threads: {train_ms:.1f} ms / step = {B / train_ms * 1e3:.0f} samples/s")


if __name__ == "__main__":
    main()
