"""`caad-sim pdms`: NAVSIM-style open loop on logged expert drives (caad_sim/runner/openloop/)."""

import json

import numpy as np
import pytest
from procs import cli

from caad_sim.core.policy import Plan
from caad_sim.runner.openloop import EGO_STEPS, RouteLog, track, trajectory_of
from caad_sim.vehicle.bicycle import BicycleParams, BicycleState

ROUTES = ("3540", "1711")  # HardBreakRoute, ParkingCutIn: short mini54 routes with a leader and a cut-in


def test_a_plan_without_a_4s_trajectory_is_continued_at_its_last_velocity():
    temporal = np.stack([np.arange(1, 7) * 4.0, np.zeros(6)], -1)  # 8 m/s for 3 s
    traj = trajectory_of(Plan(temporal=temporal, spatial=np.zeros((10, 2))))
    assert traj.shape == (8, 2)
    np.testing.assert_allclose(traj[6:, 0], [28.0, 32.0])
    given = np.stack([np.arange(1, 9) * 1.0, np.ones(8)], -1)
    assert np.array_equal(trajectory_of(Plan(temporal=temporal, spatial=np.zeros((10, 2)), trajectory=given)), given)
    # a policy written before the typed fields put it in `extras`: it fills the field all the same
    old = Plan(temporal=temporal, spatial=np.zeros((10, 2)), extras={"trajectory": given, "mine": 1})
    assert old.trajectory is given and dict(old.extras) == {"mine": 1}
    assert np.array_equal(trajectory_of(old), given)
    modes = np.stack([given, 2 * given])  # no trajectory: the selected mode's 4 s
    assert np.array_equal(trajectory_of(Plan(temporal=temporal, spatial=np.zeros((10, 2)), modes=modes,
                                             selected_mode=1)), 2 * given)
    with pytest.raises(ValueError, match="finite"):
        trajectory_of(Plan(temporal=np.full((6, 2), np.nan), spatial=np.zeros((10, 2))))


def test_the_tracker_follows_a_steady_trajectory_a_tight_turn_and_a_stop():
    p = BicycleParams()
    traj = np.stack([np.arange(9) * 5.0, np.zeros(9)], -1)  # 10 m/s straight on, from the start
    x, y, yaw, v, a, lat = track(traj, BicycleState(0.0, 0.0, 0.0, 10.0, 0.0, 0.0), p)
    assert len(x) == EGO_STEPS + 1
    assert abs(x[-1] - 40.0) < 1.0 and np.abs(y).max() < 0.05
    assert np.abs(v - 10.0).max() < 0.5
    # a right turn of 12 m radius at 6 m/s (a junction corner): no corner cut
    ang = -np.arange(9) * 0.5 * 6.0 / 12.0
    arc = np.stack([12.0 * np.sin(-ang), -12.0 + 12.0 * np.cos(ang)], -1)
    x, y, *_ = track(arc, BicycleState(0.0, 0.0, 0.0, 6.0, 0.0, 0.0), p)
    radius = np.hypot(x, y + 12.0)
    assert np.abs(radius - 12.0).max() < 0.5
    # a stop 12 m ahead from 8 m/s (8/3 m/s^2 for 3 s): ends near the stop, not past it
    t = np.minimum(np.arange(9) * 0.5, 3.0)
    stop = np.stack([8.0 * t - 4.0 / 3.0 * t * t, np.zeros(9)], -1)
    x, _, _, v, *_ = track(stop, BicycleState(0.0, 0.0, 0.0, 8.0, 0.0, 0.0), p)
    assert x[-1] < 12.5 and v[-1] < 0.5


@pytest.mark.slow
@pytest.mark.engine
def test_pdms_logs_once_scores_expert_above_cruise_and_repeats_to_the_byte(tmp_path):
    frames = tmp_path / "frames"
    runs = {}
    for policy in ("expert", "cruise", "expert"):
        out = tmp_path / f"{policy}_{len(runs)}"
        r = cli("pdms", "--routes", "mini54", "--route-ids", *ROUTES, "--policy", policy, "--frames", frames,
                "--out", out, "--jobs", "2", "--quiet")
        assert r.returncode == 0, r.stderr
        runs[len(runs)] = json.loads((out / "pdms.json").read_text())
        if len(runs) == 1:  # the frames of the first call, as they must stay
            logged = {p.name: p.read_bytes() for p in sorted(frames.iterdir())}
    assert set(logged) == {"manifest.json", *(f"{r}.npz" for r in ROUTES)}
    assert {p.name: p.read_bytes() for p in sorted(frames.iterdir())} == logged  # reused, not logged again
    expert, cruise, again = runs[0], runs[1], runs[2]
    assert expert["overall"]["frames"] == cruise["overall"]["frames"] > 40
    # cruise ignores the braking leader and the cut-in: it collides and keeps no time to collision
    assert expert["overall"]["score"] > cruise["overall"]["score"] + 0.2
    assert expert["overall"]["nc"] > cruise["overall"]["nc"] and expert["overall"]["ttc"] > cruise["overall"]["ttc"]
    drop = lambda d: {k: v for k, v in d.items() if k != "wall_s"}  # noqa: E731
    assert drop(expert) == drop(again)
    # a frames folder of another route set is refused, naming the file
    other = cli("pdms", "--routes", "bench220", "--route-ids", ROUTES[0], "--policy", "cruise", "--frames", frames,
                "--out", tmp_path / "other", "--quiet")
    assert other.returncode == 2 and "manifest.json" in other.stderr and "route_set" in other.stderr


@pytest.mark.slow
@pytest.mark.engine
def test_logged_agents_are_absent_where_the_log_does_not_have_them(tmp_path):
    r = cli("pdms", "--routes", "mini54", "--route-ids", ROUTES[1], "--policy", "cruise", "--frames", tmp_path,
            "--out", tmp_path / "out", "--jobs", "1", "--quiet")
    assert r.returncode == 0, r.stderr
    log = RouteLog.load(tmp_path / f"{ROUTES[1]}.npz")
    seen_absent = False
    for i in range(len(log.steps)):
        a = log.agents(i)
        assert a.x.shape[1] == 51 and a.present.shape == a.x.shape
        assert a.present.any(axis=1).all()  # only agents logged in the frame's 5 s
        t0 = int(log.steps[i])
        track_present = log.arrays["agent_present"][:, t0 : t0 + 51]
        assert a.present.sum() == track_present.sum()
        seen_absent |= not a.present.all()
    assert seen_absent  # some agent enters or leaves during some frame's 5 s
