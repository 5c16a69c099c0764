"""The privileged expert, as PDM-Closed's numbered steps (ExpertPolicy.act, one call each, in order):

1. progress along the route and the reference path around the ego (context.py);
2. the lateral targets to try: nudges, neighbour lanes, a pass through the oncoming lane (passing.py);
3. proposal paths, one per lateral target (proposals.py);
4. the gap plan against the drivers who will not yield, the blind flows, and the target speed (gaps.py);
5. where the rules say stop: lights, stop signs, full exits, foes with the right of way (right_of_way.py);
6. agent forecasts along their lanes, the foes that give way held short of our path (prediction.py);
7. one batched closed-loop rollout of every path times a set of target speeds with the ego's own
   bicycle model (proposals.py);
8. scoring: no collision x drivable, then progress, time to collision, lane and comfort (scoring.py);
9. the first control of the best proposal, or the gap plan's start;
10. the Plan, with the proposals as its modes.

Every tunable is in one ExpertConfig (config.py).

It acts like a model-predictive controller: it returns the first acceleration and steering of the
winning rollout as a Control. Rolling out with the very bicycle model that moves the ego keeps the
plan and the motion consistent. Its state between steps is one ExpertMemory, passed to each
component and returned by it."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import shapely

from caad_sim.core.policy import TEMPORAL_DT, TEMPORAL_STEPS, Control, EpisodeInfo, Plan, WorldView, spatial_points
from caad_sim.core.progress import RouteTracker
from caad_sim.core.types import Agents, EgoState
from caad_sim.core.vocab import AgentKind, AgentRole
from caad_sim.geometry.boxes import box_polygons
from caad_sim.geometry.frames import to_ego_frame, wrap_angle
from caad_sim.geometry.polyline import Polyline, project
from caad_sim.policies.expert import proposals as pr
from caad_sim.policies.expert.config import ExpertConfig
from caad_sim.policies.expert.context import (
    ExpertMemory,
    RouteContext,
    reference,
    route_context,
    target_speed,
)
from caad_sim.policies.expert.gaps import PROGRESS_AT, GapPlan, blind_gap
from caad_sim.policies.expert.passing import LaneOptions, lane_options
from caad_sim.policies.expert.prediction import LanePredictor
from caad_sim.policies.expert.right_of_way import blocked_exits, emergency_behind, give_way, rule_stops
from caad_sim.policies.expert.scoring import lane_preference, score
from caad_sim.policies.expert.skills import ExpertSkills, Perception
from caad_sim.policies.idm import IDMParams, idm_accel
from caad_sim.vehicle.bicycle import BicycleModel, BicycleState

LABEL_STEPS = len(PROGRESS_AT)  # 4 s of modes at 0.5 s


@dataclass(frozen=True)
class Frame:
    """Step 1's result: where the ego is on its route and the reference path around it."""
    ego: EgoState
    v: float  # m/s
    s: float  # route arc length of the ego
    index: int  # route point the tracker is at
    s_grid: np.ndarray  # the reference path's arc lengths, every metre
    ref_xy: np.ndarray
    ref_h: np.ndarray
    u0: float  # the ego's coordinate along the reference path
    d: float  # and its lateral offset


@dataclass(frozen=True)
class Forecast:
    """Step 6's result: the agents that matter and where they will be at the rollout's times."""
    agents: Agents
    x: np.ndarray  # (A, T+1) world frame
    y: np.ndarray
    yaw: np.ndarray
    u: np.ndarray  # along the reference path
    lat: np.ndarray  # beside it (99 where far from it)
    v: np.ndarray  # speed along it
    static: np.ndarray  # (A,) parked cars and props: room is kept to steer round them


class ExpertPolicy:
    name = "expert"
    privileged = True
    uses_observation = False  # it plans from the WorldView

    def __init__(self, config: ExpertConfig | dict | None = None, idm: IDMParams | None = None, **skills):
        self.cfg = config if isinstance(config, ExpertConfig) else ExpertConfig.model_validate(config or {})
        self.idm = idm or self.cfg.planner.idm.params()
        self.model = BicycleModel()
        self.skills = ExpertSkills(**skills)  # all of them, unless a validity variant takes one away

    def reset(self, episode: EpisodeInfo) -> None:
        self.ctx: RouteContext | None = None  # from the first WorldView
        self.tracker: RouteTracker | None = None
        self.predictor: LanePredictor | None = None
        self.memory = ExpertMemory()
        self.perception = Perception(self.skills)

    def act(self, obs, world: WorldView) -> Plan | Control:
        return self.drive(world)

    def drive(self, world: WorldView) -> Control:
        """PDM-Closed's steps, one call each, in order; each reads and leaves `self.memory`."""
        if self.ctx is None or self.tracker is None or self.predictor is None:
            self.ctx, self.tracker = route_context(world, self.cfg), RouteTracker(world.route)
            self.predictor = LanePredictor(world.map, self.cfg.prediction)
        scene = self.perception.see(world.scene)
        self.predictor.observe(scene.agents, scene.time, scene.signals)
        f = self._where(scene.ego, self.tracker)  # 1
        lanes, make_way = self._lateral_targets(f, scene)  # 2
        paths = pr.build_paths(f.ref_xy, f.ref_h, f.s_grid, f.u0, f.d, lanes.targets,  # 3
                               0.4 * f.v if make_way else f.v)  # making way for an emergency vehicle: slower, so it gets past
        gap, v_target = self._gap_plan(f, scene, make_way)  # 4
        stops, hold = self._rules(f, scene)  # 5
        seen = self._forecast(f, scene, gap, {**hold, **lanes.hold})  # 6
        fr = np.array(self.cfg.proposals.speed_fractions)
        path_of = np.repeat(np.arange(len(lanes.targets)), len(fr))
        roll = self._rollout(f, seen, paths, path_of, np.tile(fr, len(lanes.targets)) * v_target, stops)  # 7
        scores, valid, coll = self._score(f, seen, roll, paths, path_of, lanes, make_way)  # 8
        best, accel, steer, gap_drives = self._control(f, roll, paths, path_of, scores, valid, coll,  # 9
                                                       gap, v_target, len(fr))
        # 10. the plan: where the gap plan sets the speed, the plan says so (the labels a learned
        # planner imitates must wait where the expert waits and start where it starts); where every
        # proposal collides, it brakes in full as the expert does (not at its chosen proposal's speed)
        gap_progress = gap.progress if gap is not None and gap_drives else None
        if not np.any(valid):
            gap_progress = braking_progress(self.model, f.v, float(f.ego.acc_lon))
        state = BicycleState(f.ego.x, f.ego.y, f.ego.yaw, f.v, f.ego.steer, f.ego.acc_lon)
        trace = self._path_trace(state, paths, path_of[best], f.ref_xy, roll.u[best, -1] - roll.u[best, 0])
        futures = (seen.agents.ids, seen.x, seen.y)
        return Control(accel=accel, steer=steer,
                       plan=self._plan(roll, best, paths, path_of, f.ego, scores, futures, gap_progress, trace))

    def _where(self, ego: EgoState, tracker: RouteTracker) -> Frame:
        """1. Progress along the route and the reference path around the ego."""
        assert self.ctx is not None
        s_ego = tracker.update(ego.xy)
        s_grid, ref_xy, ref_h = reference(self.ctx, s_ego)
        u0, d_ego = project(ref_xy, s_grid, ego.xy[None])
        return Frame(ego, float(ego.speed), s_ego, tracker.index, s_grid, ref_xy, ref_h, float(u0[0]), float(d_ego[0]))

    def _lateral_targets(self, f: Frame, scene) -> tuple[LaneOptions, bool]:
        """2. The lateral targets to try (nudges, neighbour lanes, a pass through the oncoming
        lane), and whether an emergency vehicle behind asks us to make way."""
        assert self.ctx is not None
        lanes, self.memory = lane_options(self.ctx, f.index, f.d, scene, f.s, self.memory)
        if not self.skills.changes_lanes:  # the nudges inside our lane only
            lanes = LaneOptions(lanes.targets[np.abs(lanes.targets) <= self.cfg.proposals.nudge + 1e-9])
        return lanes, emergency_behind(scene)

    def _gap_plan(self, f: Frame, scene, make_way: bool) -> tuple[GapPlan | None, float]:
        """4. The gap we take in the streams that will not yield to us (gaps.py), and the target
        speed: through a gap the turn is taken briskly (`gap_lat_accel`), and every proposal runs
        at that speed, or it would brake in the gap."""
        assert self.ctx is not None
        assert self.predictor is not None
        gap = blind_gap(self.ctx, self.predictor, scene, f.s, f.v, f.ego, self.memory.gap_start) \
            if self.skills.takes_gaps else None
        self.memory = replace(self.memory, gap_start=gap.start if gap is not None else None)
        ref = self.cfg.reference
        lat_accel = ref.gap_lat_accel if gap is not None and not gap.waiting else ref.max_lat_accel
        return gap, target_speed(self.ctx, f.index, f.s, lat_accel) * (0.6 if make_way else 1.0)

    def _rules(self, f: Frame, scene) -> tuple[list[float], dict]:
        """5. Where the rules say stop (lights, stop signs, full exits, foes with the right of
        way), and the foes that give way to us, held short of our path."""
        assert self.ctx is not None
        if self.skills.obeys_signals:
            stops, self.memory = rule_stops(self.ctx, scene, f.s, f.v, f.ego, self.memory)
        else:  # it still keeps the junction's box clear
            stops = blocked_exits(self.ctx, scene, f.s + 0.5 * f.ego.length, f.ego)
        hold: dict = {}
        if self.skills.yields:
            assert self.predictor is not None
            yield_stops, hold, self.memory = give_way(self.ctx, self.predictor, scene, f.s, f.v, f.ego, self.memory)
            stops += yield_stops
        return stops, hold

    def _forecast(self, f: Frame, scene, gap: GapPlan | None, hold: dict) -> Forecast:
        """6. The agents near enough to matter (the blind drivers the gap plan covers are its
        alone), forecast along their lanes, and projected on the reference path."""
        assert self.ctx is not None and self.predictor is not None
        a, ego = scene.agents, f.ego
        near = np.hypot(a.x - ego.x, a.y - ego.y) < self.cfg.planner.agent_range + 4.0 * f.v
        if not self.skills.takes_gaps:  # without gap acceptance, nothing else plans against the blind flows
            near &= a.role != AgentRole.FLOW
        if gap is not None:
            near &= np.array([i not in gap.handled for i in a.ids], dtype=bool)
        a = a.select(near)
        t = np.arange(pr.HORIZON_STEPS + 1) * pr.DT
        ax, ay, ayaw = self.predictor.predict(a, t, hold)
        static = (a.role == AgentRole.PARKED) | (a.kind == AgentKind.STATIC)
        if not len(a):
            none = np.zeros((0, len(t)))
            return Forecast(a, ax, ay, ayaw, none, none, none, static)
        au, alat = project(f.ref_xy, f.s_grid, np.stack([ax.ravel(), ay.ravel()], -1))
        au, alat = au.reshape(ax.shape), alat.reshape(ax.shape)
        # speed along the path; agents crossing or coming towards us are obstacles at their projection
        along = a.speed[:, None] * np.cos(wrap_angle(ayaw - np.interp(au, f.s_grid, f.ref_h)))
        far = (np.abs(alat) > 8.0) | (au <= f.s_grid[0] + 0.5) | (au >= f.s_grid[-1] - 0.5)
        return Forecast(a, ax, ay, ayaw, au, np.where(far, 99.0, alat), np.maximum(along, 0.0), static)

    def _rollout(self, f: Frame, seen: Forecast, paths, path_of, v0, stops: list[float]) -> pr.Rollout:
        """7. One batched closed-loop rollout of every proposal (a path times a target speed) with
        the ego's own bicycle model; parked cars and props get room to steer round them."""
        ego, a = f.ego, seen.agents
        stops_u = np.array([[s - f.s + f.u0 for s in stops]] * len(path_of)).reshape(len(path_of), len(stops))
        state = BicycleState(ego.x, ego.y, ego.yaw, f.v, ego.steer, ego.acc_lon)
        return pr.rollout(self.model, state, paths, path_of, v0, f.ref_xy, seen.u, seen.lat, seen.v, a.length,
                          a.width, stops_u, ego.length, ego.width, self.idm,
                          np.where(seen.static, self.cfg.planner.static_standoff, 0.0))

    def _score(self, f: Frame, seen: Forecast, roll, paths, path_of, lanes: LaneOptions, make_way: bool):
        """8. Scoring: no collision x drivable, then progress, time to collision, lane and comfort.
        Agents our box already overlaps are left out, so that we can still move away from them;
        only agents that come near some rollout can collide with it."""
        assert self.ctx is not None
        ego, a = f.ego, seen.agents
        ax, ay, ayaw = seen.x, seen.y, seen.yaw
        ignore = np.zeros(len(a), dtype=bool)
        reach = np.zeros(0, dtype=bool)
        if len(a):
            ego_box = box_polygons(ego.x, ego.y, ego.yaw, ego.length, ego.width)
            ignore = shapely.intersects(ego_box, box_polygons(a.x, a.y, a.yaw, a.length, a.width))
            lo = np.array([roll.x.min(), roll.y.min()]) - 8.0
            hi = np.array([roll.x.max(), roll.y.max()]) + 8.0
            reach = ((ax >= lo[0]) & (ax <= hi[0]) & (ay >= lo[1]) & (ay <= hi[1])).any(axis=1)
        targets = paths.targets[path_of]
        lane = lane_preference(targets, self.memory.preferred, lanes.opposite_target, lanes.opposite_committed, make_way)
        ttc_ignore = ignore | seen.static if lanes.opposite_committed else ignore
        return score(roll, (ax[reach], ay[reach], ayaw[reach], a.length[reach], a.width[reach]), ego.length,
                     ego.width, self.ctx.drivable, lane, ignore[reach], ttc_ignore[reach], self.cfg.scoring)

    def _control(self, f: Frame, roll, paths, path_of, scores, valid, coll, gap: GapPlan | None, v_target: float,
                 n_speeds: int) -> tuple[int, float, float, bool]:
        """9. The first control of the best proposal (every proposal collides: brake hard on the
        path that collides latest); the gap plan's start at full throttle stands if the full-speed
        proposal on the chosen path is free (no light, stop or other traffic slows it) and
        collides with nothing, else the lower of the two. (best, accel, steer, the gap plan drives)"""
        if np.any(valid):
            best = int(np.argmax(scores))
            accel, steer = float(roll.first_accel_cmd[best]), float(roll.first_steer_cmd[best])
            self.memory = replace(self.memory, preferred=float(paths.targets[path_of[best]]))
        else:
            best = int(np.argmax(coll * 10 - path_of))
            accel, steer = -self.model.params.max_decel, float(roll.first_steer_cmd[best])
        gap_drives = False
        if gap is not None:
            full = int(path_of[best]) * n_speeds
            free = float(idm_accel(f.v, v_target, np.inf, 0.0, self.idm))
            unhindered = bool(valid[full]) and float(roll.first_accel_cmd[full]) >= free - self.cfg.planner.gap_override
            gap_drives = unhindered or gap.accel < accel
            accel = gap.accel if unhindered else min(accel, gap.accel)
        return best, accel, steer, gap_drives

    def _path_trace(self, state: BicycleState, paths, k: int, ref_xy, covered: float):
        """The path the expert's steering drives along target path k with nothing in the way, at
        `path_trace_speed` at least: the plan's spatial path where the chosen rollout stops or
        crawls (covers under `path_trace_m`). Past a short rollout's end the plan would otherwise carry the
        target path itself, sharper than the expert steers it, and a controller that follows the
        plan turns the wheels further than the expert does (a pass aborted there stops nose out).
        None where the rollout itself is long enough."""
        if covered >= self.cfg.planner.path_trace_m:
            return None
        v = max(float(state.speed), self.cfg.planner.path_trace_speed)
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
        plan = self.drive(world).plan
        assert plan is not None  # the expert's Control always carries its Plan
        return plan

