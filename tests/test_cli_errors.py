"""Bad input: one clear line naming the file and the field, exit status 2, earlier results intact."""

import json
import subprocess
import sys

import pytest
from procs import one_error_line

pytestmark = [pytest.mark.slow, pytest.mark.engine]  # tiers: docs/testing.md


def cli(*args, cwd=None):
    p = subprocess.run([sys.executable, "-m", "caad_sim.cli.main", *args], capture_output=True, text=True, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def one_line(stderr: str) -> str:
    line = one_error_line(stderr)
    assert line.startswith("caad-sim: error: ")
    return line


def test_unknown_route_set():
    rc, _, err = cli("run", "--routes", "no_such_set")
    assert rc == 2
    line = one_line(err)
    assert "no_such_set" in line and "--routes" in line and "smoke" in line


def test_malformed_yaml(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nroutes:\n  - id: 1\n    scenario_type: [unclosed\n")
    rc, _, err = cli("run", "--routes", str(bad))
    line = one_line(err)
    assert rc == 2 and str(bad) in line and "valid YAML" in line and "line" in line


@pytest.mark.parametrize(("entry", "field", "words"), [
    ("{id: '1', scenario_type: FlyingCar, length_m: 100}", "routes[0].scenario_type", ["FlyingCar", "44"]),
    ("{id: '1', scenario_type: Accident}", "routes[0].length_m", ["missing"]),
])
def test_bad_route_entry(tmp_path, entry, field, words):
    f = tmp_path / "r.yaml"
    f.write_text(f"name: r\nroutes:\n  - {entry}\n")
    rc, _, err = cli("run", "--routes", str(f))
    line = one_line(err)
    assert rc == 2 and str(f) in line and field in line and all(w in line for w in words)


def test_unknown_policy():
    rc, _, err = cli("run", "--routes", "smoke", "--policy", "no_such_policy")
    line = one_line(err)
    assert rc == 2 and "no_such_policy" in line and "expert" in line


def test_unwritable_output_folder(tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    rc, _, err = cli("run", "--routes", "smoke", "--out", str(blocker / "results"))
    line = one_line(err)
    assert rc == 2 and "--out" in line and "writable folder" in line


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("finished") / "res"
    rc, _, err = cli("run", "--routes", "smoke", "--route-ids", "2416", "--out", str(out), "--quiet")
    assert rc == 0, err
    return out


def test_errors_leave_earlier_results_intact(finished_run):
    before = (finished_run / "checkpoint.json").read_bytes()
    rc, _, err = cli("run", "--routes", "smoke", "--route-ids", "2416", "--out", str(finished_run), "--quiet")
    assert rc == 2 and "--resume" in one_line(err)  # never silently overwritten
    rc, _, err = cli("run", "--routes", "smoke", "--policy", "nope", "--out", str(finished_run), "--resume")
    assert rc == 2
    rc, _, err = cli("run", "--routes", "smoke", "--route-ids", "2416", "--policy", "cruise", "--out",
                     str(finished_run), "--resume", "--quiet")
    assert rc == 2 and "policy" in one_line(err)  # resuming with other settings is refused
    assert (finished_run / "checkpoint.json").read_bytes() == before
    assert json.loads(before)["_checkpoint"]["progress"] == [1, 1]
