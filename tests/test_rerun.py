"""Rerun recordings read back: one per route, every step, every event at its step, the very speeds
of metric_info.json; complete after a policy crash and after a killed run; replay's screenshot."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import rerun as rr
from recordings import column, rows

from caad_sim.backends.sumo import SumoBackend
from caad_sim.cli.main import main
from caad_sim.metrics import events as ev
from caad_sim.metrics.record import route_id_of
from caad_sim.runner.episode import run_episode
from caad_sim.runner.executor import run_routes
from caad_sim.scenario.spec import load_route_set
from caad_sim.viz.recorder import RERUN, RerunRecorder, rrd_name
from caad_sim.viz.replay import vulkan_driver

pytestmark = pytest.mark.engine  # tiers: docs/testing.md

SMOKE = load_route_set("smoke")
ROUTES = ["1773", "2084", "2416"]  # cruise collides, runs a red light, ...


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    out = tmp_path_factory.mktemp("rerun") / "res"
    run_routes(SMOKE, "cruise", str(out), jobs=2, progress=False, rerun=RERUN, route_ids=ROUTES)
    ckpt = json.loads((out / "checkpoint.json").read_text())["_checkpoint"]["records"]
    return out, {route_id_of(r["route_id"]): r for r in ckpt}


def test_one_complete_recording_per_route(recorded):
    out, recs = recorded
    assert sorted(p.name for p in out.glob("RouteScenario_*.rrd")) == sorted(rrd_name(r) for r in ROUTES)
    assert (out / "summary.rrd").is_file()  # the run's scores, written once every route has finished
    assert not list(out.glob("*.part"))
    for r in ROUTES:
        (entry,) = rr.chunk.RrdReader(out / rrd_name(r)).recordings()
        assert entry.recording_id == f"RouteScenario_{r}_rep0"  # its record's name: repetitions stay apart


@pytest.mark.parametrize("route", ROUTES)
def test_ego_rows_and_speeds_match_metric_info(recorded, route):
    out, recs = recorded
    metric = json.loads((out / recs[route]["save_name"] / "metric_info.json").read_text())
    path = out / rrd_name(route)
    ego = rows(path, "/world/ego")
    steps = sorted(column(ego, "step"))
    assert steps == list(range(len(metric)))
    speed = rows(path, "/metrics/speed")
    by_step = dict(zip(column(speed, "step"), column(speed, "Scalars:scalars")))
    assert [by_step[s] for s in range(len(metric))] == [metric[str(s)]["speed"] for s in range(len(metric))]
    assert len(rows(path, "/world/plan/temporal")) and len(rows(path, "/world/agents"))


@pytest.mark.parametrize("route", ROUTES)
def test_every_event_is_logged_at_its_step(recorded, route):
    out, recs = recorded
    info = json.loads((out / recs[route]["save_name"] / "route_info.json").read_text())
    logged = rows(out / rrd_name(route), "/events")
    got = sorted(zip(column(logged, "step"), column(logged, "TextLog:text")))
    want = sorted((e["step"], f"[{e['key']}] {e['message']}") for e in info["events"])
    assert got == want
    # the checkpoint's infractions are those WARN lines
    infractions = sorted(m for k, msgs in recs[route]["infractions"].items() for m in msgs)
    warned = sorted(t.split("] ", 1)[1] for t, lv in zip(column(logged, "TextLog:text"), column(logged, "TextLog:level"))
                    if lv == "WARN")
    assert warned == infractions
    assert any(infractions for r in recs.values() for infractions in r["infractions"].values())


class CrashingPolicy:
    name, privileged = "crashing", False

    def reset(self, episode):
        self.n = 0

    def act(self, obs, world=None):
        from caad_sim.core.policy import Plan

        self.n += 1
        if self.n > 30:
            raise RuntimeError("checkpoint exploded")
        return Plan(np.outer(np.arange(1, 7), [2.0, 0.0]), np.outer(np.arange(1, 11), [2.0, 0.0]))


def test_recording_is_complete_when_the_policy_crashes(tmp_path):
    path = tmp_path / "crash.rrd"
    res = run_episode(SMOKE.routes[0], CrashingPolicy(), SumoBackend(), observer=RerunRecorder(path))
    assert res.failure == ev.AGENT_CRASHED
    assert sorted(column(rows(path, "/world/ego"), "step")) == list(range(31))  # store() needs the footer
    texts = column(rows(path, "/events"), "TextLog:text")
    assert any(t.startswith(f"[failure] {ev.AGENT_CRASHED}") and "checkpoint exploded" in t for t in texts)


def test_killed_run_keeps_finished_recordings_and_resumes(tmp_path):
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "caad_sim.cli.main", "run", "--routes", "smoke", "--policy", "cruise", "--route-ids",
           *ROUTES, "--out", str(out), "--jobs", "1", "--quiet", "--rerun"]
    proc = subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 300
    try:
        while time.time() < deadline and len(list(out.glob("RouteScenario_*.rrd"))) < 1:
            time.sleep(0.05)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    done = list(out.glob("RouteScenario_*.rrd"))
    assert len(done) >= 1 and not (out / "summary.rrd").exists()
    for p in done:  # a finished route's file has its footer
        assert len(rows(p, "/world/ego")) > 0
    rc = subprocess.run(cmd + ["--resume"], capture_output=True, text=True)
    assert rc.returncode == 0, rc.stderr
    assert sorted(p.name for p in out.glob("RouteScenario_*.rrd")) == sorted(rrd_name(r) for r in ROUTES)
    assert (out / "summary.rrd").is_file()  # the run's scores, written once every route has finished
    assert not list(out.glob("*.part"))


def _infraction_route(recs) -> str:
    return next(r for r in ROUTES if any(recs[r]["infractions"].values()))


@pytest.mark.skipif(vulkan_driver() is None, reason="no Vulkan driver: the viewer cannot render (apt install "
                    "mesa-vulkan-drivers libvulkan1; .ci/run installs them)")
def test_replay_screenshot_renders_the_first_infraction(recorded, tmp_path, capsys):
    out, recs = recorded
    png = tmp_path / "shot.png"
    rc = main(["replay", str(out), "--route", _infraction_route(recs), "--screenshot", str(png), "--step", "12"])
    assert rc == 0
    from PIL import Image

    img = Image.open(png)
    assert img.size[0] >= 1600 and img.size[1] >= 900
    assert "step 12" in capsys.readouterr().err
    assert np.asarray(img.convert("L")).std() > 5  # a drawn frame, not a blank one


def test_replay_screenshot_without_a_driver_falls_back_to_the_topdown_frame(recorded, tmp_path, capsys, monkeypatch):
    """On a machine with no Vulkan driver the screenshot is drawn by the top-down renderer, said in
    one line; asking for the viewer there says which packages it needs, exits 2 and writes nothing."""
    import caad_sim.viz.replay as replay

    monkeypatch.setattr(replay, "vulkan_driver", lambda: None)
    out, recs = recorded
    png = tmp_path / "shot.png"
    assert main(["replay", str(out), "--route", _infraction_route(recs), "--screenshot", str(png)]) == 0
    err = capsys.readouterr().err
    assert "top-down renderer" in err and len(err.strip().splitlines()) == 1
    from PIL import Image

    assert Image.open(png).size == (1280, 720)
    png.unlink()
    assert main(["replay", str(out), "--route", _infraction_route(recs), "--screenshot", str(png),
                 "--renderer", "rerun"]) == 2
    err = capsys.readouterr().err
    assert not png.exists()
    assert "--screenshot" in err and "mesa-vulkan-drivers" in err and len(err.strip().splitlines()) == 1


def test_screenshot_without_a_route_takes_the_first_route_with_an_infraction(recorded, tmp_path, capsys):
    out, recs = recorded
    png = tmp_path / "first.png"
    assert main(["replay", str(out), "--screenshot", str(png), "--renderer", "topdown"]) == 0
    serious = [r for r in ROUTES if any(v for k, v in recs[r]["infractions"].items() if k != "min_speed_infractions")]
    assert rrd_name(serious[0]) in capsys.readouterr().err and png.is_file()


def test_recording_read_back_as_frames_matches_metric_info(recorded):
    """The top-down frames come from the recording: one per step, the ego where metric_info.json
    has it, every infraction at its step; the ego is drawn in its colour at the centre."""
    from caad_sim.viz.frames import KIND_COLOURS, FrameRenderer, read_recording

    out, recs = recorded
    route = _infraction_route(recs)
    layer, frames = read_recording(out / rrd_name(route))
    metric = json.loads((out / recs[route]["save_name"] / "metric_info.json").read_text())
    assert [f.step for f in frames] == list(range(len(metric)))
    got = np.array([f.ego[0, :2] for f in frames])
    want = np.array([metric[str(s)]["location"][:2] for s in range(len(metric))])
    assert np.abs(got - want).max() < 1e-3 and layer.lanes and len(layer.route) > 1
    warned = sorted(m for f in frames for m in f.events)
    infractions = sorted(f"[{k}] {m}" for k, msgs in recs[route]["infractions"].items() if k != "min_speed_infractions"
                         for m in msgs)
    assert warned == infractions
    img = FrameRenderer(layer, (320, 320)).render(frames[len(frames) // 2])
    assert img.shape == (320, 320, 3)
    assert np.abs(img[158:162, 158:162].astype(int) - KIND_COLOURS["ego"]).max() < 40


def test_replay_video_has_a_frame_per_picked_step(recorded, tmp_path, capsys):
    import imageio_ffmpeg

    out, recs = recorded
    route = _infraction_route(recs)
    mp4 = tmp_path / "route.mp4"
    assert main(["replay", str(out), "--route", route, "--video", str(mp4), "--every", "5", "--quiet"]) == 0
    steps = len(json.loads((out / recs[route]["save_name"] / "metric_info.json").read_text()))
    reader = imageio_ffmpeg.read_frames(str(mp4))
    meta = next(reader)
    assert meta["size"] == (640, 640) and meta["fps"] == 10
    assert sum(1 for _ in reader) == -(-steps // 5)
    assert not list(tmp_path.glob(".*"))  # written beside its name and renamed: no leftover
    assert main(["replay", str(out), "--route", route, "--video", str(tmp_path / "route.avi")]) == 2
    assert "'--video'" in capsys.readouterr().err and not (tmp_path / "route.avi").exists()


def test_replay_errors_name_the_folder_and_field(recorded, tmp_path, capsys):
    out, _ = recorded
    assert main(["replay", str(out), "--route", "424242"]) == 2
    assert "'--route'" in capsys.readouterr().err
    assert main(["replay", str(tmp_path)]) == 2
    assert "RouteScenario_<id>_rep<k>.rrd" in capsys.readouterr().err
    assert main(["replay", str(out), "--screenshot", str(tmp_path / "x.png"), "--size", "12xfoo"]) == 2
    assert "'--size'" in capsys.readouterr().err
    assert not Path(tmp_path / "x.png").exists()
