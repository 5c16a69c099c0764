"""The top-down pictures of docs/scenarios.md, drawn from a real episode."""

import pytest

from caad_sim.backends.sumo import SumoBackend
from caad_sim.policies.registry import make_policy
from caad_sim.runner.episode import run_episode
from caad_sim.scenario.spec import load_route_set
from caad_sim.viz.topdown import TrackRecorder, draw

pytestmark = pytest.mark.engine  # tiers: docs/testing.md


def test_picture_holds_each_step_and_each_event_once(tmp_path):
    entry = next(e for e in load_route_set("mini54").routes if e.id == "1711")  # ParkingCutIn
    rec = TrackRecorder()
    res = run_episode(entry, make_policy("cruise"), SumoBackend(), observer=rec)
    assert len(rec.ego) == len(res.metric_info)  # one point per scored Scene
    assert len(rec.marks) == len(set(rec.marks))
    assert any("collisions_vehicle" in m[3] for m in rec.marks)  # cruise hits the car pulling out
    out = tmp_path / "p.png"
    draw(rec, out, title="t")
    assert out.stat().st_size > 10_000
