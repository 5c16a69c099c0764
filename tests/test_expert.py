"""The expert's forecasts: what it assumes the other road users will do."""

import numpy as np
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
