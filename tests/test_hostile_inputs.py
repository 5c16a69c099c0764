"""Hostile and careless input: route sets, scenario files, policy configs and results folders that
are wrong in every way we found. Each gives one line naming the file and the field, exit 2, before
any route runs, and never a file outside the results folder."""

import json
import shutil
import string
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from procs import one_error_line

from caad_sim.cli.main import main
from caad_sim.paths import data_dir
from caad_sim.vehicle.controller import TrackingController

pytestmark = pytest.mark.engine  # tiers: docs/testing.md

GOOD = {"id": "1773", "scenario_type": "ParkedObstacle", "town": "Town12", "weather_id": 25, "length_m": 134.0,
        "turn_deg": 0.0, "trigger_at_m": 10.0, "params": {"direction": "right", "distance": "40", "speed": "43"},
        "seed": 1773}


def route_file(tmp_path: Path, entry: dict | None = None, text: str | None = None, **top) -> Path:
    f = tmp_path / "routes.yaml"
    if text is None:
        text = yaml.safe_dump({"name": "hostile", "routes": [entry if entry is not None else GOOD], **top})
    f.write_text(text)
    return f


def refused(capsys, *args) -> str:
    """Run the CLI in-process; it must refuse with one line and exit 2."""
    rc = main(["run", *map(str, args), "--quiet"])
    err = capsys.readouterr().err
    assert rc == 2, err
    return one_error_line(err)


def with_(**changes) -> dict:
    e = json.loads(json.dumps(GOOD))
    for k, v in changes.items():
        if v is None:
            e.pop(k, None)
        else:
            e[k] = v
    return e


NAN = float("nan")


@pytest.mark.parametrize(("entry", "field", "words"), [
    (with_(trigger_at_m=NAN), "routes[0].trigger_at_m", ["finite"]),
    (with_(trigger_at_m=1e6), "routes[0].trigger_at_m", ["1000"]),
    (with_(trigger_at_m=-100), "routes[0].trigger_at_m", ["greater than or equal to 0"]),
    (with_(trigger_at_m=200.0), "routes[0]", ["on the route"]),
    (with_(turn_deg=NAN), "routes[0].turn_deg", ["finite"]),
    (with_(turn_deg=1e9), "routes[0].turn_deg", ["180"]),
    (with_(length_m="long"), "routes[0].length_m", ["number"]),
    (with_(params={"direction": "right", "distance": "abc"}), "routes[0].params.distance", ["number"]),
    (with_(params={"direction": "right", "distance": "40", "flow_sped": "10"}), "routes[0].params.flow_sped",
     ["known key", "flow_speed"]),
    (with_(params={"direction": "up", "distance": "40"}), "routes[0].params.direction", ["left"]),
    (with_(params={"direction": "right"}), "routes[0].params.distance", ["reads $distance"]),
    (with_(trigger_at_m=None, trigger_at=10.0), "routes[0].trigger_at", ["known key", "trigger_at_m"]),
    (with_(turn_deg=None, turndeg=3.0), "routes[0].turndeg", ["known key"]),
    (with_(seed=None, sed=3), "routes[0].sed", ["known key"]),
    (with_(id=""), "routes[0].id", ["letters"]),
    (with_(id="a\nb"), "routes[0].id", ["letters"]),
    (with_(id="../../escape"), "routes[0].id", ["letters"]),
    (with_(id="x" * 300), "routes[0].id", ["64"]),
    (with_(town="../../etc"), "routes[0].town", ["letters"]),
    (with_(weather_id=1.5), "routes[0].weather_id", ["integer"]),
    (with_(seed=-1), "routes[0].seed", ["greater than or equal to 0"]),
    (with_(scenario_type="FlyingCar"), "routes[0].scenario_type", ["44"]),
])
def test_bad_route_entries_are_refused(tmp_path, capsys, entry, field, words):
    f = route_file(tmp_path, entry)
    line = refused(capsys, "--routes", f, "--out", tmp_path / "out")
    assert str(f) in line and f"field '{field}'" in line, line
    assert all(w in line for w in words), line
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(("text", "field", "words"), [
    ("name: x\nroutes: []\n", "routes", ["at least 1"]),
    ("name: x\nrouts: []\n", "routs", ["known key"]),
    ("name: x\nroutes:\n  - {id: '1', id: '2'}\n", "<file>", ["duplicate key 'id'"]),
    ("name: ../../x\nroutes:\n  - {id: '1'}\n", "name", ["letters"]),
    ("[1, 2]\n", "<root>", ["mapping"]),
    ("name: x\nroutes: [{id: &a '1'}]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
     + "".join(f"b{i}: &b{i} [{', '.join(['*b' if i == 0 else f'*b{i - 1}'] * 10)}]\n" for i in range(8)),
     "<file>", ["nodes once its aliases are expanded"]),
])
def test_bad_route_set_files_are_refused(tmp_path, capsys, text, field, words):
    f = route_file(tmp_path, text=text)
    line = refused(capsys, "--routes", f, "--out", tmp_path / "out")
    assert str(f) in line and f"field '{field}'" in line and all(w in line for w in words), line


@pytest.mark.parametrize("content", [b"\xff\xfe\x00binary\x00", b"name: caf\xe9\nroutes: []\n"])
def test_binary_and_non_utf8_files_are_refused(tmp_path, capsys, content):
    f = tmp_path / "routes.yaml"
    f.write_bytes(content)
    line = refused(capsys, "--routes", f)
    assert str(f) in line and ("UTF-8" in line or "text file" in line), line


def test_an_empty_out_is_refused(tmp_path, capsys):
    assert "--out" in refused(capsys, "--routes", "smoke", "--out", "")


def test_results_never_leave_the_results_folder(tmp_path):
    from caad_sim.core.errors import SpecError
    from caad_sim.runner.results import ResultsFolder

    folder = ResultsFolder(tmp_path / "res")
    (tmp_path / "res").mkdir()
    with pytest.raises(SpecError, match="inside the results folder"):
        folder.write_route("../escaped", {}, {})
    assert not (tmp_path / "escaped").exists()


# ---------------------------------------------------------------------------- scenario files

def data_copy(tmp_path, monkeypatch, kind: str, module) -> Path:
    """A copy of a shipped data folder that a test may break; `module` reads it from then on."""
    copy = tmp_path / kind
    shutil.copytree(data_dir(kind), copy)
    monkeypatch.setattr(module, "data_dir", lambda k: copy if k == kind else data_dir(k))
    return copy


@pytest.fixture
def scenarios(tmp_path, monkeypatch):
    import caad_sim.scenario.spec as spec

    return data_copy(tmp_path, monkeypatch, "scenarios", spec)


def edit(path: Path, fn) -> None:
    doc = yaml.safe_load(path.read_text())
    fn(doc)
    path.write_text(yaml.safe_dump(doc))


@pytest.mark.parametrize(("change", "field", "words"), [
    (lambda d: d["actors"][0].update(behaviour="teleport"), "actors", ["teleport", "obstacle"]),
    (lambda d: d["actors"][0].update(distnce=3), "actors[0].distnce", ["known key", "distance"]),
    (lambda d: d["actors"][0].update(distance="far"), "actors[0].distance", ["number"]),
    (lambda d: d["actors"][0].update(distance="$no_such_param"), "actors[0].distance", ["route parameter"]),
    (lambda d: d["road"].update(lanes="two"), "road.lanes", ["integer"]),
    (lambda d: d["road"].update(lanes=-1), "road.lanes", ["greater than or equal to 1"]),
    (lambda d: d["road"].update(speed_limit=NAN), "road.speed_limit", ["finite"]),
    (lambda d: d["road"].update(templat="road"), "road.templat", ["known key"]),
    (lambda d: d.update(flag={}), "flag", ["known key", "flags"]),
])
def test_bad_scenario_files_are_refused_before_any_route(tmp_path, capsys, scenarios, change, field, words):
    f = scenarios / "ParkedObstacle.yaml"
    edit(f, change)
    out = tmp_path / "out"
    line = refused(capsys, "--routes", "smoke", "--route-ids", "1773", "--out", out)
    assert str(f) in line and f"field '{field}'" in line and all(w in line for w in words), line
    assert not (out / "checkpoint.json").exists()


def test_a_scenario_param_the_route_lacks_is_refused(tmp_path, capsys, scenarios):
    edit(scenarios / "ParkedObstacle.yaml", lambda d: d["actors"][0].update(distance="$front_vehicle_distance"))
    line = refused(capsys, "--routes", "smoke", "--route-ids", "1773", "--out", tmp_path / "out")
    assert "routes[0].params.front_vehicle_distance" in line and "reads $front_vehicle_distance" in line


def test_an_edge_not_on_the_road_is_refused_before_any_route(tmp_path, capsys, scenarios):
    edit(scenarios / "EnterActorFlow.yaml", lambda d: d["actors"][0].update(edges=["E_in", "Nowhere_out"]))
    rid = next(r["id"] for r in yaml.safe_load((data_dir("routes") / "bench220.yaml").read_text())["routes"]
               if r["scenario_type"] == "EnterActorFlow")
    line = refused(capsys, "--routes", "bench220", "--route-ids", rid, "--out", tmp_path / "out")
    assert "EnterActorFlow.yaml" in line and "actors[0].edges" in line and "Nowhere_out" in line and "W_out" in line


# ----------------------------------------------------------------------------- policy configs

@pytest.fixture
def policies(tmp_path, monkeypatch):
    import caad_sim.policies.registry as registry

    return data_copy(tmp_path, monkeypatch, "policies", registry)


@pytest.mark.parametrize(("text", "field", "words"), [
    ("kind: cruise\nparams: {speed: -5}\n", "params.speed", ["greater than 0"]),
    ("kind: cruise\nparams: {speed: fast}\n", "params.speed", ["number"]),
    ("kind: cruise\nparams: {sped: 3}\n", "params.sped", ["known key", "speed"]),
    ("kind: idm\nparams: {speed: 3}\n", "params.speed", ["no such key"]),
    ("kind: rocket\n", "kind", ["cruise"]),
])
def test_bad_policy_configs_are_refused(tmp_path, capsys, policies, text, field, words):
    (policies / "mine.yaml").write_text(text)
    line = refused(capsys, "--routes", "smoke", "--policy", "mine", "--out", tmp_path / "out")
    assert "mine.yaml" in line and f"field '{field}'" in line and all(w in line for w in words), line


def test_a_garbage_policy_file_does_not_break_the_other_policies(tmp_path, policies):
    (policies / "garbage.yaml").write_bytes(b"\x00\xff\xfe garbage")
    from caad_sim.policies.registry import available_policies, make_policy

    assert make_policy("idm").name == "idm"
    assert "unusable" in available_policies()["garbage"]


# -------------------------------------------------------------------- resume, compare, replay

@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    out = tmp_path_factory.mktemp("done") / "res"
    assert main(["run", "--routes", "smoke", "--route-ids", "2416", "--policy", "idm", "--out", str(out),
                 "--quiet", "--jobs", "1"]) == 0
    return out


@pytest.mark.parametrize(("damage", "words"), [
    (lambda o: (o / "checkpoint.json").write_text("{}"), ["_checkpoint.records"]),
    (lambda o: (o / "checkpoint.json").write_text(json.dumps({"_checkpoint": {"records": [{"index": 0}]}})),
     ["records[0].route_id"]),
    (lambda o: (o / "run.json").write_text("[1, 2]"), ["run.json", "<root>"]),
    (lambda o: (o / "checkpoint.json").write_bytes(b"\xff\xfe"), ["UTF-8"]),
])
def test_resume_on_a_damaged_folder_is_refused(tmp_path, capsys, finished, damage, words):
    out = tmp_path / "res"
    shutil.copytree(finished, out)
    damage(out)
    line = refused(capsys, "--routes", "smoke", "--route-ids", "2416", "--policy", "idm", "--out", out, "--resume")
    assert all(w in line for w in words), line


def test_resume_and_the_gate_refuse_a_folder_run_under_another_controller(tmp_path, capsys, finished):
    """run.json records the controller: a Plan scored through another controller is not the same run."""
    assert json.loads((finished / "run.json").read_text())["controller"] == "tracker"
    out = tmp_path / "res"
    shutil.copytree(finished, out)
    line = refused(capsys, "--routes", "smoke", "--route-ids", "2416", "--policy", "idm", "--out", out, "--resume",
                   "--controller", "hipad")
    assert "run.json" in line and "controller" in line and "hipad" in line, line
    other = tmp_path / "hipad"
    assert main(["run", "--routes", "smoke", "--route-ids", "2416", "--policy", "idm", "--out", str(other),
                 "--quiet", "--jobs", "1", "--controller", "hipad"]) == 0
    capsys.readouterr()
    assert main(["compare", str(finished), str(other), "--gate"]) == 2
    assert "controller" in one_error_line(capsys.readouterr().err)


@pytest.mark.parametrize("older", [None, 2])
def test_resume_and_the_gate_refuse_a_folder_of_an_older_tracker(tmp_path, capsys, finished, older):
    """The tracker's steering changed (revisions 2 and 3); a folder written before revision 2 says
    nothing of it, so it was driven by revision 1, and neither --resume nor the gate may mix them."""
    old = tmp_path / "old"
    shutil.copytree(finished, old)
    run = json.loads((old / "run.json").read_text())
    assert run.pop("controller_revision") == TrackingController.revision
    if older is not None:
        run["controller_revision"] = older
    (old / "run.json").write_text(json.dumps(run))
    line = refused(capsys, "--routes", "smoke", "--route-ids", "2416", "--policy", "idm", "--out", old, "--resume")
    assert "run.json" in line and "controller_revision" in line, line
    assert main(["compare", str(old), str(finished), "--gate"]) == 2
    assert "controller_revision" in one_error_line(capsys.readouterr().err)


def test_compare_refuses_before_writing(tmp_path, capsys, finished):
    other = tmp_path / "other"
    assert main(["run", "--routes", "smoke", "--route-ids", "2084", "--policy", "idm", "--out", str(other),
                 "--quiet", "--jobs", "1"]) == 0
    capsys.readouterr()
    report = tmp_path / "report.md"
    assert main(["compare", str(finished), str(other), "--out", str(report)]) == 2
    assert "at least one route also in" in one_error_line(capsys.readouterr().err)
    assert not report.exists()
    assert main(["compare", str(finished), str(finished), "--out", str(tmp_path)]) == 2
    assert "not a folder" in one_error_line(capsys.readouterr().err)
    empty = tmp_path / "empty"
    shutil.copytree(finished, empty)
    doc = json.loads((empty / "checkpoint.json").read_text())
    doc["_checkpoint"]["records"], doc["_checkpoint"]["progress"] = [], [0, 1]
    (empty / "checkpoint.json").write_text(json.dumps(doc))
    assert main(["compare", str(finished), str(empty)]) == 2
    assert "at least one scored route" in one_error_line(capsys.readouterr().err)


@pytest.mark.parametrize("content", [b"", b"garbage, not a recording", None])
def test_replay_refuses_a_damaged_recording(tmp_path, capsys, content):
    import rerun as rr

    path = tmp_path / "RouteScenario_1_rep0.rrd"
    if content is None:  # truncated: a real recording cut in half
        rec = rr.RecordingStream("caad-sim-test", recording_id="t")
        rec.save(str(path))
        for i in range(200):
            rec.set_time("step", sequence=i)
            rec.log("/world/ego", rr.Points2D([[i, 0]]))
        rec.disconnect()
        content = path.read_bytes()[: len(path.read_bytes()) // 2]
    path.write_bytes(content)
    rc = main(["replay", str(tmp_path), "--route", "1", "--screenshot", str(tmp_path / "x.png")])
    assert rc == 2
    line = one_error_line(capsys.readouterr().err)
    assert "RouteScenario_1_rep0.rrd" in line and "complete Rerun recording" in line, line


# ---------------------------------------------------------------------------------- the fuzz

KEYS = list(GOOD) + ["trigger_at", "turndeg", "sed", "extra"]
scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**12, 10**12), st.floats(allow_nan=True),
                    st.text(string.printable, max_size=12), st.sampled_from(["../..", "1773", "ParkedObstacle", "$x"]))
values = st.recursive(scalars, lambda inner: st.one_of(st.lists(inner, max_size=3),
                                                       st.dictionaries(st.sampled_from(KEYS + ["from", "to"]), inner,
                                                                       max_size=3)), max_leaves=8)
entries = st.builds(lambda base, extra: {**base, **extra},
                    st.fixed_dictionaries({k: st.one_of(st.just(v), values) for k, v in GOOD.items()}),
                    st.dictionaries(st.sampled_from(KEYS), values, max_size=2))
documents = st.one_of(
    st.builds(lambda es, top: {"name": "fuzz", "routes": es, **top}, st.lists(entries, min_size=0, max_size=2),
              st.dictionaries(st.sampled_from(["name", "description", "x"]), values, max_size=1)),
    values,
)


@example(doc={"name": "fuzz", "routes": [GOOD]}, mangle="yaml", junk=b"")  # valid: it runs in SUMO
@example(doc={"name": "fuzz", "routes": [{**GOOD, "extra": {"a\nb": 1}}]}, mangle="yaml", junk=b"")
@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(doc=documents, mangle=st.sampled_from(["yaml", "bytes", "none"]), junk=st.binary(max_size=40))
def test_fuzz_route_sets_exit_0_or_one_line_and_2(tmp_path_factory, doc, mangle, junk):
    """Any route file: a clean refusal (one line, exit 2) or a run (exit 0), never an exception,
    and nothing written outside --out. A file that passes validation runs in the real engine."""
    import contextlib
    import io

    tmp = tmp_path_factory.mktemp("fuzz")
    f = tmp / "routes.yaml"
    try:
        text = yaml.safe_dump(doc, allow_unicode=True)
    except yaml.YAMLError:
        text = "{}"
    f.write_bytes(text.encode() + (junk if mangle == "bytes" else b""))
    before = sorted(p.name for p in tmp.iterdir())
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        rc = main(["run", "--routes", str(f), "--out", str(tmp / "out"), "--quiet", "--jobs", "1", "--policy", "cruise",
                   "--route-timeout", "120"])
    assert rc in (0, 2), err.getvalue()
    if rc == 2:
        assert one_error_line(err.getvalue()).startswith("caad-sim: error: ")
    assert sorted(q.name for q in tmp.iterdir() if q.name != "out") == before
