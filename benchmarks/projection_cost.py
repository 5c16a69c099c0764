"""Cost of projecting points onto a polyline (geometry/polyline.project) with the pruned
nearest-segment search against measuring every point-segment pair, in one run: the same inputs,
the two forms interleaved, the median of each. The inputs are the expert's gap-plan case: a
smooth route at 1 m spacing and forecast samples scattered up to 10 m about it.

    python benchmarks/projection_cost.py [--repeats 30]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from caad_sim.geometry import polyline
from caad_sim.geometry.polyline import Polyline


def timed(line: Polyline, xy: np.ndarray, repeats: int) -> float:
    out = []
    for _ in range(repeats):
        t = time.perf_counter()
        line.project(xy)
        out.append(time.perf_counter() - t)
    return float(np.median(out))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=30)
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    print("| route segments | points | every pair (ms) | pruned (ms) | every pair / pruned |")
    print("|---:|---:|---:|---:|---:|")
    pruned_limit = polyline.DIRECT_PAIRS
    for m in (80, 150, 300):
        heading = np.cumsum(rng.normal(0.0, 0.05, m + 1))
        line = Polyline(np.cumsum(np.stack([np.cos(heading), np.sin(heading)], -1), axis=0))
        for n in (200, 1000, 3000):
            xy = line.points[rng.integers(0, m + 1, n)] + rng.normal(0.0, 5.0, (n, 2))
            times = {}
            for name, limit in (("direct", 10**12), ("pruned", pruned_limit)) * 2:  # interleaved
                polyline.DIRECT_PAIRS = limit
                times.setdefault(name, []).append(timed(line, xy, args.repeats))
            polyline.DIRECT_PAIRS = pruned_limit
            d, p = np.median(times["direct"]) * 1e3, np.median(times["pruned"]) * 1e3
            print(f"| {m} | {n} | {d:.3f} | {p:.3f} | {d / p:.1f} |")


if __name__ == "__main__":
    main()
