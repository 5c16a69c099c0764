"""The Python API (caad_sim/api.py): the example in docs/api.md runs and its numbers are the
command line's; a factory is passed by its importable name; what cannot reach a worker is refused."""

import json
import runpy
from pathlib import Path

import pytest

import caad_sim
from caad_sim.api import policy_reference
from caad_sim.core.errors import SpecError
from caad_sim.policies.baselines import CruisePolicy

pytestmark = [pytest.mark.engine]
REPO = Path(__file__).resolve().parents[1]


def test_the_documented_example_runs_and_reads_what_the_folder_holds(tmp_path, capsys):
    got = runpy.run_path(str(REPO / "examples" / "api_example.py"))["main"](tmp_path)
    idm, cruise = got["idm"], got["cruise"]
    assert idm.driving_score == json.loads((tmp_path / "idm" / "summary.json").read_text())["driving_score"]
    assert [r["route_id"] for r in cruise.records] == ["RouteScenario_2373_rep0", "RouteScenario_2416_rep0"]
    assert cruise.driving_score < idm.driving_score  # cruise runs the red light and the stop sign
    assert got["verdict"] in ("regression", "inconclusive")
    assert "gate:" in capsys.readouterr().out
    page = got["report"]
    assert page["gate_verdict"] == got["verdict"] and Path(page["out"]).is_file()
    assert [r["summary"]["driving_score"] for r in page["runs"]] == [idm.driving_score, cruise.driving_score]
    pdms = json.loads((tmp_path / "pdms" / "pdms.json").read_text())
    assert got["pdms"]["overall"] == pdms["overall"] and pdms["overall"]["frames"] > 0


def test_a_factory_is_passed_by_its_importable_name_and_an_object_is_refused():
    assert policy_reference("idm") == "idm"
    assert policy_reference(CruisePolicy) == "caad_sim.policies.baselines:CruisePolicy"

    def local_factory():
        return CruisePolicy()

    with pytest.raises(SpecError, match="top level of an importable module"):
        policy_reference(local_factory)
    with pytest.raises(SpecError, match="cannot cross into the worker"):
        policy_reference(CruisePolicy())
    assert caad_sim.run is caad_sim.api.run and caad_sim.report is caad_sim.api.report
    assert caad_sim.pdms is caad_sim.api.pdms
