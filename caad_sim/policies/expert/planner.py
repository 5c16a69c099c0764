"""The privileged expert, as PDM-Closed's numbered steps:

1. progress along the route and the reference path around the ego (context.py);
2. the lateral targets to try: nudges, neighbour lanes, a pass through the oncoming lane (passing.py);
3. where the rules say stop: lights, stop signs, full exits, foes with the right of way (right_of_way.py);
4. proposals: a path per lateral target times a set of target speeds (proposals.py);
5. agent forecasts along their lanes, the foes that give way held short of our path (prediction.py);
6. one batched closed-loop rollout of every proposal with the ego's own bicycle model (proposals.py);
7. scoring: no collision x drivable, then progress, time to collision, lane and comfort (scoring.py);
8. the first control of the best proposal, with the proposals as the Plan's modes.

It acts like a model-predictive controller: it returns the first acceleration and steering of the
winning rollout as a Control. Rolling out with the very bicycle model that moves the ego keeps the
plan and the motion consistent. Its state between steps is one ExpertMemory, passed to each
component and returned by it."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import shapely

from caad_sim.core.policy import TEMPORAL_DT, TEMPORAL_STEPS, Control, EpisodeInfo, Plan, WorldView, spatial_points
from caad_sim.core.progress import RouteTracker
from caad_sim.core.vocab import AgentKind, AgentRole
from caad_sim.geometry.boxes import box_polygons
from caad_sim.geometry.frames import to_ego_frame, wrap_angle
from caad_sim.geometry.polyline import Polyline, project
from caad_sim.policies.expert import proposals as pr
from caad_sim.policies.expert.context import (
    GAP_LAT_ACCEL,
    MAX_LAT_ACCEL,
    ExpertMemory,
    RouteContext,
    reference,
    route_context,
    target_speed,
)
from caad_sim.policies.expert.gaps import PROGRESS_AT, blind_gap
from caad_sim.policies.expert.passing import LaneOptions, lane_options
from caad_sim.policies.expert.right_of_way import blocked_exits, emergency_behind, give_way, rule_stops
from caad_sim.policies.expert.scoring import lane_preference, score
from caad_sim.policies.expert.skills import ExpertSkills, Perception
from caad_sim.policies.idm import IDMParams, idm_accel
from caad_sim.vehicle.bicycle import BicycleModel, BicycleState

AGENT_RANGE = 70.0  # m (plus 4 s of our travel) within which agents are forecast
LABEL_STEPS = len(PROGRESS_AT)  # 4 s of modes at 0.5 s
GAP_OVERRIDE = 0.5  # m/s^2 below the free-road acceleration: something other than the gap holds us back
STATIC_STANDOFF = 5.0  # m of extra room kept behind parked cars and props, to steer round them
PATH_TRACE_M = 12.0  # m: a rollout shorter than this hands the plan's path to _path_trace
PATH_TRACE_SPEED = 3.0  # m/s: 4 s of it covers PATH_TRACE_M


class ExpertPolicy:
    name = "expert"
    privileged = True
    uses_observation = False  # it plans from the WorldView

    def __init__(self, idm: IDMParams | None = None, **skills):
        self.idm = idm or IDMParams(min_gap=2.0, headway=1.2, accel=2.0, decel=3.5)
        self.model = BicycleModel()
        self.skills = ExpertSkills(**skills)  # all of them, unless a validity variant takes one away

    def reset(self, episode: EpisodeInfo) -> None:
        self.ctx: RouteContext | None = None  # from the first WorldView
        self.tracker: RouteTracker | None = None
        self.memory = ExpertMemory()
        self.perception = Perception(self.skills)

    def act(self, obs, world: WorldView):
        if self.ctx is None or self.tracker is None:
            self.ctx, self.tracker = route_context(world), RouteTracker(world.route)
        ctx, tracker, memory, scene, skills = self.ctx, self.tracker, self.memory, self.perception.see(world.scene), self.skills
        ctx.predictor.observe(scene.agents, scene.time, scene.signals)
        ego = scene.ego
        v = float(ego.speed)
        # 1. progress and reference
        s_ego = tracker.update(ego.xy)
        index = tracker.index
        s_grid, ref_xy, ref_h = reference(ctx, s_ego)
        u0, d_ego = project(ref_xy, s_grid, ego.xy[None])
        u0, d_ego = float(u0[0]), float(d_ego[0])
        # 2. lateral targets
        lanes, memory = lane_options(ctx, index, d_ego, scene, s_ego, memory)
        if not skills.changes_lanes:  # the nudges inside our lane only
            lanes = LaneOptions(lanes.targets[np.abs(lanes.targets) <= pr.NUDGE + 1e-9])
        make_way = emergency_behind(scene)
        # 4. proposals; making way for an emergency vehicle: a brisk lane change, and slower, so it gets past
        paths = pr.build_paths(ref_xy, ref_h, s_grid, u0, d_ego, lanes.targets, 0.4 * v if make_way else v)
        # the gaps we take in the streams that will not yield to us: through one, the turn is taken
        # briskly (GAP_LAT_ACCEL), and every proposal runs at that speed, or it would brake in the gap
        gap = blind_gap(ctx, scene, s_ego, v, ego, memory.gap_start) if skills.takes_gaps else None
        memory = replace(memory, gap_start=gap.start if gap is not None else None)
        lat_accel = GAP_LAT_ACCEL if gap is not None and not gap.waiting else MAX_LAT_ACCEL
        v_target = target_speed(ctx, index, s_ego, lat_accel) * (0.6 if make_way else 1.0)
        K = len(lanes.targets)
        fr = np.array(pr.SPEED_FRACTIONS)
        path_of = np.repeat(np.arange(K), len(fr))
        v0 = np.tile(fr, K) * v_target
        # 3. rules
        if skills.obeys_signals:
            stops, memory = rule_stops(ctx, scene, s_ego, v, ego, memory)
        else:  # it still keeps the junction's box clear
            stops = blocked_exits(ctx, scene, s_ego + 0.5 * ego.length, ego)
        yield_stops, hold, memory = give_way(ctx, scene, s_ego, v, ego, memory) if skills.yields else ([], {}, memory)
        stops += yield_stops
        # agents near enough to matter; the blind drivers the gap plan covers are its alone
        a = scene.agents
        near = np.hypot(a.x - ego.x, a.y - ego.y) < AGENT_RANGE + 4.0 * v
        if not skills.takes_gaps:  # without gap acceptance, nothing else plans against the blind flows
            near &= a.role != AgentRole.FLOW
        if gap is not None:
            near &= np.array([i not in gap.handled for i in a.ids], dtype=bool)
        a = a.select(near)
        t = np.arange(pr.HORIZON_STEPS + 1) * pr.DT
        # 5. forecasts
        ax, ay, ayaw = ctx.predictor.predict(a, t, {**hold, **lanes.hold})
        futures = (a.ids, ax, ay)
        if len(a):
            au, alat = project(ref_xy, s_grid, np.stack([ax.ravel(), ay.ravel()], -1))
            au, alat = au.reshape(ax.shape), alat.reshape(ax.shape)
            # speed along the path; agents crossing or coming towards us are obstacles at their projection
            along = a.speed[:, None] * np.cos(wrap_angle(ayaw - np.interp(au, s_grid, ref_h)))
            av = np.maximum(along, 0.0)
            far = (np.abs(alat) > 8.0) | (au <= s_grid[0] + 0.5) | (au >= s_grid[-1] - 0.5)
            alat = np.where(far, 99.0, alat)
        else:
            au = alat = av = np.zeros((0, len(t)))
        # 6. rollout
        stops_u = np.array([[s - s_ego + u0 for s in stops]] * len(path_of)).reshape(len(path_of), len(stops))
        state = BicycleState(ego.x, ego.y, ego.yaw, v, ego.steer, ego.acc_lon)
        static = (a.role == AgentRole.PARKED) | (a.kind == AgentKind.STATIC)
        roll = pr.rollout(self.model, state, paths, path_of, v0, ref_xy, au, alat, av, a.length, a.width,
                          stops_u, ego.length, ego.width, self.idm, np.where(static, STATIC_STANDOFF, 0.0))
        # 7. scoring. Agents our box already overlaps are left out, so that we can still move away
        # from them; only agents that come near some rollout can collide with it.
        ignore = np.zeros(len(a), dtype=bool)
        reach = np.zeros(0, dtype=bool)
        if len(a):
            ego_box = box_polygons(ego.x, ego.y, ego.yaw, ego.length, ego.width)
            ignore = shapely.intersects(ego_box, box_polygons(a.x, a.y, a.yaw, a.length, a.width))
            lo = np.array([roll.x.min(), roll.y.min()]) - 8.0
            hi = np.array([roll.x.max(), roll.y.max()]) + 8.0
            reach = ((ax >= lo[0]) & (ax <= hi[0]) & (ay >= lo[1]) & (ay <= hi[1])).any(axis=1)
        targets = paths.targets[path_of]
        lane = lane_preference(targets, memory.preferred, lanes.opposite_target, lanes.opposite_committed, make_way)
        ttc_ignore = ignore | static if lanes.opposite_committed else ignore
        scores, valid, coll = score(roll, (ax[reach], ay[reach], ayaw[reach], a.length[reach], a.width[reach]),
                                    ego.length, ego.width, ctx.drivable, lane, ignore[reach], ttc_ignore[reach])
        # 8. the first control of the best proposal
        if np.any(valid):
            best = int(np.argmax(scores))
            accel, steer = float(roll.first_accel_cmd[best]), float(roll.first_steer_cmd[best])
            memory = replace(memory, preferred=float(paths.targets[path_of[best]]))
        else:  # every proposal collides: brake hard on the path that collides latest
            best = int(np.argmax(coll * 10 - path_of))
            accel, steer = -self.model.params.max_decel, float(roll.first_steer_cmd[best])
        if gap is not None:
            # the gap plan's start at full throttle stands if the full-speed proposal on the chosen path is
            # free (no light, stop or other traffic slows it) and collides with nothing; else the lower of the two
            full = int(path_of[best]) * len(fr)
            free = float(idm_accel(v, v_target, np.inf, 0.0, self.idm))
            unhindered = bool(valid[full]) and float(roll.first_accel_cmd[full]) >= free - GAP_OVERRIDE
            gap_drives = unhindered or gap.accel < accel
            accel = gap.accel if unhindered else min(accel, gap.accel)
        self.memory = memory
        # where the gap plan sets the speed, the plan says so: the labels a learned planner imitates
        # must wait where the expert waits and start where it starts; where every proposal
        # collides, the plan brakes in full as the expert does (not at its chosen proposal's speed)
        gap_progress = gap.progress if gap is not None and gap_drives else None
        if not np.any(valid):
            gap_progress = braking_progress(self.model, v, float(ego.acc_lon))
        return Control(accel=accel, steer=steer,
                       plan=self._plan(roll, best, paths, path_of, ego, scores, futures, gap_progress,
                                       self._path_trace(state, paths, path_of[best], ref_xy, roll.u[best, -1] - roll.u[best, 0])))

    def _path_trace(self, state: BicycleState, paths, k: int, ref_xy, covered: float):
        """The path the expert's steering drives along target path k with nothing in the way, at
        PATH_TRACE_SPEED at least: the plan's spatial path where the chosen rollout stops or crawls
        (covers under PATH_TRACE_M). Past a short rollout's end the plan would otherwise carry the
        target path itself, sharper than the expert steers it, and a controller that follows the
        plan turns the wheels further than the expert does (a pass aborted there stops nose out).
        None where the rollout itself is long enough."""
        if covered >= PATH_TRACE_M:
            return None
        v = max(float(state.speed), PATH_TRACE_SPEED)
        start = BicycleState(state.x, state.y, state.yaw, v, state.steer, 0.0)
        nobody = np.zeros((0, pr.HORIZON_STEPS + 1))
        r = pr.rollout(self.model, start, paths, np.array([k]), np.array([v]), ref_xy, nobody, nobody, nobody,
                       np.zeros(0), np.zeros(0), np.zeros((1, 0)), 0.0, 0.0, self.idm)
        return r.x[0], r.y[0], r.u[0]

    @staticmethod
    def _plan(roll, best, paths, path_of, ego, scores, futures, gap_progress=None, trace=None) -> Plan:
        # the modes run the rollouts' whole 4 s (the labels a learned planner imitates); the
        # temporal plan the controller follows is their first 3 s
        idx = (np.arange(1, LABEL_STEPS + 1) * TEMPORAL_DT / pr.DT).astype(int)
        idx = np.minimum(idx, roll.x.shape[1] - 1)
        modes = to_ego_frame(np.stack([roll.x[:, idx], roll.y[:, idx]], -1), ego.x, ego.y, ego.yaw)
        if gap_progress is not None:  # the chosen mode runs the chosen path at the gap plan's speed
            world = paths.points[path_of[best]]
            line = Polyline(world)
            s0, _ = line.project(np.array([ego.x, ego.y]))
            pts, _ = line.interpolate(np.clip(float(s0) + np.maximum(gap_progress, 0.0), 0.0, line.length))
            modes = modes.copy()
            modes[best] = to_ego_frame(pts, ego.x, ego.y, ego.yaw)
        ids, fx, fy = futures
        agent_futures = to_ego_frame(np.stack([fx[:, idx], fy[:, idx]], -1), ego.x, ego.y, ego.yaw)
        # the spatial path is where the chosen rollout drives (what was checked against every agent and
        # the drivable area: a swerve round an obstacle is its rollout, not the sharper target path it
        # pursues), or where the expert would steer where that rollout is short; then its target path
        # beyond that trace's end
        tx, ty, tu = (roll.x[best], roll.y[best], roll.u[best]) if trace is None else trace
        beyond = paths.s > tu[-1]
        world = np.vstack([np.stack([tx, ty], -1), paths.points[path_of[best]][beyond]])
        path = to_ego_frame(world, ego.x, ego.y, ego.yaw)
        path = path[np.concatenate([[True], np.linalg.norm(np.diff(path, axis=0), axis=1) > 0.05])]
        path = path[path[:, 0] >= 0.0]
        path = np.vstack([np.zeros((1, 2)), path]) if len(path) else np.array([[0.0, 0.0], [1.0, 0.0]])
        return Plan(temporal=modes[best][:TEMPORAL_STEPS], spatial=spatial_points(Polyline(path)),
                    modes=modes, mode_scores=np.asarray(scores, dtype=float), selected_mode=int(best),
                    agent_ids=np.asarray(ids), agent_futures=agent_futures)


def braking_progress(model: BicycleModel, speed: float, accel: float) -> np.ndarray:
    """Metres the ego covers by each of PROGRESS_AT under full braking from `speed`, its realised
    acceleration now `accel` (through the actuator's lag, as the rollouts brake)."""
    st = BicycleState(0.0, 0.0, 0.0, speed, 0.0, accel)
    xs = [0.0]
    for _ in range(round(PROGRESS_AT[-1] / pr.DT)):
        st = model.step(st, -model.params.max_decel, 0.0, pr.DT)
        xs.append(float(st.x))
    return np.interp(PROGRESS_AT, np.arange(len(xs)) * pr.DT, xs)


class ExpertPlanPolicy(ExpertPolicy):
    """the expert's own Plan, driven by the harness's controller: the score a perfect imitator can reach"""

    name = "expert-plan"

    def act(self, obs, world: WorldView) -> Plan:
        return super().act(obs, world).plan

