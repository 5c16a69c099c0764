"""The Observation contract: a fixed-size, ego-frame, vectorised view of the Scene with a short
history, which is all a learned policy may read."""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, replace

import numpy as np

from caad_sim import STEP_S
from caad_sim.core.errors import SpecError
from caad_sim.core.progress import RouteTracker, stop_lines_on
from caad_sim.core.types import AGENT_KINDS, DEFAULT_SPEED_LIMIT, LANE_KINDS, LINK_PRIORITIES, MapData, Route, Scene
from caad_sim.core.vocab import AgentRole
from caad_sim.geometry.boxes import box_corners
from caad_sim.geometry.frames import to_ego_frame, wrap_angle
from caad_sim.geometry.polyline import Polyline
from caad_sim.geometry.sight import sight_blocked

# 2: agents a camera could not see are left out (occluded_agents); 3: Observation v2, the fields
# the expert decides on (agents' blinkers, acceleration and flags, the lanes' topology, right of
# way and lights, the junction areas; an agent hidden now is kept as last seen, marked unseen)
OBSERVATION_VERSION = "caad-obs-3"
V1, V2 = "caad-obs-2", "caad-obs-3"  # the newest version of each layout, as a policy asks for it
# The layout of each version: versions of one layout have the same fields and shapes
LAYOUT = {"caad-obs-1": 1, "caad-obs-2": 1, "caad-obs-3": 2}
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
# Observation v2 (layout 2)
AGENT_ATTRS = ("acc", "turn_signal", "parked", "emergency_lights", "door_open", "visible")
ACC_WINDOW = 5  # steps (0.5 s) over which an agent's acceleration is its change of speed
MAP_ATTRS = ("in_junction", "on_route", "speed_limit", "stop_state", "priority")
STOP_STATES = ("none", "green", "yellow", "red", "stop")  # a lane's stop line: its light, or a stop sign
MAX_JUNCTIONS = 4
JUNCTION_POINTS = 16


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
    # --- layout 2 (Observation v2); None in a layout-1 Observation ---
    agents_attr: np.ndarray | None = None  # (MAX_AGENTS, len(AGENT_ATTRS)) at the present, 0 in empty slots
    map_attr: np.ndarray | None = None  # (MAX_POLYLINES, len(MAP_ATTRS)); stop_state and priority are indices, -1 none
    map_successors: np.ndarray | None = None  # (MAX_POLYLINES, MAX_POLYLINES) bool: [i, j] lane j follows lane i
    junctions: np.ndarray | None = None  # (MAX_JUNCTIONS, JUNCTION_POINTS, 2) the nearest junction areas' outlines
    junctions_mask: np.ndarray | None = None  # (MAX_JUNCTIONS,)
    route_priority: int | None = None  # index into LINK_PRIORITIES: the ego's right of way at its next junction, -1 none
    junction_distance: float | None = None  # m along the route to that junction's entry, -1 if none within STOP_LOOKAHEAD


class ObservationBuilder:
    """Keeps the history and the ego's route progress; one per episode.

    Everything static per route (lane polylines, target points' route positions, stop lines on
    the route; for layout 2 the lanes' attributes, topology and junction outlines) is computed
    once here; a step is a handful of array operations over the whole history, whatever the
    number of agents. `version` is the Observation a policy asks for (the newest by default)."""

    def __init__(self, map_data: MapData, route: Route, version: str = OBSERVATION_VERSION):
        if version not in LAYOUT:
            raise SpecError("<policy>", "observation_version", f"one of {list(LAYOUT)}", version)
        self.version, self.v2 = version, LAYOUT[version] == 2
        self.map, self.route = map_data, route
        # per kept step: (agent codes, (n, 6) world-frame x, y, yaw, speed, length, width)
        self.history: deque = deque(maxlen=HISTORY_STEPS)
        self._codes: dict[str, int] = {}  # agent id -> small int, stable for the episode
        self._ids: list[str] = []  # code -> agent id
        self._kinds: list[int] = []  # code -> index into AGENT_KINDS
        self.tracker = RouteTracker(route)
        self.slot_ids: list[str] = []  # the agent id in each filled slot (training labels; not in the Observation)
        self.stops = stop_lines_on(map_data, route)  # (route s of the line, stop line)
        self._target_s = np.array([route.polyline.project(t)[0] for t in route.target_points])
        lanes = list(map_data.lanes.values())
        self._lane_pts = np.stack([lane.polyline.interpolate(np.linspace(0.0, lane.polyline.length, POLYLINE_POINTS))[0]
                                   for lane in lanes]) if lanes else np.zeros((0, POLYLINE_POINTS, 2))
        self._lane_kind = np.array([LANE_KINDS.index(lane.kind) for lane in lanes], dtype=int)
        self._speed_limit = {lid: lane.speed_limit for lid, lane in map_data.lanes.items()}
        if self.v2:
            self._static_v2(lanes)

    def _static_v2(self, lanes) -> None:
        """Layout 2's per-route tables: each lane's attributes and stop line, the successor matrix,
        the junction outlines, and the route's junction entries with their right of way."""
        m, route = self.map, self.route
        index = {lane.id: k for k, lane in enumerate(lanes)}
        link_of = {lane_id: link for link in m.links for lane_id in link.via}
        on_route = set(route.lane_ids)
        attr = np.zeros((len(lanes), len(MAP_ATTRS)))
        for k, lane in enumerate(lanes):
            link = link_of.get(lane.id)
            attr[k] = (lane.in_junction, lane.id in on_route, lane.speed_limit, 0,
                       LINK_PRIORITIES.index(link.priority) if link and link.priority in LINK_PRIORITIES else -1)
        self._lane_attr = attr
        self._stop_of = {index[sl.lane_id]: sl for sl in m.stop_lines if sl.lane_id in index}
        self._successors = [[index[t] for t in lane.successors if t in index] for lane in lanes]
        outlines, centres = [], []
        for poly in m.junctions.values():
            ring = np.asarray(poly.exterior.coords)
            if len(ring) >= 2:
                line = Polyline(ring)
                outlines.append(line.interpolate(np.linspace(0.0, line.length, JUNCTION_POINTS, endpoint=False))[0])
                centres.append(ring[:-1].mean(axis=0))
        self._junction_pts = np.stack(outlines) if outlines else np.zeros((0, JUNCTION_POINTS, 2))
        self._junction_centre = np.asarray(centres).reshape(-1, 2)
        inside = np.asarray(route.in_junction, dtype=bool)
        entries = np.flatnonzero(inside & ~np.concatenate([[False], inside[:-1]]))
        self._entries = [(float(route.s[i]), link_of.get(route.lane_ids[i])) for i in entries]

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
        agents, agents_mask, agents_kind, present = self._agents(seen, ego, c, s)
        polylines, map_mask, map_kind, near = self._map(ego, c, s)
        light, kind, dist = 0, 0, -1.0
        for s_line, sl in self.stops:
            if s_line - s_ego > -1.0 and s_line - s_ego < STOP_LOOKAHEAD:
                kind = STOP_KINDS.index(sl.kind)
                state = scene.signals.get(sl.id, "green")
                light = LIGHT_STATES.index(state) if sl.kind == "traffic_light" and state in LIGHT_STATES else 0
                dist = s_line - s_ego
                break
        obs = Observation(
            self.version, ego_status, command, target, route_pts, mask, agents, agents_mask, agents_kind,
            polylines, map_mask, map_kind, light, kind, float(dist),
        )
        if not self.v2:
            return obs
        return replace(obs, agents_attr=self._agent_attr(seen, agents, agents_mask, present),
                       **self._map_v2(scene, ego, c, s, near, s_ego))

    def _agent_attr(self, seen, agents, agents_mask, present) -> np.ndarray:
        """Layout 2's per-slot attributes. The acceleration is the change of the tracked speed
        over the last ACC_WINDOW steps (fewer for an agent seen only since), as a tracker
        measures it; blinkers, the parked flag, emergency lights and an open door are what a
        camera sees now, so an agent hidden now has them at 0 and `visible` 0."""
        out = np.zeros((MAX_AGENTS, len(AGENT_ATTRS)))
        v, m = agents[:, :, 4], agents_mask
        now = m[:, -1]
        for lag in range(1, ACC_WINDOW + 1):  # the longest window the history has wins
            ok = now & m[:, -1 - lag]
            out[ok, 0] = (v[ok, -1] - v[ok, -1 - lag]) / (lag * STEP_S)
        slots, rows = present
        out[slots, 1] = seen.turn_signal[rows]
        out[slots, 2] = seen.role[rows] == AgentRole.PARKED
        out[slots, 3] = seen.emergency_lights[rows]
        out[slots, 4] = seen.door_open[rows]
        out[slots, 5] = 1.0
        return out

    def _map_v2(self, scene, ego, c: float, s: float, near, s_ego: float) -> dict:
        """Layout 2's map fields: the chosen lanes' attributes (their stop line's light this step),
        their successor matrix, the nearest junction outlines, and the ego's next right of way."""
        n = len(near)
        attr = np.zeros((MAX_POLYLINES, len(MAP_ATTRS)))
        attr[:, 3:] = -1.0
        lane_attr = self._lane_attr[near].copy()
        lane_attr[:, 3] = -1.0
        successors = np.zeros((MAX_POLYLINES, MAX_POLYLINES), dtype=bool)
        slot = {k: i for i, k in enumerate(near.tolist())}
        for i, k in enumerate(near.tolist()):
            sl = self._stop_of.get(k)
            if sl is not None:
                state = "stop" if sl.kind == "stop_sign" else scene.signals.get(sl.id, "green")
                lane_attr[i, 3] = STOP_STATES.index(state) if state in STOP_STATES else 0
            for t in self._successors[k]:
                j = slot.get(t)
                if j is not None:
                    successors[i, j] = True
        attr[:n] = lane_attr
        junctions = np.zeros((MAX_JUNCTIONS, JUNCTION_POINTS, 2))
        jmask = np.zeros(MAX_JUNCTIONS, dtype=bool)
        if len(self._junction_centre):
            d = np.hypot(self._junction_centre[:, 0] - ego.x, self._junction_centre[:, 1] - ego.y)
            pick = np.argsort(d, kind="stable")[:MAX_JUNCTIONS]
            pick = pick[d[pick] <= MAP_RADIUS + 30.0]  # a junction's centre lies up to its radius from its edge
            junctions[: len(pick)] = to_ego_frame(self._junction_pts[pick], ego.x, ego.y, ego.yaw, c, s)
            jmask[: len(pick)] = True
        priority, distance = -1, -1.0
        for s_entry, link in self._entries:
            if s_entry - s_ego > -1.0:
                if s_entry - s_ego < STOP_LOOKAHEAD:
                    distance = s_entry - s_ego
                    priority = LINK_PRIORITIES.index(link.priority) if link and link.priority in LINK_PRIORITIES else -1
                break
        return {"map_attr": attr, "map_successors": successors, "junctions": junctions, "junctions_mask": jmask,
                "route_priority": priority, "junction_distance": float(distance)}

    def _remember(self, agents) -> None:
        codes = self._codes
        for aid, kind in zip(agents.ids, agents.kind):
            if aid not in codes:
                codes[aid] = len(self._ids)
                self._ids.append(aid)
                self._kinds.append(AGENT_KINDS.index(kind))
        rows = np.empty((len(agents), 6))
        for k, column in enumerate((agents.x, agents.y, agents.yaw, agents.speed, agents.length, agents.width)):
            rows[:, k] = column
        self.history.append((np.array([codes[a] for a in agents.ids], dtype=np.intp), rows))

    def _agents(self, now, ego, c: float, s: float):
        """The slots, nearest first within AGENT_RADIUS: the agents seen now, and in layout 2 also
        those seen within the history but hidden now, placed by where they were last seen.
        Returns the arrays and (slots, rows of `now`) of the agents seen now."""
        out = np.zeros((MAX_AGENTS, HISTORY_STEPS, len(AGENT_FEATURES)))
        mask = np.zeros((MAX_AGENTS, HISTORY_STEPS), dtype=bool)
        kinds = np.full(MAX_AGENTS, -1, dtype=int)
        self.slot_ids = []
        none = (np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp))
        offset = HISTORY_STEPS - len(self.history)
        codes = np.concatenate([step_codes for step_codes, _ in self.history])
        rows = np.concatenate([step_rows for _, step_rows in self.history])
        when = np.repeat(np.arange(offset, HISTORY_STEPS), [len(step_codes) for step_codes, _ in self.history])
        present = self.history[-1][0]
        cand, cand_xy = present, (now.x, now.y)
        if self.v2:  # the last row of every agent of the history that is not seen now
            last = np.full(len(self._ids), -1, dtype=np.intp)
            last[codes] = np.arange(len(codes))  # later rows overwrite earlier ones
            gone = np.ones(len(self._ids), dtype=bool)
            gone[present] = False
            hidden = np.flatnonzero(gone & (last >= 0))
            if len(hidden):
                r = rows[last[hidden]]
                cand = np.concatenate([present, hidden])
                cand_xy = (np.concatenate([now.x, r[:, 0]]), np.concatenate([now.y, r[:, 1]]))
        if len(cand) == 0:
            return out, mask, kinds, none
        # the nearest candidates within the radius, nearest first, take the slots
        d = np.hypot(cand_xy[0] - ego.x, cand_xy[1] - ego.y)
        order = np.argsort(d, kind="stable")
        chosen = order[d[order] <= AGENT_RADIUS][:MAX_AGENTS]
        chosen_codes = cand[chosen]
        self.slot_ids = [self._ids[k] for k in chosen_codes]
        kinds[: len(chosen)] = np.asarray(self._kinds, dtype=int)[chosen_codes]  # an agent's kind, kept by its code
        slot_of = np.full(len(self._ids), -1, dtype=np.intp)
        slot_of[chosen_codes] = np.arange(len(chosen))
        # every kept step at once: which slot each past row fills, at which time index
        slots = slot_of[codes]
        ok = slots >= 0
        j, t, f = slots[ok], when[ok], rows[ok]
        feats = np.empty((len(f), len(AGENT_FEATURES)))
        feats[:, :2] = to_ego_frame(f[:, :2], ego.x, ego.y, ego.yaw, c, s)
        yaw = wrap_angle(f[:, 2] - ego.yaw)
        feats[:, 2], feats[:, 3], feats[:, 4:] = np.cos(yaw), np.sin(yaw), f[:, 3:]
        out[j, t] = feats
        mask[j, t] = True
        seen_now = chosen < len(present)
        return out, mask, kinds, (np.flatnonzero(seen_now), chosen[seen_now])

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
        return polylines, mask, kinds, near
