"""`collect`, `train`, `pdms` and `--executor ray` with `run`'s guarantees: SIGTERM stops them at
once with one line and no process left, two writers on one folder are refused, a killed trainer
leaves nothing loadable, and policy code that exits, hangs or returns junk in `pdms` costs its
route, not the command. Real CLI processes on real routes."""

import hashlib
import json
import os
import signal
import sys

import pytest
import yaml
from procs import alive, children, cli, one_error_line, start, wait_for

from caad_sim.paths import data_dir

pytestmark = [pytest.mark.slow, pytest.mark.engine,
              pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc for the process tree")]

TRAIN_IDS = ["train_HardBreakRoute_0", "train_Accident_3", "train_HardBreakRoute_1"]


def train_routes(tmp_path, ids=TRAIN_IDS):
    doc = yaml.safe_load((data_dir("routes") / "train.yaml").read_text())
    chosen = [r for r in doc["routes"] if r["id"] in ids]
    f = tmp_path / "routes.yaml"
    f.write_text(yaml.safe_dump({"name": "train-subset", "routes": chosen}))
    return f


def manifest(out):
    p = out / "manifest.json"
    return json.loads(p.read_text()) if p.exists() else {"routes": {}}


def test_collect_stops_on_sigterm_keeps_what_it_finished_refuses_a_second_writer_and_resumes(tmp_path):
    routes, out = train_routes(tmp_path), tmp_path / "data"
    proc = start("collect", "--routes", routes, "--out", out, "--jobs", "1", "--quiet")
    try:
        assert wait_for(lambda: len(manifest(out)["routes"]) >= 1, 120)
        second = cli("collect", "--routes", routes, "--out", out, "--jobs", "1", "--quiet", "--resume")
        assert second.returncode == 2 and "no other run is writing" in one_error_line(second.stderr)
        kids = children(proc.pid)
        os.kill(proc.pid, signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 143 and "terminated" in one_error_line(err) and "--resume" in err
    assert wait_for(lambda: not any(alive(k) for k in kids), 10)
    done = manifest(out)["routes"]
    assert len(done) < len(TRAIN_IDS)  # it stopped: the queued routes did not run on
    assert sorted(p.stem for p in out.glob("*.parquet")) == sorted(done)  # every file it wrote, recorded
    p = cli("collect", "--routes", routes, "--out", out, "--jobs", "1", "--quiet", "--resume")
    assert p.returncode == 0, p.stderr
    m = manifest(out)
    assert sorted(m["routes"]) == sorted(TRAIN_IDS)
    for info in m["routes"].values():
        assert hashlib.sha256((out / info["file"]).read_bytes()).hexdigest() == info["sha256"]


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("data")
    out = tmp / "data"
    p = cli("collect", "--routes", train_routes(tmp, TRAIN_IDS[:1]), "--out", out, "--jobs", "1", "--quiet")
    assert p.returncode == 0, p.stderr
    return out


def test_train_holds_its_folder_and_a_killed_trainer_leaves_nothing_loadable(tmp_path, data):
    from caad_sim.model.checkpoint import load

    out = tmp_path / "ckpt"
    proc = start("train", "--data", data, "--config", "tiny", "--epochs", "500", "--out", out, "--quiet")
    try:
        assert wait_for(lambda: (out / ".lock").exists(), 60)
        second = cli("train", "--data", data, "--config", "tiny", "--epochs", "1", "--out", out, "--quiet")
        assert second.returncode == 2 and "no other run is writing" in one_error_line(second.stderr)
        os.kill(proc.pid, signal.SIGKILL)
        proc.communicate(timeout=30)
    finally:
        proc.kill()
    assert not (out / "config.json").exists() and not (out / "model.safetensors").exists()
    p = cli("train", "--data", data, "--config", "tiny", "--epochs", "1", "--out", out, "--quiet")
    assert p.returncode == 0, p.stderr
    load(out)  # whole and loadable
    assert not list(tmp_path.glob(".ckpt.*"))  # the staging folder is gone


@pytest.mark.parametrize(("factory", "extra", "words"), [("hard_exiter", [], "died (exit status 3)"),
                                                   ("sleeper", ["--route-timeout", "5"], "wall-clock limit"),
                                                   ("not_a_plan", [], "not a Plan or a Control")])
def test_pdms_charges_a_policy_that_exits_hangs_or_returns_junk_to_its_route(tmp_path, factory, extra, words):
    frames = tmp_path / "frames"
    args = ["pdms", "--routes", "smoke", "--route-ids", "3540", "2416", "--jobs", "2", "--frames", frames, "--quiet"]
    p = cli(*args, "--policy", f"hostile_policies:{factory}", "--out", tmp_path / "pdms", *extra,
            CAAD_SIM_HOSTILE_ROUTE="3540")
    assert p.returncode == 0, p.stderr
    per_route = {r["route_id"]: r for r in json.loads((tmp_path / "pdms" / "pdms.json").read_text())["per_route"]}
    assert words in per_route["3540"]["failure"] and set(per_route["3540"]["score"]) == {0.0}
    assert "failure" not in per_route["2416"]


def test_ray_on_sigterm_ends_with_one_line_and_143(tmp_path):
    pytest.importorskip("ray")
    proc = start("run", "--routes", "smoke", "--route-ids", "2273", "3540", "2373", "2416", "--policy",
                 "hostile_policies:sleeper", "--jobs", "2", "--executor", "ray", "--out", tmp_path / "res",
                 "--route-timeout", "0", "--quiet", CAAD_SIM_HOSTILE_ROUTE="2373")
    try:
        assert wait_for(lambda: (tmp_path / "res" / "checkpoint.json").exists(), 120)
        os.kill(proc.pid, signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 143, err
    # Ray's first start on a machine prints where it saved its new cluster token (its own C++ log
    # line, once per home directory); caad-sim's own output is one line.
    err = "\n".join(ln for ln in err.splitlines() if "authentication token" not in ln)
    assert "terminated" in one_error_line(err)
