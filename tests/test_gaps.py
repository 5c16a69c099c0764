"""The expert's gap acceptance against drivers who never yield (policies/expert/gaps.py), on
hand-built crossings: our eastbound lane on y=0, and a lane with a blind flow that crosses it at
x=60, northbound (90 degrees) or up and to the left (135 degrees, a left turn's shallow crossing
of the oncoming lane)."""

import numpy as np
import shapely
from scenes import LANE_W, scene, straight_map, straight_route
from shapely.geometry import LineString

from caad_sim.core.policy import WorldView
from caad_sim.core.types import Lane, MapData
from caad_sim.geometry.boxes import box_clearance
from caad_sim.policies.expert.context import route_context
from caad_sim.policies.expert.gaps import blind_gap
from caad_sim.policies.expert.prediction import LanePredictor

CROSS_X = 60.0


def crossing_context(yaw: float = np.pi / 2) -> tuple:
    """(the route context, its forecaster): our straight route and a flow lane through (CROSS_X, 0) heading `yaw`."""
    m = straight_map()
    d = np.array([np.cos(yaw), np.sin(yaw)])
    c = np.array([CROSS_X, 0.0])
    cross = Lane("n_0", "n", 0, np.array([c - 150.0 * d, c + 150.0 * d]), LANE_W, "driving", False, 13.9)
    lanes = {**m.lanes, "n_0": cross}
    area = shapely.union_all([m.drivable_area, LineString(cross.centreline).buffer(LANE_W / 2, cap_style="flat")])
    m = MapData(lanes=lanes, links=(), stop_lines=(), junctions={}, drivable_area=area)
    route = straight_route()
    ctx = route_context(WorldView(scene(0, 0.0), m, route))
    return ctx, LanePredictor(ctx.map)


def flow_cars(ys, speed=10.0):
    return [{"id": f"fl.{k}", "role": "flow", "x": CROSS_X, "y": y, "yaw": np.pi / 2, "speed": speed}
            for k, y in enumerate(ys)]


def plan(ctx, ego_x, ego_v, ys, speed=10.0):
    sc = scene(0, ego_x, speed=ego_v, agent_rows=flow_cars(ys, speed))
    ctx[1].observe(sc.agents, sc.time)  # as the expert does each step: the forecasts place each car anew
    return blind_gap(*ctx, sc, ego_x, ego_v, sc.ego)


def test_no_blind_driver_on_our_path_means_no_gap_plan():
    ctx = crossing_context()
    sc = scene(0, 20.0, speed=5.0, agent_rows=[{"id": "bg.0", "role": "background", "x": CROSS_X, "y": -30.0,
                                                "yaw": np.pi / 2, "speed": 10.0}])
    assert blind_gap(*ctx, sc, 20.0, 5.0, sc.ego) is None


STREAM = [45.0 - 10.0 * k for k in range(30)]  # 10 m apart at 10 m/s: 0.3 s between one car and the next


def test_a_dense_stream_makes_us_wait_at_the_line():
    """No gap to cross in: from 8 m short of the line at 8 m/s we brake for the waiting line."""
    ctx = crossing_context()
    g = plan(ctx, 44.0, 8.0, STREAM)
    assert g.waiting and g.accel < -2.0
    assert "fl.5" in g.handled and "fl.0" not in g.handled  # those still to cross, not those gone by


def test_a_wide_gap_is_taken_at_full_throttle():
    """The last car has just crossed, the next is 80 m away: we go."""
    ctx = crossing_context()
    g = plan(ctx, 40.0, 5.0, [5.0, -80.0])
    assert g.feasible and not g.waiting and g.accel > 2.0


def test_in_closed_loop_we_stop_short_of_the_stream_and_stay_there():
    """Following its own plan for 8 s while car after car goes by, the ego stops before the crossing
    lane and does not creep on into it (the waiting line is measured on the drivers' path, so it
    stands still between samples)."""
    ctx = crossing_context()
    x, v, stream = 30.0, 6.0, np.array(STREAM)
    fronts = []
    for _ in range(80):
        g = plan(ctx, x, v, list(stream))
        assert g is not None  # the stream is still coming
        v = max(v + g.accel * 0.1, 0.0)
        x += v * 0.1
        stream = stream + 1.0  # 10 m/s
        fronts.append(x + 2.45)
    assert max(fronts) < CROSS_X - 0.5 * LANE_W - 0.9  # never into the lane the stream crosses on
    assert v < 0.05 and fronts[-1] - fronts[-20] < 0.05  # standing, not creeping


def test_a_driver_behind_us_in_our_lane_forbids_a_slow_merge():
    """A blind driver coming up behind in our own lane at 14 m/s: creeping on at 2 m/s would be
    rear-ended, so the plan accelerates (it will not brake in front of it)."""
    ctx = crossing_context()
    sc = scene(0, 50.0, speed=8.0, agent_rows=[{"id": "fl.b", "role": "flow", "x": 30.0, "y": 0.0, "yaw": 0.0,
                                                "speed": 14.0}])
    g = blind_gap(*ctx, sc, 50.0, 8.0, sc.ego)
    assert g is not None and g.accel > 0.0


def test_a_shallow_crossing_leaves_gaps_that_the_boxes_fit_in():
    """A left turn meets the oncoming lane at about 135 degrees. Cars 25 m apart at 10 m/s (2.5 s
    from one to the next, upstream's spacing): measured along the route, a car crossing at that
    angle counts with its whole diagonal extent and no gap was long enough. With the two boxes
    themselves the ego waits, takes one, and crosses without touching a car."""
    yaw = 3 * np.pi / 4
    ctx = crossing_context(yaw)
    d = np.array([np.cos(yaw), np.sin(yaw)])
    x, v, stream = 40.0, 0.0, np.array([-5.0 - 25.0 * k for k in range(12)])  # m along the flow lane, from the crossing
    clearance = []
    for step in range(150):
        rows = [{"id": f"fl.{k}", "role": "flow", "x": CROSS_X + s_k * d[0], "y": s_k * d[1], "yaw": yaw, "speed": 10.0}
                for k, s_k in enumerate(stream)]
        sc = scene(step, x, speed=v, agent_rows=rows)
        ctx[1].observe(sc.agents, sc.time)
        g = blind_gap(*ctx, sc, x, v, sc.ego)
        v = min(max(v + (g.accel if g is not None else 2.0) * 0.1, 0.0), 10.0)
        x += v * 0.1
        stream = stream + 1.0
        clearance.append(box_clearance(x, 0.0, 0.0, sc.ego.length, sc.ego.width, CROSS_X + stream * d[0],
                                       stream * d[1], yaw, 4.6, 1.85).min())
    assert x > CROSS_X + 20.0  # across, and on its way
    assert min(clearance) > 0.0  # never touched a car of the stream


def test_a_crossing_driver_outside_the_flow_is_planned_against_as_one_that_will_not_yield():
    """A background car crosses in the flow's wide gap, 30 m short of our path at 10 m/s: going at
    full throttle would meet it there. The gap plan counts it like the flow's cars (a timed gap that
    such a driver then closes was lost at the last moment on 2084, with a hard brake past the
    waiting line) and does not start into it."""
    ctx = crossing_context()
    rows = flow_cars([5.0, -80.0]) + [{"id": "bg.0", "role": "background", "x": CROSS_X, "y": -30.0,
                                       "yaw": np.pi / 2, "speed": 10.0}]
    sc = scene(0, 40.0, speed=5.0, agent_rows=rows)
    ctx[1].observe(sc.agents, sc.time)
    g = blind_gap(*ctx, sc, 40.0, 5.0, sc.ego)
    assert "bg.0" in g.handled
    assert g.accel < 2.0  # not the full-throttle start of the wide gap alone
    ctx = crossing_context()
    alone = plan(ctx, 40.0, 5.0, [5.0, -80.0])
    assert alone.accel > 2.0  # which it would take without the background car


def _waiting_line_everywhere(route, front, ego_width, px, py, length, width):
    """gaps.waiting_line measuring every route point ahead against every path segment: the plain
    form that its pruning must agree with."""
    from caad_sim.geometry.frames import wrap_angle
    from caad_sim.policies.expert.config import DEFAULT

    ahead = np.flatnonzero((route.s > front) & (route.s < front + DEFAULT.gaps.line_lookahead))
    if not len(ahead):
        return np.inf
    pts, heading = route.points[ahead], route.heading[ahead]
    a = np.stack([px[:, :-1], py[:, :-1]], -1)
    d = np.stack([px[:, 1:], py[:, 1:]], -1) - a
    rel = pts[:, None, None, :] - a[None]
    t = np.clip(np.einsum("makj,akj->mak", rel, d) / np.maximum(np.einsum("akj,akj->ak", d, d), 1e-9), 0.0, 1.0)
    dist = np.linalg.norm(rel - t[..., None] * d[None], axis=-1)
    theta = wrap_angle(np.arctan2(d[..., 1], d[..., 0])[None] - heading[:, None, None])
    across = np.abs(np.sin(theta)) * length[None, :, None] / 2 + np.abs(np.cos(theta)) * width[None, :, None] / 2
    along = np.abs(np.cos(theta)) * length[None, :, None] / 2 + np.abs(np.sin(theta)) * width[None, :, None] / 2
    hit = dist < 0.5 * ego_width + across + DEFAULT.gaps.corridor_margin
    first = np.flatnonzero(hit.any(axis=(1, 2)))
    if not len(first):
        return np.inf
    m = first[0]
    return float(route.s[ahead[m]] - along[m][hit[m]].max()) - DEFAULT.gaps.cross_margin - DEFAULT.gaps.wait_buffer


def test_the_waiting_line_measures_only_what_can_reach_the_route_and_finds_the_same_line():
    """waiting_line skips the route points and drivers whose paths' boxes lie out of reach of each
    other: on random routes and straight forecast paths it gives the plain form's line exactly."""
    from types import SimpleNamespace

    from caad_sim.geometry.polyline import Polyline
    from caad_sim.policies.expert.config import DEFAULT
    from caad_sim.policies.expert.gaps import waiting_line

    rng = np.random.default_rng(3)
    found = 0
    for _ in range(300):
        n = int(rng.integers(20, 150))
        heading = np.cumsum(rng.normal(0.0, 0.05, n))
        route = Polyline(np.cumsum(np.stack([np.cos(heading), np.sin(heading)], -1), axis=0))
        agents = int(rng.integers(1, 8))
        start = route.points[rng.integers(0, n, agents)] + rng.normal(0.0, 15.0, (agents, 2))
        yaw, speed = rng.uniform(-np.pi, np.pi, agents), rng.uniform(0.0, 2.0, agents)
        steps = np.arange(101)[None]
        px = start[:, :1] + (np.cos(yaw) * speed)[:, None] * steps
        py = start[:, 1:] + (np.sin(yaw) * speed)[:, None] * steps
        length, width = rng.uniform(1.0, 6.0, agents), rng.uniform(0.5, 2.5, agents)
        front = float(rng.uniform(0.0, route.length))
        want = _waiting_line_everywhere(route, front, 1.84, px, py, length, width)
        got = waiting_line(SimpleNamespace(route=route, cfg=DEFAULT), front, 1.84, px, py, length, width)
        assert got == want or (np.isinf(got) and np.isinf(want))
        found += np.isfinite(want)
    assert found > 100  # most cases have a line to find
