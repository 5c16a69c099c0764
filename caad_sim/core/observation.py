"""The Observation contract: a fixed-size, ego-frame, vectorised view of the Scene with a short
history, which is all a learned policy may read."""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from caad_sim.core.progress import RouteTracker, stop_lines_on
from caad_sim.core.types import AGENT_KINDS, DEFAULT_SPEED_LIMIT, LANE_KINDS, MapData, Route, Scene
from caad_sim.geometry.boxes import box_corners
from caad_sim.geometry.frames import to_ego_frame, wrap_angle
from caad_sim.geometry.sight import sight_blocked

OBSERVATION_VERSION = "caad-obs-2"  # 2: agents a camera could not see are left out (occluded_agents)
# Observations of these versions have the same fields and shapes; a checkpoint trained on one reads the other
SAME_LAYOUT = ("caad-obs-1", "caad-obs-2")
HISTORY_STEPS = 21  # 2 s at 10 Hz, the present included
MAX_AGENTS = 32
AGENT_RADIUS = 60.0  # m
ROUTE_POINTS = 25  # every 2 m, 50 m ahead
ROUTE_STEP = 2.0
MAX_POLYLINES = 32
POLYLINE_POINTS = 20
MAP_RADIUS = 50.0
AGENT_FEATURES = ("x", "y", "cos_yaw", "sin_yaw", "speed", "length", "width")
LIGHT_STATES = ("none", "green", "yellow", "red")
STOP_KINDS = ("none", "traffic_light", "stop_sign")
STOP_LOOKAHEAD = 60.0
# Occlusion: a roof camera 0.8 m ahead of the ego's centre (Bench2Drive's CAM_FRONT at x = 0.8 m,
# z = 1.6 m) does not see an agent whose box corners and centre are all behind parked vehicles or
# tall props. Cones and barriers stand lower than the camera and hide nothing.
SENSOR_AHEAD = 0.8
LOW_PROPS = ("static.prop.cone", "static.prop.barrier")


def occluded_agents(agents, ego) -> np.ndarray:
    """(n,) bool: the agents within AGENT_RADIUS that the ego's camera cannot see, because every
    sight line to their box (four corners and the centre) runs through an occluder's box: a
    parked vehicle or a tall static prop (role "parked"), never the agent itself."""
    hidden = np.zeros(len(agents), dtype=bool)
    occluder = (agents.role == "parked") & ~np.isin(agents.type_id, LOW_PROPS)
    if not occluder.any():
        return hidden
    near = np.flatnonzero(np.hypot(agents.x - ego.x, agents.y - ego.y) <= AGENT_RADIUS)
    occ = np.flatnonzero(occluder)
    origin = (ego.x + SENSOR_AHEAD * math.cos(ego.yaw), ego.y + SENSOR_AHEAD * math.sin(ego.yaw))
    corners = box_corners(agents.x[near], agents.y[near], agents.yaw[near], agents.length[near], agents.width[near])
    samples = np.concatenate([corners, np.stack([agents.x[near], agents.y[near]], axis=-1)[:, None]], axis=1)
    blocked = sight_blocked(origin, samples.reshape(-1, 2), agents.x[occ], agents.y[occ], agents.yaw[occ],
                            agents.length[occ], agents.width[occ]).reshape(len(near), 5, len(occ))
    blocked &= near[:, None, None] != occ[None, None, :]  # an occluder does not hide itself
    hidden[near] = np.all(np.any(blocked, axis=2), axis=1)
    return hidden


@dataclass(frozen=True)
class Observation:
    version: str
    ego_status: np.ndarray  # (6,) speed, acc_lon, acc_lat, yaw_rate, steer, speed_limit
    command: int  # index into world.COMMANDS
    target_point: np.ndarray  # (2,)
    route: np.ndarray  # (ROUTE_POINTS, 2)
    route_mask: np.ndarray  # (ROUTE_POINTS,)
    agents: np.ndarray  # (MAX_AGENTS, HISTORY_STEPS, 7), oldest first, in the present ego frame
    agents_mask: np.ndarray  # (MAX_AGENTS, HISTORY_STEPS)
    agents_kind: np.ndarray  # (MAX_AGENTS,) index into AGENT_KINDS, -1 if empty
    map_polylines: np.ndarray  # (MAX_POLYLINES, POLYLINE_POINTS, 2)
    map_mask: np.ndarray  # (MAX_POLYLINES, POLYLINE_POINTS)
    map_kind: np.ndarray  # (MAX_POLYLINES,) index into LANE_KINDS, -1 if empty
    traffic_light: int  # index into LIGHT_STATES for the next stop line on the route
    stop_kind: int  # index into STOP_KINDS
    stop_distance: float  # m along the route from the ego centre to that stop line, -1 if none


class ObservationBuilder:
    """Keeps the history and the ego's route progress; one per episode.

    Everything static per route (lane polylines, target points' route positions, stop lines on
    the route) is computed once here; a step is a handful of array operations over the whole
    history, whatever the number of agents."""

    def __init__(self, map_data: MapData, route: Route):
        self.map, self.route = map_data, route
        # per kept step: (agent codes, (n, 6) world-frame x, y, yaw, speed, length, width)
        self.history: deque = deque(maxlen=HISTORY_STEPS)
        self._codes: dict[str, int] = {}  # agent id -> small int, stable for the episode
        self._ids: list[str] = []  # code -> agent id
        self.tracker = RouteTracker(route)
        self.slot_ids: list[str] = []  # the agent id in each filled slot (training labels; not in the Observation)
        self.stops = stop_lines_on(map_data, route)  # (route s of the line, stop line)
        self._target_s = np.array([route.polyline.project(t)[0] for t in route.target_points])
        lanes = list(map_data.lanes.values())
        self._lane_pts = np.stack([lane.polyline.interpolate(np.linspace(0.0, lane.polyline.length, POLYLINE_POINTS))[0]
                                   for lane in lanes]) if lanes else np.zeros((0, POLYLINE_POINTS, 2))
        self._lane_kind = np.array([LANE_KINDS.index(lane.kind) for lane in lanes], dtype=int)
        self._speed_limit = {lid: lane.speed_limit for lid, lane in map_data.lanes.items()}

    def build(self, scene: Scene) -> Observation:
        ego = scene.ego
        hidden = occluded_agents(scene.agents, ego)
        seen = scene.agents.select(~hidden) if hidden.any() else scene.agents
        self._remember(seen)
        s_ego = self.tracker.update(ego.xy)
        route = self.route
        lane = route.lane_ids[self.tracker.index]
        ego_status = np.array([ego.speed, ego.acc_lon, ego.acc_lat, ego.yaw_rate, ego.steer,
                               self._speed_limit.get(lane, DEFAULT_SPEED_LIMIT)])
        # route ahead
        s_pts = s_ego + np.arange(ROUTE_POINTS) * ROUTE_STEP
        mask = s_pts <= route.length
        xy = np.empty((ROUTE_POINTS, 2))
        xy[:, 0], xy[:, 1] = np.interp(s_pts, route.s, route.points[:, 0]), np.interp(s_pts, route.s, route.points[:, 1])
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)  # the ego frame's rotation, shared by every feature
        route_pts = np.where(mask[:, None], to_ego_frame(xy, ego.x, ego.y, ego.yaw, c, s), 0.0)
        # target point: the first sparse target at least 5 m ahead along the route
        ahead = np.flatnonzero(self._target_s > s_ego + 5.0)
        k = int(ahead[0]) if len(ahead) else len(self._target_s) - 1
        target = to_ego_frame(route.target_points[k], ego.x, ego.y, ego.yaw, c, s)
        command = int(route.command[self.tracker.index])
        agents, agents_mask, agents_kind = self._agents(seen, ego, c, s)
        polylines, map_mask, map_kind = self._map(ego, c, s)
        light, kind, dist = 0, 0, -1.0
        for s_line, sl in self.stops:
            if s_line - s_ego > -1.0 and s_line - s_ego < STOP_LOOKAHEAD:
                kind = STOP_KINDS.index(sl.kind)
                state = scene.signals.get(sl.id, "green")
                light = LIGHT_STATES.index(state) if sl.kind == "traffic_light" and state in LIGHT_STATES else 0
                dist = s_line - s_ego
                break
        return Observation(
            OBSERVATION_VERSION, ego_status, command, target, route_pts, mask, agents, agents_mask, agents_kind,
            polylines, map_mask, map_kind, light, kind, float(dist),
        )

    def _remember(self, agents) -> None:
        codes = self._codes
        for aid in agents.ids:
            if aid not in codes:
                codes[aid] = len(self._ids)
                self._ids.append(aid)
        rows = np.empty((len(agents), 6))
        for k, column in enumerate((agents.x, agents.y, agents.yaw, agents.speed, agents.length, agents.width)):
            rows[:, k] = column
        self.history.append((np.array([codes[a] for a in agents.ids], dtype=np.intp), rows))

    def _agents(self, now, ego, c: float, s: float):
        out = np.zeros((MAX_AGENTS, HISTORY_STEPS, len(AGENT_FEATURES)))
        mask = np.zeros((MAX_AGENTS, HISTORY_STEPS), dtype=bool)
        kinds = np.full(MAX_AGENTS, -1, dtype=int)
        self.slot_ids = []
        if len(now) == 0:
            return out, mask, kinds
        # the present's nearest agents within the radius, nearest first, take the slots
        d = np.hypot(now.x - ego.x, now.y - ego.y)
        order = np.argsort(d, kind="stable")
        chosen = order[d[order] <= AGENT_RADIUS][:MAX_AGENTS]
        self.slot_ids = [now.ids[i] for i in chosen]
        kinds[: len(chosen)] = [AGENT_KINDS.index(k) for k in now.kind[chosen]]
        slot_of = np.full(len(self._ids), -1, dtype=np.intp)
        slot_of[self.history[-1][0][chosen]] = np.arange(len(chosen))
        # every kept step at once: which slot each past row fills, at which time index
        offset = HISTORY_STEPS - len(self.history)
        codes = np.concatenate([step_codes for step_codes, _ in self.history])
        rows = np.concatenate([step_rows for _, step_rows in self.history])
        when = np.repeat(np.arange(offset, HISTORY_STEPS), [len(step_codes) for step_codes, _ in self.history])
        slots = slot_of[codes]
        ok = slots >= 0
        j, t, f = slots[ok], when[ok], rows[ok]
        feats = np.empty((len(f), len(AGENT_FEATURES)))
        feats[:, :2] = to_ego_frame(f[:, :2], ego.x, ego.y, ego.yaw, c, s)
        yaw = wrap_angle(f[:, 2] - ego.yaw)
        feats[:, 2], feats[:, 3], feats[:, 4:] = np.cos(yaw), np.sin(yaw), f[:, 3:]
        out[j, t] = feats
        mask[j, t] = True
        return out, mask, kinds

    def _map(self, ego, c: float, s: float):
        polylines = np.zeros((MAX_POLYLINES, POLYLINE_POINTS, 2))
        mask = np.zeros((MAX_POLYLINES, POLYLINE_POINTS), dtype=bool)
        kinds = np.full(MAX_POLYLINES, -1, dtype=int)
        pts = self._lane_pts
        d = np.hypot(pts[:, :, 0] - ego.x, pts[:, :, 1] - ego.y).min(axis=1)
        near = np.flatnonzero(d <= MAP_RADIUS)
        near = near[np.argsort(d[near], kind="stable")][:MAX_POLYLINES]  # nearest first, ties by lane order
        n = len(near)
        polylines[:n] = to_ego_frame(pts[near], ego.x, ego.y, ego.yaw, c, s)
        mask[:n] = True
        kinds[:n] = self._lane_kind[near]
        return polylines, mask, kinds
