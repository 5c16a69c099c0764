"""One episode: backend -> Scene -> Observation -> Policy -> Plan -> controller -> bicycle -> backend,
with the criteria scoring every Scene."""

from __future__ import annotations

import hashlib
import math
import time
import traceback
from dataclasses import dataclass, field


from caad_sim import MAX_STEPS, STEP_S
from caad_sim.backends.base import EngineError
from caad_sim.metrics import events as ev
from caad_sim.metrics.abilities import abilities_of
from caad_sim.metrics.criteria import CriteriaSet
from caad_sim.metrics.record import score_penalty
from caad_sim.policies.base import Control, EpisodeInfo, Plan, WorldView
from caad_sim.policies.observation import ObservationBuilder
from caad_sim.scenario.spec import RouteEntry
from caad_sim.vehicle.bicycle import BicycleModel, BicycleParams, BicycleState
from caad_sim.vehicle.controller import PlanController
from caad_sim.world.types import EgoState


def episode_seed(route_seed: int, run_seed: int) -> int:
    """A seed from (route seed, run seed) that does not depend on the worker or the order."""
    digest = hashlib.sha256(f"{int(route_seed)}:{int(run_seed)}".encode()).digest()
    return int.from_bytes(digest[:4], "little") & 0x7FFFFFFF


@dataclass
class EpisodeResult:
    route_completion: float
    events: list[ev.Event]
    failure: str | None
    route_length: float
    duration_game: float
    duration_system: float
    metric_info: dict
    route_info: dict
    error: str = ""
    frames: list = field(default_factory=list)


def metric_frame(ego: EgoState) -> dict:
    """One metric_info.json frame, the fields of the leaderboard agent's get_metric_info()
    (world frame, z = 0; angular velocity in deg/s as CARLA reports it), plus speed."""
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    ax = ego.acc_lon * c - ego.acc_lat * s
    ay = ego.acc_lon * s + ego.acc_lat * c
    r = lambda v: round(float(v), 6)  # noqa: E731
    return {
        "acceleration": [r(ax), r(ay), 0.0],
        "angular_velocity": [0.0, 0.0, r(math.degrees(ego.yaw_rate))],
        "forward_vector": [r(c), r(s), 0.0],
        "right_vector": [r(s), r(-c), 0.0],
        "location": [r(ego.x), r(ego.y), 0.0],
        "rotation": [0.0, 0.0, r(math.degrees(ego.yaw))],
        "speed": r(ego.speed),
    }


class EpisodeObserver:
    """Hooks for recorders (Rerun); every method is optional."""

    def on_reset(self, entry, map_data, route, scene) -> None: ...

    def on_step(self, scene, plan, events, completion: float, penalty: float) -> None: ...

    def on_end(self, result: EpisodeResult) -> None: ...


def _ego_from_state(st: BicycleState, p: BicycleParams) -> EgoState:
    return EgoState(float(st.x), float(st.y), float(st.yaw), float(st.speed), float(st.accel), float(st.lat_accel),
                    float(st.yaw_rate), float(st.steer), p.length, p.width)


def run_episode(entry: RouteEntry, policy, backend, run_seed: int = 0, observer: EpisodeObserver | None = None,
                max_steps: int = MAX_STEPS) -> EpisodeResult:
    t_wall = time.perf_counter()
    seed = episode_seed(entry.seed, run_seed)
    params = BicycleParams()
    route_info = {"route_id": entry.id, "scenario_type": entry.scenario_type, "abilities": abilities_of(entry.scenario_type),
                  "seed": seed, "route_points": 0, "first_junction_index": None, "events": []}
    try:
        map_data, route, scene = backend.reset(entry, seed, ego_size=(params.length, params.width))
    except EngineError as e:
        return EpisodeResult(0.0, [], ev.SIMULATION_CRASHED, entry.length_m, 0.0, time.perf_counter() - t_wall, {},
                             route_info, error=str(e))
    route_info.update(route_points=len(route.points), first_junction_index=route.first_junction_index,
                      route_length=round(route.length, 3))
    if observer:
        observer.on_reset(entry, map_data, route, scene)
    criteria = CriteriaSet(map_data, route)
    obs_builder = ObservationBuilder(map_data, route)
    model, controller = BicycleModel(params), PlanController()
    ego = scene.ego
    state = BicycleState(ego.x, ego.y, ego.yaw, ego.speed, 0.0, 0.0)
    policy.reset(EpisodeInfo(entry.id, entry.scenario_type, seed))
    events: list[ev.Event] = []
    log: list[dict] = []
    metric_info: dict = {}
    failure, error = None, ""
    plan = None
    step = 0
    while True:
        new = criteria.update(scene)
        events += new
        metric_info[str(step)] = metric_frame(scene.ego)
        for msg in scene.scenario_events:
            log.append({"step": scene.step, "time": scene.time, "key": "scenario", "message": msg})
        if observer:
            observer.on_step(scene, plan, new, criteria.completion.value, score_penalty(events))
        if criteria.completion.success or any(e.terminal for e in new):
            break
        if step >= max_steps:
            failure = ev.TICK_RUNTIME
            break
        obs = obs_builder.build(scene)
        try:
            world = WorldView(scene, map_data, route) if policy.privileged else None
            out = policy.act(obs, world)
            if isinstance(out, Plan):
                if not out.is_finite():
                    raise ValueError("the policy returned a plan with NaN or inf")
                plan = out
                accel, steer = controller.control(out.temporal, out.spatial, float(state.speed))
            elif isinstance(out, Control):
                if not out.is_finite():
                    raise ValueError("the policy returned a control with NaN or inf")
                plan = out.plan
                accel, steer = out.accel, out.steer
            else:
                raise TypeError(f"the policy returned {type(out).__name__}, expected Plan or Control")
        except Exception:
            failure, error = ev.AGENT_CRASHED, traceback.format_exc(limit=4)
            break
        noise = scene.blackboard.get("control_noise")  # ControlLoss: the scenario shakes the ego's controls
        if noise:
            accel, steer = accel + noise[0], steer + noise[1]
        state = model.step(state, accel, steer, STEP_S)
        try:
            scene = backend.step(_ego_from_state(state, params))
        except EngineError as e:
            failure, error = ev.SIMULATION_CRASHED, str(e)
            break
        step += 1
    events += criteria.terminate(scene)
    events.sort(key=lambda e: (e.step, e.key))
    route_info["events"] = sorted(log + [e.to_dict() for e in events], key=lambda d: (d["step"], d["key"]))
    route_info["outside_route_lanes_percentage"] = round(criteria.outside.percentage, 4)
    result = EpisodeResult(
        route_completion=float(criteria.completion.value), events=events, failure=failure,
        route_length=route.length, duration_game=scene.time, duration_system=time.perf_counter() - t_wall,
        metric_info=metric_info, route_info=route_info, error=error,
    )
    if observer:
        observer.on_end(result)
    return result
