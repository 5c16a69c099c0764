"""Per-step infraction detectors, one small class each (the shape of Waymax's metrics), on the
leaderboard's definitions (research bench2drive.md §1.2-1.4).

Every criterion reads only the Scene and the static MapData/Route: never the simulator.
CARLA's criteria search a window of route points per 20 Hz tick; we tick at 10 Hz, so each window
is doubled to search the same distance per second (docs/metrics.md).
"""

from __future__ import annotations

import math

import numpy as np
from shapely.geometry import LineString

from caad_sim import STEP_S
from caad_sim.core.types import MapData, Route, Scene
from caad_sim.core.vocab import AgentKind, Infraction
from caad_sim.geometry.boxes import boxes_overlap
from caad_sim.geometry.frames import wrap_angle
from caad_sim.metrics import events as ev

TICK_RATIO = 2  # 20 Hz leaderboard ticks per caad-sim step


class Criterion:
    """reset() once per route, update() every step, terminate() once at the end."""

    name = "criterion"

    def reset(self, map_data: MapData, route: Route) -> None:
        self.map, self.route = map_data, route

    def update(self, scene: Scene) -> list[ev.Event]:
        return []

    def terminate(self, scene: Scene) -> list[ev.Event]:
        return []


def _passed(route: Route, start: int, window: int, xy: np.ndarray) -> int:
    """The leaderboard's rule: the last route index in [start, start+window] whose forward
    vector points away from the ego (dot(ego - point, forward) > 0), or start if none."""
    end = min(start + window + 1, len(route.points))
    pts, fwd = route.points[start:end], route.forward[start:end]
    ahead = (xy[0] - pts[:, 0]) * fwd[:, 0] + (xy[1] - pts[:, 1]) * fwd[:, 1] > 0
    hits = np.flatnonzero(ahead)
    return start + int(hits[-1]) if len(hits) else start


class RouteCompletion(Criterion):
    name = "route_completion"
    WINDOW = 2 * TICK_RATIO
    PERCENTAGE_THRESHOLD = 99.0
    DISTANCE_THRESHOLD = 10.0

    def reset(self, map_data, route):
        super().reset(map_data, route)
        self.index = 0
        self.percent = route.s / max(route.length, 1e-9) * 100.0
        self.value = 0.0
        self.success = False

    def update(self, scene):
        xy = scene.ego.xy
        self.index = _passed(self.route, self.index, self.WINDOW, xy)
        self.value = round(float(self.percent[self.index]), 2)
        if self.value > self.PERCENTAGE_THRESHOLD and np.linalg.norm(xy - self.route.points[-1]) < self.DISTANCE_THRESHOLD:
            self.success = True
            self.value = 100.0
        return []


class OutsideRouteLanes(Criterion):
    """Share of the travelled route distance driven off the driving lanes or against traffic."""

    name = Infraction.OUTSIDE_ROUTE_LANES
    ALLOWED_OUT_DISTANCE = 0.5
    MAX_VEHICLE_ANGLE = np.deg2rad(120.0)
    WINDOW = 3 * TICK_RATIO

    def reset(self, map_data, route):
        super().reset(map_data, route)
        self.index = 0
        self.total = 0.0
        self.wrong = 0.0
        self.first_step = None
        self.first_xy = (0.0, 0.0)

    def is_outside(self, scene) -> tuple[bool, bool]:
        """(outside the driving lanes, in a lane of the opposite direction)."""
        ego = scene.ego
        lane, dist, heading = self.map.nearest_lane(ego.xy)
        outside = dist > 0.5 * lane.width + self.ALLOWED_OUT_DISTANCE
        wrong = False
        if scene.scenario.wrong_direction_test and not lane.in_junction and not outside:
            wrong = abs(float(wrap_angle(ego.yaw - heading))) > self.MAX_VEHICLE_ANGLE
        return outside, wrong

    def update(self, scene):
        outside, wrong = self.is_outside(scene)
        new = _passed(self.route, self.index, self.WINDOW, scene.ego.xy)
        if new != self.index:
            dist = float(self.route.s[new] - self.route.s[self.index])
            self.total += dist
            if outside or wrong:
                self.wrong += dist
                if self.first_step is None:
                    self.first_step, self.first_xy = scene.step, (scene.ego.x, scene.ego.y)
            self.index = new
        return []

    @property
    def percentage(self) -> float:
        return 100.0 * self.wrong / self.total if self.total > 0 else 0.0

    def terminate(self, scene):
        if self.wrong <= 0:
            return []
        pct, metres = self.percentage, round(self.wrong, 3)
        step = self.first_step if self.first_step is not None else scene.step
        return [ev.Event(Infraction.OUTSIDE_ROUTE_LANES, step, step * STEP_S, ev.outside_lanes_message(metres, pct),
                         *self.first_xy, value=round(pct, 2), distance=metres)]


class Collision(Criterion):
    """Ego box against every agent box, with the leaderboard's de-duplication."""

    name = "collision"
    EPSILON = 0.1  # m/s: ignore collisions while the ego is (almost) stopped
    MAX_ID_TIME = 5.0  # s
    MIN_AREA_OF_COLLISION = 5.0  # m

    def reset(self, map_data, route):
        super().reset(map_data, route)
        self.last_id = None
        self.last_time = -np.inf
        self.registered: list[np.ndarray] = []

    def update(self, scene):
        ego, agents = scene.ego, scene.agents
        if len(agents) == 0:
            return []
        near = np.hypot(agents.x - ego.x, agents.y - ego.y) < 0.5 * (agents.length + ego.length) + 3.0
        if not np.any(near):
            return []
        idx = np.flatnonzero(near)
        hit = boxes_overlap(ego.x, ego.y, ego.yaw, ego.length, ego.width, agents.x[idx], agents.y[idx],
                            agents.yaw[idx], agents.length[idx], agents.width[idx])
        out = []
        for i in idx[hit]:
            other = str(agents.ids[i])
            if other == self.last_id and scene.time - self.last_time < self.MAX_ID_TIME:
                continue
            if any(np.linalg.norm(ego.xy - p) <= self.MIN_AREA_OF_COLLISION for p in self.registered):
                continue
            if ego.speed < self.EPSILON:
                continue
            kind = str(agents.kind[i])
            key = (Infraction.COLLISIONS_PEDESTRIAN if kind == AgentKind.PEDESTRIAN
                   else Infraction.COLLISIONS_LAYOUT if kind == AgentKind.STATIC else Infraction.COLLISIONS_VEHICLE)
            out.append(ev.Event(key, scene.step, scene.time,
                                ev.collision_message(str(agents.type_id[i]), other, ego.x, ego.y),
                                ego.x, ego.y, other_id=other))
            self.registered.append(ego.xy.copy())
            self.last_id, self.last_time = other, scene.time
        return out


def _tail_segment(ego) -> LineString:
    """From 0.8 half-lengths behind the centre to 1 m behind the rear bumper (CARLA's red-light test)."""
    half = 0.5 * ego.length
    back = -np.array([np.cos(ego.yaw), np.sin(ego.yaw)])
    return LineString([ego.xy + back * 0.8 * half, ego.xy + back * (half + 1.0)])


class RunningRedLight(Criterion):
    name = Infraction.RED_LIGHT
    DISTANCE_LIGHT = 15.0

    def reset(self, map_data, route):
        super().reset(map_data, route)
        self.lines = [sl for sl in map_data.stop_lines if sl.kind == "traffic_light"]
        self.last_light = None

    def update(self, scene):
        ego = scene.ego
        out = []
        tail = None
        for sl in self.lines:
            if scene.signals.get(sl.id) != "red":
                continue
            if math.hypot(ego.x - sl.position[0], ego.y - sl.position[1]) > self.DISTANCE_LIGHT or sl.id == self.last_light:
                continue
            if np.cos(ego.yaw - sl.heading) <= 0:
                continue
            tail = tail or _tail_segment(ego)
            if tail.intersects(LineString(sl.segment)):
                self.last_light = sl.id
                out.append(ev.Event(Infraction.RED_LIGHT, scene.step, scene.time,
                                    ev.red_light_message(sl.id, *sl.position), *sl.position, other_id=sl.id))
        return out


class RunningStop(Criterion):
    """A stop sign's zone is the last 4 m of its lane before the line; the ego must drop below
    0.1 m/s at least once while it is affected by the zone (docs/metrics.md)."""

    name = Infraction.STOP_INFRACTION
    PROXIMITY_THRESHOLD = 4.0
    SPEED_THRESHOLD = 0.1
    WAYPOINT_STEP = 0.5
    ZONE_LENGTH = 4.0
    ZONE_SCALE = 1.2

    def reset(self, map_data, route):
        super().reset(map_data, route)
        self.signs = [sl for sl in map_data.stop_lines if sl.kind == "stop_sign"]
        self.zones = {}
        for sl in self.signs:
            fwd = np.array([np.cos(sl.heading), np.sin(sl.heading)])
            centre = sl.position - fwd * 0.5 * self.ZONE_LENGTH
            self.zones[sl.id] = (centre, fwd, 0.5 * self.ZONE_LENGTH * self.ZONE_SCALE, 0.5 * sl.width * self.ZONE_SCALE)
        self.target = None
        self.stopped = False

    def _affected(self, ego, sl) -> bool:
        centre, fwd, half_len, half_w = self.zones[sl.id]
        if math.hypot(ego.x - centre[0], ego.y - centre[1]) > self.PROXIMITY_THRESHOLD:
            return False
        heading = np.array([np.cos(ego.yaw), np.sin(ego.yaw)])
        if float(heading @ fwd) < -0.17:
            return False
        steps = np.arange(0.0, self.PROXIMITY_THRESHOLD + 1e-9, self.WAYPOINT_STEP)
        pts = ego.xy + steps[:, None] * heading
        rel = pts - centre
        along = rel @ fwd
        across = rel @ np.array([-fwd[1], fwd[0]])
        return bool(np.any((np.abs(along) <= half_len) & (np.abs(across) <= half_w)))

    def update(self, scene):
        ego = scene.ego
        if self.target is None:
            for sl in self.signs:
                if self._affected(ego, sl):
                    self.target, self.stopped = sl, False
                    break
        if self.target is None:
            return []
        if ego.speed < self.SPEED_THRESHOLD:
            self.stopped = True
        if self._affected(ego, self.target):
            return []
        sl, stopped = self.target, self.stopped
        self.target = None
        if stopped:
            return []
        return [ev.Event(Infraction.STOP_INFRACTION, scene.step, scene.time, ev.stop_message(sl.id, *sl.position),
                         *sl.position, other_id=sl.id)]


class InRoute(Criterion):
    """Route deviation: 30 m from the route, or more than 30 % of its length driven over 15 m off it."""

    name = Infraction.ROUTE_DEV
    WINDOW = 5 * TICK_RATIO
    OFFROAD_MIN = 15.0
    OFFROAD_MAX = 30.0
    MAX_ROUTE_PERCENTAGE = 30.0

    def reset(self, map_data, route):
        super().reset(map_data, route)
        self.index = 0
        self.in_safe_route = True
        self.out_distance = 0.0
        self.fired = False

    def update(self, scene):
        if self.fired:
            return []
        xy = scene.ego.xy
        end = min(self.index + self.WINDOW + 1, len(self.route.points))
        d = np.linalg.norm(self.route.points[self.index:end] - xy, axis=1)
        closest = self.index + int(len(d) - 1 - np.argmin(d[::-1]))  # ties go to the farther point
        shortest = float(d[closest - self.index])
        off_route = True
        if shortest < self.OFFROAD_MAX:
            off_route = False
            self.in_safe_route = shortest < self.OFFROAD_MIN
        if closest != self.index:
            new_dist = float(self.route.s[closest] - self.route.s[self.index])
            if not self.in_safe_route:
                self.out_distance += new_dist
                if 100.0 * self.out_distance / self.route.length > self.MAX_ROUTE_PERCENTAGE:
                    off_route = True
            self.index = closest
        if not off_route:
            return []
        self.fired = True
        return [ev.Event(Infraction.ROUTE_DEV, scene.step, scene.time, ev.route_deviation_message(*xy), *xy, terminal=True)]


class ActorBlocked(Criterion):
    """Below 0.1 m/s for more than 60 s; off while a scenario with a timeout runs."""

    name = Infraction.VEHICLE_BLOCKED
    MIN_SPEED = 0.1
    MAX_TIME = 60.0

    def reset(self, map_data, route):
        super().reset(map_data, route)
        self.since = None
        self.fired = False

    def update(self, scene):
        if self.fired or not scene.scenario.actor_blocked_test:
            self.since = None
            return []
        if scene.ego.speed >= self.MIN_SPEED:
            self.since = None
            return []
        if self.since is None:
            self.since = scene.time
        elif scene.time - self.since > self.MAX_TIME:
            self.fired = True
            return [ev.Event(Infraction.VEHICLE_BLOCKED, scene.step, scene.time, ev.blocked_message(scene.ego.x, scene.ego.y),
                             scene.ego.x, scene.ego.y, terminal=True)]
        return []


class MinimumSpeed(Criterion):
    """Ego speed against the mean speed of the background traffic, at 20 route checkpoints."""

    name = Infraction.MIN_SPEED_INFRACTIONS
    CHECKPOINTS = 20
    WINDOW = 2 * TICK_RATIO
    END_FRACTION = 0.95

    def reset(self, map_data, route):
        super().reset(map_data, route)
        self.index = 0
        cuts = np.arange(1, self.CHECKPOINTS + 1) * route.length / self.CHECKPOINTS
        self.checkpoint_index = np.minimum(np.searchsorted(route.s, cuts - 1e-9), len(route.s) - 1)
        self.checkpoint = 0
        self._reset_sums()

    def _reset_sums(self):
        self.ego_sum = 0.0
        self.bg_sum = 0.0
        self.points = 0

    def _emit(self, scene) -> ev.Event:
        value = round(self.ego_sum / self.bg_sum * 100.0, 2) if self.points > 0 and self.bg_sum > 0 else 100.0
        self._reset_sums()
        return ev.Event(Infraction.MIN_SPEED_INFRACTIONS, scene.step, scene.time, ev.min_speed_message(value),
                        scene.ego.x, scene.ego.y, value=value)

    def update(self, scene):
        agents = scene.agents
        bg = agents.background_vehicles
        if np.any(bg):
            self.ego_sum += scene.ego.speed
            self.bg_sum += float(np.mean(agents.speed[bg]))
            self.points += 1
        self.index = _passed(self.route, self.index, self.WINDOW, scene.ego.xy)
        out = []
        while self.checkpoint < self.CHECKPOINTS and self.index >= self.checkpoint_index[self.checkpoint]:
            out.append(self._emit(scene))
            self.checkpoint += 1
        return out

    def terminate(self, scene):
        if self.checkpoint < self.CHECKPOINTS and self.route.s[self.index] > self.END_FRACTION * self.route.length:
            self.checkpoint = self.CHECKPOINTS
            return [self._emit(scene)]
        return []


class YieldToEmergencyVehicle(Criterion):
    """While the emergency-vehicle scenario runs, the ego fails if it is still in front of the EV
    when the scenario ends."""

    name = Infraction.YIELD_EMERGENCY_VEHICLE_INFRACTIONS

    def reset(self, map_data, route):
        super().reset(map_data, route)
        self.active = False
        self.failing = False
        self.done = False

    def _status(self, scene):
        ev_id = scene.scenario.emergency_vehicle
        if not ev_id:
            return None
        k = np.flatnonzero(scene.agents.ids == ev_id)
        if not len(k):
            return None
        i = int(k[0])
        fwd = np.array([np.cos(scene.agents.yaw[i]), np.sin(scene.agents.yaw[i])])
        return float(fwd @ (scene.ego.xy - np.array([scene.agents.x[i], scene.agents.y[i]]))) > 0

    def update(self, scene):
        if self.done:
            return []
        running = bool(scene.scenario.emergency_vehicle)
        if running:
            self.active = True
            status = self._status(scene)
            if status is not None:
                self.failing = status
            return []
        if self.active:  # the scenario just ended
            self.done = True
            return self._result(scene)
        return []

    def _result(self, scene):
        if not self.failing:
            return []
        return [ev.Event(Infraction.YIELD_EMERGENCY_VEHICLE_INFRACTIONS, scene.step, scene.time, ev.YIELD_EMERGENCY_MESSAGE,
                         scene.ego.x, scene.ego.y)]

    def terminate(self, scene):
        if self.active and not self.done:
            self.done = True
            return self._result(scene)
        return []


class ScenarioTimeout(Criterion):
    """240 s after a scenario starts. Unreachable under the 200 s cap, kept for fidelity."""

    name = Infraction.SCENARIO_TIMEOUTS
    TIMEOUT = 240.0

    def reset(self, map_data, route):
        super().reset(map_data, route)
        self.fired = False

    def update(self, scene):
        start = scene.scenario.started_at
        if self.fired or start is None or not scene.scenario.running:
            return []
        if scene.time - float(start) > self.TIMEOUT:
            self.fired = True
            return [ev.Event(Infraction.SCENARIO_TIMEOUTS, scene.step, scene.time, ev.SCENARIO_TIMEOUT_MESSAGE,
                             scene.ego.x, scene.ego.y)]
        return []


CRITERIA = {
    c.name: c for c in (
        RouteCompletion, OutsideRouteLanes, Collision, RunningRedLight, RunningStop, InRoute, ActorBlocked,
        MinimumSpeed, YieldToEmergencyVehicle, ScenarioTimeout,
    )
}


class CriteriaSet:
    """All criteria of a route, updated together; the route completion one is kept at hand."""

    def __init__(self, map_data: MapData, route: Route):
        self.by_name = {name: cls() for name, cls in CRITERIA.items()}
        for c in self.by_name.values():
            c.reset(map_data, route)
        self.completion = self.by_name[RouteCompletion.name]
        self.outside = self.by_name[OutsideRouteLanes.name]
        assert isinstance(self.completion, RouteCompletion) and isinstance(self.outside, OutsideRouteLanes)

    def update(self, scene: Scene) -> list[ev.Event]:
        return [e for c in self.by_name.values() for e in c.update(scene)]

    def terminate(self, scene: Scene) -> list[ev.Event]:
        return [e for c in self.by_name.values() for e in c.terminate(scene)]
