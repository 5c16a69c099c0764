"""Hostile results folders: links planted where the run writes, and results that were damaged or
tampered with before `--resume`, `compare` or the gate read them. A link is never followed out of
the folder; a folder that is not what `caad-sim run` wrote is one line and exit 2, never a
traceback and never a verdict (the gate must not pass NaN)."""

import json
import os
import shutil
import stat

import pytest
from procs import one_error_line

from caad_sim.cli.main import main

pytestmark = pytest.mark.engine  # tiers: docs/testing.md

ROUTE = "2416"  # idm completes it with infractions (a min-speed list), in about a second


def run(out, *extra) -> int:
    return main(["run", "--routes", "smoke", "--route-ids", ROUTE, "--policy", "idm", "--out", str(out), "--quiet",
                 "--jobs", "1", *map(str, extra)])


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    out = tmp_path_factory.mktemp("done") / "res"
    assert run(out) == 0
    return out


# ------------------------------------------------------------------------------------------ links

@pytest.mark.parametrize("name", [".lock", "summary.md", "summary.json", "run.json", "checkpoint.json"])
def test_a_link_planted_in_out_is_never_written_through(tmp_path, capsys, name):
    victim = tmp_path / "victim"
    victim.write_text("precious\n")
    out = tmp_path / "res"
    out.mkdir()
    (out / name).symlink_to(victim)
    rc = run(out)
    err = capsys.readouterr().err
    assert victim.read_text() == "precious\n"
    if name in (".lock", "checkpoint.json"):  # no lock through a link; a checkpoint there means "not empty"
        assert rc == 2 and ("not a link" if name == ".lock" else "already holds") in one_error_line(err)
        assert not (out / "summary.json").exists()
    else:  # replaced by the run's own file, the link's target untouched
        assert rc == 0, err
        assert not (out / name).is_symlink() and (out / name).stat().st_size > 0


def test_a_link_planted_at_a_recordings_temporary_name_is_not_followed(tmp_path):
    victim = tmp_path / "victim"
    victim.write_text("precious\n")
    out = tmp_path / "res"
    out.mkdir()
    (out / f"RouteScenario_{ROUTE}_rep0.rrd.part").symlink_to(victim)
    (out / "summary.rrd.part").symlink_to(victim)
    assert run(out, "--rerun") == 0
    assert victim.read_text() == "precious\n"
    assert (out / f"RouteScenario_{ROUTE}_rep0.rrd").stat().st_size > 0


def test_result_files_are_readable_by_the_team_as_the_umask_allows(finished):
    for path in [finished / "checkpoint.json", finished / "summary.md", finished / "summary.json",
                 *finished.glob("*/route_info.json")]:
        assert stat.S_IMODE(path.stat().st_mode) == 0o666 & ~_umask(), path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


# ------------------------------------------------------------------------------------------ damage

def _record(out):
    doc = json.loads((out / "checkpoint.json").read_text())
    return doc, doc["_checkpoint"]["records"][0]


def _set_record(key, value):
    def damage(out):
        doc, rec = _record(out)
        rec[key] = value
        (out / "checkpoint.json").write_text(json.dumps(doc))
    return damage


def _set_score(key, value):
    def damage(out):
        doc, rec = _record(out)
        rec["scores"][key] = value
        (out / "checkpoint.json").write_text(json.dumps(doc))
    return damage


def _route_info(text):
    def damage(out):
        _, rec = _record(out)
        (out / rec["save_name"] / "route_info.json").write_text(text)
    return damage


def _progress(value):
    def damage(out):
        doc, _ = _record(out)
        doc["_checkpoint"]["progress"] = value
        (out / "checkpoint.json").write_text(json.dumps(doc))
    return damage


def _deep(out):
    (out / "checkpoint.json").write_text("[" * 100_000 + "]" * 100_000)


def _forged_perfect(out):
    """A perfect score on a route whose infractions say otherwise: the penalty must be re-derived."""
    doc, rec = _record(out)
    rec["infractions"]["collisions_vehicle"] = ["Agent collided against object with type=vehicle.x"]
    (out / "checkpoint.json").write_text(json.dumps(doc))


DAMAGE = {
    "nan_score": (_set_score("score_composed", float("nan")), "finite"),
    "inf_score": (_set_score("score_route", float("inf")), "finite"),
    "text_score": (_set_score("score_composed", "abc"), "score_composed"),
    "out_of_range": (_set_score("score_composed", 250.0), "score_composed"),
    "no_scores": (_set_record("scores", {}), "score_route"),
    "progress_5": (_progress(5), "_checkpoint.progress"),
    "route_info_list": (_route_info("[]"), "route_info.json"),
    "route_info_empty": (_route_info("{}"), "route_id"),
    "infraction_not_a_list": (_set_record("infractions", {"collisions_vehicle": 3}), "infractions"),
    "nested_deep": (_deep, "deep"),
    "forged_score": (_forged_perfect, "route completion and infractions"),
}


@pytest.mark.slow  # 33 CLI calls
@pytest.mark.parametrize("case", sorted(DAMAGE))
def test_damaged_results_are_one_line_and_exit_2_for_compare_gate_and_resume(tmp_path, capsys, finished, case):
    damage, words = DAMAGE[case]
    base, new = tmp_path / "base", tmp_path / "new"
    shutil.copytree(finished, base)
    shutil.copytree(finished, new)
    damage(new)
    before = {p: p.read_bytes() for p in new.rglob("*") if p.is_file()}
    for argv in (["compare", str(base), str(new)], ["compare", str(base), str(new), "--gate"],
                 ["run", "--routes", "smoke", "--route-ids", ROUTE, "--policy", "idm", "--out", str(new), "--resume",
                  "--quiet", "--jobs", "1"]):
        rc = main(argv)
        err = capsys.readouterr().err
        assert rc == 2, (argv, err)
        assert words in one_error_line(err), (argv, err)
    after = {p: p.read_bytes() for p in new.rglob("*") if p.is_file() and p.name != ".lock"}
    assert after == {p: b for p, b in before.items() if p.name != ".lock"}  # refused before writing anything


def test_the_gate_still_passes_an_untouched_copy(tmp_path, capsys, finished):
    """The checks refuse only what was changed: the same folder twice is a pass."""
    new = tmp_path / "new"
    shutil.copytree(finished, new)
    assert main(["compare", str(finished), str(new), "--gate"]) == 0, capsys.readouterr().err
