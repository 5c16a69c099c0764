"""The blind baselines on mini54, in the real engine: a harness on which they score well measures
nothing. Each runs only the routes of the abilities it is checked on."""

import pytest

from caad_sim.runner.executor import run_routes
from caad_sim.scenario.abilities import ABILITIES
from caad_sim.scenario.spec import load_route_set

pytestmark = [pytest.mark.slow, pytest.mark.engine]  # tiers: docs/testing.md

MINI = load_route_set("mini54")


def routes_of(*abilities):
    types = {t for a in abilities for t in ABILITIES[a]}
    return [e.id for e in MINI.routes if e.scenario_type in types]


@pytest.mark.parametrize(("policy", "limits"), [
    # runs red lights, hits what crosses or cuts in, drives into the flows that never yield
    ("cruise", {"Traffic_Signs": 50.0, "Emergency_Brake": 50.0, "Merging": 30.0}),
    ("idm", {"Overtaking": 50.0, "Merging": 50.0}),  # never leaves its lane, never yields
])
def test_a_blind_baseline_loses_most_of_the_abilities_it_lacks(tmp_path, policy, limits):
    summary = run_routes(MINI, policy, str(tmp_path / "res"), jobs=2, progress=False, route_ids=routes_of(*limits))
    for a, limit in limits.items():
        assert summary["abilities"][a] < limit, (a, summary["abilities"][a])
