"""Scenario actors played in SUMO: each is set up once after the warm-up and updated every step
with the ego's route progress. They move SUMO vehicles through libsumo only; the harness's
criteria never ask them anything."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from caad_sim.geometry.polyline import Polyline, offset_polyline
from caad_sim.scenario.spec import RouteEntry, param
from caad_sim.world.types import MapData, Route


@dataclass
class SumoContext:
    ls: object  # the libsumo module
    map: MapData
    route: Route
    entry: RouteEntry
    rng: np.random.Generator
    ego_edges: list[str]
    step_s: float = 0.1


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


class ParkedVehicle(Actor):
    """A vehicle standing in (or leaning into) the ego's lane at `distance` m past the trigger."""

    def setup(self):
        ls, ctx = self.ctx.ls, self.ctx
        s = ctx.entry.trigger_at_m + float(self.get("distance", 40))
        lane_id, pos, xy, heading = route_lane_position(ctx, s)
        side = self.get("direction", "right")
        offset = float(self.get("lateral_offset", 0.4)) * (-1.0 if side == "right" else 1.0)
        self.xy = xy + offset * np.array([-np.sin(heading), np.cos(heading)])
        self.heading = heading
        self.length = float(self.spec.get("length", 4.6))
        self.id = f"pk.{self.index}"
        edge = ctx.map.lanes[lane_id].road_id
        ls.route.add(f"{self.id}.route", [edge])
        ls.vehicle.add(self.id, f"{self.id}.route", typeID="parked_car", departLane=str(ctx.map.lanes[lane_id].index),
                       departPos=f"{pos:.2f}", departSpeed="0")
        ls.vehicle.setSpeedMode(self.id, 0)
        ls.vehicle.setLaneChangeMode(self.id, 0)
        self._hold()
        return [f"parked vehicle {self.id} blocks the lane {s:.0f} m along the route"]

    def _hold(self):
        ls = self.ctx.ls
        fx, fy, angle = sumo_pose(*self.xy, self.heading, self.length)
        ls.vehicle.moveToXY(self.id, "", -1, fx, fy, angle, keepRoute=2)
        ls.vehicle.setSpeed(self.id, 0.0)

    def update(self, progress, time):
        self._hold()
        return []

    def protected_points(self):
        return [self.xy]


class HardBrakeLeader(Actor):
    """A vehicle ahead of the ego in its lane; once the ego is `brake_after_m` past the trigger it
    brakes at `decel` to a stop, stands for `hold_s` and drives on (Bench2Drive's HardBreakRoute)."""

    def setup(self):
        ls, ctx = self.ctx.ls, self.ctx
        lane_id, pos, xy, _ = route_lane_position(ctx, float(self.get("ahead", 25.0)))
        edge = ctx.map.lanes[lane_id].road_id
        self.id = f"sc.lead{self.index}"
        edges = ctx.ego_edges[ctx.ego_edges.index(edge):]
        ls.route.add(f"{self.id}.route", edges)
        ls.vehicle.add(self.id, f"{self.id}.route", typeID="sc_car", departLane=str(ctx.map.lanes[lane_id].index),
                       departPos=f"{pos:.2f}", departSpeed="0")
        ls.vehicle.setLaneChangeMode(self.id, 0)
        self.speed = float(self.get("speed", 10.0))
        ls.vehicle.setMaxSpeed(self.id, self.speed)
        self.decel = float(self.get("decel", 6.0))
        self.hold_s = float(self.get("hold_s", 10.0))
        self.brake_at = ctx.entry.trigger_at_m + float(self.get("brake_after_m", 30.0))
        self.gap = float(self.get("gap", 12.0))
        self.start_s = float(self.get("ahead", 25.0))
        self.state, self.t_state = "driving", 0.0
        self.xy = xy
        return []

    def update(self, progress, time):
        ls = self.ctx.ls
        if self.id not in ls.vehicle.getIDList():
            return []
        v = ls.vehicle.getSpeed(self.id)
        if self.state == "driving":
            if progress < self.brake_at:
                self._pace(progress)
                return []
            self.state, self.t_state = "braking", time
            ls.vehicle.setDecel(self.id, self.decel)
            ls.vehicle.setSpeed(self.id, 0.0)
            return [f"{self.id} brakes hard ({self.decel:.1f} m/s^2) from {v:.1f} m/s"]
        if self.state == "braking" and v < 0.1:
            self.state, self.t_state = "stopped", time
            ls.vehicle.setSpeed(self.id, 0.0)
            return [f"{self.id} stopped; stands {self.hold_s:.0f} s"]
        if self.state == "stopped" and time - self.t_state >= self.hold_s:
            self.state = "resumed"
            ls.vehicle.setDecel(self.id, 4.5)
            ls.vehicle.setSpeed(self.id, -1)
            return [f"{self.id} drives on"]
        return []

    def _pace(self, progress):
        """Until it brakes, the leader paces itself a following distance ahead of the ego, whatever
        the ego's speed, so that every policy meets the hard braking from the same short gap."""
        ls = self.ctx.ls
        ego_v = ls.vehicle.getSpeed("ego") if "ego" in ls.vehicle.getIDList() else 0.0
        lead_s = ls.vehicle.getDistance(self.id) + self.start_s
        gap = lead_s - progress
        desired = self.gap + 0.8 * ego_v
        ls.vehicle.setSpeed(self.id, float(np.clip(ego_v - 0.5 * (gap - desired), 0.0, self.speed)))

    def protected_points(self):
        return [self.xy]


class ActorFlow(Actor):
    """A stream of vehicles on one lane of an edge route at `speed`, spaced by gaps drawn from
    `gap` (metres, {from, to}), as Bench2Drive's ActorFlow behaviour. `prefill` fills the lane
    from source to sink when the episode starts, so the ego meets the flow whatever its speed."""

    def setup(self):
        ls, ctx = self.ctx.ls, self.ctx
        self.edges = list(self.spec["edges"])
        self.lane = int(self.spec.get("lane", 0))
        self.speed = float(self.get("speed", 10.0))
        self.gap_spec = self.get("gap", {"from": 15, "to": 25})
        self.count = 0
        self.last = None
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
                self._spawn(k, min(s - acc, lengths[k] - 0.5), self.speed)
        return [f"actor flow {self.index}: {self.speed:.1f} m/s, gaps {self.gap_spec}"]

    def _lane_on(self, k: int) -> int:
        lanes = self.spec.get("lanes")
        return int(lanes[k]) if lanes else self.lane

    def _spawn(self, k: int, pos: float, speed: float):
        ls = self.ctx.ls
        vid = f"sc.flow{self.index}.{self.count}"
        self.count += 1
        ls.vehicle.add(vid, self.route_ids[k], typeID="sc_car", departLane=str(self._lane_on(k)),
                       departPos=f"{max(pos, 0.0):.2f}", departSpeed=f"{speed:.2f}")
        ls.vehicle.setMaxSpeed(vid, speed)
        ls.vehicle.setLaneChangeMode(vid, 0)
        if k == 0:
            self.last = vid

    def update(self, progress, time):
        ls = self.ctx.ls
        ids = set(ls.vehicle.getIDList())
        if self.last is not None and self.last in ids and ls.vehicle.getRoadID(self.last) == self.edges[0]:
            if ls.vehicle.getLanePosition(self.last) < self.next_gap:
                return []
        elif self.last is not None and self.last not in ids and self.last in ls.simulation.getPendingVehicles():
            return []  # still waiting to be inserted
        self._spawn(0, 0.0, self.speed)
        self.next_gap = _gap(self.gap_spec, self.ctx.rng)
        return []


class TrafficLightEvent(Actor):
    """At the trigger, switches the light governing the ego's turn to `state` (red or green) and
    holds it for `hold_s`; the signal program then runs on as usual."""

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
        start = self.spec.get("initial", "green" if self.state == "red" else "red")
        init = [k for k, st in enumerate(states) if (st[i] in "Gg") == (start == "green")]
        ctx.ls.trafficlight.setPhase(self.link.tls_id, init[0])
        return []

    def update(self, progress, time):
        if self.triggered or progress < self.ctx.entry.trigger_at_m:
            return []
        self.triggered = True
        ls = self.ctx.ls
        ls.trafficlight.setPhase(self.link.tls_id, self.phase)
        ls.trafficlight.setPhaseDuration(self.link.tls_id, self.hold_s)
        return [f"light {self.link.tls_id} turns {self.state} for the ego for {self.hold_s:.0f} s"]


class InvadingFlow(Actor):
    """Oncoming vehicles on the opposite lane, shifted towards the ego's lane by
    offset + lane_width / 2 - 0.7 m (Bench2Drive's InvadingTurn, `offset` from the route). They are
    placed every step (moveToXY) so the shift is exact whatever SUMO's lateral model."""

    def setup(self):
        ctx = self.ctx
        lane = ctx.map.lanes[self.spec.get("lane", "road_back_0")]
        shift = float(self.get("offset", 0.3)) + 0.5 * lane.width - 0.7
        self.path = Polyline(offset_polyline(lane.centreline, shift))
        self.edge, self.lane_index = lane.road_id, lane.index
        self.speed = float(self.get("speed", 8.0))
        count = int(self.get("count", 4))
        # Time them so that the first meets the ego around trigger + distance.
        meet = ctx.entry.trigger_at_m + float(self.get("distance", 60))
        _, _, meet_xy, _ = route_lane_position(ctx, meet)
        s_meet, _ = self.path.project(meet_xy)
        s0 = float(s_meet) - self.speed * meet / float(self.get("ego_speed_estimate", 7.0))
        ctx.ls.route.add(f"sc.inv{self.index}.route", [self.edge])
        self.pending, self.active = [], []
        for k in range(count):
            self.pending.append([f"sc.inv{self.index}.{k}", s0])
            s0 -= _gap(self.get("gap", {"from": 18, "to": 26}), ctx.rng)
        self._place()
        return [f"{count} oncoming vehicles invade the ego lane by {shift:.2f} m"]

    def _place(self):
        ls = self.ctx.ls
        while self.pending and self.pending[0][1] >= 0.0:
            vid, s = self.pending.pop(0)
            ls.vehicle.add(vid, f"sc.inv{self.index}.route", typeID="sc_car", departLane=str(self.lane_index),
                           departPos="0", departSpeed="0")
            ls.vehicle.setSpeedMode(vid, 0)
            ls.vehicle.setLaneChangeMode(vid, 0)
            self.active.append([vid, s])
        for v in list(self.active):
            vid, s = v
            if s > self.path.length - 1.0:
                ls.vehicle.remove(vid)
                self.active.remove(v)
                continue
            xy, heading = self.path.interpolate(s)
            fx, fy, angle = sumo_pose(xy[0], xy[1], float(heading), 4.6)
            ls.vehicle.moveToXY(vid, self.edge, self.lane_index, fx, fy, angle, keepRoute=2)
            ls.vehicle.setSpeed(vid, self.speed)

    def update(self, progress, time):
        for v in self.pending + self.active:
            v[1] += self.speed * self.ctx.step_s
        self._place()
        return []


BEHAVIOURS = {
    "parked_vehicle": ParkedVehicle,
    "hard_brake": HardBrakeLeader,
    "actor_flow": ActorFlow,
    "traffic_light": TrafficLightEvent,
    "invading_flow": InvadingFlow,
}
