"""Per-route status and scores, and the global DS / SR / Efficiency / Comfortness / abilities."""

import math

import pytest

from caad_sim.metrics.comfort import route_smoothness
from caad_sim.metrics.events import Event
from caad_sim.metrics.record import build_record, is_success
from caad_sim.metrics.summary import global_record, route_efficiency, summarize
from caad_sim.scenario.abilities import SCENARIO_TYPES, abilities_of, ability_scores


def record(route_id="1", rc=100.0, events=(), failure=None, length=100.0, index=0):
    return build_record(index=index, route_id=route_id, scenario_name="X_1", weather_id="0", save_name=f"s{route_id}",
                        town="Town12", route_completion=rc, events=list(events), failure=failure, route_length=length,
                        duration_game=10.0, duration_system=1.0)


def ev(key, value=None, message="m"):
    return Event(key, 0, 0.0, message, value=value)


def test_status_rules():
    assert record()["status"] == "Perfect"
    assert record(events=[ev("min_speed_infractions", 90.0)])["status"] == "Completed"
    assert record(rc=40.0, events=[ev("route_dev")])["status"] == "Failed - Agent deviated from the route"
    assert record(rc=40.0, events=[ev("vehicle_blocked")])["status"] == "Failed - Agent got blocked"
    assert record(rc=40.0)["status"] == "Failed"
    assert record(rc=40.0, failure="TickRuntime")["status"] == "Failed - TickRuntime"
    assert record(rc=0.0, failure="Agent crashed")["status"] == "Failed - Agent crashed"


def test_scores_and_success():
    r = record(rc=80.0, events=[ev("collisions_vehicle"), ev("red_light"), ev("min_speed_infractions", 50.0)])
    assert r["scores"] == {"score_route": 80.0, "score_penalty": 0.42, "score_composed": 33.6}
    assert r["num_infractions"] == 3
    assert not is_success(r)
    assert is_success(record(events=[ev("min_speed_infractions", 50.0)]))
    assert not is_success(record(events=[ev("outside_route_lanes", 0.1)]))


def test_driving_score_counts_missing_routes_as_zero():
    recs = [record("1", 100.0), record("2", 50.0, index=1)]
    info = {r["route_id"]: {"scenario_type": "Accident", "route_points": 100, "first_junction_index": None} for r in recs}
    s = summarize(recs, info, {}, total_routes=4)
    assert s["driving_score"] == pytest.approx((100.0 + 50.0) / 4)
    assert s["success_rate"] == pytest.approx(25.0)
    g = global_record(recs, 4, infos(recs))
    assert g["scores_mean"]["score_composed"] == pytest.approx(37.5)
    # infractions per km driven: none here; km = 0.1 * 1 + 0.1 * 0.5
    assert g["infractions"]["collisions_vehicle"] == 0.0


def infos(recs, *events):
    """route_info.json of each record: the events' numbers, which the record keeps as strings."""
    return {r["route_id"]: {"events": [e.to_dict() for e in events]} for r in recs}


def test_global_record_per_km_and_outside_metres():
    outside = Event("outside_route_lanes", 0, 0.0, "m", value=4.46, distance=6.0)
    recs = [record("1", 100.0, [ev("collisions_vehicle"), outside], length=500.0)]
    g = global_record(recs, 1, infos(recs, outside))
    assert g["infractions"]["collisions_vehicle"] == pytest.approx(2.0)  # 1 per 0.5 km
    assert g["infractions"]["outside_route_lanes"] == pytest.approx(0.006)  # metres / 1000, not per km


def test_efficiency_is_the_mean_min_speed_percentage():
    events = [ev("min_speed_infractions", v) for v in (80.0, 1200.0, 60.0)]
    assert route_efficiency({"events": [e.to_dict() for e in events]}) == pytest.approx(70.0)  # above 1000 dropped
    assert route_efficiency({"events": []}) is None


def test_outside_lanes_message_and_event_carry_the_same_metres():
    from scenes import scene, straight_map, straight_route

    from caad_sim.metrics.criteria import OutsideRouteLanes

    c = OutsideRouteLanes()
    c.reset(straight_map(), straight_route())
    for k in range(40):  # 10 m of the 40 driven beside the road
        c.update(scene(k, float(k), y=6.0 if 10 <= k < 20 else 0.0))
    (e,) = c.terminate(scene(40, 40.0))
    assert e.distance == pytest.approx(10.0, abs=1.01) and f"about {e.distance} meters" in e.message


def test_ability_mapping_and_traffic_signs_partial_credit():
    assert len(SCENARIO_TYPES) == 44
    assert abilities_of("OppositeVehicleRunningRedLight") == ["Emergency_Brake", "Traffic_Signs"]
    rows = [
        # failed, but got past the first junction (index 29 -> count 30, (30 + 8) / 100 = 0.38 < 0.5) cleanly
        {"scenario_type": "VanillaNonSignalizedTurn", "success": False, "score_route": 50.0, "red_light": [], "stop": [],
         "route_points": 100, "first_junction_index": 29},
        # same, but ran a stop sign: no credit
        {"scenario_type": "VanillaNonSignalizedTurn", "success": False, "score_route": 50.0, "red_light": [],
         "stop": ["x"], "route_points": 100, "first_junction_index": 29},
        {"scenario_type": "Accident", "success": True, "score_route": 100.0, "red_light": [], "stop": [],
         "route_points": 100, "first_junction_index": None},
    ]
    s = ability_scores(rows)
    assert s["Traffic_Signs"] == pytest.approx(0.5)
    assert s["Overtaking"] == 1.0 and s["Merging"] is None
    assert s["mean"] == pytest.approx(0.75)


def _frames(n, acc=0.0, yaw_rate_deg=0.0):
    return {str(k): {"acceleration": [acc, 0.0, 0.0], "angular_velocity": [0.0, 0.0, yaw_rate_deg],
                     "forward_vector": [1.0, 0.0, 0.0], "right_vector": [0.0, -1.0, 0.0]} for k in range(n)}


def test_comfort_faithful_and_corrected():
    assert route_smoothness(_frames(60)) == 1.0
    assert route_smoothness(_frames(60, acc=3.0)) == 0.0  # above the 2.40 m/s^2 bound
    # 10 deg/s of yaw rate breaks the faithful 0.95 bound (read as deg/s) but not the corrected one (0.17 rad/s)
    assert route_smoothness(_frames(60, yaw_rate_deg=10.0)) == 0.0
    assert route_smoothness(_frames(60, yaw_rate_deg=10.0), corrected=True) == 1.0
    assert math.isclose(route_smoothness(_frames(45)), 1.0)  # 2 full chunks of 20, the partial one dropped
