"""NAVSIM v1.1's PDM Score and CaAD's continuous training reward, batched over trajectories and time.

One call scores B ego trajectories (41 states at 10 Hz: t0 and 4 s) against the agents' futures
and the map:

- PDMS v1.1 (`pdm_score`): NC (0 / 0.5 / 1 with nuPlan's at-fault rules) and DAC multiply
  `(5·TTC + 5·EP + 2·C) / 12`; DDC is computed and reported with weight 0, as in v1.1.
- CaAD's reward (`caad_reward`, the paper's appendix A): the same decomposition with NC binary,
  DAC the fraction of steps in the drivable area, DD linear between 2 and 6 m of oncoming
  progress (a multiplier), TTC the first infraction step over the horizon and comfort
  min_k exp(-Δ_k / α_k).

Exactness and speed come from two accelerators that change no result: the collisions go through
an axis-aligned broad phase per chunk of steps before the exact separating-axis test of the boxes,
and the point-in-polygon questions (lanes, drivable area, intersections) through a grid classified
once per map, which sends to shapely only the points in cells that a polygon's boundary crosses.
docs/pdms.md lists where this follows NAVSIM's code and the few places it decides otherwise.

The parts: `base` (inputs, constants, result), `map`, `collisions`, `comfort`, `score`.
"""

from caad_sim.metrics.pdms.base import AgentFutures, Areas, EgoTrajectories, PDMParams, PDMResult
from caad_sim.metrics.pdms.map import PDMMap, PolygonSet, ego_areas, lane_polygon, map_parts
from caad_sim.metrics.pdms.score import caad_reward, pdm_score

__all__ = ["AgentFutures", "Areas", "EgoTrajectories", "PDMMap", "PDMParams", "PDMResult", "PolygonSet", "caad_reward",
           "ego_areas", "lane_polygon", "map_parts", "pdm_score"]
