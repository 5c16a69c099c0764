"""The shared vocabularies are StrEnums: a member is its string everywhere results are written."""

import json
from pathlib import Path

import numpy as np

from caad_sim.core.types import AGENT_KINDS
from caad_sim.core.vocab import AgentKind, AgentRole, Infraction
from caad_sim.metrics import events as ev


def test_a_member_writes_compares_and_hashes_as_its_string():
    key = Infraction.MIN_SPEED_INFRACTIONS
    assert json.dumps({key: [key]}) == '{"min_speed_infractions": ["min_speed_infractions"]}'
    assert f"{key}" == str(key) == "min_speed_infractions"
    assert {"min_speed_infractions": 1}[key] == 1 and {key: 2}["min_speed_infractions"] == 2
    roles = np.array(["background", "parked", "flow"])
    assert (roles == AgentRole.PARKED).tolist() == [False, True, False]
    assert AGENT_KINDS.index("static") == AGENT_KINDS.index(AgentKind.STATIC)


def test_a_record_lists_the_infractions_in_the_leaderboards_order():
    """Every record of a results folder written before these enums (the shipped baselines) holds
    its infraction lists in Infraction's order, and every penalty and failure key is an Infraction."""
    checkpoint = json.loads((Path(__file__).parents[1] / "baselines" / "smoke_expert" / "checkpoint.json").read_text())
    for record in checkpoint["_checkpoint"]["records"]:
        assert tuple(record["infractions"]) == ev.INFRACTION_KEYS
    assert set(ev.PENALTY_FACTOR) <= set(Infraction) and set(ev.FAILURE_MESSAGE) <= set(Infraction)
