"""The fixed costs of a run and of a route, measured in one run on this machine.

What a command pays before its first route and what each route pays before its first step:
a process's imports (each in a fresh interpreter, the median of three), the road network
(netconvert into an empty cache, then read from the cache), the engine's start and warm-up
with the scenario's actors (`backend.reset`), the first Observation against a later one, and
the CaAD checkpoint's load and trace against the worker's cache. Each is also given in harness
steps of the same route (the median step of `cruise` on it, measured here), the unit a route's
run is made of.

    python benchmarks/fixed_costs.py [--route 2084]
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np
from model_cost import median_ms  # this folder is on the path when the script runs

IMPORTS = {
    "the CLI (caad_sim.cli.main)": "import caad_sim.cli.main",
    "a worker's modules (runner, episode)": "import caad_sim.runner.executor, caad_sim.runner.episode",
    "scipy.optimize (the tracker's first steer)": "import scipy.optimize",
    "scipy.signal (a run's summary: Comfortness)": "import scipy.signal",
    "torch (a worker of caad without a current plan.onnx)": "import torch",
    "onnxruntime (a worker of caad with one)": "import onnxruntime",
    # the shipped checkpoint in a fresh process: the ONNX Runtime path never imports torch
    "a caad policy, fresh process (shipped plan.onnx)": "from caad_sim.model.policy import CaADPolicy; CaADPolicy()",
}


def import_ms(stmt: str, n: int = 3) -> float:
    code = f"import time; t = time.perf_counter(); {stmt}; print(time.perf_counter() - t)"
    return float(np.median([float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                                 check=True).stdout) for _ in range(n)])) * 1e3


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--routes", default="smoke")
    ap.add_argument("--route", default="2084")
    args = ap.parse_args()
    rows = [(name, import_ms(stmt)) for name, stmt in IMPORTS.items()]
    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "caad_sim", "--help"], capture_output=True, check=True)
    rows.insert(0, ("`caad-sim --help`, the whole process", (time.perf_counter() - t) * 1e3))

    os.environ["CAAD_SIM_CACHE"] = tempfile.mkdtemp(prefix="caad-fixed-")  # an empty network cache
    from caad_sim.backends.registry import make_backend
    from caad_sim.backends.sumo.netgen import build_network
    from caad_sim.core.observation import ObservationBuilder
    from caad_sim.core.policy import EpisodeInfo
    from caad_sim.model import policy as caad_policy
    from caad_sim.policies.registry import make_policy
    from caad_sim.runner.episode import Episode, episode_seed
    from caad_sim.scenario.builder import build_scenario
    from caad_sim.scenario.spec import load_route_set

    entry = next(e for e in load_route_set(args.routes).routes if e.id == args.route)
    scenario = build_scenario(entry)
    t = time.perf_counter()
    build_network(scenario.layout)
    rows.append(("road network, netconvert (empty cache)", (time.perf_counter() - t) * 1e3))
    rows.append(("road network, from the cache", median_ms(lambda: build_network(scenario.layout), 5, warm=0)))
    backend = make_backend("sumo")
    seed = episode_seed(entry.seed, 0)
    rows.append(("engine start, warm-up and actors (`reset`), the process's first", median_ms(
        lambda: backend.reset(scenario, seed), 1, warm=0)))  # the network is read once per process (load_network)
    rows.append(("the same, a later route on that network", median_ms(lambda: backend.reset(scenario, seed), 5, warm=0)))
    map_data, route, scene = backend.reset(scenario, seed)
    first = median_ms(lambda: ObservationBuilder(map_data, route).build(scene), 5, warm=0)
    builder = ObservationBuilder(map_data, route)
    builder.build(scene)
    rows.append(("first Observation (builder and one build)", first))
    rows.append(("a later Observation", median_ms(lambda: builder.build(scene), 50, warm=0)))
    backend.close()

    ep = Episode(entry, make_backend("sumo"))
    obs = ep.start()
    import torch  # noqa: F401  (its import is a row above)

    caad_policy._LOADED.clear()  # as in a fresh worker: no checkpoint loaded yet
    rows.append(("CaAD checkpoint: open plan.onnx, first act", median_ms(lambda: make_policy("caad").act(obs), 1, warm=0)))
    rows.append(("CaAD: a route's policy and first act from the worker's cache",
                 median_ms(lambda: make_policy("caad").act(obs), 5, warm=0)))
    with tempfile.TemporaryDirectory() as tmp:  # the same weights without their export: loaded and traced
        for name in ("config.json", "model.safetensors"):
            shutil.copy(caad_policy.shipped_checkpoint() / name, tmp)
        rows.append(("CaAD checkpoint without plan.onnx: load, trace, first act",
                     median_ms(lambda: make_policy("caad", checkpoint=tmp).act(obs), 1, warm=0)))
    ep.backend.close()

    # the unit: one harness step of this route with cruise, the route driven for 200 steps
    cruise = make_policy("cruise")
    ep = Episode(entry, make_backend("sumo"))
    obs = ep.start()
    cruise.reset(EpisodeInfo(entry.id, entry.scenario_type, ep.seed))
    steps = []
    for _ in range(200):
        if ep.done:
            break
        t = time.perf_counter()
        obs = ep.advance(cruise.act(obs))
        steps.append(time.perf_counter() - t)
    ep.backend.close()
    step_ms = float(np.median(steps)) * 1e3
    print(f"route {entry.id} ({entry.scenario_type}); one harness step with cruise: {step_ms:.3f} ms\n")
    print("| what | ms | harness steps |\n|---|---:|---:|")
    for name, ms in rows:
        print(f"| {name} | {ms:.1f} | {ms / step_ms:.0f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
