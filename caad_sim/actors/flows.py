"""The actor flows: a stream of vehicles the ego must merge into, cross or pass (upstream's ActorFlow,
OppositeActorFlow and InvadingTurn's invading flow)."""


from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from caad_sim import STEP_S
from caad_sim.actors.base import (
    BLIND_PREFIX,
    IGNORE_EVERYONE,
    INSERT_MARGIN,
    Actor,
    BrakeForEgo,
    _box_of,
    _gap,
    _gap_text,
    _route_pose,
    arrives_within,
    behaviour,
    sumo_pose,
)
from caad_sim.actors.obstacles import Obstacle
from caad_sim.geometry import box_corners, boxes_overlap
from caad_sim.geometry.polyline import Polyline, offset_polyline
from caad_sim.scenario import models


@dataclass(frozen=True)
class FlowSettings:
    """How a flow drives, from its spec (ActorFlow) or fixed by its kind (OppositeActorFlow)."""
    edges: list[str]
    lane: int
    lanes: list[int] | None  # one lane per edge, else `lane` on every edge
    speed: float
    gap: models.Span | float | str  # m: a span to draw each gap from, or a fixed gap
    vtype: str
    prefill: bool
    brake_for_ego: bool
    blind: bool
    wakes: bool
    source_m: float = 0.0  # m along the first edge's lane where vehicles enter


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

    spec: models.ActorFlowSpec

    def flow(self) -> FlowSettings:
        s = self.spec
        return FlowSettings(list(s.edges), s.lane, s.lanes, float(s.speed), s.gap, s.vtype, s.prefill, s.brake_for_ego,
                            s.blind, s.wakes, float(s.source_m))

    def setup(self):
        ls, ctx = self.ctx.ls, self.ctx
        f = self.settings = self.flow()
        self.edges = f.edges
        self.blind = f.blind
        self.awake = False  # a blind flow wakes up (drives as SUMO's drivers do) when one of it hits the ego
        self.ego_braking = BrakeForEgo(ctx)
        self.lane = f.lane
        self.speed = f.speed
        self.gap_spec = f.gap
        self.count = 0
        self.last = None
        self.source_pos = f.source_m  # m along the first edge's lane where vehicles enter
        self.depart_speed = None  # m/s they enter at (None: the flow's speed)
        self.prefilled: list[str] = []
        self.next_gap = _gap(self.gap_spec, ctx.rng)
        self.route_ids = {}
        for k in range(len(self.edges)):
            rid = f"sc.flow{self.index}.r{k}"
            ls.route.add(rid, self.edges[k:])
            self.route_ids[k] = rid
        if f.prefill:
            lengths = [ls.lane.getLength(f"{e}_{self._lane_on(k)}") for k, e in enumerate(self.edges)]
            total = float(sum(lengths))
            s = total - 5.0
            positions = []
            while s > 2.0 + f.source_m:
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
        return [f"actor flow {self.index}: {self.speed:.1f} m/s, gaps {_gap_text(self.gap_spec)}"]

    def _refused(self, k: int, to_end: float) -> bool:
        """Whether SUMO would refuse to insert a car at the flow's speed this close to the end of
        edge k's lane, before a junction where it has no priority (it could not stop in time). SUMO
        discards such a car with an error on stderr; the prefill leaves the place empty instead."""
        lane = f"{self.edges[k]}_{self._lane_on(k)}"
        if all(link.priority in ("major", "signal") for link in self.ctx.map.links if link.from_lane == lane):
            return False
        decel = self.ctx.ls.vehicletype.getDecel(self.settings.vtype)
        return to_end < self.speed**2 / (2.0 * decel) + INSERT_MARGIN

    def _lane_on(self, k: int) -> int:
        lanes = self.settings.lanes
        return int(lanes[k]) if lanes else self.lane

    def _spawn(self, k: int, pos: float, speed: float, depart: float | None = None):
        ls = self.ctx.ls
        vid = f"{BLIND_PREFIX if self.blind else 'sc.'}flow{self.index}.{self.count}"
        self.count += 1
        speed = min(speed, ls.vehicletype.getMaxSpeed(self.settings.vtype))
        depart = speed if depart is None else depart
        ls.vehicle.add(vid, self.route_ids[k], typeID=self.settings.vtype, departLane=str(self._lane_on(k)),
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
        if self.settings.brake_for_ego:
            prefix = f"sc.flow{self.index}."
            self.ego_braking.update([vid for vid in sorted(ids) if vid.startswith(prefix)], lambda vid: self.speed)
        elif self.blind and self.settings.wakes:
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

    spec: models.OppositeFlowSpec  # type: ignore[assignment]  # its own behaviour's schema, not actor_flow's

    def flow(self) -> FlowSettings:
        # at the ego lane's speed limit, with no prefill, braking for the ego; a BasicAgent drives
        # its target speed: a vType without SUMO's spread of desired speeds
        limit = self.ctx.map.lanes[self.ctx.route.lane_ids[0]].speed_limit
        return FlowSettings(list(self.spec.edges), self.spec.lane, self.spec.lanes, float(limit), self.spec.gap, "sc_agent",
                            prefill=False, brake_for_ego=True, blind=False, wakes=True)

    def setup(self):
        ctx = self.ctx
        super().setup()
        self.s_ref = ctx.entry.trigger_at_m + float(self.spec.at)
        start = self.spec.start
        self.within_m, self.tta_s, self.idle_s = start.within_m, start.tta_s, start.idle_s
        lane = ctx.map.lanes[f"{self.edges[0]}_{self._lane_on(0)}"]
        beyond = OPPOSITE_TIME_DISTANCE * self.settings.speed * 3.6 + OPPOSITE_BASE_DISTANCE  # the lane's limit
        source_xy, _ = _route_pose(ctx, self.s_ref + beyond, 0.0)
        self.source_pos = float(np.clip(lane.polyline.project(source_xy)[0], 0.0, lane.polyline.length - 1.0))
        self.depart_speed = 0.0  # upstream spawns them standing; their BasicAgents drive off
        self.started_at = None
        self.near_at = None
        return [f"opposite flow {self.index}: from {beyond:.0f} m beyond the reference point at {self.speed:.1f} m/s, "
                f"gaps {_gap_text(self.gap_spec)}"]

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

    spec: models.InvadingFlowSpec

    def setup(self):
        ctx, spec = self.ctx, self.spec
        lane = ctx.map.lanes[spec.lane]
        self.shift = float(spec.offset) + 0.5 * lane.width - INVADE_CONSTANT
        self.path = Polyline(offset_polyline(lane.centreline, self.shift))
        self.edge, self.lane_index = lane.road_id, lane.index
        self.speed = float(spec.speed) if spec.speed is not None else ctx.map.lanes[ctx.route.lane_ids[0]].speed_limit
        distance = float(spec.distance)
        t = ctx.entry.trigger_at_m
        self.s_source = float(self.path.project(_route_pose(ctx, t + distance + 30.0, 0.0)[0])[0])
        self.s_sink = float(self.path.project(_route_pose(ctx, t, 0.0)[0])[0])
        self.gap = spec.gap
        self.width = ctx.ls.vehicletype.getWidth("sc_car")
        ctx.ls.route.add(f"sc.inv{self.index}.route", [self.edge])
        self.active: list[list] = []  # [id, s along the shifted path, speed]
        self.count = 0
        # the cones, on the opposite lane's own right (away from us), 0.8 of its half width out
        cone_lateral = 0.5 * lane.width + 0.5 * lane.width + 0.8 * 0.5 * lane.width  # from our route's centre
        start = t + distance + 30.0 - 10.0
        # built, not validated: the row of cones is this actor's own, and may be longer than a file's may
        items = [models.ObstacleItem.model_construct(kind="cone", ahead=-5.0 * k, lateral=cone_lateral)
                 for k in range(1, int(0.5 * distance / 5) + 1)]
        cones = models.ObstacleSpec.model_construct(behaviour="obstacle", distance=start - t, direction="left", items=items)
        self.cones = Obstacle(cones, ctx, self.index + 100) if items else None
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
            self.ctx.move(vid, fx, fy, angle, edge=self.edge, lane=self.lane_index)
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
