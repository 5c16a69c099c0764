"""Parked and static obstacles on the route (accidents, construction, parked cars, opened doors),
and the vehicle that drives off from a blocked exit."""


from __future__ import annotations

import numpy as np

from caad_sim.actors.base import (
    Actor,
    _route_pose,
    _start_lane_pose,
    arrives_within,
    behaviour,
    route_lane_position,
    sumo_pose,
)
from caad_sim.scenario import models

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

    spec: models.ObstacleSpec

    def setup(self):
        ctx, ls, spec = self.ctx, self.ctx.ls, self.spec
        ref = spec.from_
        if ref == "junction_exit" and ctx.route.first_junction_index is not None:
            j = np.flatnonzero(ctx.route.in_junction)
            origin = float(ctx.route.s[j[-1]])
        else:
            origin = 0.0 if ref == "start" else ctx.entry.trigger_at_m
        base = float(spec.distance) + origin
        side = -1.0 if spec.direction == "right" else 1.0
        self.items = []
        for j, item in enumerate(spec.items):
            kind = item.kind
            s = base + item.sign * float(item.ahead) + item.ahead_offset
            lateral = side * float(item.lateral)
            xy, heading = _start_lane_pose(ctx, s, lateral) if spec.along == "start_lane" \
                else _route_pose(ctx, s, lateral)
            heading += np.deg2rad(item.yaw_deg) * side
            vid = f"{'st' if kind in STATIC_KINDS else 'pk'}.{self.index}.{j}"
            lane_id, pos, _, _ = route_lane_position(ctx, max(s, 0.0))
            edge = ctx.map.lanes[lane_id].road_id
            vtype = VTYPE_OF.get(kind, "parked_car")
            length, width = ls.vehicletype.getLength(vtype), ls.vehicletype.getWidth(vtype)
            # On a CARLA town a thing at the kerb, clear of the ego's lane, stands where the road has
            # no parking lane to hold it, and SUMO would map it onto a driving lane and queue its
            # drivers behind it for good: it is played outside SUMO (its agent row), as CARLA's
            # traffic passes a parked car. On a template it stands in the parking lane.
            kerbside = "town" in ctx.road and abs(lateral) - 0.5 * width >= 0.5 * ctx.map.lanes[lane_id].width
            if not kerbside:
                ls.route.add(f"{vid}.route", [edge])
                ls.vehicle.add(vid, f"{vid}.route", typeID=vtype, departLane=str(ctx.map.lanes[lane_id].index),
                               departPos=f"{pos:.2f}", departSpeed="0")
                ls.vehicle.setSpeedMode(vid, 0)
                ls.vehicle.setLaneChangeMode(vid, 0)
            self.items.append({"id": vid, "edge": edge, "xy": xy, "heading": heading, "length": length, "width": width,
                               "door": item.door, "side": side, "released": False, "kerbside": kerbside,
                               "kind": "static" if kind in STATIC_KINDS else "car",  # as the Scene reads SUMO's
                               "type_id": f"{'static.prop' if kind in STATIC_KINDS else 'vehicle'}.{vtype}"})
        self.s_first = float(ctx.route.polyline.project(self.items[0]["xy"])[0])  # fixed: project once
        self.door_open = False
        self.release_after = spec.release_after_s
        self.release_within = spec.release_within_m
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
            if it["released"] or it["kerbside"]:
                continue
            fx, fy, angle = sumo_pose(*it["xy"], it["heading"], it["length"])
            self.ctx.move(it["id"], fx, fy, angle)
            ls.vehicle.setSpeed(it["id"], 0.0)

    def update(self, progress, time):
        events = []
        ls = self.ctx.ls
        first = self.items[0]
        gap = self.s_first - progress
        if any(it["door"] for it in self.items) and not self.door_open:
            opens = self.spec.door_opens
            if arrives_within(ls, gap, opens.tta_s or 0.0, opens.within_m):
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
                for it in (it for it in self.items if not it["kerbside"]):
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
        rows = [{"id": it["id"], "kind": it["kind"], "type_id": it["type_id"],
                 "role": "parked", "x": it["xy"][0], "y": it["xy"][1],
                 "yaw": it["heading"], "speed": 0.0, "length": it["length"], "width": it["width"],
                 "emergency_lights": False, "door_open": False} for it in self.items if it["kerbside"]]
        if not self.door_open:
            return rows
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
        pos = float(lane.polyline.project(ctx.route.points[0])[0]) + self.spec.ahead
        self.id = f"sc.off{self.index}"
        edges = ctx.ego_edges[ctx.ego_edges.index(lane.road_id):]
        ls.route.add(f"{self.id}.route", edges)
        length = ls.vehicletype.getLength("sc_car")
        ls.vehicle.add(self.id, f"{self.id}.route", typeID="sc_car", departLane=str(lane.index),
                       departPos=f"{min(max(pos + 0.5 * length, length), lane.polyline.length):.2f}", departSpeed="0")
        ls.vehicle.setLaneChangeMode(self.id, 0)
        self.xy = lane.polyline.interpolate(max(pos, 0.0))[0]
        self.drive_m, self.gone = self.spec.drive_m, False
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
