"""A plain PDM scorer for the tests: one trajectory at a time, shapely polygons and Python loops in
NAVSIM v1.1's order, written from its description (docs/pdms.md), sharing nothing with
caad_sim/metrics/pdms/ but its constants. The batched scorer must
agree with it exactly; benchmarks/pdms_throughput.py times the two against each other."""

import math

import numpy as np
import shapely
from scipy.signal import savgol_filter
from shapely.geometry import LineString, Point, Polygon

from caad_sim.core.comfort import COMFORT_BOUNDS


def _box(x, y, yaw, length, width):
    c, s = math.cos(yaw), math.sin(yaw)
    pts = []
    for dl, dw in ((1, 1), (-1, 1), (-1, -1), (1, -1)):  # front-left, rear-left, rear-right, front-right
        pts.append((x + c * dl * length / 2 - s * dw * width / 2, y + s * dl * length / 2 + c * dw * width / 2))
    return pts


def _angle(px, py, pyaw, qx, qy):
    a = math.atan2(qy - py, qx - px) - pyaw
    return abs(math.atan2(math.sin(a), math.cos(a)))


class ReferenceScorer:
    def __init__(self, lanes, on_route, drivable, intersections, centreline, p):
        self.lanes, self.on_route, self.drivable = list(lanes), list(on_route), drivable
        self.intersections, self.centre, self.p = list(intersections), LineString(centreline), p

    def areas(self, ego, b, t):
        corners = _box(ego.x[b, t], ego.y[b, t], ego.yaw[b, t], ego.length, ego.width)
        lanes_with = [sum(lane.contains(Point(c)) for c in corners) for lane in self.lanes]
        multiple = sum(n > 0 for n in lanes_with) > 1 and all(n != 4 for n in lanes_with)
        non_drivable = not all(self.drivable.contains(Point(c)) for c in corners)
        centre = Point(ego.x[b, t], ego.y[b, t])
        oncoming = not any(lane.contains(centre) for lane, r in zip(self.lanes, self.on_route) if r)
        rear = self.rear(ego, b, t)
        in_intersection = any(j.contains(Point(rear[0], rear[1])) for j in self.intersections)
        return multiple, non_drivable, oncoming, in_intersection

    def rear(self, ego, b, t):
        return (ego.x[b, t] - ego.rear_to_centre * math.cos(ego.yaw[b, t]),
                ego.y[b, t] - ego.rear_to_centre * math.sin(ego.yaw[b, t]))

    def score_one(self, ego, agents, b):  # noqa: C901 (a reference transcription, kept close to its source)
        p = self.p
        T = ego.x.shape[1]
        areas = [self.areas(ego, b, t) for t in range(T)]
        start = Polygon(_box(ego.x[0, 0], ego.y[0, 0], ego.yaw[0, 0], ego.length, ego.width))
        collided = {a for a in range(len(agents)) if start.intersects(self.agent_poly(agents, a, 0))}
        # NC
        nc, coll_step, ignore = 1.0, T, set(collided)
        for t in range(T):
            ego_poly = Polygon(_box(ego.x[b, t], ego.y[b, t], ego.yaw[b, t], ego.length, ego.width))
            for a in range(len(agents)):
                track = self.agent_poly(agents, a, t)
                if a in ignore or not ego_poly.intersects(track):
                    continue
                rx, ry = self.rear(ego, b, t)
                if ego.speed[b, t] <= p.stopped_speed:
                    kind = "stopped_ego"
                elif not agents.is_agent[a] or agents.speed[a, t] <= p.stopped_speed:
                    kind = "stopped_track"
                elif _angle(rx, ry, ego.yaw[b, t], agents.x[a, t], agents.y[a, t]) > math.radians(p.behind_deg):
                    kind = "rear"
                elif LineString([ego_poly.exterior.coords[0], ego_poly.exterior.coords[3]]).intersects(track):
                    kind = "front"
                else:
                    kind = "lateral"
                exposed = areas[t][0] or areas[t][1]
                if kind in ("front", "stopped_track") or (kind == "lateral" and exposed):
                    nc = min(nc, 0.0 if agents.is_agent[a] else p.static_collision)
                    coll_step = min(coll_step, t)
                else:
                    ignore.add(a)
        # TTC
        ttc, ttc_step, ignore = 1.0, T, set(collided)
        for t in range(T):
            for d in p.ttc_steps:
                if t + d >= agents.x.shape[1]:
                    continue
                shift = ego.speed[b, t] * d * p.dt
                bx = ego.x[b, t] + shift * math.cos(ego.yaw[b, t])
                by = ego.y[b, t] + shift * math.sin(ego.yaw[b, t])
                poly = Polygon(_box(bx, by, ego.yaw[b, t], ego.length, ego.width))
                for a in range(len(agents)):
                    if a in ignore or ego.speed[b, t] < p.ttc_stopped_speed:
                        continue
                    if not poly.intersects(self.agent_poly(agents, a, t + d)):
                        continue
                    rx, ry = self.rear(ego, b, t)
                    ang = _angle(rx, ry, ego.yaw[b, t], agents.x[a, t + d], agents.y[a, t + d])
                    exposed = areas[t][0] or areas[t][1] or areas[t][3]
                    if ang < math.radians(p.ahead_deg) or (exposed and not ang > math.radians(p.behind_deg)):
                        ttc, ttc_step = 0.0, min(ttc_step, t)
                    else:
                        ignore.add(a)
        # DAC, DDC, progress
        dac = 0.0 if any(a[1] for a in areas) else 1.0
        moves = [0.0] + [math.hypot(ego.x[b, t] - ego.x[b, t - 1], ego.y[b, t] - ego.y[b, t - 1]) if areas[t][2] else 0.0
                         for t in range(1, T)]
        h = int(round(p.ddc_horizon_s / p.dt))
        onc = max(sum(moves[max(0, t - h):t + 1]) for t in range(T))
        ddc = 1.0 if onc < p.ddc_compliance else 0.5 if onc < p.ddc_violation else 0.0
        s0 = self.centre.project(Point(ego.x[b, 0], ego.y[b, 0]))
        s1 = self.centre.project(Point(ego.x[b, -1], ego.y[b, -1]))
        return {"nc": nc, "dac": dac, "ddc": ddc, "ttc": ttc, "progress": max(s1 - s0, 0.0), "collision_step": coll_step,
                    "ttc_step": ttc_step, "oncoming_progress": onc}

    def comfortable(self, ego, b):
        """NAVSIM v1.1's six checks on one trajectory, with scipy's filter itself."""
        T, dt = ego.x.shape[1], self.p.dt
        ax = ego.accel_lon[b]
        ay = ego.accel_lat[b] if ego.accel_lat is not None else np.zeros(T)

        def smooth(x, window):
            return np.round(savgol_filter(x, window_length=min(window, T), polyorder=2), 8)

        def deriv(x, window, poly, order):
            return savgol_filter(x, window_length=min(window, T), polyorder=poly, deriv=order, delta=dt)

        heading = np.unwrap(ego.yaw[b])
        sig = {"lon_accel": smooth(ax, T), "lat_accel": smooth(ay, T),
               "jerk": deriv(smooth(np.hypot(ax, ay), 8), T, 2, 1), "lon_jerk": deriv(smooth(ax, 8), T, 2, 1),
               "yaw_rate": deriv(heading, 5, 2, 1), "yaw_accel": deriv(heading, 5, 3, 2)}
        return float(all(((sig[k] > lo) & (sig[k] < hi)).all() for k, (lo, hi) in COMFORT_BOUNDS.items()))

    @staticmethod
    def agent_poly(agents, a, t):
        return Polygon(_box(agents.x[a, t], agents.y[a, t], agents.yaw[a, t], agents.length[a], agents.width[a]))

    def score(self, ego, agents):
        """The PDMS v1.1 of each trajectory, EP normalised over the batch."""
        p = self.p
        rows = [self.score_one(ego, agents, b) for b in range(ego.x.shape[0])]
        comfort = [self.comfortable(ego, b) for b in range(len(rows))]
        masked = [r["progress"] * r["nc"] * r["dac"] for r in rows]
        best = max(masked)
        for r, m, c in zip(rows, masked, comfort):
            multi = r["nc"] * r["dac"]
            r["ep"] = m / best if best > p.progress_threshold else (0.0 if multi == 0.0 else 1.0)
            r["comfort"] = c
            r["score"] = multi * (p.w_ttc * r["ttc"] + p.w_ep * r["ep"] + p.w_comfort * c) / (p.w_ttc + p.w_ep + p.w_comfort)
        return rows


def random_scene(rng, trajectories: int = 32, agents: int = 32, steps: int = 41, agent_steps: int = 51):
    """A crossroads of two-lane roads (one lane each way, 3.5 m) and its junction box; ego
    trajectories that start in the eastbound lane and wander (into the oncoming lane, off the road,
    through the junction), and agents near them: moving cars, stopped cars and static objects.
    Returns (map parts for PDMMap.from_polygons, EgoTrajectories, AgentFutures)."""
    from caad_sim.metrics.pdms import AgentFutures, EgoTrajectories, lane_polygon

    w = 3.5
    east = lane_polygon([(-60, -w / 2), (60, -w / 2)], w)
    west = lane_polygon([(60, w / 2), (-60, w / 2)], w)
    north = lane_polygon([(w / 2 + 20, -60), (w / 2 + 20, 60)], w)
    south = lane_polygon([(-w / 2 + 20, 60), (-w / 2 + 20, -60)], w)
    turn = lane_polygon([(16.5, -w / 2), (19.0, -w / 2 + 0.5), (21.0, -w / 2 + 3.0), (21.75, 4.0)], w)
    lanes = [east, west, north, south, turn]
    on_route = [True, False, False, False, True]
    drivable = shapely.union_all(lanes + [shapely.box(-60, -6, 60, -w)])  # a shoulder south of the road
    junction = shapely.box(20 - w, -w, 20 + w, w)
    centreline = np.array([(-60.0, -w / 2), (60.0, -w / 2)])
    B, T, dt = trajectories, steps, 0.1
    # every proposal starts from the same state, as NAVSIM's do; its controls differ
    v0 = rng.uniform(0.0, 12.0)
    acc = np.clip(rng.normal(0.0, 1.5, (B, 1)) + rng.normal(0.0, 0.5, (B, T)).cumsum(axis=1) * 0.2, -7.0, 4.0)
    yaw_rate = rng.normal(0.0, 0.06, (B, 1)) + rng.normal(0.0, 0.02, (B, T)).cumsum(axis=1)
    v = np.maximum(v0 + np.concatenate([np.zeros((B, 1)), np.cumsum(acc[:, :-1] * dt, axis=1)], axis=1), 0.0)
    yaw = np.concatenate([np.zeros((B, 1)), np.cumsum(yaw_rate[:, :-1] * dt, axis=1)], axis=1)
    x0, y0 = -10.0, -w / 2 + rng.normal(0.0, 0.2)
    x = x0 + np.concatenate([np.zeros((B, 1)), np.cumsum((v * np.cos(yaw))[:, :-1] * dt, axis=1)], axis=1)
    y = y0 + np.concatenate([np.zeros((B, 1)), np.cumsum((v * np.sin(yaw))[:, :-1] * dt, axis=1)], axis=1)
    ego = EgoTrajectories(x, y, yaw, v, np.gradient(v, dt, axis=1))
    A = agents
    lane = rng.choice(3, A, p=[0.3, 0.5, 0.2])  # ours (ahead), the oncoming one, the shoulder
    ax0 = np.where(lane == 0, rng.uniform(8.0, 90.0, A), rng.uniform(-40.0, 90.0, A))
    ay0 = np.array([-w / 2, w / 2, -4.8])[lane] + rng.normal(0.0, 0.3, A)
    ayaw = np.where(lane == 1, np.pi, 0.0) + rng.normal(0.0, 0.1, A)
    kind = np.where(lane == 2, 2, rng.choice(2, A, p=[0.8, 0.2]))  # moving car, stopped car, static object
    speed = np.where(kind == 0, rng.uniform(2.0, 12.0, A), 0.0)
    ts = np.arange(agent_steps) * dt
    axx = ax0[:, None] + speed[:, None] * np.cos(ayaw)[:, None] * ts
    ayy = ay0[:, None] + speed[:, None] * np.sin(ayaw)[:, None] * ts
    length = np.where(kind == 2, rng.uniform(0.5, 1.5, A), rng.uniform(4.0, 5.5, A))
    width = np.where(kind == 2, rng.uniform(0.5, 1.0, A), rng.uniform(1.7, 2.1, A))
    futures = AgentFutures(axx, ayy, np.repeat(ayaw[:, None], agent_steps, 1), np.repeat(speed[:, None], agent_steps, 1),
                           length, width, kind != 2)
    return (lanes, on_route, drivable, [junction], centreline), ego, futures
