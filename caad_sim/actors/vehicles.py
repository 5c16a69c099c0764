"""Scripted vehicles: cut-ins, ramp cut-ins, side riders, the emergency vehicle behind the ego, the
ego's loss of control, and the vehicle that runs its light or priority."""


from __future__ import annotations

import numpy as np

from caad_sim import STEP_S
from caad_sim.actors.base import (
    IGNORE_EVERYONE,
    Actor,
    _ego_state,
    _route_pose,
    arrives_within,
    behaviour,
    route_lane_position,
    sumo_pose,
)
from caad_sim.geometry.polyline import Polyline
from caad_sim.scenario import models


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
        self.ctx.move(vid, fx, fy, angle)
        self.ctx.ls.vehicle.setSpeed(vid, max(speed, 0.0))
        return xy


@behaviour(models.CutInSpec)
class CutIn(ScriptedVehicle):
    """A vehicle beside the ego's lane (`lateral` m: a parking spot, a queue) that waits standing
    and pulls into the ego's lane just ahead of it once the ego is `start_gap` m behind it, or, with
    `start_tta_s`, on the ego's time to arrival at its spot (upstream's InTimeToArrivalToLocation)."""

    spec: models.CutInSpec

    def setup(self):
        ctx = self.ctx
        side = -1.0 if self.spec.direction == "right" else 1.0
        self.lat0 = side * float(self.spec.lateral)
        self.s = ctx.entry.trigger_at_m + float(self.spec.distance) + float(self.spec.ahead)
        self.id = f"sc.cut{self.index}"
        self._add(self.id, "sc_car", self.s, self.lat0)
        self.speed_after = float(self.spec.speed)
        self.duration = float(self.spec.duration)
        self.start_gap = float(self.spec.start_gap)
        self.tta = self.spec.start_tta_s
        self.start_within = float(self.spec.start_within_m)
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

    spec: models.RampCutInSpec

    def setup(self):
        ctx = self.ctx
        lanes = [ctx.map.lanes[ln] for ln in self.spec.path]
        self.path = Polyline(np.vstack([ln.centreline for ln in lanes]))
        merge = float(self.path.project(lanes[-1].centreline[0])[0])
        self.s_target = merge + float(self.spec.lead)
        # the ego reaches the merge where its route first runs on the merged-into lane's edge
        edge = lanes[-1].road_id
        first = next((i for i, ln in enumerate(ctx.route.lane_ids) if ctx.map.lanes[ln].road_id == edge), 0)
        self.s_ego_merge = float(ctx.route.s[first])
        start_xy, _ = _route_pose(ctx, ctx.entry.trigger_at_m + float(self.spec.ahead), 0.0)
        self.s = min(float(self.path.project(start_xy)[0]), self.s_target - 1.0)
        self.id = f"sc.cut{self.index}"
        self._add(self.id, "sc_car", 0.0, 0.0)
        self.state, self.t, self.v, self.lat, self.lat0 = "waiting", 0.0, 0.0, 0.0, 0.0
        self.perc = float(self.spec.speed_perc) / 100.0
        self.xy = self._place_on_path()
        return [f"{self.id} waits on the on-ramp, {self.s_target - self.s:.0f} m from its meeting point"]

    def _place_on_path(self):
        xy, heading = self.path.interpolate(self.s)
        fx, fy, angle = sumo_pose(xy[0], xy[1], float(heading), 4.6)
        self.ctx.move(self.id, fx, fy, angle)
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
        change_from = self.t + float(self.spec.same_lane_s)
        change_s = float(self.spec.change_s)
        frac = float(np.clip((time - change_from) / change_s, 0.0, 1.0))
        self.lat = self.lat0 * (1.0 - frac * frac * (3 - 2 * frac))
        if time - change_from > change_s + float(self.spec.other_lane_s) or self.s >= self.ctx.route.s[-1] - 1.0:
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

    spec: models.SideRidersSpec

    def setup(self):
        ctx = self.ctx
        lane = ctx.map.lanes[ctx.route.lane_ids[0]]
        self.lat = -(0.5 * lane.width - 0.6)
        self.s0 = ctx.entry.trigger_at_m + float(self.spec.distance)
        self.speed = float(self.spec.speed_kmh) / 3.6
        self.drive = float(self.spec.drive_distance)
        n = int(self.spec.count)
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

    spec: models.EmergencyVehicleSpec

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
            pos = max(ls.vehicle.getLanePosition("ego") - float(self.spec.distance), 0.0)
            edge = lane.rsplit("_", 1)[0]
            ls.route.add(f"{self.id}.route", ctx.ego_edges[ctx.ego_edges.index(edge):])
            speed = self._speed(ls)
            ls.vehicle.add(self.id, f"{self.id}.route", typeID="emergency", departLane=lane.rsplit("_", 1)[1],
                           departPos=f"{pos:.2f}", departSpeed=f"{min(speed, ls.vehicle.getSpeed('ego') + 4.0):.2f}")
            ls.vehicle.setMaxSpeed(self.id, 45.0 if self.spec.speed_over_ego is not None else speed)
            ls.vehicle.setLaneChangeMode(self.id, 0)
            # a commanded speed overrides SUMO's keep-right speed adaptation (safe gaps still hold)
            ls.vehicle.setSpeed(self.id, speed)
            return [f"emergency vehicle {self.id} approaches from {float(self.spec.distance):g} m behind"]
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
        over = self.spec.speed_over_ego
        return float(self.spec.speed) if over is None else (_ego_state(ls) or 0.0) + float(over)

    def scenario_state(self):
        return {"emergency_vehicle": self.id} if self.added and not self.done else {}


@behaviour(models.ControlLossSpec)
class ControlLoss(Actor):
    """Bench2Drive's ControlLoss: debris `at` m past the trigger (14, 48, 74); while the ego's centre
    is within `within_m` (2) of one, noise is added to its controls every step, drawn from a
    normal law whose mean has a sign drawn once per debris (AddNoiseToRouteEgo). Upstream's steer
    0.055 ± 0.015 and throttle 0.03 ± 0.01 are fractions of full lock and full throttle; here
    they are given in rad of road-wheel angle and m/s^2 (`steer_mean`, `accel_mean`, ...)."""

    spec: models.ControlLossSpec

    def setup(self):
        rng = self.ctx.rng
        self.debris = [_route_pose(self.ctx, self.ctx.entry.trigger_at_m + float(d), 0.0)[0]
                       for d in self.spec.at]
        # the signs are drawn now, in order, so the episode's stream does not depend on the ego's path
        self.signs = [(float(rng.choice([-1.0, 1.0])), float(rng.choice([-1.0, 1.0]))) for _ in self.debris]
        self.noise_rng = np.random.default_rng(rng.integers(2**32))
        self.noise, self.inside = (0.0, 0.0), None
        return [f"{len(self.debris)} debris patches, noise within {float(self.spec.within_m):g} m of each"]

    def update(self, progress, time):
        ego_xy, _ = _route_pose(self.ctx, progress, 0.0)
        within = float(self.spec.within_m)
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
        self.noise = (float(r.normal(sign_a * float(self.spec.accel_mean), float(self.spec.accel_std))),
                      float(r.normal(sign_s * float(self.spec.steer_mean), float(self.spec.steer_std))))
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

    spec: models.PriorityRunnerSpec

    def setup(self):
        from caad_sim.scenario.roads import LEFT_OF, OPPOSITE, RIGHT_OF

        ctx = self.ctx
        meta = self.ctx.road
        direction = self.spec.direction
        # upstream: it enters from the approach `direction` names and goes straight across
        if "edge_roles" in meta:  # a CARLA town (scenario/towns.py): the real junction's arms
            across = {"right": "left", "left": "right", "opposite": "approach"}[direction]
            roles = meta["edge_roles"]
            if f"{direction}_in" not in roles or f"{across}_out" not in roles:
                raise ValueError(f"the route's junction has no arm {direction} of the ego's to come from and "
                                 f"one across it to leave by")
            self.edges = [roles[f"{direction}_in"][-1], roles[f"{across}_out"][0]]
        else:
            ego_from = meta.get("ego_from", "S")
            src = {"right": RIGHT_OF[ego_from], "left": LEFT_OF[ego_from], "opposite": OPPOSITE[ego_from]}[direction]
            self.edges = [f"{src}_in", f"{OPPOSITE[src]}_out"]
        self.lanes = [min((lane.index for lane in ctx.map.lanes.values() if lane.road_id == e and lane.kind == "driving"),
                          default=0) for e in self.edges]
        self.id = f"sc.run{self.index}"
        self.speed = float(self.spec.speed)
        # no bluelight device: with one, SUMO slows an emergency vehicle to a crawl at a red light
        self.vtype = "emergency_runner" if self.spec.kind == "emergency" else "sc_car"
        # upstream's collision location: where the line on from the ego's junction entry meets the
        # runner's line on from its own entry (get_geometric_linear_intersection)
        r = ctx.route
        j = np.flatnonzero(r.in_junction)
        i = max(int(j[0]) - 1, 0) if len(j) else len(r.s) // 2
        self.meet = r.points[i]
        src_lane, dst_lane = (ctx.map.lanes.get(f"{e}_{k}") for e, k in zip(self.edges, self.lanes))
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
            lane = f"{self.edges[0]}_{self.lanes[0]}"
            pos = max(ls.lane.getLength(lane) - float(self.spec.stand_m), 0.0)
            for vid in ls.edge.getLastStepVehicleIDs(self.edges[0]):  # upstream clears the runner's entry
                if vid.startswith("bg."):
                    ls.vehicle.remove(vid)
            ls.route.add(f"{self.id}.route", self.edges)
            ls.vehicle.add(self.id, f"{self.id}.route", typeID=self.vtype, departLane=str(self.lanes[0]), departPos=f"{pos:.2f}",
                           departSpeed="0")
            # ignores lights, right of way and everyone (bit 5: not even foes already on the junction)
            ls.vehicle.setSpeedMode(self.id, IGNORE_EVERYONE)
            ls.vehicle.setLaneChangeMode(self.id, 0)
            ls.vehicle.setSpeed(self.id, 0.0)
            return [f"{self.id} stands {float(self.spec.stand_m):g} m before the junction, on the "
                    f"{self.spec.direction}"]
        if self.state == "standing" and self.id in ls.vehicle.getIDList() and arrives_within(
                ls, float(np.hypot(*(self.meet - _route_pose(ctx, progress, 0.0)[0]))),
                float(self.spec.start_tta_s), float(self.spec.start_within_m)):
            self.state = "running"
            ls.vehicle.setPreviousSpeed(self.id, self.speed)  # a constant-velocity agent: at speed at once
            ls.vehicle.setSpeed(self.id, self.speed)
            return [f"{self.id} runs through the junction from the {self.spec.direction}"]
        return []
