"""Agent forecasts for the expert: vehicles follow their lane at constant speed, keeping their
lateral offset (privileged: it reads the map, never the scenario script); the rest move at
constant velocity. At a junction a vehicle goes the way its blinker shows (the most turning link
that way), else straight on (the least-turning link); it keeps the chain of lanes it was forecast
on while it drives along it.
A vehicle already braking for its red (or yellow) light is forecast to stop at the line."""

from __future__ import annotations

import numpy as np

from caad_sim.core.types import MapData
from caad_sim.geometry.frames import wrap_angle
from caad_sim.geometry.polyline import Polyline
from caad_sim.policies.expert.config import Prediction


class LanePredictor:
    def __init__(self, map_data: MapData, p: Prediction | None = None, horizon_m: float = 120.0):
        self.map = map_data
        self.p = p or Prediction()
        self.horizon_m = horizon_m
        self._chains: dict[tuple[str, int], Polyline] = {}
        self._chain_last: dict[tuple[str, int], str] = {}  # the lane each chain ends on
        self._last: tuple[float, dict] | None = None  # (time, {id: (x, y, speed)})
        self._velocity: dict = {}
        self._accel: dict = {}
        self._light_lines = [sl for sl in map_data.stop_lines if sl.kind == "traffic_light"]
        self._red_lanes: dict[str, np.ndarray] = {}  # lane id -> stop line position, light red or yellow
        self._line_s: dict[str, float] = {}  # lane id -> the stop line's arc length on the lane's chain
        self._kept: dict[str, tuple[str, int]] = {}  # agent id -> the (lane, turn) chain it was last forecast on
        self._placed: dict[str, tuple | None] = {}  # agent id -> (lane, turn, s, lateral) this step: predict runs more than once a step

    def observe(self, agents, time: float, signals: dict | None = None) -> None:
        """Remember where everyone is: an agent that leaves its lane (a cut-in) is forecast with the
        velocity it shows, which a scripted sideways move does not match with speed and heading.
        `signals` (stop line id -> state) tells which lanes face a red or yellow light."""
        self._velocity, self._accel, self._placed = {}, {}, {}
        if self._last is not None and time > self._last[0]:
            dt, before = time - self._last[0], self._last[1]
            for aid, x, y, v in zip(agents.ids, agents.x, agents.y, agents.speed):
                if aid in before:
                    self._velocity[aid] = ((x - before[aid][0]) / dt, (y - before[aid][1]) / dt)
                    self._accel[aid] = (v - before[aid][2]) / dt
        self._last = (time, {aid: (x, y, v) for aid, x, y, v in zip(agents.ids, agents.x, agents.y, agents.speed)})
        signals = signals or {}
        self._red_lanes = {sl.lane_id: sl.position for sl in self._light_lines if signals.get(sl.id) in ("red", "yellow")}

    def _chain(self, lane_id: str, turn: int = 0) -> Polyline:
        """The lane continued for horizon_m: at its first junction the most turning link the way
        `turn` says (+1 left, -1 right), where there is one; elsewhere the least-turning successor."""
        key = (lane_id, turn)
        if key in self._chains:
            return self._chains[key]
        lanes = self.map.lanes
        pts = [lanes[lane_id].centreline]
        length = Polyline(pts[0]).length
        cur = lanes[lane_id]
        seen = {lane_id}
        while length < self.horizon_m + 60.0 and cur.successors:
            end_h = np.arctan2(*(cur.centreline[-1] - cur.centreline[-2])[::-1])
            options = [nid for nid in cur.successors if nid in lanes and nid not in seen]
            if not options:
                break
            turns = [self._turn_of(nid, end_h) for nid in options]
            best = options[int(np.argmin([abs(t) + w for t, w in turns]))]
            signalled = [k for k, (t, _) in enumerate(turns) if turn * t > self.p.turning]
            if signalled and len(options) > 1:
                best = options[max(signalled, key=lambda k: turn * turns[k][0])]
            if len(options) > 1:
                turn = 0  # the blinker tells of this junction only
            seen.add(best)
            cur = lanes[best]
            pts.append(cur.centreline[1:] if np.allclose(cur.centreline[0], pts[-1][-1]) else cur.centreline)
            length += Polyline(cur.centreline).length
        poly = Polyline(np.vstack(pts))
        self._chains[key] = poly
        self._chain_last[key] = cur.id
        return poly

    def _continuing_neighbour(self, lane) -> str | None:
        """The neighbour lane (left first) that goes on where this one ends, if any."""
        for nid in (lane.left_neighbour, lane.right_neighbour):
            if nid in self.map.lanes and self.map.lanes[nid].successors:
                return nid
        return None

    def _merge_lane(self, lane_id: str) -> str | None:
        """The lane a car on `lane_id` must merge into: its neighbour (left first) that goes on
        where `lane_id` ends without a successor, or None."""
        lane = self.map.lanes[lane_id]
        if lane.successors or lane.in_junction:
            return None
        return self._continuing_neighbour(lane)

    def _turn_of(self, lane_id: str, end_h: float) -> tuple[float, float]:
        """How far a link turns from `end_h`: judged by the first normal lane it leads to, over its
        first 20 m (SUMO splits a link that crosses others into pieces, and the first piece of a
        left turn can point almost straight on), with that lane's end heading to break a tie (an
        exit that runs beside the motorway before it bends away). (signed turn, left positive; the
        tie-break term)."""
        lanes, seen = self.map.lanes, set()
        while lanes[lane_id].in_junction and lane_id not in seen:
            seen.add(lane_id)
            nxt = [n for n in lanes[lane_id].successors if n in lanes]
            if not nxt:
                break
            lane_id = nxt[0]
        c = lanes[lane_id].centreline
        line = Polyline(c)
        start, _ = line.interpolate(np.array([0.0, min(20.0, line.length)]))
        chord = float(np.arctan2(*(start[1] - start[0])[::-1]))
        end = float(np.arctan2(*(c[-1] - c[-2])[::-1]))
        return float(wrap_angle(chord - end_h)), 0.1 * abs(float(wrap_angle(end - end_h)))

    def _kept_lane(self, aid, xy, yaw):
        """(lane, turn, s, lateral) of this vehicle on the chain it was forecast on before, while it
        still drives on that chain, else None: in a junction its nearest lane may be another one
        crossing there, and a forecast that jumps from link to link makes a gap appear and vanish
        from one step to the next."""
        kept = self._kept.get(aid)
        if kept is None:
            return None
        lane_id, kept_turn = kept
        chain = self._chain(lane_id, kept_turn)
        s0, lat = chain.project(xy)
        _, hd = chain.interpolate(np.array([float(s0)]))
        on = abs(float(lat)) < self.p.max_lane_dist and float(s0) < chain.length - 1.0
        return (lane_id, kept_turn, s0, lat) if on and abs(float(wrap_angle(hd[0] - yaw))) < self.p.max_heading_diff else None

    def _announced(self, lane_id: str, s0: float, speed: float, signal: int) -> int:
        """The turn a blinker announces for the junction at the end of this lane: the signal while the
        car is on a normal lane within reach of its end, else 0 (in the junction its chain is kept)."""
        lane = self.map.lanes[lane_id]
        if not signal or lane.in_junction:
            return 0
        return signal if lane.polyline.length - s0 <= self.p.signal_s * speed + self.p.signal_m else 0

    def _place(self, agents, i: int):
        """(lane, turn, s, lateral) of vehicle i on the chain it is forecast on, or None off every
        lane; worked out once a step, whatever the times and holds asked for."""
        aid = agents.ids[i]
        if aid in self._placed:
            return self._placed[aid]
        xy = np.array([agents.x[i], agents.y[i]])
        kept = self._kept_lane(aid, xy, agents.yaw[i])
        signal, v = int(agents.turn_signal[i]), float(agents.speed[i])
        if kept is not None and kept[1] != self._announced(kept[0], float(kept[2]), v, signal):
            kept = None  # before its junction, a blinker that came on (or went off) asks for a new chain
        if kept is None:
            ids, dist, heading = self.map.lane_distances((agents.x[i], agents.y[i]), kinds=("driving",))
            ok = (dist < self.p.max_lane_dist) & (np.abs(wrap_angle(heading - agents.yaw[i])) < self.p.max_heading_diff)
            if not np.any(ok):
                self._kept.pop(aid, None)
                self._placed[aid] = None
                return None
            lane_id = ids[int(np.argmin(np.where(ok, dist, np.inf)))]
            s0, _ = self._chain(lane_id).project(xy)
            turn = self._announced(lane_id, float(s0), v, signal)
            self._kept[aid] = (lane_id, turn)
            s0, lat = self._chain(lane_id, turn).project(xy)
            kept = (lane_id, turn, s0, lat)
        self._placed[aid] = kept
        return kept

    def predict(self, agents, times: np.ndarray, hold: dict | None = None):
        """(x, y, yaw), each (A, T). `hold` maps agent ids to the distance (m) after which they are
        expected to stand: foes we expect to give way to us at a junction."""
        hold = hold or {}
        A, T = len(agents), len(times)
        vx, vy = agents.speed * np.cos(agents.yaw), agents.speed * np.sin(agents.yaw)
        for i, aid in enumerate(agents.ids):
            if aid in self._velocity:
                vx[i], vy[i] = self._velocity[aid]
        x = agents.x[:, None] + vx[:, None] * times[None]
        y = agents.y[:, None] + vy[:, None] * times[None]
        yaw = np.repeat(agents.yaw[:, None], T, axis=1)
        for i in range(A):
            if agents.kind[i] == "pedestrian" or agents.speed[i] < 0.2:
                continue
            placed = self._place(agents, i)
            if placed is None:
                continue
            lane_id, turn, s0, lat = placed
            chain, v = self._chain(lane_id, turn), float(agents.speed[i])

            travel = agents.speed[i] * times
            if agents.ids[i] in hold:
                travel = np.minimum(travel, max(hold[agents.ids[i]], 0.0))
            if lane_id in self._red_lanes:
                if lane_id not in self._line_s:
                    self._line_s[lane_id] = float(chain.project(self._red_lanes[lane_id])[0])
                room = self._line_s[lane_id] - float(s0) - 0.5 * float(agents.length[i]) - 0.5
                stopping = v < self.p.slow or self._accel.get(agents.ids[i], 0.0) < self.p.braking
                if room > 0.0 and stopping and v * v < 2.0 * self.p.max_stop_decel * room:
                    travel = np.minimum(travel, room)
            s = float(s0) + travel
            pts, hd = chain.interpolate(s)
            normal = np.stack([-np.sin(hd), np.cos(hd)], -1)
            pts = pts + float(lat) * normal
            last = self._chain_last[(lane_id, turn)]
            merge_into = self._merge_lane(last)
            if merge_into is not None:  # bound for an acceleration lane: it may merge as soon as it is on it
                other = self._chain(merge_into)
                target, _ = other.interpolate(np.asarray(other.project(pts)[0]))
                on_last = chain.length - self.map.lanes[last].polyline.length
                w = np.clip((times - max(on_last - float(s0), 0.0) / max(v, 0.1)) / self.p.merge_s, 0.0, 1.0)
                pts = pts + (w * w * (3.0 - 2.0 * w))[:, None] * (target - pts)
            beyond = s > chain.length
            if np.any(beyond):  # past the chain: straight on
                h_end = hd[~beyond][-1] if np.any(~beyond) else hd[0]
                base = pts[~beyond][-1] if np.any(~beyond) else pts[0]
                extra = s[beyond] - (s[~beyond][-1] if np.any(~beyond) else s[0])
                pts[beyond] = base + extra[:, None] * np.array([np.cos(h_end), np.sin(h_end)])
                hd = np.where(beyond, h_end, hd)
            x[i], y[i], yaw[i] = pts[:, 0], pts[:, 1], hd
        return x, y, yaw



