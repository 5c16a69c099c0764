"""Bench2Drive's BackgroundActivity on caad-sim's roads: traffic kept around the ego all the time.

Upstream (`scenario_runner/srunner/scenarios/background_activity.py`) runs three behaviours,
and so does this one, through the TraCI subset both engines answer (`core/engine.py`):
- **road**: `road_front` vehicles ahead of the ego and `road_back` behind, in each lane of its
  road, `spawn_dist` apart. A vehicle ahead slows down linearly between the min and max radius,
  (front, front + 1) x spawn_dist plus `radius_per_mps` m per m/s of the ego's speed, and stands at
  the max radius, so it waits for the ego instead of driving off. Sources at the max radius behind
  the ego keep `road_back` coming; a vehicle fallen further behind is removed.
- **opposite**: sources `opposite_source_dist` ahead of the ego on the opposite lanes, one vehicle
  each `opposite_spawn_dist`; removed once well past the ego.
- **junction**: once the ego is within `junction_detection` m (+1.5 m per m/s) of a junction,
  each of its other entries gets a source (with probability `junction_source_prob`)
  `junction_source_dist` before it, one vehicle each `junction_spawn_dist`, at most
  `junction_max_actors` alive; they drive through to any other exit.
The vehicles are the engine's own reactive traffic: they follow, brake and yield as its car
following and junction model do. The hooks upstream's scenarios call when they start run at the
trigger: `leave_space_m` (LeaveSpaceInFront), `remove_ego_lane` (RemoveRoadLane),
`clear_ego_entry` (HandleJunctionScenario's) and `stop_front` (StopFrontVehicles, HardBreakRoute).
"""

from __future__ import annotations

import math

import numpy as np

from caad_sim.actors import BrakeForEgo
from caad_sim.core.types import DEFAULT_SPEED_LIMIT, MOTOR_KINDS
from caad_sim.core.vocab import AgentRole
from caad_sim.geometry.polyline import Polyline
from caad_sim.scenario.models import Activity

PREFIX = "bg.ba."  # "bg." makes them background in the Scene
STRATEGIC_ONLY = 1  # TraCI lane change mode: strategic changes only, no overtaking or keep-right
VTYPE = "ba"  # the engine's vType distribution for them (engine.VTYPES)
REMOVE_BEHIND = 15.0  # m past the max radius behind the ego before a road vehicle is removed
OPPOSITE_REMOVE_BEHIND = 60.0  # m behind the ego before an opposite vehicle is removed
MIN_CLEARANCE = 8.0  # m a new vehicle keeps from any other vehicle, the ego or a scenario actor
LANE_HALF = 1.75  # m across: nearer than this is the same lane
JUNCTION_DETECTION_PER_MPS = 1.5
JUNCTION_CLEAR = 15.0  # m before the junction centre where the opposite sources stop


class BackgroundActivity:
    def __init__(self, ctx, activity: Activity, opposite_of: dict[str, str], opposite_routes: dict[str, list[str]],
                 junction: Junction | None, protected):
        """`ctx`: the scenario actors' SumoContext; `activity`: the scenario file's background.activity
        as the route plays it (every '$name' resolved);
        `opposite_of`: each ego edge's reverse edge, where there is one, and `opposite_routes` the
        edges an opposite vehicle drives from there; `junction`: the route's junction centre and,
        for each other entry edge, the edge routes through it; `protected`: points where a scenario
        actor starts, kept clear."""
        self.ctx, self.ls, self.map, self.route = ctx, ctx.ls, ctx.map, ctx.route
        self.p = activity
        # its own stream, seeded once from the episode's: its many draws do not shift the actors' later ones
        self.rng = np.random.default_rng(ctx.rng.integers(2**32))
        self.ego_edges = list(ctx.ego_edges)
        self.opposite_of, self.opposite_routes = opposite_of, opposite_routes
        self.protected = [np.asarray(p, dtype=float) for p in protected]
        self.count = 0
        self.ego_s = 0.0
        self._lines: dict[str, Polyline] = {}
        self._capped: dict[str, float] = {}  # vehicle -> the speed cap set on it (-1: none)
        self.junction_xy: np.ndarray | None = None
        self.sources: list[dict] = []  # {entry, routes, alive} of each junction entry that plays a source
        if junction is not None and self.p.junction:
            self.junction_xy = np.asarray(junction[0], dtype=float)
            self.junction_s = float(self.route.polyline.project(self.junction_xy[None])[0][0])
            for entry, routes in junction[1]:
                if self.rng.random() < self.p.junction_source_prob:
                    self.sources.append({"entry": entry, "routes": routes, "alive": []})
        self.stopped_until: float | None = None
        self.triggered = False
        self.opposite_active = self.p.opposite  # ChangeOppositeBehavior(active=False) turns it off
        self.opposite_spacing = self.p.opposite_spawn_dist  # ChangeOppositeBehavior(spawn_dist) changes it
        self.opposite_braking = BrakeForEgo(ctx)  # the opposite drivers brake for an ego in their lane
        self.near_at: float | None = None  # when the ego came within opposite_near.within_m of the first actor
        self._last_opposite: dict[str, str] = {}  # opposite lane -> the vehicle its source last spawned
        self.space_end_s: float | None = None  # route s up to which LeaveSpaceInFront keeps the lane free
        self._routes: set[str] = set()
        self.closed_lanes: set[int] = set()  # SUMO lane indices RemoveRoadLane closed
        self.road_ids: set[str] = set()  # the road behaviour's vehicles (not the junction's or opposite ones)
        pts = np.array(self.protected).reshape(-1, 2)
        self.actor_s = self.route.polyline.project(pts, extend=True)[0] if len(pts) else np.zeros(0)

    # -- where things are --------------------------------------------------------------------
    def _line(self, lane_id: str) -> Polyline:
        if lane_id not in self._lines:
            self._lines[lane_id] = Polyline(self.map.lanes[lane_id].centreline)
        return self._lines[lane_id]

    def _driving_lanes(self, edge: str) -> list[str]:
        return sorted((lid for lid, lane in self.map.lanes.items() if lane.road_id == edge and lane.kind == "driving"),
                      key=lambda lid: self.map.lanes[lid].index)

    def _road_slot(self, s: float) -> tuple[str, float] | None:
        """(edge, position along its lanes) of the ego's road at route arc length s, also behind the
        route's start (on the first edge), never on a junction's internal lane."""
        route = self.route
        i = int(np.clip(np.searchsorted(route.s, max(s, 0.0)), 0, len(route.s) - 1))
        k = i
        while self.map.lanes[route.lane_ids[k]].in_junction:
            k += 1 if s >= 0 else -1
            if not 0 <= k < len(route.s):
                return None
        lane_id = route.lane_ids[k]
        pos = float(self._line(lane_id).project(route.points[k][None])[0][0]) + (min(s, 0.0) if k == i else 0.0)
        return self.map.lanes[lane_id].road_id, pos

    @staticmethod
    def _clear(xy, heading: float, others: list) -> bool:
        """No vehicle, the ego or a scenario actor's start within MIN_CLEARANCE m along the lane
        and half a lane across it."""
        if not others:
            return True
        rel = np.asarray(others, dtype=float) - xy
        along = np.abs(rel[:, 0] * math.cos(heading) + rel[:, 1] * math.sin(heading))
        across = np.abs(-rel[:, 0] * math.sin(heading) + rel[:, 1] * math.cos(heading))
        return not ((along < MIN_CLEARANCE) & (across < LANE_HALF)).any()

    def _spawn(self, edge: str, lane_id: str, pos: float, route_edges: list[str], speed, others: list) -> str | None:
        """A vehicle on `lane_id` with its centre `pos` m along it, unless the place is taken;
        `others` (centres) gets its position."""
        lane_len = self.ls.lane.getLength(lane_id)
        if not 5.0 <= pos <= lane_len - 3.0:
            return None
        xy, heading = self._line(lane_id).interpolate(np.array([pos]))
        xy, heading = xy[0], float(heading[0])
        if not self._clear(xy, heading, others + self.protected):
            return None
        others.append(xy)
        rid = f"{PREFIX}r.{'.'.join(route_edges)}"
        if rid not in self._routes:
            self.ls.route.add(rid, route_edges)
            self._routes.add(rid)
        vid = f"{PREFIX}{self.count}"
        self.count += 1
        self.ls.vehicle.add(vid, rid, typeID=VTYPE, departLane=str(self.map.lanes[lane_id].index),
                            departPos=f"{pos + 2.3:.2f}", departSpeed=speed)  # departPos: the front bumper
        # upstream's background vehicles keep their lane (its _vehicle_lane_change = False): only the
        # changes their route needs
        self.ls.vehicle.setLaneChangeMode(vid, STRATEGIC_ONLY)
        return vid

    # -- the episode -------------------------------------------------------------------------
    def setup(self, ego_xy) -> list[str]:
        """The first vehicles: each lane of the ego's road ahead and behind, the opposite lanes."""
        others = [*self._positions()[1], np.asarray(ego_xy, dtype=float)]
        placed = 0
        p = self.p
        offsets = [k * p.spawn_dist for k in range(1, p.road_front + 1)] + \
                  [-k * p.spawn_dist for k in range(1, p.road_back + 1)]
        for d in offsets:
            placed += self._road_vehicle_at(d, others, "0")
        if p.opposite:  # from behind the ego up to the source, so that the last placed is the source's
            d = p.opposite_source_dist
            ds = []
            while d >= -p.opposite_source_dist / 2:
                ds.append(d)
                d -= p.opposite_spawn_dist
            for d in reversed(ds):
                placed += self._opposite_vehicle_at(d, others, "0")
        return [f"background activity: {placed} vehicles placed around the ego"]

    def _road_vehicle_at(self, d: float, others, speed="max", lanes=None) -> int:
        slot = self._road_slot(self.ego_s + d)
        if slot is None:
            return 0
        edge, pos = slot
        route_edges = self.ego_edges[self.ego_edges.index(edge):]
        n = 0
        for lane_id in self._driving_lanes(edge):
            index = self.map.lanes[lane_id].index
            if (lanes is not None and index not in lanes) or index in self.closed_lanes:
                continue
            vid = self._spawn(edge, lane_id, pos, route_edges, speed, others)
            if vid is not None:
                self.road_ids.add(vid)
                n += 1
        return n

    def _opposite_vehicle_at(self, d: float, others, speed="max", spaced: bool = False) -> int:
        """Opposite vehicles d m ahead of the ego; `spaced` (the source): only on a lane whose last
        one has gone `opposite_spacing` m on from here, as upstream's source spawns."""
        # upstream's opposite sources stay on the ego's road: not past a junction still ahead, whose
        # own sources play the traffic coming out of it
        if self.junction_xy is not None and self.ego_s < self.junction_s:
            d = min(d, self.junction_s - JUNCTION_CLEAR - self.ego_s)
        slot = self._road_slot(self.ego_s + d)
        if slot is None or slot[0] not in self.opposite_of:
            return 0
        edge = self.opposite_of[slot[0]]
        xy = self.route.points[int(np.clip(np.searchsorted(self.route.s, self.ego_s + d), 0, len(self.route.s) - 1))]
        n = 0
        alive = set(self.ls.vehicle.getIDList()) if spaced else set()
        for lane_id in self._driving_lanes(edge):
            last = self._last_opposite.get(lane_id)
            if spaced and last in alive and float(np.hypot(*(np.asarray(self.ls.vehicle.getPosition(last)) - xy))) \
                    < self.opposite_spacing:
                continue
            pos = float(self._line(lane_id).project(xy[None])[0][0])
            vid = self._spawn(edge, lane_id, pos, self.opposite_routes[edge], speed, others)
            if vid is not None:
                self._last_opposite[lane_id] = vid
                n += 1
        return n

    def _positions(self):
        """(ids, (n, 2) centres) of every vehicle but the ego, and the background ones' ids."""
        v = self.ls.vehicle
        ids = [vid for vid in v.getIDList() if vid != "ego"]
        xy = np.array([v.getPosition(vid) for vid in ids]).reshape(-1, 2)
        return ids, xy

    def update(self, progress: float, time: float, ego) -> list[str]:  # noqa: C901 (one step of every source, in upstream's order)
        self.ego_s = progress
        events = []
        p, v = self.p, self.ls.vehicle
        for vid in self.ls.simulation.getPendingVehicles():
            if vid.startswith(PREFIX):  # its place was taken after all: a later spawn tries again
                v.remove(vid)
        ids, xy = self._positions()
        others = [*xy, np.array([ego.x, ego.y])]
        ours = [k for k, vid in enumerate(ids) if vid.startswith(PREFIX)]
        speed = max(float(ego.speed), 0.0)
        min_r = p.road_front * p.spawn_dist + p.radius_per_mps * speed
        max_r = (p.road_front + 1) * p.spawn_dist + p.radius_per_mps * speed
        road, behind, oncoming = [], 0, []
        opposite = set(self.opposite_of.values())
        if ours:
            s, lat = self.route.polyline.project(xy[ours], extend=True)
            ego_edges = set(self.ego_edges)
            for j, k in enumerate(ours):
                vid = ids[k]
                edge = v.getRoadID(vid)
                d = float(s[j]) - progress
                if vid in self.road_ids and (edge in ego_edges or (
                        edge.startswith(":") and abs(lat[j]) < 6.0 and self._aligned(vid, s[j]))):
                    if d < -(max_r + REMOVE_BEHIND):
                        v.remove(vid)
                        self._capped.pop(vid, None)
                        continue
                    road.append((vid, d))
                    behind += d < 0
                elif edge in opposite:
                    if d < -OPPOSITE_REMOVE_BEHIND:
                        v.remove(vid)
                    else:
                        oncoming.append(vid)
        self.opposite_braking.update(oncoming, self._lane_speed)
        events += self._opposite_near(progress, time)
        # the hooks upstream's scenarios call when they start
        if not self.triggered and progress >= self.ctx.entry.trigger_at_m:
            self.triggered = True
            if p.leave_space_m is not None:
                beyond = self.actor_s[self.actor_s > progress]
                space = (float(beyond.max()) - progress if len(beyond) else 0.0) + p.leave_space_m
                self.space_end_s = progress + space
                road, said = self._leave_space(road, space, xy, ids, ego)
                events += said
            if p.remove_ego_lane:
                lane = self._ego_lane_index()
                self.closed_lanes.add(lane)
                gone = [vid for vid, _ in road if self._lane_index(vid) == lane]
                road = self._remove(road, gone)
                events.append(f"background activity: the ego's lane is cleared ({len(gone)} vehicles) and closed")
            if p.clear_ego_entry and self.junction_xy is not None:
                gone = [vid for vid, d in road if 0 < d < self.junction_s - progress]
                road = self._remove(road, gone)
                events.append(f"background activity: the ego's entry to the junction is cleared ({len(gone)} vehicles)")
            if p.stop_front is not None:
                ahead = [vid for vid, d in road if d > 0]
                for vid in ahead:
                    v.setDecel(vid, p.stop_front.decel)
                    v.setSpeed(vid, 0.0)
                    self._capped[vid] = 0.0
                self.stopped_until = time + p.stop_front.hold_s
                events.append(f"background activity: the {len(ahead)} vehicles ahead stop for {p.stop_front.hold_s:g} s")
        if self.stopped_until is not None and time >= self.stopped_until:
            self.stopped_until = None
            events.append("background activity: the vehicles ahead drive on")
            for vid, _ in road:
                v.setDecel(vid, self.ls.vehicletype.getDecel(v.getTypeID(vid)))
        # road vehicles ahead wait for the ego at the max radius; not past a junction the ego has
        # still to cross, where standing cars would block the junction's own traffic
        # (and not inside the space LeaveSpaceInFront made: none waits there for the ego to pass)
        if self.stopped_until is None:
            across = self.junction_xy is not None and progress < self.junction_s
            shift = max(self.space_end_s - progress - min_r, 0.0) if self.space_end_s is not None else 0.0
            for vid, d in road:
                wait = d > min_r + shift and not (across and progress + d > self.junction_s)
                cap = max(0.0, (max_r + shift - d) / (max_r - min_r)) * self._lane_speed(vid) if wait else -1.0
                if vid not in self._capped or abs(self._capped[vid] - cap) > 0.25:
                    v.setSpeed(vid, cap)
                    self._capped[vid] = cap
        # sources
        # a source behind refills the lanes behind, while the road holds fewer than front + back a lane
        lanes = max(len(self._driving_lanes(self._ego_edge())) - len(self.closed_lanes), 1)
        if p.road_back > 0 and behind < p.road_back * lanes and len(road) < (p.road_front + p.road_back) * lanes:
            self._road_vehicle_at(-max_r, others)
        if self.opposite_active:
            self._opposite_vehicle_at(p.opposite_source_dist, others, spaced=True)
        if self.sources and self._junction_active(ego, speed, progress):
            alive = set(ids)
            for src in self.sources:
                src["alive"] = [vid for vid in src["alive"] if vid in alive]
                if len(src["alive"]) >= p.junction_max_actors:
                    continue
                for lane_id in self._driving_lanes(src["entry"]):
                    pos = self.ls.lane.getLength(lane_id) - p.junction_source_dist
                    route_edges = src["routes"][int(self.rng.integers(len(src["routes"])))]
                    vid = self._spawn(src["entry"], lane_id, max(pos, 5.0), route_edges, "max", others)
                    if vid:
                        src["alive"].append(vid)
        return events

    def _opposite_near(self, progress: float, time: float) -> list[str]:
        """HazardAtSideLaneTwoWays' ChangeOppositeBehavior(spawn_dist=frequency): `opposite_near.idle_s`
        after the ego comes within `within_m` of the first scenario actor ahead, the opposite
        sources space their vehicles `spawn_dist` apart."""
        near = self.p.opposite_near
        if near is None or self.near_at == -1.0 or not len(self.actor_s):
            return []
        if self.near_at is None and float(self.actor_s.min()) - progress <= near.within_m:
            self.near_at = time
        if self.near_at is None or time - self.near_at < near.idle_s - 1e-6:
            return []
        self.near_at = -1.0  # done
        self.opposite_spacing = float(near.spawn_dist)
        return [f"background activity: opposite vehicles now {self.opposite_spacing:g} m apart"]

    def _junction_active(self, ego, speed, progress) -> bool:
        assert self.junction_xy is not None  # there are sources only where there is a junction
        near = math.hypot(ego.x - self.junction_xy[0], ego.y - self.junction_xy[1]) <= \
            self.p.junction_detection + JUNCTION_DETECTION_PER_MPS * speed
        return near and progress < self.junction_s + 5.0

    def _remove(self, road, gone) -> list:
        for vid in gone:
            self.ls.vehicle.remove(vid)
            self._capped.pop(vid, None)
        return [(vid, d) for vid, d in road if vid not in set(gone)]

    def _lane_index(self, vid) -> int | None:
        lane = self.map.lanes.get(self.ls.vehicle.getLaneID(vid))
        return lane.index if lane is not None else None

    def _ego_lane_index(self) -> int:
        i = int(np.clip(np.searchsorted(self.route.s, self.ego_s), 0, len(self.route.s) - 1))
        return self.map.lanes[self.route.lane_ids[i]].index

    def _ego_edge(self) -> str:
        slot = self._road_slot(self.ego_s)
        return slot[0] if slot else self.ego_edges[0]

    def _aligned(self, vid, s) -> bool:
        i = int(np.clip(np.searchsorted(self.route.s, s), 0, len(self.route.s) - 1))
        yaw = math.radians(90.0 - self.ls.vehicle.getAngle(vid))
        return math.cos(yaw - float(self.route.heading[i])) > 0.5

    def _lane_speed(self, vid) -> float:
        lane = self.map.lanes.get(self.ls.vehicle.getLaneID(vid))
        return lane.speed_limit if lane is not None else DEFAULT_SPEED_LIMIT

    def _leave_space(self, road, space, xy, ids, ego) -> tuple[list, list[str]]:
        """Upstream's LeaveSpaceInFront: the vehicles ahead in the ego's lane move forward until the
        nearest is `space` m ahead (here: they are taken out and put back that much further on)."""
        lane_index = self._ego_lane_index()
        ahead = [(vid, d) for vid, d in road if d > 0 and self._lane_index(vid) == lane_index]
        step = space - min((d for _, d in ahead), default=space)
        if not ahead or step <= 0:
            return road, []
        road = self._remove(road, [vid for vid, _ in ahead])
        gone = {a for a, _ in ahead}
        keep = [xy[k] for k, vid in enumerate(ids) if vid not in gone] + [np.array([ego.x, ego.y])]
        moved = sum(self._road_vehicle_at(d + step, keep, "0", lanes={lane_index}) for _, d in ahead)
        return road, [f"background activity: {len(ahead)} vehicles ahead moved {step:.0f} m on, {moved} put back"]



Junction = tuple[tuple[float, float], list[tuple[str, list[list[str]]]]]  # centre, (entry edge, routes) of each entry


def activity_topology(net, layout, ego_edges: list[str]) -> tuple[dict[str, str], dict[str, list[str]], Junction | None]:
    """What BackgroundActivity needs of the network, from sumolib's net: each ego edge's reverse
    edge, the edges an opposite vehicle drives from each of them (back along the ego's route while
    the network connects them), and the route's junction: its centre and, for each entry that is
    not the ego's, the edge routes through it (the road template's flows)."""
    opposite_of = {}
    for e in ego_edges:
        edge = net.getEdge(e)
        for cand in edge.getToNode().getOutgoing():
            if cand.getToNode() == edge.getFromNode() and not cand.getID().startswith(":"):
                opposite_of[e] = cand.getID()
    routes = {}
    for k, e in enumerate(ego_edges):
        if e not in opposite_of:
            continue
        chain = [opposite_of[e]]
        for back in reversed(ego_edges[:k]):
            nxt = opposite_of.get(back)
            if nxt is None or net.getEdge(nxt) not in net.getEdge(chain[-1]).getOutgoing():
                break
            chain.append(nxt)
        routes[opposite_of[e]] = chain
    junction = None
    if layout.junction:
        node = next(n for n in layout.nodes if n["id"] == layout.junction)
        mine = set(ego_edges) | set(opposite_of.values())
        entries: dict = {}
        for edges in layout.traffic_edges:
            if edges[0] not in mine:
                entries.setdefault(edges[0], []).append(list(edges))
        junction = ((float(node["x"]), float(node["y"])), sorted(entries.items()))
    return opposite_of, routes, junction


DENSITY_RADIUS = 50.0  # m: the density docs/scenarios.md reports


def vehicles_near(scene, radius: float = DENSITY_RADIUS) -> int:
    """Moving-traffic vehicles (any role but parked) within `radius` m of the ego this step."""
    a = scene.agents
    d = np.hypot(a.x - scene.ego.x, a.y - scene.ego.y)
    return int(((d <= radius) & np.isin(a.kind, MOTOR_KINDS) & (a.role != AgentRole.PARKED)).sum())


def configured_density(activity: Activity, lanes: int, opposite_lanes: int, radius: float = DENSITY_RADIUS) -> float:
    """What upstream's BackgroundActivity parameters put within `radius` m of the ego on a straight
    road with `lanes` lanes its way and `opposite_lanes` the other: road_front + road_back a lane
    (those within the radius), and the opposite lanes' vehicles every opposite_spawn_dist."""
    p = activity
    within = lambda n: sum(1 for k in range(1, n + 1) if k * p.spawn_dist <= radius)  # noqa: E731
    road = (within(p.road_front) + within(p.road_back)) * lanes
    opposite = opposite_lanes * 2.0 * radius / p.opposite_spawn_dist if p.opposite else 0.0
    return float(road + opposite)
