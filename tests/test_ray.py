"""`caad-sim run --executor ray`: the same result bytes as the local pool, and a killed Ray worker
costs its route one retry, not the run. Each test starts a local Ray of 2 CPUs (ray.init inside the
run) on real smoke routes in SUMO."""

import json
import os
import sys

import pytest
from procs import cli, one_error_line, wait_for, without_clock

pytestmark = [pytest.mark.slow, pytest.mark.engine]  # tiers: docs/testing.md

ROUTES = ["2273", "3540", "2373", "2084"]


def run(out, policy="idm", *extra, **env):
    return cli("run", "--routes", "smoke", "--route-ids", *ROUTES, "--policy", policy, "--jobs", "2",
               "--out", out, "--quiet", *extra, **env)


def route_files(folder):
    """{record name: (metric_info bytes, route_info bytes, record without wall-clock fields)}."""
    doc = json.loads((folder / "checkpoint.json").read_text())
    out = {}
    for r in doc["_checkpoint"]["records"]:
        out[r["route_id"]] = ((folder / r["save_name"] / "metric_info.json").read_bytes(),
                              (folder / r["save_name"] / "route_info.json").read_bytes(), without_clock(r))
    return out


@pytest.fixture(scope="module")
def local(tmp_path_factory):
    out = tmp_path_factory.mktemp("local") / "res"
    p = run(out, "idm", "--reps", "2")
    assert p.returncode == 0, p.stderr
    return out


def test_ray_and_the_local_pool_agree_byte_for_byte(local, tmp_path):
    p = run(tmp_path / "ray", "idm", "--reps", "2", "--executor", "ray")
    assert p.returncode == 0, p.stderr
    got, want = route_files(tmp_path / "ray"), route_files(local)
    assert list(got) == list(want) and len(got) == 2 * len(ROUTES)
    for name in want:
        assert got[name] == want[name], name
    assert json.loads((tmp_path / "ray" / "summary.json").read_text())["driving_score"] == \
        json.loads((local / "summary.json").read_text())["driving_score"]


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="SIGKILL of the worker process")
def test_a_killed_ray_worker_costs_its_route_one_retry_not_the_run(local, tmp_path):
    marker = tmp_path / "killed-once"
    p = run(tmp_path / "ray", "hostile_policies:once_killer", "--reps", "2", "--executor", "ray",
            CAAD_SIM_HOSTILE_ROUTE="2373", CAAD_SIM_HOSTILE_ONCE=marker)
    assert p.returncode == 0, p.stderr
    assert marker.exists()  # the worker was killed once...
    got, want = route_files(tmp_path / "ray"), route_files(local)
    for name in want:  # ...and every route run, the victim's included, scored as the clean run did
        assert got[name][0] == want[name][0] and got[name][2]["scores"] == want[name][2]["scores"], name


def test_address_without_ray_executor_is_refused(tmp_path):
    p = cli("run", "--routes", "smoke", "--address", "auto", "--out", tmp_path / "x", "--quiet")
    assert p.returncode == 2 and "--executor ray" in one_error_line(p.stderr)
    assert not (tmp_path / "x").exists()


def _ray_processes() -> set[int]:
    found = set()
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                cmd = f.read().decode(errors="replace")
        except OSError:
            continue
        if any(word in cmd for word in ("raylet", "gcs_server", "ray::", "default_worker.py")):
            found.add(int(pid))
    return found


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc for the process tree")
def test_a_worker_that_dies_every_time_is_that_routes_crash_and_no_ray_process_outlives_the_run(tmp_path):
    before = _ray_processes()
    p = cli("run", "--routes", "smoke", "--route-ids", "2273", "2373", "--policy", "hostile_policies:worker_killer",
            "--jobs", "2", "--out", tmp_path / "ray", "--quiet", "--executor", "ray", CAAD_SIM_HOSTILE_ROUTE="2373")
    assert p.returncode == 0, p.stderr
    doc = json.loads((tmp_path / "ray" / "checkpoint.json").read_text())
    status = {r["route_id"]: r["status"] for r in doc["_checkpoint"]["records"]}
    assert status["RouteScenario_2373_rep0"] == "Failed - Simulation crashed"
    assert status["RouteScenario_2273_rep0"] != "Failed - Simulation crashed"
    info = json.loads((tmp_path / "ray" / next(r["save_name"] for r in doc["_checkpoint"]["records"]
                                                if r["route_id"] == "RouteScenario_2373_rep0") / "route_info.json").read_text())
    assert "died twice" in info["error"]
    assert wait_for(lambda: not (_ray_processes() - before), timeout=20), _ray_processes() - before


def test_a_local_module_factory_policy_is_shipped_to_the_ray_workers(local, tmp_path):
    """A `module:factory` of the user's own folder (not installed) reaches the workers through
    Ray's runtime_env: the driver alone can import it (its sys.path, not PYTHONPATH, has it), and
    the run scores as the registered policy it wraps."""
    import subprocess

    code = tmp_path / "code"
    code.mkdir()
    (code / "my_planner.py").write_text("from caad_sim.policies.registry import make_policy\n\n\n"
                                        "def make(checkpoint=None):\n    return make_policy('idm')\n")
    driver = ("import sys; sys.path.insert(0, sys.argv[1]); from caad_sim.cli.main import main; "
              "sys.exit(main(sys.argv[2:]))")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    p = subprocess.run([sys.executable, "-c", driver, str(code), "run", "--routes", "smoke", "--route-ids", *ROUTES,
                        "--policy", "my_planner:make", "--jobs", "2", "--reps", "2", "--executor", "ray",
                        "--out", str(tmp_path / "ray"), "--quiet"], capture_output=True, text=True, env=env,
                       cwd=tmp_path, timeout=600)
    assert p.returncode == 0, p.stderr
    got, want = route_files(tmp_path / "ray"), route_files(local)
    assert {n: g[2]["scores"] for n, g in got.items()} == {n: w[2]["scores"] for n, w in want.items()}
