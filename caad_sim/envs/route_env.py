"""`caad_sim/Route-v0`: one Bench2Drive-protocol route as a gymnasium environment, on SUMO or
highway-env.

Observation: the Observation contract ("caad-obs-2") as a Dict space, one key per field.
Action: `action_type="control"` (default) a Box [accel m/s², steer rad]; `action_type="plan"` a
Dict {temporal (6, 2), spatial (10, 2)} ego-frame plan, tracked by the harness's controller.
Reward: the change of the running driving score, (RC·P)_t − (RC·P)_{t−1}, over 100, where RC is
the route completion in percent and P the product of the infraction penalties so far; an
episode's rewards sum to its Driving Score / 100. The final step adds the terminal criteria
(route deviation, timeouts), so the sum equals the route's score_composed / 100 exactly.
Terminated: the route is completed, or a terminal infraction (route deviation, blocked, timeout)
ended it; truncated: the 2000-step tick cap. `info` carries the step's events and, at the end,
the route's leaderboard record."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from caad_sim.backends.registry import DEFAULT_ENGINE, engine, make_backend
from caad_sim.core import observation as ob
from caad_sim.core.policy import SPATIAL_POINTS, TEMPORAL_STEPS, Control, Plan
from caad_sim.core.types import AGENT_KINDS, COMMANDS, LANE_KINDS, LINK_PRIORITIES
from caad_sim.metrics import events as ev
from caad_sim.metrics.record import build_record, score_penalty
from caad_sim.runner.episode import Episode
from caad_sim.scenario.spec import load_route_set

MAX_ACCEL, MAX_DECEL, MAX_STEER = 4.0, 9.0, 0.7
# libsumo runs one simulation per process: a SUMO env's reset replaces any other's simulation. The
# env whose episode libsumo holds now; another one's step is refused instead of failing obscurely.
_SUMO_HOLDER: list = []
ONE_SUMO = ("caad-sim: another SUMO RouteEnv in this process has reset since this one did, and libsumo runs one "
            "simulation per process: use one SUMO env per process (gymnasium.vector.AsyncVectorEnv for several)")
BIG = 1e4


def observation_space() -> spaces.Dict:
    f = np.float64
    box = lambda shape, lo=-BIG, hi=BIG: spaces.Box(lo, hi, shape=shape, dtype=f)  # noqa: E731
    return spaces.Dict({
        "ego_status": box((6,)),
        "command": spaces.Discrete(len(COMMANDS)),
        "target_point": box((2,)),
        "route": box((ob.ROUTE_POINTS, 2)),
        "route_mask": spaces.MultiBinary(ob.ROUTE_POINTS),
        "agents": box((ob.MAX_AGENTS, ob.HISTORY_STEPS, len(ob.AGENT_FEATURES))),
        "agents_mask": spaces.MultiBinary((ob.MAX_AGENTS, ob.HISTORY_STEPS)),
        "agents_kind": spaces.Box(-1, len(AGENT_KINDS) - 1, shape=(ob.MAX_AGENTS,), dtype=np.int64),
        "map_polylines": box((ob.MAX_POLYLINES, ob.POLYLINE_POINTS, 2)),
        "map_mask": spaces.MultiBinary((ob.MAX_POLYLINES, ob.POLYLINE_POINTS)),
        "map_kind": spaces.Box(-1, len(LANE_KINDS) - 1, shape=(ob.MAX_POLYLINES,), dtype=np.int64),
        "traffic_light": spaces.Discrete(len(ob.LIGHT_STATES)),
        "stop_kind": spaces.Discrete(len(ob.STOP_KINDS)),
        "stop_distance": box((1,), -1.0, BIG),
        # Observation v2 (layout 2)
        "agents_attr": box((ob.MAX_AGENTS, len(ob.AGENT_ATTRS))),
        "map_attr": box((ob.MAX_POLYLINES, len(ob.MAP_ATTRS))),
        "map_successors": spaces.MultiBinary((ob.MAX_POLYLINES, ob.MAX_POLYLINES)),
        "junctions": box((ob.MAX_JUNCTIONS, ob.JUNCTION_POINTS, 2)),
        "junctions_mask": spaces.MultiBinary(ob.MAX_JUNCTIONS),
        "route_priority": spaces.Box(-1, len(LINK_PRIORITIES) - 1, shape=(1,), dtype=np.int64),
        "junction_distance": box((1,), -1.0, BIG),
    })


def to_space(obs: ob.Observation) -> dict:
    i8 = np.int8
    return {
        "ego_status": np.asarray(obs.ego_status, dtype=np.float64), "command": int(obs.command),
        "target_point": np.asarray(obs.target_point, dtype=np.float64), "route": np.asarray(obs.route, dtype=np.float64),
        "route_mask": np.asarray(obs.route_mask, dtype=i8), "agents": np.asarray(obs.agents, dtype=np.float64),
        "agents_mask": np.asarray(obs.agents_mask, dtype=i8), "agents_kind": np.asarray(obs.agents_kind, dtype=np.int64),
        "map_polylines": np.asarray(obs.map_polylines, dtype=np.float64),
        "map_mask": np.asarray(obs.map_mask, dtype=i8), "map_kind": np.asarray(obs.map_kind, dtype=np.int64),
        "traffic_light": int(obs.traffic_light), "stop_kind": int(obs.stop_kind),
        "stop_distance": np.array([obs.stop_distance], dtype=np.float64),
        "agents_attr": np.asarray(obs.agents_attr, dtype=np.float64), "map_attr": np.asarray(obs.map_attr, dtype=np.float64),
        "map_successors": np.asarray(obs.map_successors, dtype=i8), "junctions": np.asarray(obs.junctions, dtype=np.float64),
        "junctions_mask": np.asarray(obs.junctions_mask, dtype=i8),
        "route_priority": np.array([obs.route_priority], dtype=np.int64),
        "junction_distance": np.array([obs.junction_distance], dtype=np.float64),
    }


class RouteEnv(gym.Env):
    """See the module docstring. `routes`: a route-set name or file; `route_id`: one route of it,
    or None to draw one per reset from the env's seeded generator."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, routes: str = "smoke", route_id: str | None = None, backend: str = DEFAULT_ENGINE,
                 action_type: str = "control", run_seed: int = 0, render_mode: str | None = None):
        from caad_sim.runner.executor import playable

        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode: expected None or 'rgb_array', got {render_mode!r}")
        self.render_mode, self._renderer = render_mode, None

        self.route_set = load_route_set(routes)
        self.entries, _ = playable(backend, [e for e in self.route_set.routes if route_id is None or e.id == str(route_id)])
        if not self.entries:
            from caad_sim.core.errors import SpecError

            raise SpecError(self.route_set.path, "route_id", f"a route of this set that --backend {backend} plays", route_id)
        if action_type not in ("control", "plan"):
            raise ValueError(f"action_type: expected 'control' or 'plan', got {action_type!r}")
        self.backend_name, self.action_type, self.run_seed = backend, action_type, run_seed
        self.one_per_process = engine(backend).one_per_process
        self.backend = make_backend(backend)
        self.observation_space = observation_space()
        if action_type == "control":
            self.action_space = spaces.Box(np.array([-MAX_DECEL, -MAX_STEER]), np.array([MAX_ACCEL, MAX_STEER]),
                                           dtype=np.float64)
        else:
            self.action_space = spaces.Dict({
                "temporal": spaces.Box(-BIG, BIG, shape=(TEMPORAL_STEPS, 2), dtype=np.float64),
                "spatial": spaces.Box(-BIG, BIG, shape=(SPATIAL_POINTS, 2), dtype=np.float64),
            })
        self.episode: Episode | None = None
        self._observation: ob.Observation | None = None
        self._last_obs: dict | None = None

    # the privileged view, for an expert driving the env (never part of the observation)
    def world(self):
        return self.episode.world()

    def observation(self) -> ob.Observation:
        """The present Observation as the dataclass a caad-sim Policy takes."""
        assert self._observation is not None, "reset() the environment first"
        return self._observation

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        options = options or {}
        if "route_id" in options:
            entry = next((e for e in self.entries if e.id == str(options["route_id"])), None)
            if entry is None:
                from caad_sim.core.errors import SpecError

                raise SpecError(self.route_set.path, "options['route_id']", f"a route of this set that "
                                f"{self.backend_name} plays ({', '.join(e.id for e in self.entries[:5])}, ...)",
                                options["route_id"])
        else:
            entry = self.entries[int(self.np_random.integers(len(self.entries)))]
        run_seed = self.run_seed if seed is None else int(seed)  # reset(seed=s) plays `caad-sim run --seed s`
        if self.one_per_process:
            _SUMO_HOLDER[:] = [self]
        self.episode, self._renderer = Episode(entry, self.backend, run_seed), None
        obs = self.episode.start()
        if self.episode.done:
            raise RuntimeError(f"route {entry.id}: the engine failed to start: {self.episode.error}")
        self._score = 0.0
        self._observation, self._last_obs = obs, to_space(obs)
        return self._last_obs, {"route_id": entry.id, "scenario_type": entry.scenario_type, "events": []}

    def _running_score(self) -> float:
        ep = self.episode
        assert ep is not None  # reset() came first
        return ep.criteria.completion.value * score_penalty(ep.events)

    def step(self, action):
        ep = self.episode
        if ep is None or ep.done:
            raise RuntimeError("step() on a finished episode: call reset()")
        if self.one_per_process and self not in _SUMO_HOLDER:
            raise RuntimeError(ONE_SUMO)
        if isinstance(action, (Plan, Control)):
            out = action
        elif self.action_type == "control":
            a = np.asarray(action, dtype=np.float64).reshape(2)
            out = Control(accel=float(a[0]), steer=float(a[1]))
        else:
            out = Plan(np.asarray(action["temporal"], dtype=float), np.asarray(action["spatial"], dtype=float))
        obs = ep.advance(out)
        info = {"events": [e.to_dict() for e in ep.new_events], "step": ep.step}
        if not ep.done:
            self._observation, self._last_obs = obs, to_space(obs)
            score = self._running_score()
            reward, self._score = (score - self._score) / 100.0, score
            return self._last_obs, reward, False, False, info
        res = ep.result()
        record = build_record(
            index=0, route_id=ep.entry.id, scenario_name=ep.entry.scenario_name, weather_id=str(ep.entry.weather_id),
            save_name="", town=ep.entry.town, route_completion=res.route_completion, events=res.events,
            failure=res.failure, route_length=res.route_length, duration_game=res.duration_game,
            duration_system=res.duration_system)
        final = float(record["scores"]["score_composed"])
        reward, self._score = (final - self._score) / 100.0, final
        info.update(record=record, failure=res.failure, route_info=res.route_info)
        truncated = res.failure == ev.TICK_RUNTIME
        return self._last_obs, reward, not truncated, truncated, info

    def render(self):
        """With render_mode="rgb_array": the top-down frame around the ego, (640, 640, 3) uint8
        (the renderer of `caad-sim replay --video`), so gymnasium's RecordVideo works."""
        if self.render_mode != "rgb_array" or self.episode is None or self.episode.scene is None:
            return None
        from caad_sim.viz.frames import FrameRenderer, frame_from_scene, map_layer

        ep = self.episode
        if self._renderer is None:
            self._renderer = FrameRenderer(map_layer(ep.map, ep.route), title=f"route {ep.entry.id}")
        return self._renderer.render(frame_from_scene(ep.scene, ep.plan))

    def close(self):
        # libsumo is the process's: only the env whose episode it holds may close it
        if self.backend is not None and (not self.one_per_process or self in _SUMO_HOLDER):
            self.backend.close()
        if self in _SUMO_HOLDER:
            _SUMO_HOLDER.clear()
        self.backend = None
