"""Scenario actors played in SUMO: each is set up once after the warm-up and updated every step
with the ego's route progress. They move SUMO vehicles through libsumo only; the harness's
criteria never ask them anything."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from caad_sim import STEP_S
from caad_sim.backends.base import JunctionTraci
from caad_sim.core.types import MapData, Route
from caad_sim.geometry import box_corners, boxes_overlap
from caad_sim.geometry.polyline import Polyline, offset_polyline
from caad_sim.scenario import models
from caad_sim.scenario.spec import RouteEntry, param


@dataclass
class SumoContext:
    ls: JunctionTraci  # libsumo itself, or an engine that answers the same calls (backends/base.py)
    map: MapData
    route: Route
    entry: RouteEntry
    rng: np.random.Generator
    ego_edges: list[str]
    road: dict  # what the road template says of the road it laid out (RoadLayout.meta: turn, approaches, ...)


def sumo_pose(x, y, yaw, length):
    """Centre pose -> SUMO's front-bumper position and angle (degrees, 0 = north, clockwise)."""
    fx, fy = x + 0.5 * length * np.cos(yaw), y + 0.5 * length * np.sin(yaw)
    return float(fx), float(fy), float((90.0 - np.degrees(yaw)) % 360.0)


def route_lane_position(ctx: SumoContext, s: float) -> tuple[str, float, np.ndarray, float]:
    """(lane id, position along that lane, point, heading) of the route at arc length s."""
    i = int(np.clip(np.searchsorted(ctx.route.s, s), 0, len(ctx.route.s) - 1))
    lane_id = ctx.route.lane_ids[i]
    k = i
    while ctx.map.lanes[lane_id].in_junction and k > 0:  # SUMO can't insert on junction lanes
        k -= 1
        lane_id = ctx.route.lane_ids[k]
    lane = ctx.map.lanes[lane_id]
    pos, _ = Polyline(lane.centreline).project(ctx.route.points[i])
    return lane_id, float(pos), ctx.route.points[i], float(ctx.route.heading[i])


def _gap(value, rng) -> float:
    if isinstance(value, dict):
        return float(rng.uniform(float(value["from"]), float(value["to"])))
    if isinstance(value, (list, tuple)):
        return float(rng.uniform(float(value[0]), float(value[1])))
    return float(value)


class Actor:
    triggered = False
    ends_opposite_traffic = False  # set once it takes over the opposite lane (upstream's ChangeOppositeBehavior)

    def __init__(self, spec: dict, ctx: SumoContext, index: int):
        self.spec, self.ctx, self.index = spec, ctx, index

    def get(self, key, default=None):
        return param(self.ctx.entry, self.spec.get(key), default)

    def setup(self) -> list[str]:
        return []

    def update(self, progress: float, time: float) -> list[str]:
        return []

    def protected_points(self) -> list[np.ndarray]:
        """Places where background vehicles must not stand when the episode starts."""
        return []

    def agent_rows(self) -> list[dict]:
        """Agents this actor plays outside SUMO (pedestrians, an open door), for the Scene."""
        return []

    def scenario_state(self) -> dict:
        """This actor's fields of the step's ScenarioState (emergency_vehicle, control_noise)."""
        return {}


# SUMO speed mode with every check off; bit 5 set, because 0 still yields to foes already on the junction
IGNORE_EVERYONE = 32
BLIND_PREFIX = "fl."  # vehicles of a blind flow: the Scene gives them the role "flow"
INSERT_MARGIN = 1.0  # m beyond the braking distance that SUMO insists on before a junction without priority


def _box_of(ls, vid: str) -> np.ndarray:
    """(x, y, yaw, length, width) of a SUMO vehicle, centred."""
    fx, fy = ls.vehicle.getPosition(vid)
    yaw = np.radians(90.0 - ls.vehicle.getAngle(vid))
    length, width = ls.vehicle.getLength(vid), ls.vehicle.getWidth(vid)
    return np.array([fx - 0.5 * length * np.cos(yaw), fy - 0.5 * length * np.sin(yaw), yaw, length, width])


EGO_LOOKAHEAD = 70.0  # m ahead within which a flow driver reacts to the ego in its lane
EGO_STANDOFF = 30.0  # m it stops short of the ego's front: room to finish a pass round an obstacle
PASSING_MARGIN = 0.3  # m a driver keeps each side when it squeezes past an ego that reaches into its lane
FLOW_DECEL = 4.0  # m/s^2 it brakes at, within SUMO's default 4.5


class BrakeForEgo:
    """Drivers that brake for an ego reaching into their lane ahead of them, head-on included, as
    CARLA's traffic manager and BasicAgents do for anything on their path (SUMO's own drivers only
    see vehicles going their way): each such driver slows to stop EGO_STANDOFF m short of the
    ego's front, at most at FLOW_DECEL, measured along its lane (so on curves too); the others
    drive on freely. One that still has room beside the ego's body squeezes by."""

    def __init__(self, ctx: SumoContext):
        self.ctx, self.braking = ctx, set()
        self._lines: dict[str, Polyline] = {}

    def update(self, vids, top_speed) -> None:
        """`vids`: the drivers to look after; `top_speed(vid)`: the speed each may brake from."""
        ls, lanes = self.ctx.ls, self.ctx.map.lanes
        if "ego" not in ls.vehicle.getIDList():
            return
        fx, fy = ls.vehicle.getPosition("ego")
        yaw = np.radians(90.0 - ls.vehicle.getAngle("ego"))
        half_l, half_w = 0.5 * ls.vehicle.getLength("ego"), 0.5 * ls.vehicle.getWidth("ego")
        centre = np.array([fx - half_l * np.cos(yaw), fy - half_l * np.sin(yaw)])
        for vid in vids:
            lane_id = ls.vehicle.getLaneID(vid)
            if lane_id not in lanes:
                continue  # on a junction's internal lane
            if lane_id not in self._lines:
                self._lines[lane_id] = Polyline(lanes[lane_id].centreline)
            s_ego, side = self._lines[lane_id].project(centre)
            ahead = float(s_ego) - ls.vehicle.getLanePosition(vid)
            # how far the ego's body reaches into the lane; a driver with room left beside it goes by
            reach = 0.5 * lanes[lane_id].width + half_w - abs(float(side))
            if 0.0 < ahead < EGO_LOOKAHEAD and reach > lanes[lane_id].width - ls.vehicle.getWidth(vid) - 2 * PASSING_MARGIN:
                room = max(ahead - half_l - EGO_STANDOFF, 0.0)
                ls.vehicle.setSpeed(vid, min(float(np.sqrt(2.0 * FLOW_DECEL * room)), top_speed(vid)))
                self.braking.add(vid)
            elif vid in self.braking:
                ls.vehicle.setSpeed(vid, -1)  # back to its own car-following
                self.braking.discard(vid)


BEHAVIOURS: dict[str, type] = {}  # behaviour name -> its actor class, filled by @behaviour


def behaviour(spec_model):
    """Register an actor class as the one that plays `spec_model`'s behaviour (one of
    scenario/models.py's ACTOR_MODELS): the schema a scenario file's actor is validated with and the
    class that plays it are named together, so the two registries cannot drift."""
    name = spec_model.model_fields["behaviour"].annotation.__args__[0]
    if models.ACTOR_MODELS.get(name) is not spec_model:
        raise ImportError(f"{spec_model.__name__}: not a schema of scenario/models.py's ACTOR_MODELS")

    def register(cls):
        if name in BEHAVIOURS:
            raise ImportError(f"two actors for the behaviour {name!r}: {BEHAVIOURS[name].__name__}, {cls.__name__}")
        BEHAVIOURS[name] = cls
        return cls

    return register


@behaviour(models.ActorFlowSpec)
class ActorFlow(Actor):
    """A stream of vehicles on one lane of an edge route at `speed`, spaced by gaps drawn from
    `gap` (metres, {from, to}). `prefill` fills the lane from source to sink when the episode
    starts, so the ego meets the flow whatever its speed.

    Its drivers follow SUMO's car-following and right-of-way rules. With `blind` they drive as
    Bench2Drive's ActorFlow and BicycleFlow do instead: constant speed, no car-following, no
    right of way, no lights (SUMO speed mode 32), until one of them first hits the ego; from then
    on the whole flow, and every vehicle it spawns later, drives as SUMO's drivers do (upstream's
    collision sensor calls `stop_constant_velocity`, which wakes every actor of the flow). With `brake_for_ego` (OppositeActorFlow, the TwoWays types) its
    drivers brake for an ego that reaches into their lane ahead of them, head-on included, as
    CARLA's traffic manager does for anything on its path; SUMO's own drivers only see vehicles
    going their way."""

    def setup(self):
        ls, ctx = self.ctx.ls, self.ctx
        self.edges = list(self.spec["edges"])
        self.blind = bool(self.spec.get("blind", False))
        self.awake = False  # a blind flow wakes up (drives as SUMO's drivers do) when one of it hits the ego
        self.ego_braking = BrakeForEgo(ctx)
        self.lane = int(self.spec.get("lane", 0))
        self.speed = float(self.get("speed", 10.0))
        self.gap_spec = self.get("gap", {"from": 15, "to": 25})
        self.count = 0
        self.last = None
        self.source_pos = 0.0  # m along the first edge's lane where vehicles enter
        self.depart_speed = None  # m/s they enter at (None: the flow's speed)
        self.prefilled: list[str] = []
        self.next_gap = _gap(self.gap_spec, ctx.rng)
        self.route_ids = {}
        for k in range(len(self.edges)):
            rid = f"sc.flow{self.index}.r{k}"
            ls.route.add(rid, self.edges[k:])
            self.route_ids[k] = rid
        if self.spec.get("prefill", True):
            lengths = [ls.lane.getLength(f"{e}_{self._lane_on(k)}") for k, e in enumerate(self.edges)]
            total = float(sum(lengths))
            s = total - 5.0
            positions = []
            while s > 2.0:
                positions.append(s)
                s -= _gap(self.gap_spec, ctx.rng)
            for s in sorted(positions):  # upstream first, so the last added is the one nearest the source
                k, acc = 0, 0.0
                while k < len(lengths) - 1 and s > acc + lengths[k]:
                    acc += lengths[k]
                    k += 1
                pos = min(s - acc, lengths[k] - 0.5)
                if not self._refused(k, lengths[k] - pos):
                    self.prefilled.append(self._spawn(k, pos, self.speed))
        return [f"actor flow {self.index}: {self.speed:.1f} m/s, gaps {self.gap_spec}"]

    def _refused(self, k: int, to_end: float) -> bool:
        """Whether SUMO would refuse to insert a car at the flow's speed this close to the end of
        edge k's lane, before a junction where it has no priority (it could not stop in time). SUMO
        discards such a car with an error on stderr; the prefill leaves the place empty instead."""
        lane = f"{self.edges[k]}_{self._lane_on(k)}"
        if all(link.priority in ("major", "signal") for link in self.ctx.map.links if link.from_lane == lane):
            return False
        decel = self.ctx.ls.vehicletype.getDecel(self.spec.get("vtype", "sc_car"))
        return to_end < self.speed**2 / (2.0 * decel) + INSERT_MARGIN

    def _lane_on(self, k: int) -> int:
        lanes = self.spec.get("lanes")
        return int(lanes[k]) if lanes else self.lane

    def _spawn(self, k: int, pos: float, speed: float, depart: float | None = None):
        ls = self.ctx.ls
        vid = f"{BLIND_PREFIX if self.blind else 'sc.'}flow{self.index}.{self.count}"
        self.count += 1
        speed = min(speed, ls.vehicletype.getMaxSpeed(self.spec.get("vtype", "sc_car")))
        depart = speed if depart is None else depart
        ls.vehicle.add(vid, self.route_ids[k], typeID=self.spec.get("vtype", "sc_car"), departLane=str(self._lane_on(k)),
                       departPos=f"{max(pos, 0.0):.2f}", departSpeed=f"{depart:.2f}")
        ls.vehicle.setMaxSpeed(vid, speed)
        ls.vehicle.setLaneChangeMode(vid, 0)
        if self.blind and not self.awake:
            ls.vehicle.setSpeedMode(vid, IGNORE_EVERYONE)  # no safe speed, no right of way, no red lights
            ls.vehicle.setSpeed(vid, speed)
        if k == 0:
            self.last = vid
        return vid

    def update(self, progress, time):
        ls = self.ctx.ls
        if self.prefilled:  # a prefill vehicle SUMO could not insert at its place would appear there later, beside the ego
            pending = set(ls.simulation.getPendingVehicles())
            for vid in self.prefilled:
                if vid in pending:
                    ls.vehicle.remove(vid)
                    if vid == self.last:
                        self.last = None
            self.prefilled = []
        ids = set(ls.vehicle.getIDList())
        if self.spec.get("brake_for_ego"):
            prefix = f"sc.flow{self.index}."
            self.ego_braking.update([vid for vid in sorted(ids) if vid.startswith(prefix)], lambda vid: self.speed)
        elif self.blind and self.spec.get("wakes", True):
            self._wake_on_collision(sorted(ids))
        if self.last is not None and self.last in ids and ls.vehicle.getRoadID(self.last) == self.edges[0]:
            if ls.vehicle.getLanePosition(self.last) < self.source_pos + self.next_gap:
                return []
        elif self.last is not None and self.last not in ids and self.last in ls.simulation.getPendingVehicles():
            return []  # still waiting to be inserted
        self._spawn(0, self.source_pos, self.speed, self.depart_speed)
        self.next_gap = _gap(self.gap_spec, self.ctx.rng)
        return []

    def _wake_on_collision(self, ids):
        """When a blind vehicle's box first touches the ego's, the whole flow stops being blind
        (upstream: one actor's collision sensor fires and the traffic manager takes over them all)."""
        ls = self.ctx.ls
        if self.awake or "ego" not in ids:
            return
        ego = _box_of(ls, "ego")
        mine = [vid for vid in ids if vid.startswith(f"{BLIND_PREFIX}flow{self.index}.")]
        for vid in mine:
            box = _box_of(ls, vid)
            if np.hypot(*(box[:2] - ego[:2])) < 8.0 and bool(boxes_overlap(*box, *ego)):
                self.awake = True
                break
        if self.awake:
            for vid in mine:
                ls.vehicle.setSpeedMode(vid, 31)
                ls.vehicle.setSpeed(vid, -1)  # SUMO's car-following from here on

OPPOSITE_TIME_DISTANCE = 1.5  # upstream's OppositeActorFlow: its source lies 1.5 m per km/h of the
OPPOSITE_BASE_DISTANCE = 30.0  # speed limit plus 30 m beyond the reference point, along the opposite lane


@behaviour(models.OppositeFlowSpec)
class OppositeActorFlow(ActorFlow):
    """Bench2Drive's OppositeActorFlow (the TwoWays types): the oncoming flow the ego must pass
    through. It starts once the ego is `start.within_m` of the reference point `at` m past the
    trigger (or, with `start.tta_s`, would reach it within that time), plus `start.idle_s`; then
    the background activity's opposite traffic stops (ChangeOppositeBehavior(active=False)) and
    vehicles enter the opposite lane 1.5 m per km/h of the ego's speed limit plus 30 m beyond the
    reference point, at that limit, `gap` m apart, with no prefill. Its drivers brake for the ego
    in their lane, as upstream's BasicAgents do."""

    def setup(self):
        ctx = self.ctx
        # a BasicAgent drives its target speed: a vType without SUMO's spread of desired speeds
        self.spec = {**self.spec, "prefill": False, "brake_for_ego": True, "lane": self.spec.get("lane", 0),
                     "vtype": "sc_agent"}
        limit = ctx.map.lanes[ctx.route.lane_ids[0]].speed_limit
        self.spec.setdefault("speed", limit)
        super().setup()
        self.s_ref = ctx.entry.trigger_at_m + float(self.get("at", 0.0))
        start = dict(self.spec.get("start") or {})
        self.within_m, self.tta_s = float(start.get("within_m", 50.0)), start.get("tta_s")
        self.idle_s = float(start.get("idle_s", 5.0))
        lane = ctx.map.lanes[f"{self.edges[0]}_{self.lane}"]
        beyond = OPPOSITE_TIME_DISTANCE * limit * 3.6 + OPPOSITE_BASE_DISTANCE
        source_xy, _ = _route_pose(ctx, self.s_ref + beyond, 0.0)
        self.source_pos = float(np.clip(lane.polyline.project(source_xy)[0], 0.0, lane.polyline.length - 1.0))
        self.depart_speed = 0.0  # upstream spawns them standing; their BasicAgents drive off
        self.started_at = None
        self.near_at = None
        return [f"opposite flow {self.index}: from {beyond:.0f} m beyond the reference point at {self.speed:.1f} m/s, "
                f"gaps {self.gap_spec}"]

    def update(self, progress, time):
        if self.started_at is None:
            gap = self.s_ref - progress
            near = arrives_within(self.ctx.ls, gap, float(self.tta_s), self.within_m) if self.tta_s is not None \
                else gap <= self.within_m
            if self.near_at is None and near:
                self.near_at = time
            if self.near_at is None or time - self.near_at < self.idle_s - 1e-6:
                return []
            self.started_at = time
            self.ends_opposite_traffic = True
            super().update(progress, time)
            return [f"the opposite flow starts, {self.idle_s:g} s after the ego came near"]
        return super().update(progress, time)


@behaviour(models.TrafficLightSpec)
class TrafficLightEvent(Actor):
    """At the trigger, switches the light governing the ego's turn to `state` (red or green) and
    holds it for `hold_s`; the signal program then runs on as usual.

    CARLA's signalised junction scenarios freeze the lights instead, which `green_with` (edges)
    and `red_s` reproduce: at the trigger the ego's light is red and those edges' green for
    `red_s` seconds (the scenario's `green_light_delay`), then the ego's light turns green too, by
    default as a permissive green ('g': it yields to them where their paths cross; `ego_green: G`
    where it merges behind them instead), and every other light stays red.

    `freeze` plays a fixed sequence from the trigger instead, as the Vanilla types' TrafficLightFreezer:
    [{ego: red|green, s: seconds}, ...], every other light red; after the last timed entry the signal
    program runs on, and an entry without `s` holds for good; `from_start` plays it from the route's
    first step instead of the trigger."""

    def setup(self):
        ctx = self.ctx
        route_lanes = set(ctx.route.lane_ids)
        self.link = next((lk for lk in ctx.map.links if lk.tls_id and lk.via and lk.via[0] in route_lanes), None)
        if self.link is None:
            raise RuntimeError("TrafficLightEvent needs a route through a signalised junction")
        logic = ctx.ls.trafficlight.getAllProgramLogics(self.link.tls_id)[0]
        states = [p.state for p in logic.phases]
        i = self.link.link_index
        self.state = str(self.get("state", "red"))
        if self.state == "red":
            cand = [k for k, st in enumerate(states) if st[i] in "rs" and "G" in st]
        else:
            cand = [k for k, st in enumerate(states) if st[i] in "Gg"]
        self.phase = cand[0]
        self.hold_s = float(self.get("hold_s", 12.0))
        self.green_with = set(self.spec.get("green_with", []) or [])
        self.red_s = float(self.get("red_s", 0.0))
        self.switch_at = None
        self.freeze = list(self.spec.get("freeze") or [])
        self.frozen_at = None
        if self.green_with or self.freeze:
            roads = {lane.road_id for lane in ctx.map.lanes.values() if not lane.road_id.startswith(":")}
            if not self.green_with <= roads:
                raise RuntimeError(f"traffic_light green_with: expected edges of this road ({', '.join(sorted(roads))}), "
                                   f"got {sorted(self.green_with - roads)}")
            edge_of = {lk.link_index: ctx.map.lanes[lk.from_lane].road_id for lk in ctx.map.links
                       if lk.tls_id == self.link.tls_id and lk.from_lane in ctx.map.lanes}
            ego_edge = ctx.map.lanes[self.link.from_lane].road_id

            def frozen(ego_char):
                return "".join("G" if edge_of.get(j) in self.green_with else ego_char if edge_of.get(j) == ego_edge
                               else "r" for j in range(len(states[0])))
            self.frozen_red, self.frozen_green = frozen("r"), frozen(str(self.spec.get("ego_green", "g")))
        start = self.spec.get("initial", "green" if self.state == "red" else "red")
        init = [k for k, st in enumerate(states) if (st[i] in "Gg") == (start == "green")]
        ctx.ls.trafficlight.setPhase(self.link.tls_id, init[0])
        if self.freeze and self.spec.get("from_start", False):
            self.triggered = True
            return self._next_frozen(0.0)
        return []

    def _clear_entry_and_junction(self):
        """Upstream's HandleJunctionScenario(clear_junction, clear_ego_entry): background vehicles
        on the ego's entry road and inside the junction are removed, so that none waits there for
        ever on the frozen lights."""
        ls = self.ctx.ls
        entry = self.ctx.map.lanes[self.link.from_lane].road_id
        for vid in ls.vehicle.getIDList():
            road = ls.vehicle.getRoadID(vid)
            if vid.startswith("bg.") and (road == entry or road.startswith(":")):
                ls.vehicle.remove(vid)

    def _next_frozen(self, time) -> list[str]:
        tl, tls = self.ctx.ls.trafficlight, self.link.tls_id
        if not self.freeze:
            self.frozen_at = None
            tl.setProgram(tls, "0")  # the signal program runs on from where it is
            return [f"light {tls} runs its program again"]
        step = self.freeze.pop(0)
        ego = str(step.get("ego", "red"))
        tl.setRedYellowGreenState(tls, self.frozen_red if ego == "red" else self.frozen_green)
        hold = step.get("s")
        self.frozen_at = None if hold is None else time + float(hold)
        return [f"light {tls} frozen: {ego} for the ego" + (f" for {float(hold):g} s" if hold is not None else "")
                + ", red for the others"]

    def update(self, progress, time):
        tl, tls = self.ctx.ls.trafficlight, self.link.tls_id
        if self.frozen_at is not None and time >= self.frozen_at - 1e-6:
            return self._next_frozen(time)
        if self.switch_at is not None and time >= self.switch_at - 1e-6:
            self.switch_at = None
            tl.setRedYellowGreenState(tls, self.frozen_green)
            return [f"light {tls} turns green for the ego, with {', '.join(sorted(self.green_with))}"]
        if self.triggered or progress < self.ctx.entry.trigger_at_m:
            return []
        self.triggered = True
        if self.freeze:
            return self._next_frozen(time)
        if self.green_with:
            self._clear_entry_and_junction()
            tl.setRedYellowGreenState(tls, self.frozen_red)
            self.switch_at = time + self.red_s
            return [f"light {tls} frozen: red for the ego for {self.red_s:.0f} s, green for {', '.join(sorted(self.green_with))}"]
        tl.setPhase(tls, self.phase)
        tl.setPhaseDuration(tls, self.hold_s)
        return [f"light {tls} turns {self.state} for the ego for {self.hold_s:.0f} s"]


INVADE_CONSTANT = 0.7  # m: upstream's offset formula, offset + lane width / 2 - 0.7
INVADING_DETECTION = (10.0, 2.0)  # m + s: an invading driver brakes for the ego this far ahead, plus per m/s
INVADING_DECEL = 6.0  # m/s^2: BasicAgent's emergency stop


@behaviour(models.InvadingFlowSpec)
class InvadingFlow(Actor):
    """Bench2Drive's InvadingTurn: from the trigger, an oncoming flow on the opposite lane, shifted
    towards the ego's lane by offset + lane_width / 2 - 0.7 m, from `distance` + 30 m past the
    trigger to the trigger, a car each time the last is `gap` m (40) from the source, at the ego
    lane's speed limit; its drivers stop hard for the ego on their path within 10 m plus 2 s of
    their speed (upstream's BasicAgents). Cones every 5 m on the far edge of the opposite lane,
    from 10 m past the source over half of `distance`, push them over. The cars are placed every
    step (moveToXY), so the shift is exact whatever SUMO's lateral model."""

    def setup(self):
        ctx = self.ctx
        lane = ctx.map.lanes[self.spec.get("lane", "road_back_0")]
        self.shift = float(self.get("offset", 0.25)) + 0.5 * lane.width - INVADE_CONSTANT
        self.path = Polyline(offset_polyline(lane.centreline, self.shift))
        self.edge, self.lane_index = lane.road_id, lane.index
        self.speed = float(self.get("speed", ctx.map.lanes[ctx.route.lane_ids[0]].speed_limit))
        distance = float(self.get("distance", 100.0))
        t = ctx.entry.trigger_at_m
        self.s_source = float(self.path.project(_route_pose(ctx, t + distance + 30.0, 0.0)[0])[0])
        self.s_sink = float(self.path.project(_route_pose(ctx, t, 0.0)[0])[0])
        self.gap = float(self.get("gap", 40.0))
        self.width = ctx.ls.vehicletype.getWidth("sc_car")
        ctx.ls.route.add(f"sc.inv{self.index}.route", [self.edge])
        self.active: list[list] = []  # [id, s along the shifted path, speed]
        self.count = 0
        # the cones, on the opposite lane's own right (away from us), 0.8 of its half width out
        cone_lateral = 0.5 * lane.width + 0.5 * lane.width + 0.8 * 0.5 * lane.width  # from our route's centre
        start = t + distance + 30.0 - 10.0
        items = [{"kind": "cone", "ahead": -5.0 * k, "lateral": cone_lateral} for k in range(1, int(0.5 * distance / 5) + 1)]
        self.cones = Obstacle({"behaviour": "obstacle", "distance": start - t, "direction": "left", "items": items},
                              ctx, self.index + 100) if items else None
        said = self.cones.setup() if self.cones else []
        return [*said, f"an invading flow every {self.gap:g} m at {self.speed:.1f} m/s, {self.shift:.2f} m over"]

    def update(self, progress, time):
        ls = self.ctx.ls
        if self.cones:
            self.cones.update(progress, time)
        if progress < self.ctx.entry.trigger_at_m:
            return []
        if not self.active or self.active[-1][1] - self.s_source >= self.gap:
            vid = f"sc.inv{self.index}.{self.count}"
            self.count += 1
            ls.vehicle.add(vid, f"sc.inv{self.index}.route", typeID="sc_car", departLane=str(self.lane_index),
                           departPos="0", departSpeed="0")
            ls.vehicle.setSpeedMode(vid, 0)
            ls.vehicle.setLaneChangeMode(vid, 0)
            self.active.append([vid, self.s_source, self.speed])
        ego = _box_of(ls, "ego") if "ego" in ls.vehicle.getIDList() else None
        for car in list(self.active):
            vid, s_car, v = car
            if s_car >= self.s_sink or s_car > self.path.length - 1.0:
                ls.vehicle.remove(vid)
                self.active.remove(car)
                continue
            v = self._speed_for_ego(s_car, v, ego)
            car[2] = v
            car[1] = s_car + v * STEP_S
            xy, heading = self.path.interpolate(car[1])
            fx, fy, angle = sumo_pose(xy[0], xy[1], float(heading), 4.6)
            ls.vehicle.moveToXY(vid, self.edge, self.lane_index, fx, fy, angle, keepRoute=2)
            ls.vehicle.setSpeed(vid, v)
        return []

    def _speed_for_ego(self, s_car: float, v: float, ego) -> float:
        """The speed it drives this step: an emergency stop while the ego's body is on its path
        (within its half width) less than 10 m plus 2 s of its speed ahead, else the limit."""
        if ego is not None:
            corners = box_corners(*ego)
            s_e, lat_e = self.path.project(corners)
            ahead = np.asarray(s_e) - s_car
            on_path = (np.abs(np.asarray(lat_e)) < 0.5 * self.width + 0.2) & (ahead > 0.0)
            reach = INVADING_DETECTION[0] + INVADING_DETECTION[1] * v + 2.3
            if np.any(on_path & (ahead < reach)):
                return max(v - INVADING_DECEL * STEP_S, 0.0)
        return min(v + 2.0 * STEP_S, self.speed) if v < self.speed else self.speed

    def protected_points(self):
        return self.cones.protected_points() if self.cones else []


def _route_pose(ctx: SumoContext, s: float, lateral: float):
    """Point and heading on the route at arc length s, shifted `lateral` m to its left."""
    r = ctx.route
    if s < 0.0:  # behind the route's start: straight back along its first heading
        heading = float(r.heading[0])
        xy = r.points[0] + s * np.array([np.cos(heading), np.sin(heading)])
    elif s > r.s[-1]:  # past its end: straight on along its last heading
        heading = float(r.heading[-1])
        xy = r.points[-1] + (s - r.s[-1]) * np.array([np.cos(heading), np.sin(heading)])
    else:
        xy, heading = r.polyline.interpolate(s)
        heading = float(heading)
    return xy + lateral * np.array([-np.sin(heading), np.cos(heading)]), heading


def _start_lane_pose(ctx: SumoContext, s: float, lateral: float):
    """Like _route_pose, along the lane the route starts on (a parking spot's row of cars stays in
    the parking lane while the route pulls out of it)."""
    line = Polyline(ctx.map.lanes[ctx.route.lane_ids[0]].centreline)
    s0, _ = line.project(ctx.route.points[0])
    at = float(s0) + s
    xy, heading = line.interpolate(min(max(at, 0.0), line.length))
    heading = float(heading)
    xy = np.asarray(xy) + (at - min(max(at, 0.0), line.length)) * np.array([np.cos(heading), np.sin(heading)])
    return xy + lateral * np.array([-np.sin(heading), np.cos(heading)]), heading


def _ego_state(ls):
    if "ego" not in ls.vehicle.getIDList():
        return None
    return ls.vehicle.getSpeed("ego")


def arrives_within(ls, gap: float, tta_s: float, within_m: float) -> bool:
    """Upstream's InTimeToArrivalToLocation or InTriggerDistanceToLocation, whichever comes first:
    the ego, at its present speed, reaches a point `gap` m ahead within `tta_s`, or is `within_m` of it."""
    return gap <= max((_ego_state(ls) or 0.0) * tta_s, within_m)


VTYPE_OF = {"car": "parked_car", "police": "police", "cone": "cone", "sign": "sign", "barrier": "barrier",
            "advertisement": "advertisement", "bicycle": "sc_bicycle", "truck": "parked_truck"}
STATIC_KINDS = ("cone", "sign", "barrier", "advertisement", "debris")
DOOR_SWING = 1.2  # m an opened car door reaches out from the car's side


@behaviour(models.ObstacleSpec)
class Obstacle(Actor):
    """Things standing in or beside the ego's lane: parked and crashed vehicles, a police car,
    construction cones and signs, a car whose door opens. Each item is placed `ahead` m past the
    reference point (`distance` m past the trigger, or past the route start with `from: start`)
    and `lateral` m towards `direction` from the route's centre line."""

    def setup(self):
        ctx, ls = self.ctx, self.ctx.ls
        ref = self.spec.get("from", "trigger")
        if ref == "junction_exit" and ctx.route.first_junction_index is not None:
            j = np.flatnonzero(ctx.route.in_junction)
            origin = float(ctx.route.s[j[-1]])
        else:
            origin = 0.0 if ref == "start" else ctx.entry.trigger_at_m
        base = float(self.get("distance", 40)) + origin
        side = -1.0 if self.get("direction", "right") == "right" else 1.0
        self.items = []
        for j, item in enumerate(self.spec.get("items", [{}])):
            kind = item.get("kind", "car")
            s = base + float(item.get("sign", 1.0)) * float(param(ctx.entry, item.get("ahead", 0.0), 0.0)) \
                + float(item.get("ahead_offset", 0.0))
            lateral = side * float(param(ctx.entry, item.get("lateral", 0.3), 0.3))
            xy, heading = _start_lane_pose(ctx, s, lateral) if self.spec.get("along") == "start_lane" \
                else _route_pose(ctx, s, lateral)
            heading += np.deg2rad(float(item.get("yaw_deg", 0.0))) * side
            vid = f"{'st' if kind in STATIC_KINDS else 'pk'}.{self.index}.{j}"
            lane_id, pos, _, _ = route_lane_position(ctx, max(s, 0.0))
            edge = ctx.map.lanes[lane_id].road_id
            ls.route.add(f"{vid}.route", [edge])
            ls.vehicle.add(vid, f"{vid}.route", typeID=VTYPE_OF.get(kind, "parked_car"),
                           departLane=str(ctx.map.lanes[lane_id].index), departPos=f"{pos:.2f}", departSpeed="0")
            ls.vehicle.setSpeedMode(vid, 0)
            ls.vehicle.setLaneChangeMode(vid, 0)
            length = ls.vehicletype.getLength(VTYPE_OF.get(kind, "parked_car"))
            width = ls.vehicletype.getWidth(VTYPE_OF.get(kind, "parked_car"))
            self.items.append({"id": vid, "edge": edge, "xy": xy, "heading": heading, "length": length, "width": width,
                               "door": bool(item.get("door", False)), "side": side, "released": False})
        self.s_first = float(ctx.route.polyline.project(self.items[0]["xy"])[0])  # fixed: project once
        self.door_open = False
        self.release_after = self.spec.get("release_after_s")
        self.release_within = float(self.get("release_within_m", 13.0))
        self.release_clock = None  # when the ego first came within release_within_m
        if self.release_after is not None:  # the junction lanes that lead into the blocker's edge
            internal = [ln for ln in ls.lane.getIDList() if ln.startswith(":")]
            into = {f"{self.items[0]['edge']}_{k}" for k in range(ls.edge.getLaneNumber(self.items[0]["edge"]))}
            grown = True
            while grown:  # a turn may run over two internal lanes: follow the links back to a fixed point
                more = {ln for ln in internal if ln not in into and any(link[0] in into for link in ls.lane.getLinks(ln))}
                into |= more
                grown = bool(more)
            self.feeders = sorted(ln for ln in into if ln.startswith(":"))
        self._hold()
        return [f"{len(self.items)} obstacle(s) {base:.0f} m along the route"]

    def _hold(self):
        ls = self.ctx.ls
        for it in self.items:
            if it["released"]:
                continue
            fx, fy, angle = sumo_pose(*it["xy"], it["heading"], it["length"])
            ls.vehicle.moveToXY(it["id"], "", -1, fx, fy, angle, keepRoute=2)
            ls.vehicle.setSpeed(it["id"], 0.0)

    def update(self, progress, time):
        events = []
        ls = self.ctx.ls
        first = self.items[0]
        gap = self.s_first - progress
        if any(it["door"] for it in self.items) and not self.door_open:
            opens = self.spec.get("door_opens") or {}
            tta = opens.get("tta_s")
            if arrives_within(ls, gap, 0.0 if tta is None else float(tta), float(opens.get("within_m", 20.0))):
                self.door_open = True
                events.append(f"a parked car opens its door into the lane, {gap:.0f} m ahead of the ego")
        if self.release_after is not None and not first["released"]:
            self._clear_before_blocker(progress)
            # upstream's BlockedIntersection: the blocker drives off `release_after_s` after the ego
            # first comes within `release_within_m` of it, whatever the ego does meanwhile
            if self.release_clock is None and gap < self.release_within:
                self.release_clock = time
                events.append(f"the ego is within {self.release_within:g} m of the blocker")
            if self.release_clock is not None and time - self.release_clock >= float(self.release_after):
                for it in self.items:
                    it["released"] = True
                    ls.vehicle.setSpeedMode(it["id"], 31)
                    ls.vehicle.setSpeed(it["id"], -1)
                events.append("the blocking vehicle drives off")
        self._hold()
        return events

    def _clear_before_blocker(self, progress):
        """Background cars that would queue between the ego and the blocker (in its lane, or on the
        junction heading for it) are removed, as upstream's HandleJunctionScenario clears the
        junction and its exit: the ego itself must meet the blocker, not a gridlock."""
        ls, route = self.ctx.ls, self.ctx.route
        for vid in ls.edge.getLastStepVehicleIDs(self.items[0]["edge"]):
            if vid.startswith("bg."):
                s, _ = route.polyline.project(np.array(ls.vehicle.getPosition(vid)))
                if progress + 2.0 < float(s) < self.s_first + 2.0:
                    ls.vehicle.remove(vid)
        for lane in self.feeders:
            for vid in ls.lane.getLastStepVehicleIDs(lane):
                if vid.startswith("bg."):
                    ls.vehicle.remove(vid)

    def protected_points(self):
        return [it["xy"] for it in self.items]

    def agent_rows(self):
        if not self.door_open:
            return []
        rows = []
        for it in self.items:
            if not it["door"]:
                continue
            h = it["heading"]
            fwd, left = np.array([np.cos(h), np.sin(h)]), np.array([-np.sin(h), np.cos(h)])
            # the driver's door, hinged near the front, swung out 1.2 m towards the traffic lane
            xy = it["xy"] + 0.6 * fwd - it["side"] * (0.5 * it["width"] + 0.5 * DOOR_SWING) * left
            rows.append({"id": f"{it['id']}.door", "kind": "static", "type_id": "static.prop.door", "role": "scenario",
                         "x": xy[0], "y": xy[1], "yaw": h, "speed": 0.0, "length": 0.9, "width": DOOR_SWING,
                         "emergency_lights": False, "door_open": True})
        return rows


@behaviour(models.CrossingSpec)
class Crossing(Actor):
    """A pedestrian (or a group, or a cyclist) that crosses the ego's path `distance` m past the
    trigger (or `after_junction` m past the end of the route's junction, or `before_junction` m
    before its start), from the
    `direction` side. It starts when the ego is `start_gap` m from the crossing point or, with
    `start_tta_s`, as upstream's InTimeToArrivalToLocation: when the ego, at its present speed,
    would reach the crossing point within that time (plus `start_tta_per_5deg_s` per 5 degrees
    of crossing angle), or comes within `start_within_m` of it. Played by caad-sim outside SUMO:
    SUMO's drivers ignore people off the crossings anyway (research, sumo §3)."""

    def setup(self):
        ctx = self.ctx
        r = ctx.route
        j = np.flatnonzero(r.in_junction)
        if "after_junction" in self.spec and len(j):
            s_cross = float(r.s[j[-1]]) + float(self.spec["after_junction"])
        elif "before_junction" in self.spec and len(j):
            s_cross = float(r.s[j[0]]) - float(self.spec["before_junction"])
        else:
            s_cross = ctx.entry.trigger_at_m + float(self.get("distance", 40))
        self.s_cross = s_cross
        direction = self.get("direction", "right")
        if direction == "outside_of_turn":  # upstream: a left turn's walker from the right, a right turn's from the left
            direction = "left" if ctx.road.get("turn") == "right" else "right"
        side = -1.0 if direction == "right" else 1.0
        angle = np.deg2rad(float(self.get("crossing_angle", 0.0) or 0.0))
        start_lat = float(self.spec.get("start_lateral", 5.0))
        end_lat = float(self.spec.get("end_lateral", 6.0))
        p0, heading = _route_pose(ctx, s_cross, side * start_lat)
        p1, _ = _route_pose(ctx, s_cross, -side * end_lat)
        d = p1 - p0
        rot = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
        self.p0, self.dir = p0, rot @ (d / np.linalg.norm(d))
        self.length = float(np.linalg.norm(d)) + 2.0
        self.kind = self.spec.get("kind", "pedestrian")
        self.count = int(self.spec.get("count", 1))
        # upstream's PedestrianCrossing draws each walker's speed and idle time
        speed = self.get("speed", 1.8 if self.kind == "pedestrian" else 4.0)
        self.speeds = [_gap(speed, ctx.rng) for _ in range(self.count)]
        self.idles = [_gap(self.spec.get("idle_s", 0.0), ctx.rng) for _ in range(self.count)]
        self.start_gap = float(self.get("start_gap", 22.0))
        self.tta = self.spec.get("start_tta_s")
        if self.tta is not None:
            steps = np.floor(float(self.get("crossing_angle", 0.0) or 0.0) / 5.0)
            self.tta = float(self.tta) + float(self.spec.get("start_tta_per_5deg_s", 0.0)) * steps
        self.start_within = float(self.spec.get("start_within_m", 6.0))
        self.t0, self.done, self.now = None, False, 0.0
        self.size = (0.5, 0.5) if self.kind == "pedestrian" else (1.8, 0.7)
        return []

    def _starts(self, progress: float) -> bool:
        gap = self.s_cross - progress
        if self.tta is None:
            return gap <= self.start_gap
        return arrives_within(self.ctx.ls, gap, self.tta, self.start_within)

    def update(self, progress, time):
        if self.t0 is None and self._starts(progress):
            self.t0 = time
            return [f"{self.kind} starts crossing {self.s_cross - progress:.0f} m ahead of the ego"]
        if self.t0 is not None and not self.done and all(
                self._walked(k, time) > self.length + 1.2 * k for k in range(self.count)):
            self.done = True
        self.now = time
        return []

    def _walked(self, k: int, time: float) -> float:
        """m walker k has covered by `time` (it waits its idle time after the start)."""
        return 0.0 if self.t0 is None else max(time - self.t0 - self.idles[k], 0.0) * self.speeds[k]

    def agent_rows(self):
        if self.done:
            return []
        rows = []
        normal = np.array([-self.dir[1], self.dir[0]])
        for k in range(self.count):
            back = 1.2 * k  # a group stands a little apart, the later ones farther out on the kerb
            travelled = self._walked(k, self.now)
            xy = self.p0 + self.dir * (travelled - back) + normal * (0.8 * (k % 2) - 0.4 * (k > 0))
            moving = travelled > 0.0
            rows.append({"id": f"sc.cross{self.index}.{k}", "kind": self.kind,
                         "type_id": "walker.pedestrian" if self.kind == "pedestrian" else "vehicle.bicycle",
                         "role": "scenario", "x": xy[0], "y": xy[1], "yaw": float(np.arctan2(self.dir[1], self.dir[0])),
                         "speed": self.speeds[k] if moving else 0.0, "length": self.size[0], "width": self.size[1],
                         "emergency_lights": False, "door_open": False})
        return rows


@behaviour(models.DriveOffSpec)
class DriveOff(Actor):
    """A car on the driving lane beside the ego's start that drives off on the first step, as
    SUMO's drivers do, and is removed `drive_m` m on (ParkingExit's side actor: autopilot on,
    DriveDistance(50), then out of the way)."""

    def setup(self):
        ctx, ls = self.ctx, self.ctx.ls
        lane_id = next((ln for ln in ctx.route.lane_ids if ctx.map.lanes[ln].kind == "driving"
                        and not ctx.map.lanes[ln].in_junction), None)
        if lane_id is None:
            raise RuntimeError("drive_off needs a route that joins a driving lane")
        lane = ctx.map.lanes[lane_id]
        pos = float(lane.polyline.project(ctx.route.points[0])[0]) + float(self.get("ahead", 0.0))
        self.id = f"sc.off{self.index}"
        edges = ctx.ego_edges[ctx.ego_edges.index(lane.road_id):]
        ls.route.add(f"{self.id}.route", edges)
        length = ls.vehicletype.getLength("sc_car")
        ls.vehicle.add(self.id, f"{self.id}.route", typeID="sc_car", departLane=str(lane.index),
                       departPos=f"{min(max(pos + 0.5 * length, length), lane.polyline.length):.2f}", departSpeed="0")
        ls.vehicle.setLaneChangeMode(self.id, 0)
        self.xy = lane.polyline.interpolate(max(pos, 0.0))[0]
        self.drive_m, self.gone = float(self.get("drive_m", 50.0)), False
        return [f"{self.id} stands beside the ego on lane {lane_id} and drives off"]

    def update(self, progress, time):
        ls = self.ctx.ls
        if not self.gone and self.id in ls.vehicle.getIDList() and ls.vehicle.getDistance(self.id) >= self.drive_m:
            ls.vehicle.remove(self.id)
            self.gone = True
            return [f"{self.id} has driven {self.drive_m:g} m and leaves"]
        return []

    def protected_points(self):
        return [self.xy]


class ScriptedVehicle(Actor):
    """A SUMO vehicle moved along the route by the script (moveToXY every step)."""

    def _add(self, vid, vtype, s, lateral):
        ctx, ls = self.ctx, self.ctx.ls
        lane_id, pos, _, _ = route_lane_position(ctx, s)
        edge = ctx.map.lanes[lane_id].road_id
        ls.route.add(f"{vid}.route", ctx.ego_edges[ctx.ego_edges.index(edge):] if edge in ctx.ego_edges else [edge])
        ls.vehicle.add(vid, f"{vid}.route", typeID=vtype, departLane=str(ctx.map.lanes[lane_id].index),
                       departPos=f"{pos:.2f}", departSpeed="0")
        ls.vehicle.setSpeedMode(vid, 0)
        ls.vehicle.setLaneChangeMode(vid, 0)

    def _place(self, vid, s, lateral, speed, length=4.6, yaw_extra=0.0):
        xy, heading = _route_pose(self.ctx, s, lateral)
        fx, fy, angle = sumo_pose(xy[0], xy[1], heading + yaw_extra, length)
        self.ctx.ls.vehicle.moveToXY(vid, "", -1, fx, fy, angle, keepRoute=2)
        self.ctx.ls.vehicle.setSpeed(vid, max(speed, 0.0))
        return xy


@behaviour(models.CutInSpec)
class CutIn(ScriptedVehicle):
    """A vehicle beside the ego's lane (`lateral` m: a parking spot, a queue) that waits standing
    and pulls into the ego's lane just ahead of it once the ego is `start_gap` m behind it, or, with
    `start_tta_s`, on the ego's time to arrival at its spot (upstream's InTimeToArrivalToLocation)."""

    def setup(self):
        ctx = self.ctx
        side = -1.0 if self.get("direction", "right") == "right" else 1.0
        self.lat0 = side * float(self.spec.get("lateral", 3.5))
        self.s = ctx.entry.trigger_at_m + float(self.get("distance", 30)) + float(self.spec.get("ahead", 0.0))
        self.id = f"sc.cut{self.index}"
        self._add(self.id, "sc_car", self.s, self.lat0)
        self.speed_after = float(self.get("speed", 6.0))
        self.duration = float(self.get("duration", 2.5))
        self.start_gap = float(self.get("start_gap", 16.0))
        self.tta = self.spec.get("start_tta_s")
        self.start_within = float(self.spec.get("start_within_m", 10.0))
        self.state, self.t = "waiting", 0.0
        self.v = 0.0
        self.lat = self.lat0
        self.xy = self._place(self.id, self.s, self.lat, 0.0)
        return []

    def update(self, progress, time):
        ls = self.ctx.ls
        if self.id not in ls.vehicle.getIDList():
            return []
        events = []
        dt = STEP_S
        if self.state == "waiting":
            if self.tta is not None:  # upstream: time to arrival at the point where it cuts in
                go = arrives_within(ls, self.s - progress, float(self.tta), self.start_within)
            else:
                go = self.s - progress <= self.start_gap
            if go:
                self.state, self.t = "cutting", time
                events.append(f"{self.id} cuts in {self.s - progress:.1f} m ahead of the ego")
        elif self.state == "cutting":
            frac = min((time - self.t) / self.duration, 1.0)
            self.lat = self.lat0 * (1.0 - frac * frac * (3 - 2 * frac))
            self.v = min(self.v + 2.5 * dt, self.speed_after)
            self.s += self.v * dt
            if frac >= 1.0:
                self.state = "following"
        else:
            self.v = min(self.v + 1.5 * dt, self.speed_after)
            self.s += self.v * dt
            if self.s >= self.ctx.route.s[-1] - 1.0:
                ls.vehicle.remove(self.id)
                return events
        yaw = 0.0
        if self.state == "cutting":
            yaw = -np.sign(self.lat0) * 0.3
        self.xy = self._place(self.id, self.s, self.lat, self.v, yaw_extra=yaw)
        return events

    def protected_points(self):
        return [self.xy]


@behaviour(models.RampCutInSpec)
class RampCutIn(ScriptedVehicle):
    """Bench2Drive's HighwayCutIn: at the trigger a car stands on the on-ramp `ahead` m past the
    trigger; it times its run down `path` (the ramp's lane, then the lane it merges into) to reach
    `lead` m past the merge when the ego reaches the merge (SyncArrivalWithAgent), then cuts into
    the ego's lane at `speed_perc` % of the ego's speed: `same_lane_s` in its lane, the change over
    `change_s`, `other_lane_s` in the ego's lane, and is gone (CutIn, then ActorDestroy)."""

    def setup(self):
        ctx = self.ctx
        lanes = [ctx.map.lanes[ln] for ln in self.spec.get("path", ["ramp_0", "weave_0"])]
        self.path = Polyline(np.vstack([ln.centreline for ln in lanes]))
        merge = float(self.path.project(lanes[-1].centreline[0])[0])
        self.s_target = merge + float(self.get("lead", 10.0))
        # the ego reaches the merge where its route first runs on the merged-into lane's edge
        edge = lanes[-1].road_id
        first = next((i for i, ln in enumerate(ctx.route.lane_ids) if ctx.map.lanes[ln].road_id == edge), 0)
        self.s_ego_merge = float(ctx.route.s[first])
        start_xy, _ = _route_pose(ctx, ctx.entry.trigger_at_m + float(self.get("ahead", 22.0)), 0.0)
        self.s = min(float(self.path.project(start_xy)[0]), self.s_target - 1.0)
        self.id = f"sc.cut{self.index}"
        self._add(self.id, "sc_car", 0.0, 0.0)
        self.state, self.t, self.v, self.lat, self.lat0 = "waiting", 0.0, 0.0, 0.0, 0.0
        self.perc = float(self.get("speed_perc", 80.0)) / 100.0
        self.xy = self._place_on_path()
        return [f"{self.id} waits on the on-ramp, {self.s_target - self.s:.0f} m from its meeting point"]

    def _place_on_path(self):
        xy, heading = self.path.interpolate(self.s)
        fx, fy, angle = sumo_pose(xy[0], xy[1], float(heading), 4.6)
        self.ctx.ls.vehicle.moveToXY(self.id, "", -1, fx, fy, angle, keepRoute=2)
        self.ctx.ls.vehicle.setSpeed(self.id, max(self.v, 0.0))
        return np.asarray(xy)

    def update(self, progress, time):
        ls = self.ctx.ls
        if self.id not in ls.vehicle.getIDList():
            return []
        ego_v = _ego_state(ls) or 0.0
        events = []
        if self.state == "waiting" and progress >= self.ctx.entry.trigger_at_m:
            self.state = "sync"
        if self.state == "sync":
            to_go, ego_to_go = self.s_target - self.s, self.s_ego_merge - progress
            if to_go > 0.0 and ego_to_go > 0.5:  # arrive together: its speed from the ego's time to the merge
                self.v = float(np.clip(to_go * max(ego_v, 0.5) / ego_to_go, 0.0, 30.0))
                self.s += self.v * STEP_S
                self.xy = self._place_on_path()
                return events
            # from here on it moves in the ego route's frame, from where it is
            s_r, lat = self.ctx.route.polyline.project(self.xy)
            self.s, self.lat0, self.lat = float(s_r), float(lat), float(lat)
            self.state, self.t = "cutting", time
            self.v = self.perc * ego_v  # upstream's BasicAgent keeps the speed it was given at the start
            events.append(f"{self.id} cuts in {self.s - progress:.1f} m ahead of the ego at {self.v:.1f} m/s")
        if self.state == "waiting":
            self.xy = self._place_on_path()
            return events
        self.s += self.v * STEP_S
        change_from = self.t + float(self.get("same_lane_s", 0.3))
        change_s = float(self.get("change_s", 2.0))
        frac = float(np.clip((time - change_from) / change_s, 0.0, 1.0))
        self.lat = self.lat0 * (1.0 - frac * frac * (3 - 2 * frac))
        if time - change_from > change_s + float(self.get("other_lane_s", 3.0)) or self.s >= self.ctx.route.s[-1] - 1.0:
            ls.vehicle.remove(self.id)
            return [*events, f"{self.id} has cut in and is gone"]
        yaw = -np.sign(self.lat0) * 0.15 if 0.0 < frac < 1.0 else 0.0
        self.xy = self._place(self.id, self.s, self.lat, self.v, yaw_extra=yaw)
        return events

    def protected_points(self):
        return [self.xy]


@behaviour(models.SideRidersSpec)
class SideRiders(ScriptedVehicle):
    """Slow cyclists riding at the right edge of the ego's lane (HazardAtSideLane), from
    `distance` m past the trigger for `drive_distance` m at `speed_kmh`."""

    def setup(self):
        ctx = self.ctx
        lane = ctx.map.lanes[ctx.route.lane_ids[0]]
        self.lat = -(0.5 * lane.width - 0.6)
        self.s0 = ctx.entry.trigger_at_m + float(self.get("distance", 40))
        self.speed = float(self.get("speed_kmh", 11)) / 3.6
        self.drive = float(self.get("drive_distance", 80))
        n = int(self.spec.get("count", 2))
        self.riders = []
        for k in range(n):
            vid = f"sc.bike{self.index}.{k}"
            s = self.s0 + 6.0 * k
            self._add(vid, "sc_bicycle", s, self.lat)
            self.riders.append([vid, s])
        self.t_start = None
        for vid, s in self.riders:
            self._place(vid, s, self.lat, 0.0, length=1.8)
        return [f"{n} cyclists ride at the lane edge {self.s0:.0f} m along the route"]

    def update(self, progress, time):
        ls = self.ctx.ls
        if self.t_start is None and progress >= self.ctx.entry.trigger_at_m:
            self.t_start = time
        events = []
        for r in self.riders:
            if r[0] not in ls.vehicle.getIDList():
                continue
            moving = self.t_start is not None and r[1] < self.s0 + self.drive + 6.0 * self.riders.index(r)
            if moving:
                r[1] += self.speed * STEP_S
            if r[1] >= self.ctx.route.s[-1] - 1.0:
                ls.vehicle.remove(r[0])
                continue
            self._place(r[0], r[1], self.lat, self.speed if moving else 0.0, length=1.8)
        return events

    def protected_points(self):
        return [_route_pose(self.ctx, s, self.lat)[0] for _, s in self.riders]


@behaviour(models.EmergencyVehicleSpec)
class EmergencyVehicle(Actor):
    """At the trigger, an emergency vehicle with its blue lights on enters the ego's lane
    `distance` m behind it, faster than the traffic (YieldToEmergencyVehicle)."""

    def setup(self):
        self.id = f"sc.ev{self.index}"
        self.added, self.done = False, False
        return []

    def update(self, progress, time):
        ls, ctx = self.ctx.ls, self.ctx
        if not self.added and progress >= ctx.entry.trigger_at_m:
            self.added = True
            lane = ls.vehicle.getLaneID("ego")
            if not lane or lane.startswith(":"):
                lane = ctx.route.lane_ids[0]
            pos = max(ls.vehicle.getLanePosition("ego") - float(self.get("distance", 27)), 0.0)
            edge = lane.rsplit("_", 1)[0]
            ls.route.add(f"{self.id}.route", ctx.ego_edges[ctx.ego_edges.index(edge):])
            speed = self._speed(ls)
            ls.vehicle.add(self.id, f"{self.id}.route", typeID="emergency", departLane=lane.rsplit("_", 1)[1],
                           departPos=f"{pos:.2f}", departSpeed=f"{min(speed, ls.vehicle.getSpeed('ego') + 4.0):.2f}")
            ls.vehicle.setMaxSpeed(self.id, 45.0 if self.spec.get("speed_over_ego") is not None else speed)
            ls.vehicle.setLaneChangeMode(self.id, 0)
            # a commanded speed overrides SUMO's keep-right speed adaptation (safe gaps still hold)
            ls.vehicle.setSpeed(self.id, speed)
            return [f"emergency vehicle {self.id} approaches from {self.get('distance', 27)} m behind"]
        if self.added and not self.done:
            if self.id not in ls.vehicle.getIDList():
                self.done = True
                return ["the emergency vehicle has gone"]
            # SUMO's keep-right rules make it hold back beside a car on its left lane; an emergency
            # vehicle with a clear lane ahead passes, so drop the safe-speed rule until a leader shows up
            ls.vehicle.setSpeedMode(self.id, 7 if ls.vehicle.getLeader(self.id, 60.0) else 6)
            ls.vehicle.setSpeed(self.id, self._speed(ls))
            ex, ey = ls.vehicle.getPosition("ego")
            vx, vy = ls.vehicle.getPosition(self.id)
            a = np.radians(ls.vehicle.getAngle(self.id))
            if (ex - vx) * np.sin(a) + (ey - vy) * np.cos(a) < -10.0:  # the ego is 10 m behind it
                self.done = True
                return ["the emergency vehicle has passed the ego"]
        return []

    def _speed(self, ls) -> float:
        over = self.spec.get("speed_over_ego")
        return float(self.get("speed", 16.0)) if over is None else (_ego_state(ls) or 0.0) + float(over)

    def scenario_state(self):
        return {"emergency_vehicle": self.id} if self.added and not self.done else {}


@behaviour(models.ControlLossSpec)
class ControlLoss(Actor):
    """Bench2Drive's ControlLoss: debris `at` m past the trigger (14, 48, 74); while the ego's centre
    is within `within_m` (2) of one, noise is added to its controls every step, drawn from a
    normal law whose mean has a sign drawn once per debris (AddNoiseToRouteEgo). Upstream's steer
    0.055 ± 0.015 and throttle 0.03 ± 0.01 are fractions of full lock and full throttle; here
    they are given in rad of road-wheel angle and m/s^2 (`steer_mean`, `accel_mean`, ...)."""

    def setup(self):
        rng = self.ctx.rng
        self.debris = [_route_pose(self.ctx, self.ctx.entry.trigger_at_m + float(d), 0.0)[0]
                       for d in self.spec.get("at", [14.0, 48.0, 74.0])]
        # the signs are drawn now, in order, so the episode's stream does not depend on the ego's path
        self.signs = [(float(rng.choice([-1.0, 1.0])), float(rng.choice([-1.0, 1.0]))) for _ in self.debris]
        self.noise_rng = np.random.default_rng(rng.integers(2**32))
        self.noise, self.inside = (0.0, 0.0), None
        return [f"{len(self.debris)} debris patches, noise within {float(self.get('within_m', 2.0)):g} m of each"]

    def update(self, progress, time):
        ego_xy, _ = _route_pose(self.ctx, progress, 0.0)
        within = float(self.get("within_m", 2.0))
        near = next((k for k, d in enumerate(self.debris) if np.hypot(*(ego_xy - d)) < within), None)
        events = []
        if near is not None and near != self.inside:
            events.append(f"the ego is on debris {near + 1}: noise on its steering and throttle")
        self.inside = near
        if near is None:
            self.noise = (0.0, 0.0)
            return events
        sign_a, sign_s = self.signs[near]
        r = self.noise_rng
        self.noise = (float(r.normal(sign_a * float(self.get("accel_mean", 0.1)), float(self.get("accel_std", 0.03)))),
                      float(r.normal(sign_s * float(self.get("steer_mean", 0.0385)), float(self.get("steer_std", 0.0105)))))
        return events

    def scenario_state(self):
        return {"control_noise": self.noise} if self.noise != (0.0, 0.0) else {}


@behaviour(models.PriorityRunnerSpec)
class PriorityRunner(Actor):
    """Bench2Drive's OppositeVehicleJunction (RunningRedLight, TakingPriority): at the trigger a
    vehicle stands `stand_m` m before the junction on the approach `direction` names, in sight;
    when the ego, at its present speed, would reach the point where their paths cross within
    `start_tta_s` (or is within `start_within_m` of it), it goes straight across at `speed`
    (ConstantVelocityAgent), ignoring the lights, the right of way and everyone."""

    def setup(self):
        from caad_sim.scenario.roads import LEFT_OF, OPPOSITE, RIGHT_OF

        ctx = self.ctx
        meta = self.ctx.road
        ego_from = meta.get("ego_from", "S")
        direction = self.get("direction", "right")
        # upstream: it enters from the approach `direction` names and goes straight across
        src = {"right": RIGHT_OF[ego_from], "left": LEFT_OF[ego_from], "opposite": OPPOSITE[ego_from]}[direction]
        dst = OPPOSITE[src]
        self.edges = [f"{src}_in", f"{dst}_out"]
        self.id = f"sc.run{self.index}"
        self.speed = float(self.get("speed", 16.7))
        # no bluelight device: with one, SUMO slows an emergency vehicle to a crawl at a red light
        self.vtype = "emergency_runner" if self.spec.get("kind") == "emergency" else "sc_car"
        # upstream's collision location: where the line on from the ego's junction entry meets the
        # runner's line on from its own entry (get_geometric_linear_intersection)
        r = ctx.route
        j = np.flatnonzero(r.in_junction)
        i = max(int(j[0]) - 1, 0) if len(j) else len(r.s) // 2
        self.meet = r.points[i]
        src_lane, dst_lane = ctx.map.lanes.get(f"{src}_in_0"), ctx.map.lanes.get(f"{dst}_out_0")
        if src_lane is not None and dst_lane is not None:
            p, q = r.points[i], src_lane.centreline[-1]
            d1 = np.array([np.cos(r.heading[i]), np.sin(r.heading[i])])
            d2 = (src_lane.centreline[-1] - src_lane.centreline[-2]) / np.linalg.norm(
                src_lane.centreline[-1] - src_lane.centreline[-2])
            den = d1[0] * d2[1] - d1[1] * d2[0]
            if abs(den) > np.sin(np.radians(20.0)):
                self.meet = p + ((q[0] - p[0]) * d2[1] - (q[1] - p[1]) * d2[0]) / den * d1
            else:  # head-on (the ego turns across it): where its straight path first crosses the ego's route
                from shapely.geometry import LineString

                cross = LineString([q, dst_lane.centreline[0]]).intersection(LineString(r.points))
                if not cross.is_empty:
                    pts = np.array([c for g in getattr(cross, "geoms", [cross]) for c in g.coords])
                    self.meet = pts[int(np.argmin(r.polyline.project(pts)[0]))]
        self.state = "hidden"
        return []

    def update(self, progress, time):
        ls, ctx = self.ctx.ls, self.ctx
        if self.state == "hidden" and progress >= ctx.entry.trigger_at_m:
            self.state = "standing"
            lane = f"{self.edges[0]}_0"
            pos = max(ls.lane.getLength(lane) - float(self.get("stand_m", 30.0)), 0.0)
            for vid in ls.edge.getLastStepVehicleIDs(self.edges[0]):  # upstream clears the runner's entry
                if vid.startswith("bg."):
                    ls.vehicle.remove(vid)
            ls.route.add(f"{self.id}.route", self.edges)
            ls.vehicle.add(self.id, f"{self.id}.route", typeID=self.vtype, departLane="0", departPos=f"{pos:.2f}",
                           departSpeed="0")
            # ignores lights, right of way and everyone (bit 5: not even foes already on the junction)
            ls.vehicle.setSpeedMode(self.id, IGNORE_EVERYONE)
            ls.vehicle.setLaneChangeMode(self.id, 0)
            ls.vehicle.setSpeed(self.id, 0.0)
            return [f"{self.id} stands {float(self.get('stand_m', 30.0)):g} m before the junction, on the "
                    f"{self.get('direction', 'right')}"]
        if self.state == "standing" and self.id in ls.vehicle.getIDList() and arrives_within(
                ls, float(np.hypot(*(self.meet - _route_pose(ctx, progress, 0.0)[0]))),
                float(self.get("start_tta_s", 2.2)), float(self.get("start_within_m", 12.0))):
            self.state = "running"
            ls.vehicle.setPreviousSpeed(self.id, self.speed)  # a constant-velocity agent: at speed at once
            ls.vehicle.setSpeed(self.id, self.speed)
            return [f"{self.id} runs through the junction from the {self.get('direction', 'right')}"]
        return []


_missing = set(models.ACTOR_MODELS) - set(BEHAVIOURS)
if _missing:  # a schema the scenario files may use, with nothing that plays it
    raise ImportError(f"behaviours with a schema in scenario/models.py but no actor here: {sorted(_missing)}")
