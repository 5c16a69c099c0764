"""Bench2Drive's BackgroundActivity on real routes: the density upstream's parameters give, kept
around the ego all route long, and the hooks the scenarios call at their trigger."""

import numpy as np
import pytest
from test_scenarios import play, route_coords

from caad_sim.backends.sumo.background import configured_density, vehicles_near
from caad_sim.scenario.builder import build_scenario
from caad_sim.scenario.spec import load_route_set

pytestmark = [pytest.mark.slow, pytest.mark.engine]
MINI = {e.id: e for e in load_route_set("mini54").routes}


@pytest.mark.parametrize("route_id", ["3540", "2534", "17563"])  # HardBreakRoute (1 lane), Accident (2), SequentialLaneChange (3)
def test_the_traffic_around_the_ego_is_as_dense_as_upstreams_parameters_make_it(route_id):
    rec, _, record = play(route_id)
    spec = build_scenario(MINI[route_id]).spec
    want = configured_density(spec.background.activity, spec.road.lanes, spec.road.opposite_lanes)
    counts = np.array([vehicles_near(sc) for sc in rec.scenes])
    assert 0.7 * want <= counts.mean() <= 1.5 * want, (counts.mean(), want)
    assert np.quantile(counts, 0.1) >= 0.3 * want  # all route long, not a crowd at the start that drives off


def test_leave_space_in_front_empties_the_ego_lane_up_to_past_the_accident():
    rec, _, record = play("2534")  # Accident: LeaveSpaceInFront at the trigger
    started = next(sc.scenario.started_at for sc in rec.scenes if sc.scenario.started_at is not None)
    after = next(sc for sc in rec.scenes if sc.time >= started + 0.2)
    a = after.agents
    s_e = route_coords(rec.route, after.ego.x, after.ego.y)[0][0]
    parked = a.role == "parked"
    s_p, _ = route_coords(rec.route, a.x[parked], a.y[parked])
    s_b, lat_b = route_coords(rec.route, a.x, a.y)
    in_lane_ahead = (a.role == "background") & (np.abs(lat_b) < 1.0) & (s_b > s_e)
    assert in_lane_ahead.any()  # the vehicles were moved on, not removed
    assert s_b[in_lane_ahead].min() >= s_p.max() + 15.0  # all of them past the last crashed car
    # and the neighbour lane keeps its traffic, which the ego must merge into
    assert ((a.role == "background") & (np.abs(lat_b - 3.5) < 1.0) & (np.abs(s_b - s_e) < 50.0)).sum() >= 2


def test_remove_road_lane_clears_the_lane_the_emergency_vehicle_comes_up():
    rec, _, record = play("3364")  # YieldToEmergencyVehicle: RemoveRoadLane(the ego's lane)
    started = next(sc.scenario.started_at for sc in rec.scenes if sc.scenario.started_at is not None)
    lane_at_trigger = None
    for sc in rec.scenes:
        if sc.time < started + 0.2:
            continue
        a = sc.agents
        s_e, lat_e = route_coords(rec.route, sc.ego.x, sc.ego.y)
        if lane_at_trigger is None:
            lane_at_trigger = float(lat_e[0])
        s_b, lat_b = route_coords(rec.route, a.x, a.y)
        near = (a.role == "background") & (np.abs(s_b - s_e[0]) < 60.0)
        assert not (near & (np.abs(lat_b - lane_at_trigger) < 1.0)).any(), sc.time
    assert record["scores"]["score_composed"] > 0
