"""The shared vocabularies are StrEnums: a member is its string everywhere results are written."""

import json

import numpy as np

from caad_sim.core.types import AGENT_KINDS, LANE_KINDS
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


def test_the_vocabularies_keep_the_leaderboards_and_the_observations_order():
    assert ev.INFRACTION_KEYS[:3] == ("collisions_layout", "collisions_pedestrian", "collisions_vehicle")
    assert ev.INFRACTION_KEYS[-1] == "route_timeout" and len(ev.INFRACTION_KEYS) == 12
    assert set(ev.PENALTY_FACTOR) <= set(Infraction) and set(ev.FAILURE_MESSAGE) <= set(Infraction)
    assert LANE_KINDS == ("driving", "parking", "bike", "sidewalk")  # a checkpoint's embedding rows
    assert AGENT_KINDS == ("car", "truck", "bus", "bicycle", "pedestrian", "emergency", "static")
