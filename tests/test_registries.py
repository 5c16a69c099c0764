"""The scenario actors' two registries are one: each actor class is registered with the schema
its scenario-file entry is validated with (`@behaviour(Spec)` in caad_sim/actors/)."""

from __future__ import annotations

import subprocess
import sys
from typing import Literal

import pytest

from caad_sim.actors import BEHAVIOURS, behaviour
from caad_sim.scenario.models import ACTOR_MODELS, ObstacleSpec


def test_every_schema_has_its_actor_and_every_actor_its_schema():
    assert set(BEHAVIOURS) == set(ACTOR_MODELS)


def test_an_actor_registered_without_a_schema_of_the_scenario_files_is_refused():
    class LoneSpec(ObstacleSpec):  # a schema the scenario files cannot name
        behaviour: Literal["lone"] = "lone"

    with pytest.raises(ImportError, match="LoneSpec"):
        behaviour(LoneSpec)


def test_a_second_actor_for_one_behaviour_is_refused():
    with pytest.raises(ImportError, match="two actors"):
        behaviour(ObstacleSpec)(type("Again", (), {}))


def test_a_schema_with_no_actor_stops_the_import():
    code = ("from typing import Literal\n"
            "import caad_sim.scenario.models as m\n"
            "class GhostSpec(m.ObstacleSpec):\n"
            "    behaviour: Literal['ghost'] = 'ghost'\n"
            "m.ACTOR_MODELS['ghost'] = GhostSpec\n"
            "import caad_sim.actors\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert p.returncode != 0 and "ghost" in p.stderr and "no actor" in p.stderr, p.stderr
