"""Runs that survive anything: a killed worker, a policy that hangs, exits, kills its process or
raises BaseException, SIGTERM, SIGKILL and Ctrl-C of the run, two runs on one folder. Every case
runs the real CLI on real smoke routes in SUMO."""

import json
import os
import pickle
import signal
import subprocess
import sys
import time

import pytest
from procs import alive, children, cli, one_error_line, records, start, viewer_ports, wait_for, workers_started

from caad_sim.core.errors import SpecError

pytestmark = [pytest.mark.slow, pytest.mark.engine,  # tiers: docs/testing.md
              pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc for the process tree")]

ROUTES = ["2273", "3540", "2373", "2416", "2084", "2790"]  # idm drives each in about a second
VICTIM = "2373"  # the route a hostile policy misbehaves on


def run(out, policy, *extra, **env):
    return cli("run", "--routes", "smoke", "--route-ids", *ROUTES, "--policy", policy, "--jobs", "2",
               "--out", out, "--quiet", *extra, **env)


@pytest.fixture(scope="module")
def clean(tmp_path_factory):
    """The same routes with the plain idm policy: what every other route must still score."""
    out = tmp_path_factory.mktemp("clean") / "res"
    p = run(out, "idm")
    assert p.returncode == 0, p.stderr
    return records(out)


def same_scores(got: dict, want: dict, but=()):
    for rid in ROUTES:
        if rid not in but:
            assert got[rid]["scores"] == want[rid]["scores"] and got[rid]["status"] == want[rid]["status"], rid


def test_a_privileged_policy_in_its_own_process_scores_as_the_same_policy_in_the_worker(tmp_path):
    """The map of the WorldView crosses to the policy's process; the results are those of the same
    policy run in the worker itself, to the byte."""
    routes = ["2416", "2373"]
    outs = {}
    for policy in ("hostile_policies:privileged_expert_plan", "expert-plan"):
        outs[policy] = tmp_path / policy.replace(":", "_")
        p = cli("run", "--routes", "smoke", "--route-ids", *routes, "--policy", policy, "--jobs", "2",
                "--out", outs[policy], "--quiet")
        assert p.returncode == 0, p.stderr
    mine, builtin = (records(o) for o in outs.values())
    for rid in routes:
        assert mine[rid]["status"] != "Failed - Agent crashed", rid
        assert mine[rid]["scores"] == builtin[rid]["scores"] and mine[rid]["infractions"] == builtin[rid]["infractions"]


def test_a_worker_that_dies_is_charged_to_its_own_route_after_one_retry(tmp_path, clean):
    p = run(tmp_path / "res", "hostile_policies:worker_killer", CAAD_SIM_HOSTILE_ROUTE=VICTIM)
    assert p.returncode == 0, p.stderr
    assert f"caad-sim: route {VICTIM}: the worker process died (killed by SIGKILL); retrying" in p.stderr
    got = records(tmp_path / "res")
    assert sorted(got) == sorted(ROUTES)
    assert got[VICTIM]["status"] == "Failed - Simulation crashed"
    info = json.loads((tmp_path / "res" / got[VICTIM]["save_name"] / "route_info.json").read_text())
    assert "died twice" in info["error"]
    same_scores(got, clean, but=[VICTIM])


def test_a_worker_killed_from_outside_is_retried_and_the_results_do_not_change(tmp_path, clean):
    proc = start("run", "--routes", "smoke", "--route-ids", *ROUTES, "--policy", "hostile_policies:sleeper",
                 "--jobs", "2", "--out", tmp_path / "res", "--quiet", "--route-timeout", "0",
                 CAAD_SIM_HOSTILE_ROUTE="none")  # a sleeper that never sleeps: plain idm, loaded by reference
    try:
        victim = workers_started(proc.pid, 2)[0]
        time.sleep(1.5)
        os.kill(victim, signal.SIGKILL)
        _, err = proc.communicate(timeout=120)
    finally:
        proc.kill()
    assert proc.returncode == 0, err
    assert "retrying it once in a fresh worker" in err
    same_scores(records(tmp_path / "res"), clean)


def test_a_hanging_policy_times_out_its_route_and_the_run_goes_on(tmp_path, clean):
    t0 = time.monotonic()
    # long enough for an ordinary route on a loaded machine (tests run two at a time), far short of never
    p = run(tmp_path / "res", "hostile_policies:sleeper", "--route-timeout", "30", CAAD_SIM_HOSTILE_ROUTE=VICTIM)
    assert p.returncode == 0, p.stderr
    assert time.monotonic() - t0 < 120
    got = records(tmp_path / "res")
    assert got[VICTIM]["status"] == "Failed - Agent timed out"
    info = json.loads((tmp_path / "res" / got[VICTIM]["save_name"] / "route_info.json").read_text())
    assert "--route-timeout" in info["error"]
    same_scores(got, clean, but=[VICTIM])


@pytest.mark.parametrize("factory", ["exiter", "interrupter", "reset_raiser"])
def test_sys_exit_keyboard_interrupt_or_a_failing_reset_is_that_routes_agent_crash(tmp_path, clean, factory):
    p = run(tmp_path / "res", f"hostile_policies:{factory}", CAAD_SIM_HOSTILE_ROUTE=VICTIM)
    assert p.returncode == 0, p.stderr
    got = records(tmp_path / "res")
    victims = ROUTES if factory == "reset_raiser" else [VICTIM]
    for rid in victims:
        assert got[rid]["status"] == "Failed - Agent crashed", rid
    info = json.loads((tmp_path / "res" / got[VICTIM]["save_name"] / "route_info.json").read_text())
    assert {"exiter": "SystemExit", "interrupter": "KeyboardInterrupt", "reset_raiser": "reset failed"}[factory] \
        in info["error"]
    same_scores(got, clean, but=victims)


@pytest.mark.parametrize(("factory", "words"), [("hard_exiter", "exit status 3"), ("self_killer", "killed by SIGKILL")])
def test_a_policy_that_ends_its_own_process_is_that_routes_agent_crash(tmp_path, clean, factory, words):
    p = run(tmp_path / "res", f"hostile_policies:{factory}", CAAD_SIM_HOSTILE_ROUTE=VICTIM)
    assert p.returncode == 0, p.stderr
    assert "retrying" not in p.stderr  # its worker lives on: nothing to retry
    got = records(tmp_path / "res")
    assert got[VICTIM]["status"] == "Failed - Agent crashed"
    info = json.loads((tmp_path / "res" / got[VICTIM]["save_name"] / "route_info.json").read_text())
    assert words in info["error"]
    same_scores(got, clean, but=[VICTIM])


@pytest.mark.parametrize(("factory", "words"), [("bad_constructor", "constructor failed on purpose"),
                                             ("not_a_policy", "returns a Policy"),
                                             ("no_such_factory", "callable"),
                                             ("no_such_module_x:f", "importable")])
def test_a_policy_that_cannot_be_built_is_refused_before_any_route(tmp_path, factory, words):
    ref = factory if ":" in factory else f"hostile_policies:{factory}"
    p = run(tmp_path / "res", ref)
    assert p.returncode == 2
    assert words in one_error_line(p.stderr)
    assert not (tmp_path / "res" / "checkpoint.json").exists()


def test_spec_error_survives_pickling():
    e = SpecError("routes/x.yaml", "routes[3].id", "a route id", "a/b")
    back = pickle.loads(pickle.dumps(e))
    assert type(back) is SpecError and str(back) == str(e) and back.field == "routes[3].id"


def _hung_run(tmp_path, **env):
    """A run whose route VICTIM hangs: it is certainly in flight when the test signals it."""
    proc = start("run", "--routes", "smoke", "--route-ids", *ROUTES, "--policy", "hostile_policies:sleeper",
                 "--jobs", "2", "--out", tmp_path / "res", "--route-timeout", "0", "--quiet",
                 CAAD_SIM_HOSTILE_ROUTE=VICTIM, **env)
    workers_started(proc.pid, 1)
    assert wait_for(lambda: (tmp_path / "res" / "checkpoint.json").exists(), 60)  # a route is already saved
    return proc, children(proc.pid)


STOP_IN_A_CALLBACK = """
import os, signal, sys, weakref
from caad_sim.runner import pool
signal.signal(signal.SIGTERM, pool._stop)
if sys.argv[1] == "hook":
    sys.unraisablehook = pool._stop_again
class Thing:
    pass
thing = Thing()
# the stop arrives while a weakref callback runs, as it does during an import's module-lock cleanup
ref = weakref.ref(thing, lambda _: os.kill(os.getpid(), signal.SIGTERM) or sum(range(1000)))
try:
    del thing
    sum(range(10**6))
    print("ran on")
except pool.WorkerStop:
    print("stopped")
"""


@pytest.mark.parametrize(("hook", "out", "quiet"), [("hook", "stopped", True), ("none", "ran on", False)])
def test_a_stop_that_lands_in_a_callback_still_stops_the_worker_quietly(hook, out, quiet):
    p = subprocess.run([sys.executable, "-c", STOP_IN_A_CALLBACK, hook], capture_output=True, text=True, timeout=60)
    assert p.stdout.strip() == out, p.stderr  # without the hook the stop is printed and lost: the worker runs on
    assert (p.stderr.strip() == "") == quiet, p.stderr


@pytest.mark.parametrize(("how", "code", "word"), [(signal.SIGTERM, 143, "terminated"), (signal.SIGINT, 130, "interrupted")])
def test_sigterm_and_ctrl_c_end_the_run_with_one_line_and_no_process_left(tmp_path, how, code, word):
    proc, kids = _hung_run(tmp_path)
    try:
        if how == signal.SIGINT:
            os.killpg(proc.pid, signal.SIGINT)  # a terminal's Ctrl-C reaches the whole group, workers too
        else:
            os.kill(proc.pid, signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == code
    line = one_error_line(err)
    assert word in line and "--resume" in line and "Traceback" not in err
    assert wait_for(lambda: not any(alive(k) for k in kids), 10), [k for k in kids if alive(k)]
    done = records(tmp_path / "res")
    assert done and VICTIM not in done
    p = cli("run", "--routes", "smoke", "--route-ids", *ROUTES, "--policy", "hostile_policies:sleeper", "--jobs", "2",
            "--out", tmp_path / "res", "--route-timeout", "0", "--resume", "--quiet", CAAD_SIM_HOSTILE_ROUTE="none")
    assert p.returncode == 0, p.stderr
    assert sorted(records(tmp_path / "res")) == sorted(ROUTES)


def test_sigkill_of_the_run_takes_its_workers_with_it(tmp_path):
    proc, kids = _hung_run(tmp_path)
    assert kids
    os.kill(proc.pid, signal.SIGKILL)
    proc.communicate(timeout=30)
    assert wait_for(lambda: not any(alive(k) for k in kids), 10), [k for k in kids if alive(k)]


def test_a_second_run_on_the_same_folder_is_refused(tmp_path):
    proc, _ = _hung_run(tmp_path)
    try:
        p = cli("run", "--routes", "smoke", "--route-ids", *ROUTES, "--policy", "idm", "--seed", "1",
                "--out", tmp_path / "res", "--resume", "--quiet")
        assert p.returncode == 2
        assert "no other run is writing" in one_error_line(p.stderr)
        run_json = json.loads((tmp_path / "res" / "run.json").read_text())
        assert run_json["seed"] == 0 and run_json["policy"] == "hostile_policies:sleeper"
    finally:
        os.kill(proc.pid, signal.SIGTERM)
        proc.communicate(timeout=60)
    names = [d.name for d in (tmp_path / "res").iterdir() if d.is_dir()]
    assert len(names) == len(records(tmp_path / "res"))  # one folder per recorded route, nothing mixed in


def test_a_killed_web_replay_takes_its_viewer_with_it(tmp_path):
    import rerun as rr

    rec = rr.RecordingStream("caad-sim-test", recording_id="t")
    rec.save(str(tmp_path / "RouteScenario_1_rep0.rrd"))
    rec.log("x", rr.Points2D([[0, 0]]))
    rec.disconnect()
    with viewer_ports():
        proc = start("replay", str(tmp_path), "--web")
        try:
            assert wait_for(lambda: children(proc.pid), 30)
            viewers = children(proc.pid)
            os.kill(proc.pid, signal.SIGKILL)
            proc.communicate(timeout=30)
            assert wait_for(lambda: not any(alive(v) for v in viewers), 10)
        finally:
            proc.kill()


# ------------------------------------------------- policy code outside the process that writes results

@pytest.mark.parametrize(("factory", "words"), [("exiting_constructor", "SystemExit"),
                                             ("hard_exiting_constructor", "exit status 0"),
                                             ("interrupted_constructor", "KeyboardInterrupt"),
                                             ("raising_name", "name failed on purpose"),
                                             ("hanging_constructor", "within 5 s")])
def test_a_constructor_that_exits_hangs_or_raises_anything_is_one_line_and_exit_2(tmp_path, factory, words):
    p = run(tmp_path / "res", f"hostile_policies:{factory}", "--route-timeout", "5")
    assert p.returncode == 2, p.stderr
    assert words in one_error_line(p.stderr)
    assert not (tmp_path / "res" / "checkpoint.json").exists()


def test_a_constructor_that_ignores_sigterm_cannot_disable_it_for_the_run(tmp_path):
    proc = start("run", "--routes", "smoke", "--route-ids", *ROUTES, "--policy", "hostile_policies:sigterm_ignoring_sleeper",
                 "--jobs", "2", "--out", tmp_path / "res", "--route-timeout", "0", "--quiet", CAAD_SIM_HOSTILE_ROUTE=VICTIM)
    try:
        workers_started(proc.pid, 1)
        assert wait_for(lambda: (tmp_path / "res" / "checkpoint.json").exists(), 60)
        kids = children(proc.pid)
        os.kill(proc.pid, signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 143 and "terminated" in one_error_line(err)
    assert wait_for(lambda: not any(alive(k) for k in kids), 10)


def _tagged(tag: str) -> list[int]:
    out = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                if tag.encode() in f.read():
                    out.append(int(pid))
        except OSError:
            pass
    return out


@pytest.mark.parametrize("setsid", ["0", "1"])
def test_processes_a_policy_starts_do_not_outlive_the_run(tmp_path, setsid):
    tag = f"caad-sim-hostile-{os.getpid()}-{setsid}-{time.monotonic_ns()}"
    p = run(tmp_path / "res", "hostile_policies:spawner", CAAD_SIM_HOSTILE_ROUTE=VICTIM, CAAD_SIM_HOSTILE_TAG=tag,
            CAAD_SIM_HOSTILE_SETSID=setsid)
    try:
        assert p.returncode == 0, p.stderr
        assert wait_for(lambda: not _tagged(tag), 10), _tagged(tag)
    finally:
        for pid in _tagged(tag):
            os.kill(pid, signal.SIGKILL)


def test_junk_a_policy_writes_to_the_result_pipe_is_its_routes_crash_not_the_runs(tmp_path, clean):
    p = run(tmp_path / "res", "hostile_policies:pipe_writer", CAAD_SIM_HOSTILE_ROUTE=VICTIM)
    assert p.returncode == 0, p.stderr
    got = records(tmp_path / "res")
    assert got[VICTIM]["status"] == "Failed - Agent crashed"
    info = json.loads((tmp_path / "res" / got[VICTIM]["save_name"] / "route_info.json").read_text())
    assert "result pipe" in info["error"]
    same_scores(got, clean, but=[VICTIM])


@pytest.mark.parametrize("factory", ["forger", "nan_state"])
def test_a_policy_cannot_reach_the_episode_loop_or_the_scorer(tmp_path, clean, factory):
    """It patches them in its own process: the route runs and is scored as plain idm's."""
    p = run(tmp_path / "res", f"hostile_policies:{factory}")
    assert p.returncode == 0, p.stderr
    same_scores(records(tmp_path / "res"), clean)


def test_a_nan_or_malformed_payload_is_that_routes_crash():
    from caad_sim.metrics import events as ev
    from caad_sim.runner.executor import _checked_payload, _failure_payload
    from caad_sim.scenario.spec import load_route_set

    entry = load_route_set("smoke").subset([VICTIM]).routes[0]
    good = _failure_payload(entry, ev.AGENT_CRASHED, "x")
    good.update(route_completion=40.0, failure=None, metric_info={"0": {"x": 1.0}})
    assert _checked_payload(entry, good)[0] is good
    for bad in ({**good, "route_completion": float("nan")}, {**good, "metric_info": {"0": {"x": float("nan")}}},
                {**good, "events": [{"key": "red_light"}]}, {**good, "route_info": []}):
        crash, events = _checked_payload(entry, bad)
        assert crash["failure"] == ev.SIMULATION_CRASHED and events == [] and "unusable" in crash["error"]


def test_a_workers_start_up_does_not_count_against_its_first_routes_time_limit(monkeypatch):
    """Which routes time out must not depend on --jobs: the clock starts once the worker is ready."""
    from procs import HERE

    from caad_sim.runner.pool import Job, WorkerPool

    monkeypatch.syspath_prepend(str(HERE))
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(HERE), os.environ.get("PYTHONPATH", "")]))
    import slow_start_work

    outcomes = []
    WorkerPool(slow_start_work.echo, jobs=2, route_timeout=2.0).run([Job("a", 0), Job("b", 1)], (), outcomes.append)
    assert sorted(o.payload["task"] for o in outcomes if o.payload) == ["a", "b"], outcomes
