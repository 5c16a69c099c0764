"""Cost of building one Observation of layout 1 (caad-obs-2) and of layout 2 (caad-obs-3,
Observation v2) on the same scenes, in one run, with a raw SUMO step of those scenes beside them.

The ego drives the route at 6 m/s without a policy (poses set directly), the Scenes are kept,
and each builder then builds the Observation of every kept Scene, the two layouts interleaved
three times; medians per step. The raw step is the same scenes' libsumo.simulationStep().

    python benchmarks/observation_cost.py [--routes mini54] [--route 2050] [--steps 300]
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from caad_sim.backends.sumo import SumoBackend
from caad_sim.core import observation as ob
from caad_sim.core.types import EgoState
from caad_sim.scenario.builder import build_scenario
from caad_sim.scenario.spec import load_route_set


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--routes", default="mini54")
    ap.add_argument("--route", default="2050")
    ap.add_argument("--steps", type=int, default=300)
    args = ap.parse_args()
    import libsumo

    entry = next(e for e in load_route_set(args.routes).routes if e.id == args.route)
    backend = SumoBackend()
    m, route, scene = backend.reset(build_scenario(entry), 0)
    scenes, raw = [scene], []
    for _ in range(args.steps - 1):
        e = scene.ego
        scene = backend.step(EgoState(e.x + 0.6 * math.cos(e.yaw), e.y + 0.6 * math.sin(e.yaw), e.yaw, 6.0))
        scenes.append(scene)
    backend.close()
    # the raw engine step of the same scenes: reset again, the same ego poses, only SUMO's own step timed
    backend.reset(build_scenario(entry), 0)
    step = libsumo.simulationStep
    def timed_step():
        t = time.perf_counter()
        step()
        raw.append(time.perf_counter() - t)
    libsumo.simulationStep = timed_step
    try:
        for sc in scenes[1:]:
            backend.step(sc.ego)
    finally:
        libsumo.simulationStep = step
    backend.close()
    per = {ob.V1: [], ob.V2: []}
    for _ in range(3):
        for version in (ob.V1, ob.V2):
            b = ob.ObservationBuilder(m, route, version)
            times = []
            for sc in scenes:
                t = time.perf_counter()
                b.build(sc)
                times.append(time.perf_counter() - t)
            per[version].append(float(np.median(times)))
    v1, v2, r = (np.median(per[ob.V1]) * 1e3, np.median(per[ob.V2]) * 1e3, np.median(raw) * 1e3)
    print(f"route {args.route}, {len(scenes)} scenes, {len(m.lanes)} lanes, ms per step (medians)")
    print("| layout 1 | layout 2 | raw SUMO step | layout 2 / layout 1 | layout 2 / raw |")
    print("|---:|---:|---:|---:|---:|")
    print(f"| {v1:.3f} | {v2:.3f} | {r:.3f} | {v2 / v1:.2f} | {v2 / r:.1f} |")


if __name__ == "__main__":
    main()
