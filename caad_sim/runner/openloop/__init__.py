"""`caad-sim pdms`: NAVSIM-style open-loop evaluation on logged expert drives.

1. Logs (cached, reused): the privileged expert drives every route closed loop; every 0.5 s of
   its drive is a frame: the Observation a policy would get there, and the agents' logged tracks
   (non-reactive afterwards, as NAVSIM's log replay). One compressed .npz per route (no pickles)
   and a manifest.json with their hashes.
2. Scoring: at each frame the policy plans once; its 4 s trajectory is driven on the bicycle
   model by the open-loop tracker (vehicle/tracker.py, where NAVSIM runs an LQR) for 40 steps of
   0.1 s from the logged state, and scored with NAVSIM v1.1's PDMS against the logged agents, EP
   normalised within the pair [the expert's logged next 4 s, the policy's], as NAVSIM pairs each
   agent with PDM-Closed. The expert itself is scored on its logged drive, as NAVSIM scores the
   human log.
Scores are the mean over frames, overall and per scenario type (docs/pdms.md).


The parts: `frames` (the expert's logged drives, cached as npz) and `scoring` (each frame's plan
tracked and scored, the summary, `run_pdms`)."""

from caad_sim.runner.openloop.frames import EGO_STEPS, RouteLog, ensure_logs, log_route
from caad_sim.runner.openloop.scoring import (
    default_paths,
    format_table,
    run_pdms,
    score_log,
    summarise,
    track,
    trajectory_of,
)

__all__ = ["EGO_STEPS", "RouteLog", "default_paths", "ensure_logs", "format_table", "log_route", "run_pdms", "score_log", "summarise", "track", "trajectory_of"]
