"""Throughput of the batched PDM scorer on one core, and its ratio over the plain shapely scorer
of the tests, measured in one run on the same random scenes (tests/pdms_reference.py: a
crossroads, 41 states of 0.1 s, 32 agents with 51 logged states). The batched time is the best
of --repeats calls (this machine is shared); the reference scores --reference-trajectories of
the same scene once. Both give the same scores (tests/test_pdms.py checks it).

    python benchmarks/pdms_throughput.py [--trajectories 4096] [--agents 32] [--seeds 3]
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):  # one core, before numpy loads
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from pdms_reference import ReferenceScorer, random_scene  # noqa: E402

from caad_sim.metrics.pdms import EgoTrajectories, PDMMap, PDMParams, caad_reward, pdm_score  # noqa: E402


def head(ego: EgoTrajectories, n: int) -> EgoTrajectories:
    return EgoTrajectories(ego.x[:n], ego.y[:n], ego.yaw[:n], ego.speed[:n], ego.accel_lon[:n])


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--trajectories", type=int, default=4096)
    p.add_argument("--agents", type=int, default=32)
    p.add_argument("--seeds", type=int, default=3, help="random scenes, each timed on its own")
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--reference-trajectories", type=int, default=32)
    p.add_argument("--out", type=Path, help="also write the numbers as JSON here")
    args = p.parse_args(argv)
    params = PDMParams()
    rows = []
    for seed in range(args.seeds):
        parts, ego, agents = random_scene(np.random.default_rng(seed), args.trajectories, args.agents)
        t = time.perf_counter()
        m = PDMMap.from_polygons(*parts)
        build = time.perf_counter() - t
        times = {}
        for name, fn in (("pdms", pdm_score), ("caad_reward", caad_reward)):
            best = np.inf
            for _ in range(args.repeats):
                t = time.perf_counter()
                fn(ego, agents, m, params)
                best = min(best, time.perf_counter() - t)
            times[name] = best
        n_ref = min(args.reference_trajectories, args.trajectories)
        t = time.perf_counter()
        ReferenceScorer(*parts, params).score(head(ego, n_ref), agents)
        ref = time.perf_counter() - t
        rows.append({"seed": seed, "map_build_s": build, "pdms_traj_per_s": args.trajectories / times["pdms"],
                     "caad_reward_traj_per_s": args.trajectories / times["caad_reward"],
                     "reference_traj_per_s": n_ref / ref})
    print(f"{args.trajectories} trajectories x 41 states, {args.agents} agents, one core; best of {args.repeats}\n")
    print("| scene seed | map grid (s) | PDMS (traj/s) | CaAD reward (traj/s) | shapely reference (traj/s) | ratio |")
    print("|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        print(f"| {r['seed']} | {r['map_build_s']:.3f} | {r['pdms_traj_per_s']:,.0f} | {r['caad_reward_traj_per_s']:,.0f} "
              f"| {r['reference_traj_per_s']:.1f} | {r['pdms_traj_per_s'] / r['reference_traj_per_s']:,.0f} |")
    if args.out:
        args.out.write_text(json.dumps(rows, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
