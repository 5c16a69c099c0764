"""How much traffic each scenario type puts around the ego: vehicles within 50 m, the mean over
a route driven by the expert, beside what upstream's BackgroundActivity parameters give on a
straight road with the same lanes (docs/scenarios.md, "Background traffic").

    python tools/traffic_density.py [--routes mini54] [--seed 0] [--out density.md]

One route per type (the first in the set), run in this process on SUMO."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from caad_sim.backends.sumo import SumoBackend
from caad_sim.backends.sumo.background import configured_density, vehicles_near
from caad_sim.core.observer import EpisodeObserver
from caad_sim.policies.registry import make_policy
from caad_sim.runner.episode import run_episode
from caad_sim.scenario.builder import build_scenario
from caad_sim.scenario.spec import load_route_set


class Density(EpisodeObserver):
    def __init__(self):
        self.counts = []

    def on_step(self, scene, plan, events, completion, penalty):
        self.counts.append(vehicles_near(scene))


def route_density(entry, seed: int = 0) -> float:
    """The mean number of vehicles within 50 m of the expert's ego over the route."""
    obs = Density()
    run_episode(entry, make_policy("expert"), SumoBackend(), run_seed=seed, observer=obs)
    return float(np.mean(obs.counts)) if obs.counts else 0.0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--routes", default="mini54")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", type=Path)
    args = ap.parse_args(argv)
    first = {}
    for e in load_route_set(args.routes).routes:
        first.setdefault(e.scenario_type, e)
    rows = ["| type | route | model | vehicles within 50 m | upstream's parameters |", "|---|---|---|---|---|"]
    for t in sorted(first):
        entry = first[t]
        spec = build_scenario(entry).spec
        road = spec.road
        activity = spec.background.get("activity")
        model = "activity" if activity is not None else f"flows, {spec.background.get('vehicles_per_hour', 300):g} veh/h"
        upstream = configured_density(activity or {}, int(road.get("lanes", 1)), int(road.get("opposite_lanes", 1)))
        rows.append(f"| {t} | {entry.id} | {model} | {route_density(entry, args.seed):.1f} | {upstream:.1f} |")
        print(rows[-1], file=sys.stderr)
    text = "\n".join(rows) + "\n"
    if args.out:
        args.out.write_text(text)
    else:
        print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
