"""The expert's forecasts: what it assumes the other road users will do."""

import numpy as np
import pytest
from scenes import agents, straight_map

from caad_sim.policies.expert.prediction import LanePredictor

T = np.arange(0.0, 6.01, 0.5)


def forecast(speeds_before, speeds_now, light):
    """Two cars on the eastbound lane, 40 m before the stop line at x=100, seen 0.1 s apart."""
    m = straight_map("traffic_light")
    pred = LanePredictor(m)
    rows = lambda speeds, dx: [{"id": f"c{k}", "x": 60.0 + dx * v, "speed": v} for k, v in enumerate(speeds)]  # noqa: E731
    pred.observe(agents(rows(speeds_before, 0.0)), 0.0, {"J:e_0": light})
    pred.observe(agents(rows(speeds_now, 0.1)), 0.1, {"J:e_0": light})
    x, _, _ = pred.predict(agents(rows(speeds_now, 0.1)), T)
    return x[:, -1]


def test_a_car_braking_for_its_red_is_forecast_to_stop_at_the_line():
    braking, running = forecast([10.0, 10.0], [9.7, 10.0], "red")
    assert braking < 100.0  # front bumper before the line
    assert running > 100.0  # not braking: it may run the light, and is forecast to
    braking_on_green, _ = forecast([10.0, 10.0], [9.7, 10.0], "green")
    assert braking_on_green > 100.0  # on green nothing holds it


# -- the rollout and the scorer's fault rule -------------------------------------------------------

def straight_reference(length=90.0):
    s = np.arange(-4.0, length, 1.0)
    return s, np.stack([s, np.zeros_like(s)], -1), np.zeros_like(s)


def roll_straight(speed, v_target, stops=(), agent=None):
    """One proposal along the x axis from the origin; `agent` is (route coordinate, speed) of a
    car ahead in our lane, moving at constant speed."""
    from caad_sim.policies.expert import proposals as pr
    from caad_sim.policies.idm import IDMParams
    from caad_sim.vehicle import BicycleModel, BicycleState

    s, xy, h = straight_reference()
    paths = pr.build_paths(xy, h, s, 0.0, 0.0, [0.0], speed)
    t = np.arange(pr.HORIZON_STEPS + 1) * pr.DT
    if agent is None:
        au = alat = av = np.zeros((0, len(t)))
        alen = awid = np.zeros(0)
    else:
        au, alat, av = (agent[0] + agent[1] * t)[None], np.zeros((1, len(t))), np.full((1, len(t)), agent[1])
        alen, awid = np.array([4.6]), np.array([1.85])
    return pr.rollout(BicycleModel(), BicycleState(0.0, 0.0, 0.0, speed, 0.0, 0.0), paths, np.array([0]),
                      np.array([v_target]), xy, au, alat, av, alen, awid, np.array([list(stops)]), 4.89, 1.84,
                      IDMParams(min_gap=2.0, headway=1.2, accel=2.0, decel=3.5))


def test_the_rollout_stops_its_front_bumper_before_a_stop_point():
    roll = roll_straight(8.0, 10.0, stops=[20.0])
    front = roll.x[0] + 0.5 * 4.89
    assert front.max() <= 20.0 and roll.v[0, -1] < 1.0  # creeping to a stop short of the line (IDM min gap 2 m)
    free = roll_straight(8.0, 10.0)
    assert free.x[0, -1] > 30.0 and abs(free.v[0, -1] - 10.0) < 1.5  # no stop: on to its target speed


def test_the_rollout_follows_a_slower_leader_without_touching_it():
    roll = roll_straight(10.0, 12.0, agent=(25.0, 5.0))
    leader = 25.0 + 5.0 * np.arange(roll.x.shape[1]) * 0.1
    gap = leader - 0.5 * 4.6 - (roll.x[0] + 0.5 * 4.89)
    assert gap.min() > 1.0 and 4.0 <= roll.v[0, -1] <= 6.5  # settles near its speed


def test_a_car_running_into_us_from_behind_is_its_fault_not_ours():
    from caad_sim.policies.expert.scoring import first_collision

    T = 5
    ex, ey, eyaw = np.zeros((1, T)), np.zeros((1, T)), np.zeros((1, T))

    def hit(x, y, ego_speed=5.0):
        ax, ay, ayaw = np.full((1, T), x), np.full((1, T), y), np.zeros((1, T))
        return first_collision(ex, ey, eyaw, np.full((1, T), ego_speed), 4.89, 1.84, ax, ay, ayaw,
                               np.array([4.6]), np.array([1.85]), np.array([False]))[0]
    assert hit(-4.0, 0.0) == T  # straight behind, overlapping: not counted
    assert hit(4.0, 0.0) == 0  # ahead: ours
    assert hit(-3.0, 1.2) == 0  # behind but beside, in the lane we move into: ours (we cut in)
    assert hit(4.0, 0.0, ego_speed=0.0) == T  # an overlap while we stand still does not count


# -- blinkers at a junction ------------------------------------------------------------------------

@pytest.mark.engine
@pytest.mark.parametrize(("signal", "arm"), [(-1, "W"), (0, "S"), (1, "E")])
def test_a_car_at_a_junction_is_forecast_the_way_its_blinker_shows(signal, arm):
    """On a real four-way junction (route 28087's), a car 20 m before the junction on the north
    arm, heading south: right blinker -> it turns onto the west arm, none -> straight on to the
    south arm, left -> the east arm."""
    from caad_sim.backends.sumo import SumoBackend
    from caad_sim.scenario.builder import build_scenario
    from caad_sim.scenario.spec import load_route_set

    entry = next(e for e in load_route_set("mini54").routes if e.id == "28087")
    m, _, _ = SumoBackend().reset(build_scenario(entry), entry.seed)
    lane = m.lanes["N_in_0"]
    end = lane.centreline[-1]
    car = agents([{"id": "c", "x": float(end[0]), "y": float(end[1]) + 20.0, "yaw": -np.pi / 2, "speed": 8.0,
                   "turn_signal": signal}])
    x, y, _ = LanePredictor(m).predict(car, np.array([0.0, 8.0]))  # 64 m: past the junction
    ids, dist, _ = m.lane_distances((x[0, -1], y[0, -1]), kinds=("driving",))
    assert m.lanes[ids[int(np.argmin(dist))]].road_id == f"{arm}_out"
