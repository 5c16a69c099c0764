"""Pedestrians and cyclists that cross the ego's path."""


from __future__ import annotations

import numpy as np

from caad_sim.actors.base import Actor, _gap, _route_pose, arrives_within, behaviour
from caad_sim.scenario import models

WALKING_SPEED = {"pedestrian": 1.8, "bicycle": 4.0}  # m/s, where the file gives no `speed`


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

    spec: models.CrossingSpec

    def setup(self):
        ctx, spec = self.ctx, self.spec
        r = ctx.route
        j = np.flatnonzero(r.in_junction)
        if spec.after_junction is not None and len(j):
            s_cross = float(r.s[j[-1]]) + spec.after_junction
        elif spec.before_junction is not None and len(j):
            s_cross = float(r.s[j[0]]) - spec.before_junction
        else:
            s_cross = ctx.entry.trigger_at_m + float(spec.distance)
        self.s_cross = s_cross
        direction = spec.direction
        if direction == "outside_of_turn":  # upstream: a left turn's walker from the right, a right turn's from the left
            direction = "left" if ctx.road.get("turn") == "right" else "right"
        side = -1.0 if direction == "right" else 1.0
        angle = np.deg2rad(float(spec.crossing_angle))
        start_lat, end_lat = spec.start_lateral, spec.end_lateral
        p0, heading = _route_pose(ctx, s_cross, side * start_lat)
        p1, _ = _route_pose(ctx, s_cross, -side * end_lat)
        d = p1 - p0
        rot = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
        self.p0, self.dir = p0, rot @ (d / np.linalg.norm(d))
        self.length = float(np.linalg.norm(d)) + 2.0
        self.kind = spec.kind
        self.count = spec.count
        # upstream's PedestrianCrossing draws each walker's speed and idle time
        speed = spec.speed if spec.speed is not None else WALKING_SPEED[self.kind]
        self.speeds = [_gap(speed, ctx.rng) for _ in range(self.count)]
        self.idles = [_gap(spec.idle_s, ctx.rng) for _ in range(self.count)]
        self.start_gap = float(spec.start_gap)
        self.tta = spec.start_tta_s
        if self.tta is not None:
            steps = np.floor(float(spec.crossing_angle) / 5.0)
            self.tta = float(self.tta) + spec.start_tta_per_5deg_s * steps
        self.start_within = spec.start_within_m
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
