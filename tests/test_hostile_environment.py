"""A hostile environment and careless arguments: an unusable or damaged network cache, a route file
edited under a resumed run, special files given as route sets, limits past what the OS can hold, a
full disk, a folder where a file goes, a policy that moves its working folder or raises 50 MiB of
text. Each is one line and exit 2 (nothing lost), or that route's failure, never a traceback."""

import json
import os
import resource
import subprocess
import sys
import threading
from pathlib import Path

import pytest
import yaml
from procs import cli, env, one_error_line

from caad_sim.cli.main import main
from caad_sim.core.errors import SpecError

pytestmark = [pytest.mark.slow, pytest.mark.engine]  # CLI processes and real routes; tiers: docs/testing.md

ROUTE = "2416"


def run_args(out, *extra):
    return ["run", "--routes", "smoke", "--route-ids", ROUTE, "--policy", "idm", "--out", str(out), "--quiet",
            "--jobs", "1", *map(str, extra)]


def refused(capsys, argv) -> str:
    rc = main(argv)
    err = capsys.readouterr().err
    assert rc == 2, err
    return one_error_line(err)


@pytest.mark.parametrize(("var", "value"), [("CAAD_SIM_CACHE", "/etc/passwd"), ("XDG_CACHE_HOME", "/proc/x")])
def test_an_unusable_cache_folder_is_bad_input_not_a_crash_of_every_route(tmp_path, capsys, monkeypatch, var, value):
    monkeypatch.delenv("CAAD_SIM_CACHE", raising=False)
    monkeypatch.setenv(var, value)
    line = refused(capsys, run_args(tmp_path / "res"))
    assert var in line
    assert not (tmp_path / "res" / "checkpoint.json").exists()


def test_a_damaged_cached_network_is_converted_again(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("CAAD_SIM_CACHE", str(tmp_path / "cache"))
    assert main(run_args(tmp_path / "a")) == 0
    nets = sorted((tmp_path / "cache" / "nets").glob("*.net.xml"))
    assert nets
    good = {p: p.read_bytes() for p in nets}
    for p in nets:  # truncated, as a full disk or a killed copy leaves it
        p.write_bytes(good[p][: len(good[p]) // 3])
    assert main(run_args(tmp_path / "b")) == 0, capsys.readouterr().err
    for p in nets:  # whole again (netconvert stamps its header with the time, so not the same bytes)
        assert len(p.read_bytes()) > len(good[p]) // 2 and p.read_bytes().rstrip().endswith(b"</net>")
    a = json.loads((tmp_path / "a" / "checkpoint.json").read_text())["_checkpoint"]["records"][0]
    b = json.loads((tmp_path / "b" / "checkpoint.json").read_text())["_checkpoint"]["records"][0]
    assert a["scores"] == b["scores"] and a["status"] == b["status"]


def test_resume_refuses_a_route_file_edited_under_the_same_name_and_ids(tmp_path, capsys):
    doc = {"name": "mine", "routes": [{"id": "1773", "scenario_type": "ParkedObstacle", "town": "Town12",
                                        "weather_id": 25, "length_m": 134.0, "turn_deg": 0.0, "trigger_at_m": 10.0,
                                        "params": {"direction": "right", "distance": "40", "speed": "43"},
                                        "seed": 1773}]}
    f = tmp_path / "mine.yaml"
    f.write_text(yaml.safe_dump(doc))
    out = tmp_path / "res"
    argv = ["run", "--routes", str(f), "--policy", "idm", "--out", str(out), "--quiet", "--jobs", "1"]
    assert main(argv) == 0
    assert main([*argv, "--resume"]) == 0
    doc["routes"][0]["length_m"] = 200.0
    f.write_text(yaml.safe_dump(doc))
    capsys.readouterr()
    assert "routes_sha256" in refused(capsys, [*argv, "--resume"])


@pytest.mark.parametrize("special", ["/dev/zero", "fifo"])
def test_a_device_or_a_pipe_as_route_file_is_refused_at_once(tmp_path, capsys, special):
    path = special
    if special == "fifo":
        path = str(tmp_path / "routes.yaml")
        os.mkfifo(path)
    done = []
    t = threading.Thread(target=lambda: done.append(main(["run", "--routes", path, "--out", str(tmp_path / "r"),
                                                          "--quiet"])), daemon=True)
    t.start()
    t.join(30)
    assert done == [2]
    assert "regular" in one_error_line(capsys.readouterr().err)


@pytest.mark.parametrize("argv", [
    ["run", "--routes", "smoke", "--route-timeout", "3e6"],
    ["run", "--routes", "smoke", "--reps", "1000000000"],
    ["collect", "--routes", "train", "--out", "x", "--stride", "0"],
    ["collect", "--routes", "train", "--out", "x", "--max-steps", "0"],
    ["train", "--data", "x", "--out", "y", "--epochs", "0"],
    ["train", "--stage", "rl", "--data", "x", "--init", "z", "--out", "y", "--steps", "-1"],
])
def test_counts_and_limits_out_of_range_are_usage_errors(capsys, argv):
    with pytest.raises(SystemExit) as e:
        main(argv)
    assert e.value.code == 2
    err = capsys.readouterr().err
    assert "expected a" in err and "Traceback" not in err


def _fsize_limit():
    resource.setrlimit(resource.RLIMIT_FSIZE, (32768, 32768))


def test_a_file_size_limit_is_one_line_and_leaves_valid_results(tmp_path):
    cache = env(CAAD_SIM_CACHE=tmp_path / "cache")
    assert subprocess.run([sys.executable, "-m", "caad_sim", *run_args(tmp_path / "warm")], env=cache,
                          capture_output=True, timeout=300).returncode == 0  # the network is cached: SUMO writes none
    out = tmp_path / "res"
    p = subprocess.run([sys.executable, "-m", "caad_sim", *run_args(out)], capture_output=True, text=True, env=cache,
                       preexec_fn=_fsize_limit, timeout=300)
    assert p.returncode == 2, p.stderr
    assert "File too large" in one_error_line(p.stderr)
    if (out / "checkpoint.json").exists():  # what was written is whole
        json.loads((out / "checkpoint.json").read_text())


def test_a_folder_where_the_summary_goes_is_one_line(tmp_path, capsys):
    out = tmp_path / "res"
    (out / "summary.md").mkdir(parents=True)
    line = refused(capsys, run_args(out))
    assert "summary.md" in line and "--resume" in line
    json.loads((out / "checkpoint.json").read_text())  # the route's results are kept


def test_a_policy_that_changes_folder_still_records_into_a_relative_out(tmp_path):
    away = tmp_path / "away"
    away.mkdir()
    p = subprocess.run([sys.executable, "-m", "caad_sim", "run", "--routes", "smoke", "--route-ids", ROUTE,
                        "--policy", "hostile_policies:chdir", "--out", "res", "--rerun", "--quiet", "--jobs", "1"],
                       capture_output=True, text=True, cwd=tmp_path, env=env(CAAD_SIM_HOSTILE_CHDIR=away), timeout=300)
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "res" / f"RouteScenario_{ROUTE}_rep0.rrd").is_file()
    assert not list(away.rglob("*.rrd"))


def test_a_50_mib_exception_message_is_cut_in_the_results(tmp_path):
    p = cli("run", "--routes", "smoke", "--route-ids", ROUTE, "--policy", "hostile_policies:huge_error", "--out",
            tmp_path / "res", "--quiet", "--jobs", "1")
    assert p.returncode == 0, p.stderr
    infos = list((tmp_path / "res").glob("*/route_info.json"))
    assert infos and infos[0].stat().st_size < 100_000
    assert "characters cut" in json.loads(infos[0].read_text())["error"]


def test_a_huge_weights_file_is_refused_before_it_is_read(tmp_path, capsys, monkeypatch):
    import builtins
    import shutil

    from caad_sim.model import checkpoint
    from caad_sim.model.policy import shipped_checkpoint

    ckpt = tmp_path / "ckpt"
    shutil.copytree(shipped_checkpoint(), ckpt)
    with open(ckpt / "model.safetensors", "r+b") as f:
        f.truncate(5 * 2**30)  # sparse: 5 GiB that occupy no disk

    def not_the_weights(path):
        assert not str(path).endswith("model.safetensors"), f"{path} read before its size was checked"

    read_bytes = Path.read_bytes
    with monkeypatch.context() as m:  # the digest a run takes of a checkpoint (its identity) reads nothing first
        m.setattr(checkpoint, "open", lambda path, *a, **k: not_the_weights(path) or builtins.open(path, *a, **k),  # noqa: SIM115
                  raising=False)
        m.setattr(Path, "read_bytes", lambda self: not_the_weights(self) or read_bytes(self))
        with pytest.raises(SpecError, match="at most"):
            checkpoint.content_digest(ckpt)
    for argv in (["collect", "--routes", "train", "--out", str(tmp_path / "d"), "--student", str(ckpt)],
                 ["run", "--routes", "smoke", "--route-ids", ROUTE, "--policy", "caad", "--checkpoint", str(ckpt),
                  "--out", str(tmp_path / "r"), "--quiet"]):
        line = refused(capsys, argv)
        assert "at most" in line and "model.safetensors" in line, argv
