"""One episode: backend -> Scene -> Observation -> Policy -> Plan -> controller -> bicycle -> backend,
with the criteria scoring every Scene."""

from __future__ import annotations

import hashlib
import math
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from caad_sim import MAX_STEPS, STEP_S
from caad_sim.core.engine import EngineError
from caad_sim.core.errors import short
from caad_sim.core.observation import OBSERVATION_VERSION, ObservationBuilder
from caad_sim.core.observer import EpisodeObserver
from caad_sim.core.policy import Control, EpisodeInfo, Plan, WorldView
from caad_sim.core.types import EgoState
from caad_sim.metrics import events as ev
from caad_sim.metrics.criteria import CriteriaSet
from caad_sim.metrics.record import score_penalty
from caad_sim.runner.pool import WorkerStop
from caad_sim.scenario.abilities import abilities_of
from caad_sim.scenario.builder import build_scenario
from caad_sim.scenario.spec import RouteEntry
from caad_sim.vehicle.bicycle import BicycleModel, BicycleParams, BicycleState
from caad_sim.vehicle.controller import DEFAULT_CONTROLLER, make_controller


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


@dataclass(frozen=True)
class Recording:
    """What `--rerun` adds to a run. The runner sits below the viewer (layers: docs/architecture.md),
    so the viewer's side hands it in (`viz.recorder.RERUN`): `observer(folder, route_id, rep)` opens
    the observer that records one route run into the results folder (it has `close()`, called
    however the route ends); `summary(summary, run, folder, files)` logs the run's scores once its
    summary is written. Both are module-level functions, so they reach the workers by reference."""

    observer: Callable[[Path, str, int], EpisodeObserver]
    summary: Callable[[dict, dict, Path, dict[str, str]], object]


def _ego_from_state(st: BicycleState, p: BicycleParams) -> EgoState:
    return EgoState(float(st.x), float(st.y), float(st.yaw), float(st.speed), float(st.accel), float(st.lat_accel),
                    float(st.yaw_rate), float(st.steer), p.length, p.width)


class Episode:
    """One route, stepped from outside: `start()` gives the first Observation, each `advance(out)`
    applies a policy's Plan or Control and gives the next, until `done`; `result()` ends it.
    run_episode and the gymnasium environment both drive this one loop."""

    def __init__(self, entry: RouteEntry, backend, run_seed: int = 0, observer: EpisodeObserver | None = None,
                 max_steps: int = MAX_STEPS, controller: str = DEFAULT_CONTROLLER):
        self.entry, self.backend, self.observer, self.max_steps = entry, backend, observer, max_steps
        self.controller_name = controller  # which controller turns a Plan into the ego's commands
        self.seed = episode_seed(entry.seed, run_seed)
        self.t_wall = time.perf_counter()
        self.params = BicycleParams()
        self.route_info = {"route_id": entry.id, "scenario_type": entry.scenario_type,
                           "abilities": abilities_of(entry.scenario_type), "seed": self.seed, "route_points": 0,
                           "first_junction_index": None, "events": []}
        self.events: list[ev.Event] = []
        self.new_events: list[ev.Event] = []
        self.log: list[dict] = []
        self.metric_info: dict = {}
        self.failure: str | None = None
        self.error = ""
        self.plan = None
        self.step = 0
        self.done = False
        self.build_observations = True  # False for a policy that plans from the WorldView alone
        self.observation_version = OBSERVATION_VERSION  # the Observation the policy asks for
        self._result: EpisodeResult | None = None

    def start(self):
        """Reset the engine; the first Observation (None when the engine failed: done is then True,
        or when build_observations is off)."""
        try:
            self.map, self.route, self.scene = self.backend.reset(build_scenario(self.entry), self.seed,
                                                                  ego_size=(self.params.length, self.params.width))
        except EngineError as e:
            self.failure, self.error, self.done = ev.SIMULATION_CRASHED, short(str(e)), True
            self.route, self.scene = None, None
            return None
        self.route_info.update(route_points=len(self.route.points), first_junction_index=self.route.first_junction_index,
                               route_length=round(self.route.length, 3))
        if self.observer:
            self.observer.on_reset(self.entry, self.map, self.route, self.scene)
        self.criteria = CriteriaSet(self.map, self.route)
        self.obs_builder = ObservationBuilder(self.map, self.route, self.observation_version)
        self.model, self.controller = BicycleModel(self.params), make_controller(self.controller_name, self.params)
        ego = self.scene.ego
        self.state = BicycleState(ego.x, ego.y, ego.yaw, ego.speed, 0.0, 0.0)
        return self._observe()

    def world(self) -> WorldView:
        return WorldView(self.scene, self.map, self.route)

    def _observe(self):
        """Score the present Scene; the Observation of it, or None when the route has ended."""
        scene = self.scene
        self.new_events = self.criteria.update(scene)
        self.events += self.new_events
        self.metric_info[str(self.step)] = metric_frame(scene.ego)
        for msg in scene.scenario_events:
            self.log.append({"step": scene.step, "time": scene.time, "key": "scenario", "message": msg})
        if self.observer:
            self.observer.on_step(scene, self.plan, self.new_events, self.criteria.completion.value,
                                  score_penalty(self.events))
        if self.criteria.completion.success or any(e.terminal for e in self.new_events):
            self.done = True
        elif self.step >= self.max_steps:
            self.failure, self.done = ev.TICK_RUNTIME, True
        return None if self.done or not self.build_observations else self.obs_builder.build(scene)

    def fail_agent(self, error: str) -> None:
        self.failure, self.error, self.done = ev.AGENT_CRASHED, short(error), True

    def advance(self, out):
        """Apply the policy's output to the present Scene; the next Observation (None when done or
        when build_observations is off)."""
        try:
            if isinstance(out, Plan):
                if not out.is_finite():
                    raise ValueError("the policy returned a plan with NaN or inf")
                self.plan = out
                accel, steer = self.controller.control(out.temporal, out.spatial, float(self.state.speed),
                                                      float(self.state.accel))
            elif isinstance(out, Control):
                if not out.is_finite():
                    raise ValueError("the policy returned a control with NaN or inf")
                self.plan = out.plan
                accel, steer = out.accel, out.steer
            else:
                raise TypeError(f"the policy returned {type(out).__name__}, expected Plan or Control")
        except Exception:
            self.fail_agent(traceback.format_exc(limit=4))
            return None
        if self.observer:
            self.observer.on_plan(self.scene, self.plan)
        noise = self.scene.scenario.control_noise  # ControlLoss: the scenario shakes the ego's controls
        if noise != (0.0, 0.0):
            accel, steer = accel + noise[0], steer + noise[1]
        self.state = self.model.step(self.state, accel, steer, STEP_S)
        try:
            self.scene = self.backend.step(_ego_from_state(self.state, self.params))
        except EngineError as e:
            self.failure, self.error, self.done = ev.SIMULATION_CRASHED, short(str(e)), True
            return None
        self.step += 1
        return self._observe()

    def result(self) -> EpisodeResult:
        if self._result is not None:
            return self._result
        if self.route is None:  # the engine never started
            self._result = EpisodeResult(0.0, [], self.failure, self.entry.length_m, 0.0,
                                         time.perf_counter() - self.t_wall, {}, self.route_info, error=self.error)
            return self._result
        events = self.events + self.criteria.terminate(self.scene)
        events.sort(key=lambda e: (e.step, e.key))
        self.route_info["events"] = sorted(self.log + [e.to_dict() for e in events], key=lambda d: (d["step"], d["key"]))
        self.route_info["outside_route_lanes_percentage"] = round(self.criteria.outside.percentage, 4)
        self._result = EpisodeResult(
            route_completion=float(self.criteria.completion.value), events=events, failure=self.failure,
            route_length=self.route.length, duration_game=self.scene.time,
            duration_system=time.perf_counter() - self.t_wall, metric_info=self.metric_info,
            route_info=self.route_info, error=self.error,
        )
        if self.observer:
            self.observer.on_end(self._result)
        return self._result


def run_episode(entry: RouteEntry, policy, backend, run_seed: int = 0, observer: EpisodeObserver | None = None,
                max_steps: int = MAX_STEPS, controller: str = DEFAULT_CONTROLLER) -> EpisodeResult:
    episode = Episode(entry, backend, run_seed, observer, max_steps, controller)
    episode.build_observations = getattr(policy, "uses_observation", True)
    episode.observation_version = getattr(policy, "observation_version", OBSERVATION_VERSION)
    obs = episode.start()
    if episode.done:
        return episode.result()
    # Policy code may raise anything, SystemExit and KeyboardInterrupt included: that route's agent
    # crash, never the run's end. Only the pool's own stop request goes through.
    try:
        policy.reset(EpisodeInfo(entry.id, entry.scenario_type, episode.seed))
    except WorkerStop:
        raise
    except BaseException:
        episode.fail_agent(traceback.format_exc(limit=4))
    while not episode.done:
        try:
            out = policy.act(obs, episode.world() if policy.privileged else None)
        except WorkerStop:
            raise
        except BaseException:
            episode.fail_agent(traceback.format_exc(limit=4))
            break
        obs = episode.advance(out)
    return episode.result()
