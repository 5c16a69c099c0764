"""The expert's planning loop: reference path, rules (lights, stop signs, right of way), proposals,
one batched rollout and scoring, then the first control of the best proposal.

It acts like a model-predictive controller: it returns the first acceleration and steering of the
winning rollout as a Control, with that rollout as the Plan for drawing. Rolling out with the very
bicycle model that moves the ego keeps the plan and the motion consistent."""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import LineString

from caad_sim.geometry.boxes import box_polygons
from caad_sim.geometry.frames import to_ego_frame, wrap_angle
from caad_sim.geometry.polyline import resample_polyline
from caad_sim.policies.base import TEMPORAL_DT, TEMPORAL_STEPS, Control, EpisodeInfo, Plan, WorldView
from caad_sim.policies.expert import proposals as pr
from caad_sim.policies.expert.prediction import LanePredictor
from caad_sim.policies.expert.scoring import score
from caad_sim.policies.idm import IDMParams
from caad_sim.vehicle.bicycle import BicycleModel, BicycleState
from caad_sim.world.progress import RouteTracker

LOOK_BEHIND = 4.0  # m of reference path behind the ego
LOOK_AHEAD = 90.0
MAX_LAT_ACCEL = 2.0  # m/s^2 used to cap speed in curves
AGENT_RANGE = 70.0
PASS_RETURN = 10.0  # m past the last obstacle where we are back in our lane
PASS_ACCEL = 2.0  # m/s^2 we pull out with
PASS_SPARE_S = 3.0  # s to spare before the next oncoming car reaches the end of the pass
ONCOMING_STANDOFF = 5.0  # m short of the end of our pass where an oncoming driver braking for us stops
ONCOMING_REACTION_S = 1.0  # s before it brakes
GAP_HOLD_S = 3.0  # s an oncoming gap, once judged long enough, stays ours
LABEL_STEPS = 8  # 4 s of modes at 0.5 s
YIELD_HORIZON = 7.0  # s of constant-velocity prediction for right-of-way checks
YIELD_MARGIN = 1.5  # s
YIELDING_LINKS = ("minor", "stop", "allway_stop", "right_before_left")
STATIC_STANDOFF = 5.0  # m of extra room kept behind parked cars and props, to steer round them
FOE_COMFORT_DECEL = 3.0  # m/s^2 a foe may be asked to brake at, to give way to us on the junction
FOE_STOP_BUFFER = 5.0  # m it keeps from our path when it does


class ExpertPolicy:
    name = "expert"
    privileged = True
    uses_observation = False  # it plans from the WorldView

    def __init__(self, idm: IDMParams | None = None):
        self.idm = idm or IDMParams(min_gap=2.0, headway=1.2, accel=2.0, decel=3.5)
        self.model = BicycleModel()

    def reset(self, episode: EpisodeInfo) -> None:
        self.tracker = None
        self.preferred = 0.0
        self.stopped_signs: set[str] = set()
        self.committed: set[int] = set()
        self.hold: dict = {}
        self.pass_hold: dict = {}
        self.gap_open_until = -1.0

    # -- static route analysis (once per episode) ------------------------------------------------
    def _prepare(self, world: WorldView):
        route, m = world.route, world.map
        self.tracker = RouteTracker(route)
        self.route = route
        self.map = m
        hd = np.unwrap(route.heading)
        curv = np.abs(np.gradient(hd, route.s)) if len(route.s) > 2 else np.zeros(len(route.s))
        # smooth curvature over +-3 m so corners of the 1 m polyline do not spike
        kernel = np.ones(7) / 7.0
        self.curvature = np.convolve(curv, kernel, mode="same")
        lane_of = {lid: i for i, lid in enumerate(route.lane_ids)}
        self.stop_lines = []  # (route s, stop line)
        for sl in m.stop_lines:
            if sl.lane_id in lane_of:
                s, _ = route.polyline.project(sl.position)
                self.stop_lines.append((float(s), sl))
        self.stop_lines.sort(key=lambda t: t[0])
        self.junctions = []  # (entry index, exit index, link)
        inj = route.in_junction
        i = 0
        while i < len(inj):
            if inj[i]:
                j = i
                while j + 1 < len(inj) and inj[j + 1]:
                    j += 1
                link = m.link_via(route.lane_ids[i])
                self.junctions.append((i, j, link))
                i = j + 1
            else:
                i += 1
        self.predictor = LanePredictor(m)
        self.drivable = m.drivable_area.buffer(0.3)  # nuPlan's drivable-area tolerance
        shapely.prepare(self.drivable)
        self.speed_limits = np.array([m.lanes[lid].speed_limit if lid in m.lanes else 13.9 for lid in route.lane_ids])

    # -- helpers --------------------------------------------------------------------------------
    def _reference(self, s_ego):
        r = self.route
        s_grid = np.arange(s_ego - LOOK_BEHIND, s_ego + LOOK_AHEAD, 1.0)
        xy = np.stack([np.interp(s_grid, r.s, r.points[:, 0]), np.interp(s_grid, r.s, r.points[:, 1])], -1)
        # past the route's end, continue straight along its last heading
        beyond = s_grid > r.s[-1]
        if np.any(beyond):
            h = r.heading[-1]
            xy[beyond] = r.points[-1] + (s_grid[beyond] - r.s[-1])[:, None] * np.array([np.cos(h), np.sin(h)])
        before = s_grid < 0
        if np.any(before):
            h = r.heading[0]
            xy[before] = r.points[0] + (s_grid[before])[:, None] * np.array([np.cos(h), np.sin(h)])
        heading = np.interp(s_grid, r.s, np.unwrap(r.heading))
        return s_grid, xy, heading

    def _target_speed(self, s_ego, v):
        r = self.route
        ahead = (r.s >= s_ego) & (r.s <= s_ego + 60.0)
        limit = float(self.speed_limits[min(self.tracker.index, len(self.speed_limits) - 1)])
        if not np.any(ahead):
            return limit
        v_curve = np.sqrt(MAX_LAT_ACCEL / np.maximum(self.curvature[ahead], 1e-4))
        v_curve = np.minimum(v_curve, self.speed_limits[ahead])
        reachable = np.sqrt(v_curve**2 + 2.0 * 2.0 * np.maximum(r.s[ahead] - s_ego - 5.0, 0.0))
        return float(max(min(limit, reachable.min()), 2.0))

    def _lane_targets(self, d_ego, scene, s_ego):
        """Lateral offsets to try: PDM-Closed's nudges, the neighbour lanes of our direction, and
        the oncoming lane when our lane is blocked by something that will not move."""
        lane = self.map.lanes.get(self.route.lane_ids[self.tracker.index])
        targets = [0.0, -0.5 * pr.NUDGE, 0.5 * pr.NUDGE, -pr.NUDGE, pr.NUDGE]
        self.opposite_target = None
        self.opposite_committed = False
        self.pass_hold = {}
        if lane is not None and not lane.in_junction:
            if lane.left_neighbour:
                targets.append(self.map.lanes[lane.left_neighbour].width * 0.5 + lane.width * 0.5)
            else:
                opp = self._opposite_offset(lane)
                blocked_until = self._blocked_ahead(scene, s_ego)
                # over in the oncoming lane after taking a gap (not after creeping there with a nudge)
                committed = opp is not None and d_ego > 0.4 * opp and scene.time <= self.gap_open_until + 10.0
                if opp is not None and blocked_until and self._opposite_clear(scene, s_ego, blocked_until):
                    # a gap found is kept for a while: pulling out from a standstill behind the
                    # obstacle takes seconds before we count as committed
                    self.gap_open_until = scene.time + GAP_HOLD_S
                gap_open = blocked_until is not None and scene.time <= self.gap_open_until
                if opp is not None and (committed or gap_open):
                    targets.append(opp)
                    self.opposite_target = opp
                    self.opposite_committed = committed and blocked_until is not None
                elif opp is not None and blocked_until:
                    # waiting for a gap: stay in our lane, well behind the obstacle, rather than nudge
                    # up beside it, half in the oncoming lane, where no swerve is left to get round it
                    targets = [t for t in targets if t <= 0.0]
            if lane.right_neighbour:
                targets.append(-(self.map.lanes[lane.right_neighbour].width * 0.5 + lane.width * 0.5))
        if abs(d_ego) > 1.5 and len(targets) == 5 and not any(abs(t - d_ego) < 0.75 for t in targets):
            targets.append(float(d_ego))
        return np.array(targets)

    def _opposite_offset(self, lane):
        """Offset of the oncoming lane to our left, if there is one."""
        i = self.tracker.index
        p, h = self.route.points[i], self.route.heading[i]
        probe = p + lane.width * np.array([-np.sin(h), np.cos(h)])
        ids, dist, heading = self.map.lane_distances(probe, kinds=("driving",))
        k = int(np.argmin(dist))
        if dist[k] < 1.0 and abs(float(wrap_angle(heading[k] - h))) > 2.5:
            return float(lane.width * 0.5 + self.map.lanes[ids[k]].width * 0.5)
        return None

    def _blocked_ahead(self, scene, s_ego) -> float | None:
        """Route coordinate past the last thing ahead on our lane that will not clear it (parked,
        static, a cyclist; those within 12 m of each other count as one), or None."""
        a = scene.agents
        if len(a) == 0:
            return None
        r = self.route
        ends = []
        for k in range(len(a)):
            if not (a.role[k] == "parked" or a.kind[k] in ("static", "bicycle")):
                continue
            if np.hypot(a.x[k] - scene.ego.x, a.y[k] - scene.ego.y) > 60.0:
                continue
            s_k, lat = r.polyline.project(np.array([a.x[k], a.y[k]]))
            if float(s_k) > s_ego and abs(float(lat)) < 2.5:
                ends.append((float(s_k) - 0.5 * a.length[k], float(s_k) + 0.5 * a.length[k]))
        if not ends:
            return None
        ends.sort()
        end = ends[0][1]
        for lo, hi in ends[1:]:
            if lo - end < 12.0:
                end = max(end, hi)
        return end

    def _opposite_clear(self, scene, s_ego, s_end) -> bool:
        """True when every oncoming vehicle either stays out of the overtaking zone (up to
        PASS_RETURN past the last obstacle) until we have driven through it, or is far enough to
        stop for us comfortably short of it, as an oncoming driver does for a car in its lane.
        Those are put in `pass_hold`, so that the forecasts let them stop there."""
        a, r = scene.agents, self.route
        zone_end = s_end + PASS_RETURN
        t_need = self._time_to_cover(zone_end - s_ego, scene.ego.speed, accel=PASS_ACCEL, v_max=8.0) + PASS_SPARE_S
        for k in range(len(a)):
            if a.kind[k] == "pedestrian" or a.role[k] == "parked":
                continue
            # extended: an oncoming car still beyond the route's end is measured there, not clamped to it
            s_k, lat = r.polyline.project(np.array([a.x[k], a.y[k]]), extend=True)
            j = min(int(s_k), len(r.heading) - 1)
            if not (1.5 < float(lat) < 6.0) or abs(float(wrap_angle(a.yaw[k] - r.heading[j]))) < 2.0:
                continue  # not on the oncoming lane, or not oncoming
            if float(s_k) < s_ego - 0.5 * (scene.ego.length + a.length[k]) - 1.0:
                continue  # already past us
            if float(s_k) <= zone_end:
                return False  # in the zone now
            v_k = max(float(a.speed[k]), 0.1)
            if (float(s_k) - zone_end) / v_k >= t_need:
                continue
            room = float(s_k) - zone_end - ONCOMING_STANDOFF
            if room < v_k * ONCOMING_REACTION_S + v_k**2 / (2 * FOE_COMFORT_DECEL):
                return False  # it would reach the end of the pass before we are out, and could not stop for us
            self.pass_hold[str(a.ids[k])] = room
        return True

    def _emergency_behind(self, scene) -> bool:
        a, ego = scene.agents, scene.ego
        for k in np.flatnonzero(a.emergency_lights):
            dx, dy = a.x[k] - ego.x, a.y[k] - ego.y
            rx = dx * np.cos(ego.yaw) + dy * np.sin(ego.yaw)
            ry = -dx * np.sin(ego.yaw) + dy * np.cos(ego.yaw)
            if -70.0 < rx < 2.0 and abs(ry) < 3.0:  # behind us, in our lane or the one we just left
                return True
        return False

    def _stops(self, scene, s_ego, v, ego) -> list[float]:
        """Route coordinates where the front bumper must stop now."""
        out = []
        front = s_ego + 0.5 * ego.length
        for s_line, sl in self.stop_lines:
            if s_line < front - 0.5 or s_line > s_ego + 80.0:
                continue
            state = scene.signals.get(sl.id, "green")
            if sl.kind == "traffic_light":
                comfortable = v * v / (2.0 * 3.5) + 0.5
                if state == "red" or (state == "yellow" and s_line - front > comfortable):
                    out.append(s_line)
            elif sl.id not in self.stopped_signs:
                if v < 0.1 and s_line - front < 3.0:
                    self.stopped_signs.add(sl.id)
                else:
                    out.append(s_line)
        out += self._blocked_exits(scene, front, ego)
        return out

    def _blocked_exits(self, scene, front, ego) -> list[float]:
        """Don't block the box: wait before a junction whose exit has no room for us, rather than
        stop inside it across the paths of the cross traffic. A parked car in the exit is not a
        queue that will move up: we drive up to it and wait there (BlockedIntersection)."""
        r, a = self.route, scene.agents
        out = []
        for i, j, _ in self.junctions:
            entry, exit_ = float(r.s[i]), float(r.s[j])
            if front > entry - 0.5 or entry - front > 40.0:
                continue  # already in it, or far
            standing = (a.speed < 0.5) & (a.kind != "pedestrian") & (a.role != "parked")
            if not np.any(standing):
                continue
            s_a, lat = r.polyline.project(np.stack([a.x[standing], a.y[standing]], -1))
            room = s_a - 0.5 * a.length[standing] - exit_
            if np.any((np.abs(lat) < 1.5) & (room > -2.0) & (room < ego.length + 2.0)):
                out.append(entry - 0.5)
        return out

    def _must_yield(self, scene, s_ego, v, ego) -> list[float]:
        """A stop point at the entry of the next junction where we lack the right of way, while a
        foe that could not stop comfortably would reach our path before we have cleared it. Foes
        that can still stop are expected to give way once we are in the junction (SUMO's drivers,
        like Bench2Drive's flow actors, brake for a car already on the junction)."""
        r = self.route
        out = []
        front = s_ego + 0.5 * ego.length
        self.hold = {}
        for n, (i0, i1, link) in enumerate(self.junctions):
            s_in, s_out = float(r.s[i0]), float(r.s[i1])
            if s_out < s_ego or s_in > s_ego + 60.0:
                continue
            prio = link.priority if link is not None else "major"
            if prio == "signal":
                state = scene.blackboard.get("link_states", {}).get(link.via[0] if link.via else "", "G")
                if state != "g":
                    continue
            elif prio not in YIELDING_LINKS:
                continue
            blocking, yielding = self._foes(scene, i0, i1, s_in, s_out, s_ego, v, ego)
            if n in self.committed or front > s_in + 1.0:
                # On the junction: every foe that can still stop is expected to let us clear it.
                self.committed.add(n)
                self.hold.update(yielding)
            elif blocking:
                out.append(s_in - 0.5)
            else:
                self.hold.update(yielding)
        return out

    def _foes(self, scene, i0, i1, s_in, s_out, s_ego, v, ego):
        """(a foe we must wait for?, {id: distance it can still drive} for the foes that can stop)."""
        r = self.route
        j1 = min(i1 + 6, len(r.points) - 1)
        corridor = LineString(r.points[max(i0 - 2, 0):j1 + 1]).buffer(2.4)
        shapely.prepare(corridor)
        a = scene.agents
        yielding = {}
        if len(a) == 0:
            return False, yielding
        t_clear = self._time_to_cover(s_out + 6.0 - s_ego, v)
        ts = np.arange(0.0, YIELD_HORIZON + 1e-9, 0.1)
        moving = (a.speed > 0.3) & (a.kind != "pedestrian") & (a.role != "parked")
        near = np.hypot(a.x - ego.x, a.y - ego.y) < 90.0
        idx = np.flatnonzero(moving & near)
        if not len(idx):
            return False, yielding
        sub = a.select(idx)
        px, py, _ = self.predictor.predict(sub, ts)
        blocking = False
        for k in range(len(sub)):
            # traffic going our way on our path is a leader or a follower, not a foe
            j = int(np.argmin(np.hypot(r.points[:, 0] - sub.x[k], r.points[:, 1] - sub.y[k])))
            if np.hypot(*(r.points[j] - (sub.x[k], sub.y[k]))) < 2.0 and abs(float(wrap_angle(sub.yaw[k] - r.heading[j]))) < 0.5:
                continue
            inside = shapely.contains_xy(corridor, px[k], py[k])
            if not np.any(inside):
                continue
            k_in = int(np.argmax(inside))
            t_in = float(ts[k_in])
            if t_in > t_clear + YIELD_MARGIN:
                continue
            after = np.flatnonzero(~inside[k_in:])
            t_out = float(ts[k_in + after[0]]) if len(after) else np.inf
            # when would our front reach the place where this foe crosses our path?
            s_cross, _ = r.polyline.project(np.array([px[k, k_in], py[k, k_in]]))
            t_arrive = self._time_to_cover(float(s_cross) - 2.0 - (s_ego + 0.5 * ego.length), v)
            if t_out + 0.5 < t_arrive:
                continue  # it will have crossed before we get there
            d_in = float(sub.speed[k]) * t_in
            if inside[0] or d_in < sub.speed[k] ** 2 / (2.0 * FOE_COMFORT_DECEL) + FOE_STOP_BUFFER:
                blocking = True
            else:
                yielding[str(sub.ids[k])] = d_in - FOE_STOP_BUFFER
        return blocking, yielding

    @staticmethod
    def _time_to_cover(d: float, v: float, accel: float = 2.0, v_max: float = 8.0) -> float:
        """Seconds to drive d metres from speed v, accelerating at `accel` up to v_max."""
        if d <= 0:
            return 0.0
        v = max(v, 0.0)
        t_acc = max((v_max - v) / accel, 0.0)
        d_acc = v * t_acc + 0.5 * accel * t_acc**2
        if d <= d_acc:
            return float((-v + np.sqrt(v * v + 2 * accel * d)) / accel)
        return t_acc + (d - d_acc) / max(v_max, v, 0.1)

    # -- act ------------------------------------------------------------------------------------
    def act(self, obs, world: WorldView):
        if self.tracker is None:
            self._prepare(world)
        scene = world.scene
        self.predictor.observe(scene.agents, scene.time, scene.signals)
        ego = scene.ego
        s_ego = self.tracker.update(ego.xy)
        v = float(ego.speed)
        s_grid, ref_xy, ref_h = self._reference(s_ego)
        u0, d_ego = pr.project_on_grid(ref_xy, s_grid, ego.xy[None])
        u0, d_ego = float(u0[0]), float(d_ego[0])
        targets = self._lane_targets(d_ego, scene, s_ego)
        make_way = self._emergency_behind(scene)
        # making way for an emergency vehicle: a brisk lane change, and slower, so it gets past
        paths = pr.build_paths(ref_xy, ref_h, s_grid, u0, d_ego, targets, 0.4 * v if make_way else v)
        v_target = self._target_speed(s_ego, v) * (0.6 if make_way else 1.0)
        K = len(targets)
        fr = np.array(pr.SPEED_FRACTIONS)
        path_of = np.repeat(np.arange(K), len(fr))
        v0 = np.tile(fr, K) * v_target
        # agents near enough to matter, predicted at constant velocity
        a = scene.agents
        near = np.hypot(a.x - ego.x, a.y - ego.y) < AGENT_RANGE + 4.0 * v
        a = a.select(near)
        t = np.arange(pr.HORIZON_STEPS + 1) * pr.DT
        stops = self._stops(scene, s_ego, v, ego) + self._must_yield(scene, s_ego, v, ego)
        ax, ay, ayaw = self.predictor.predict(a, t, {**self.hold, **self.pass_hold})
        futures = (a.ids, ax, ay)
        if len(a):
            au, alat = pr.project_on_grid(ref_xy, s_grid, np.stack([ax.ravel(), ay.ravel()], -1))
            au, alat = au.reshape(ax.shape), alat.reshape(ax.shape)
            # speed along the path; agents crossing or coming towards us are obstacles at their projection
            along = a.speed[:, None] * np.cos(wrap_angle(ayaw - np.interp(au, s_grid, ref_h)))
            av = np.maximum(along, 0.0)
            far = (np.abs(alat) > 8.0) | (au <= s_grid[0] + 0.5) | (au >= s_grid[-1] - 0.5)
            alat = np.where(far, 99.0, alat)
        else:
            au = alat = av = np.zeros((0, len(t)))
        stops_u = np.array([[s - s_ego + u0 for s in stops]] * len(path_of)).reshape(len(path_of), len(stops))
        state = BicycleState(ego.x, ego.y, ego.yaw, v, ego.steer, ego.acc_lon)
        static = (a.role == "parked") | (a.kind == "static")
        roll = pr.rollout(self.model, state, paths, path_of, v0, ref_xy, au, alat, av, a.length, a.width,
                          stops_u, ego.length, ego.width, self.idm, np.where(static, STATIC_STANDOFF, 0.0))
        # Agents our box already overlaps are left out, so that we can still move away from them.
        ignore = np.zeros(len(a), dtype=bool)
        if len(a):
            ego_box = box_polygons(ego.x, ego.y, ego.yaw, ego.length, ego.width)
            ignore = shapely.intersects(ego_box, box_polygons(a.x, a.y, a.yaw, a.length, a.width))
        # Only agents that come near some rollout can collide with it.
        if len(a):
            lo = np.array([roll.x.min(), roll.y.min()]) - 8.0
            hi = np.array([roll.x.max(), roll.y.max()]) + 8.0
            reach = ((ax >= lo[0]) & (ax <= hi[0]) & (ay >= lo[1]) & (ay <= hi[1])).any(axis=1)
        else:
            reach = np.zeros(0, dtype=bool)
        scores, valid, coll = score(roll, (ax[reach], ay[reach], ayaw[reach], a.length[reach], a.width[reach]),
                                    ego.length, ego.width, self.drivable, paths.targets[path_of],
                                    self.preferred, ignore[reach], self.opposite_target, make_way,
                                    self.opposite_committed, static[reach])
        if np.any(valid):
            best = int(np.argmax(scores))
            accel, steer = float(roll.first_accel_cmd[best]), float(roll.first_steer_cmd[best])
            self.preferred = float(paths.targets[path_of[best]])
        else:  # every proposal collides: brake hard on the path that collides latest
            best = int(np.argmax(coll * 10 - path_of))
            accel, steer = -self.model.params.max_decel, float(roll.first_steer_cmd[best])
        plan = self._plan(roll, best, paths, path_of, ego, scores, futures)
        return Control(accel=accel, steer=steer, plan=plan)

    def _plan(self, roll, best, paths, path_of, ego, scores, futures) -> Plan:
        # the modes run the rollouts' whole 4 s (the labels a learned planner imitates); the
        # temporal plan the controller follows is their first 3 s
        idx = (np.arange(1, LABEL_STEPS + 1) * TEMPORAL_DT / pr.DT).astype(int)
        idx = np.minimum(idx, roll.x.shape[1] - 1)
        modes = to_ego_frame(np.stack([roll.x[:, idx], roll.y[:, idx]], -1), ego.x, ego.y, ego.yaw)
        ids, fx, fy = futures
        agent_futures = to_ego_frame(np.stack([fx[:, idx], fy[:, idx]], -1), ego.x, ego.y, ego.yaw)
        path = to_ego_frame(paths.points[path_of[best]], ego.x, ego.y, ego.yaw)
        path = path[path[:, 0] >= 0.0]
        path = np.vstack([np.zeros((1, 2)), path]) if len(path) else np.array([[0.0, 0.0], [1.0, 0.0]])
        spatial = resample_polyline(path, 2.0)[1:11]
        if len(spatial) < 10:
            spatial = np.vstack([spatial, np.repeat(spatial[-1:], 10 - len(spatial), axis=0)])
        return Plan(temporal=modes[best][:TEMPORAL_STEPS], spatial=spatial,
                    extras={"modes": modes, "mode_scores": np.asarray(scores, dtype=float), "selected_mode": best,
                            "agent_ids": np.asarray(ids), "agent_futures": agent_futures})
