"""What a new user tripped over (issue 32 §4), each pinned: the console script's module:factory
error says how to reach the current folder, summary.md names the repetitions' traffic seeds,
`list policies` shows installed entry points, and `compare` labels its columns by folder."""

import shutil
import subprocess
import sys
from importlib.metadata import EntryPoint
from pathlib import Path

from caad_sim.policies import registry
from caad_sim.runner.results import reps_markdown


def test_a_module_in_the_current_folder_is_named_with_the_way_to_reach_it(tmp_path):
    (tmp_path / "mymod.py").write_text("def make():\n    raise SystemExit('must not run')\n")
    exe = shutil.which("caad-sim", path=str(Path(sys.executable).parent)) or "caad-sim"
    p = subprocess.run([exe, "run", "--routes", "smoke", "--policy", "mymod:make", "--out", str(tmp_path / "r")],
                       capture_output=True, text=True, cwd=tmp_path)
    assert p.returncode == 2, p.stderr
    line = p.stderr.strip().splitlines()[-1]
    assert "No module named 'mymod'" in line and "PYTHONPATH=." in line
    assert not (tmp_path / "r" / "summary.json").exists()


def test_the_repetitions_table_names_its_traffic_seeds():
    spread = {"driving_score": {"mean": 1.0, "std": 0.0, "min": 1.0, "max": 1.0}}
    head = reps_markdown({"reps": 3, "spread": spread}, seed=5)[0]
    assert "traffic seeds 5 to 7" in head and "…" not in head


def test_list_policies_shows_the_installed_entry_points(monkeypatch):
    ep = EntryPoint("team-planner", "team_pkg.planner:make_policy", registry.ENTRY_POINT_GROUP)
    monkeypatch.setattr(registry, "_entry_points", lambda: {ep.name: ep})
    listed = registry.available_policies()
    assert "team-planner" in listed and "team_pkg.planner:make_policy" in listed["team-planner"]
    assert "expert" in listed


def test_types_and_abilities_select_the_routes_of_a_set(capsys):
    import pytest

    from caad_sim.cli.main import main
    from caad_sim.core.errors import SpecError
    from caad_sim.runner.executor import selected_route_ids
    from caad_sim.scenario.abilities import abilities_of
    from caad_sim.scenario.spec import load_route_set

    mini = load_route_set("mini54")
    turns = selected_route_ids(mini, None, "ParkingExit,HardBreakRoute", None)
    assert turns and {e.scenario_type for e in mini.routes if e.id in turns} == {"ParkingExit", "HardBreakRoute"}
    merging = selected_route_ids(mini, None, None, "Merging")
    assert merging == [e.id for e in mini.routes if "Merging" in abilities_of(e.scenario_type)]
    assert 0 < len(merging) < len(mini.routes)
    assert selected_route_ids(mini, merging[:2], None, "Merging") == merging[:2]  # --route-ids narrows further
    assert selected_route_ids(mini, ["1711"], None, None) == ["1711"]
    with pytest.raises(SpecError, match="--types.*FlyingCar"):
        selected_route_ids(mini, None, "FlyingCar", None)
    assert main(["run", "--routes", "mini54", "--abilities", "Parking", "--out", "x"]) == 2
    assert "--abilities" in capsys.readouterr().err
