"""Cost of one harness step against one raw engine step of the same scene, measured in one run.

Pass 1 runs the route closed-loop and times each stage of every step (observation, policy,
controller + bicycle, criteria, backend step). Pass 2 resets the same route and seed and replays the
recorded ego poses through the backend, scenario actors included, timing only the engine's own
step: libsumo.simulationStep() for SUMO, highway-env's `road.act(); road.step(0.1)` for highway-env.
"harness" is every stage but the policy; "ours" is that less the engine's own step, which the
backend stage contains. The ratio is harness over raw engine time; medians over the steps, so a
noisy neighbour moves both passes alike.

    python benchmarks/step_cost.py --route 2084 --policies cruise idm expert
    python benchmarks/step_cost.py --backend highway --routes mini54 --route 2273
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from caad_sim import STEP_S
from caad_sim.backends.registry import make_backend
from caad_sim.core.observation import ObservationBuilder
from caad_sim.core.policy import EpisodeInfo, Plan, WorldView
from caad_sim.metrics.criteria import CriteriaSet
from caad_sim.policies.registry import make_policy
from caad_sim.runner.episode import episode_seed

try:
    from caad_sim.scenario.builder import build_scenario
except ImportError:  # caad-sim before 0.2, whose backends took the route entry: to compare against it
    def build_scenario(entry):
        return entry
from caad_sim.core.types import EgoState
from caad_sim.scenario.spec import load_route_set
from caad_sim.vehicle import DEFAULT_CONTROLLER, BicycleModel, BicycleParams, BicycleState, make_controller

STAGES = ("observation", "policy", "controller", "criteria", "backend")


def harness_pass(entry, policy_name, steps, seed, engine):
    backend = make_backend(engine)
    p = BicycleParams()
    map_data, route, scene = backend.reset(build_scenario(entry), seed)
    crit, obs_b = CriteriaSet(map_data, route), ObservationBuilder(map_data, route)
    model, ctrl, policy = BicycleModel(p), make_controller(DEFAULT_CONTROLLER), make_policy(policy_name)
    policy.reset(EpisodeInfo(entry.id, entry.scenario_type, seed))
    st = BicycleState(scene.ego.x, scene.ego.y, scene.ego.yaw, 0.0, 0.0, 0.0)
    times = {k: [] for k in STAGES}
    poses = []
    for _ in range(steps):
        t0 = time.perf_counter()
        obs = obs_b.build(scene) if getattr(policy, "uses_observation", True) else None
        t1 = time.perf_counter()
        out = policy.act(obs, WorldView(scene, map_data, route) if policy.privileged else None)
        t2 = time.perf_counter()
        if isinstance(out, Plan):
            a, d = ctrl.control(out.temporal, out.spatial, float(st.speed), float(st.accel))
        else:
            a, d = out.accel, out.steer
        st = model.step(st, a, d, STEP_S)
        ego = EgoState(float(st.x), float(st.y), float(st.yaw), float(st.speed), float(st.accel), float(st.lat_accel),
                       float(st.yaw_rate), float(st.steer), p.length, p.width)
        t3 = time.perf_counter()
        scene = backend.step(ego)
        t4 = time.perf_counter()
        crit.update(scene)
        t5 = time.perf_counter()
        for k, dt in zip(STAGES, (t1 - t0, t2 - t1, t3 - t2, t5 - t4, t4 - t3)):
            times[k].append(dt)
        poses.append(ego)
    backend.close()
    return times, poses


def raw_pass(entry, poses, seed, engine):
    """The same scene with the same ego motion: the backend steps as in pass 1, scenario actors
    included (a flow that spawns cars makes the engine's step dearer), but only the engine's own
    step is timed."""
    backend = make_backend(engine)
    backend.reset(build_scenario(entry), seed)
    raw = []

    def timed(f):
        def g(*args, **kwargs):
            t0 = time.perf_counter()
            out = f(*args, **kwargs)
            raw[-1] += time.perf_counter() - t0
            return out
        return g

    ls = backend.ls
    if engine == "highway":  # the engine is highway-env's road; the TraCI layer above it is ours
        road = ls.road
        road.act, road.step = timed(road.act), timed(road.step)
    else:
        real_step = ls.simulationStep
        ls.simulationStep = timed(real_step)  # libsumo is a module: restored below
    try:
        for ego in poses:
            raw.append(0.0)
            backend.step(ego)
        n_vehicles = len(ls.vehicle.getIDList())
    finally:
        if engine != "highway":
            ls.simulationStep = real_step
        backend.close()
    return raw, n_vehicles


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--routes", default="smoke")
    ap.add_argument("--backend", default="sumo", choices=["sumo", "highway"])
    ap.add_argument("--route", default="2084", help="route id (default: 2084, a junction with an actor flow)")
    ap.add_argument("--policies", nargs="+", default=["cruise", "idm", "expert"])
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", help="also write the numbers to this file")
    args = ap.parse_args()
    entry = next(e for e in load_route_set(args.routes).routes if e.id == args.route)
    seed = episode_seed(entry.seed, args.seed)
    rows = []
    harness_stages = [k for k in STAGES if k != "policy"]
    for name in args.policies:
        times, poses = harness_pass(entry, name, args.steps, seed, args.backend)
        raw, n_veh = raw_pass(entry, poses, seed, args.backend)
        med = {k: float(np.median(v)) * 1e3 for k, v in times.items()}
        step = float(np.median(np.sum([times[k] for k in STAGES], axis=0))) * 1e3
        harness = float(np.median(np.sum([times[k] for k in harness_stages], axis=0))) * 1e3
        raw_ms = float(np.median(raw)) * 1e3
        rows.append({"policy": name, "backend": args.backend, "route": entry.id, "steps": args.steps,
                     "vehicles_at_end": n_veh, "step_ms": round(step, 4), "harness_step_ms": round(harness, 4),
                     "raw_engine_step_ms": round(raw_ms, 4), "ours_ms": round(harness - raw_ms, 4),
                     "ratio": round(harness / raw_ms, 2), **{f"{k}_ms": round(v, 4) for k, v in med.items()}})
    hdr = (f"{'policy':<8} {'step ms':>8} {'harness ms':>10} {'raw engine ms':>13} {'ours ms':>8} {'ratio':>6}  "
           + "  ".join(f"{k:>11}" for k in STAGES))
    print(f"route {entry.id} ({entry.scenario_type}) on {args.backend}, {args.steps} steps, medians per step")
    print("(harness: every stage but the policy; ours: the harness less the engine's own step)")
    print(hdr)
    for r in rows:
        print(f"{r['policy']:<8} {r['step_ms']:>8.3f} {r['harness_step_ms']:>10.3f} {r['raw_engine_step_ms']:>13.3f} "
              f"{r['ours_ms']:>8.3f} {r['ratio']:>6.1f}  " + "  ".join(f"{r[k + '_ms']:>11.3f}" for k in STAGES))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=2)


if __name__ == "__main__":
    main()
