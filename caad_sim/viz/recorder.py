"""One Rerun recording (.rrd) per episode: the static map, every actor, the plan and its modes,
agent forecasts, traffic lights, the event log and the metric time series, with a stored
blueprint (a top-down view that follows the ego, the plots, the log).

Entity layout (docs/replay.md):
  /world/map/{drivable,lanes,stop_lines,route}   static
  /world/ego, /world/agents                      oriented boxes, coloured by kind, labelled by id
  /world/plan/{temporal,spatial,modes}           red temporal plan, sky-blue spatial path, grey modes
  /world/forecasts                               predicted agent futures
  /world/signals                                 stop lines coloured by light state
  /events                                        infractions (WARN) and scenario events (INFO)
  /metrics/{speed,acceleration,route_completion,penalty,driving_score}
Timelines: `step` (sequence) and `sim_time` (duration)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Literal

import numpy as np

from caad_sim import STEP_S
from caad_sim.atomic import unlink_link
from caad_sim.core.observer import EpisodeObserver
from caad_sim.geometry.frames import from_ego_frame
from caad_sim.metrics.record import record_name
from caad_sim.runner.episode import Recording, metric_frame
from caad_sim.viz.frames import KIND_COLOURS, TEMPORAL_RED, agent_colours, map_layer
from caad_sim.viz.scores import log_run_summary

RERUN_VERSION = "0.41.0"
APP_ID = "caad_sim"
EGO_ID = "ego"
Z_BOX = 0.8  # box centre height; boxes are 1.6 m tall, pedestrians and cones included (a top view)

SIGNAL_COLOURS = {"red": (230, 30, 30), "yellow": (240, 200, 20), "green": (30, 200, 60), "stop": (230, 30, 30)}
SPATIAL_SKY_BLUE = (90, 180, 250)
METRICS = ("speed", "acceleration", "route_completion", "penalty", "driving_score")


def rrd_name(route_id: str, rep: int = 0) -> str:
    """The recording of one repetition of a route, named like its checkpoint record (`RouteScenario_<id>_rep<k>`)."""
    return f"{record_name(route_id, rep)}.rrd"


def _xyz(xy: np.ndarray, z: float = 0.0) -> np.ndarray:
    xy = np.asarray(xy, dtype=np.float32).reshape(-1, 2)
    return np.column_stack([xy, np.full(len(xy), z, dtype=np.float32)])


def _quaternions(yaw: np.ndarray | list[float]) -> np.ndarray:
    yaw = np.asarray(yaw, dtype=np.float32)
    q = np.zeros((len(yaw), 4), dtype=np.float32)
    q[:, 2], q[:, 3] = np.sin(yaw / 2), np.cos(yaw / 2)  # xyzw about +z
    return q


# The top-down camera frames what it tracks: an invisible square this many metres either side of
# the ego, so that the ego and its neighbours fill the view (about 30 m of road top to bottom).
VIEW_HALF_SIZE = 7.0
# Logical pixels on the right kept free for the viewer's notifications (a software-renderer
# warning, the graphics adapter), which a screenshot cannot turn off: replay crops them away.
NOTIFICATION_STRIP = 380


def blueprint(play_state: Literal["paused", "playing", "following"] = "paused", screenshot_width: int | None = None):
    """The stored layout. For a screenshot `screenshot_width` logical pixels wide (the spare strip
    not counted), the time cursor follows the last step, the time panel is hidden, and a spare
    column on the right takes the notifications."""
    import rerun.blueprint as rrb

    top_down = rrb.Spatial3DView(
        origin="/world", name="top-down (follows the ego)",
        eye_controls=rrb.EyeControls3D(tracking_entity="/world/view", position=[-4.0, 0.0, 70.0], look_target=[0.0, 0.0, 0.0],
                                       eye_up=[1.0, 0.0, 0.0]),
        line_grid=False, background=(25, 25, 30))
    plots = rrb.Vertical(
        rrb.TimeSeriesView(origin="/metrics/speed", name="speed (m/s)"),
        rrb.TimeSeriesView(origin="/metrics/acceleration", name="acceleration (m/s²)"),
        rrb.TimeSeriesView(origin="/metrics", contents=["/metrics/route_completion", "/metrics/driving_score"],
                           name="route completion and driving score (%)"),
        rrb.TimeSeriesView(origin="/metrics/penalty", name="infraction penalty"),
        rrb.TextLogView(origin="/events", name="events"),
    )
    if screenshot_width is None:
        return rrb.Blueprint(rrb.Horizontal(top_down, plots, column_shares=[3, 2]),
                             rrb.TimePanel(state="expanded", timeline="step", play_state=play_state),
                             collapse_panels=True)
    spare = rrb.TextDocumentView(origin="/screenshot_strip", name=" ")
    return rrb.Blueprint(rrb.Horizontal(top_down, plots, spare, column_shares=[0.6 * screenshot_width, 0.4 * screenshot_width,
                                                                      NOTIFICATION_STRIP]),
                         rrb.TimePanel(state="hidden", timeline="step", play_state="following"),
                         collapse_panels=True)


class _Columns:
    """Per-step rows of one entity, sent as one columnar chunk every FLUSH_STEPS steps: building
    an archetype per step costs about 0.2 ms a call, a column of a hundred steps about the same."""

    def __init__(self, archetype):
        self.archetype = archetype
        self.steps: list[int] = []
        self.lengths: list[int] = []
        self.fields: dict[str, list] = {}

    def add(self, step: int, n: int, **fields) -> None:
        self.steps.append(step)
        self.lengths.append(n)
        for k, v in fields.items():
            self.fields.setdefault(k, []).append(v)

    def send(self, rr, rec, entity: str) -> None:
        if not self.steps:
            return
        joined: dict[str, Any] = {k: (sum(v, []) if isinstance(v[0], list) else np.concatenate(v)) for k, v in self.fields.items()}
        steps = np.asarray(self.steps, dtype=np.int64)
        index = [rr.TimeColumn("step", sequence=steps), rr.TimeColumn("sim_time", duration=np.round(steps * STEP_S, 6))]
        rec.send_columns(entity, indexes=index, columns=self.archetype.columns(**joined).partition(self.lengths))
        self.steps, self.lengths, self.fields = [], [], {}


FLUSH_STEPS = 100


class RerunRecorder(EpisodeObserver):
    """An EpisodeObserver that writes `path`; the file appears under its name only once complete
    (written as `<path>.part` and renamed at close). Rows are buffered and sent in columns every
    FLUSH_STEPS steps and at the end."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self.part = self.path.with_name(self.path.name + ".part")
        self.rec: Any = None  # rerun.RecordingStream from on_reset on (rerun is imported there, not here)
        self._signals: dict = {}
        self._stop_lines: dict = {}
        self._logged: set = set()
        self._last_step = 0

    # --- EpisodeObserver -------------------------------------------------------------------
    def on_reset(self, entry, map_data, route, scene) -> None:
        import rerun as rr

        self.rr = rr
        self.cols = {"/world/ego": _Columns(rr.Boxes3D), "/world/agents": _Columns(rr.Boxes3D),
                     "/world/view": _Columns(rr.Points3D), "/world/plan/temporal": _Columns(rr.LineStrips3D),
                     "/world/plan/spatial": _Columns(rr.LineStrips3D), "/world/plan/modes": _Columns(rr.LineStrips3D),
                     "/world/forecasts": _Columns(rr.LineStrips3D),
                     **{f"/metrics/{k}": _Columns(rr.Scalars) for k in METRICS}}
        self.rec = rr.RecordingStream(APP_ID, recording_id=self.path.stem, send_properties=False)
        self.rec.set_log_time_enabled(False)  # wall-clock timestamps would break byte-equal reruns
        self.part.parent.mkdir(parents=True, exist_ok=True)
        unlink_link(self.part)  # Rerun opens the name itself: a link planted there must not be followed
        self.rec.save(str(self.part), default_blueprint=blueprint())
        self._log_map(entry, map_data, route)
        self._log_styles()

    def on_step(self, scene, plan, events, completion: float, penalty: float) -> None:
        rr, rec, cols, step = self.rr, self.rec, self.cols, scene.step
        self._last_step = step
        ego, a = scene.ego, scene.agents
        cols["/world/ego"].add(step, 1, centers=np.array([[ego.x, ego.y, Z_BOX]], dtype=np.float32),
                               half_sizes=np.array([[ego.length / 2, ego.width / 2, 0.8]], dtype=np.float32),
                               quaternions=_quaternions([ego.yaw]))
        colours = agent_colours(a)
        cols["/world/agents"].add(step, len(a), centers=_xyz(np.column_stack([a.x, a.y]), Z_BOX),
                                  half_sizes=np.column_stack([a.length / 2, a.width / 2, np.full(len(a), 0.8)]
                                                             ).astype(np.float32),
                                  quaternions=_quaternions(a.yaw), colors=colours, labels=[str(i) for i in a.ids])
        h = VIEW_HALF_SIZE  # the camera frames this square around the ego, not the 5 m car
        cols["/world/view"].add(step, 2, positions=np.array([[ego.x - h, ego.y - h, 0.0], [ego.x + h, ego.y + h, 0.0]],
                                                            dtype=np.float32))
        frame = metric_frame(ego)  # the very numbers metric_info.json holds
        for k, v in (("speed", frame["speed"]), ("acceleration", round(float(ego.acc_lon), 6)),
                     ("route_completion", float(completion)), ("penalty", float(penalty)),
                     ("driving_score", float(completion) * float(penalty))):
            cols[f"/metrics/{k}"].add(step, 1, scalars=np.array([v], dtype=np.float64))
        if events or scene.scenario_events or scene.signals != self._signals:
            self._time(step)
            self._log_signals(scene.signals)
            for e in events:
                self._log_event(e)
            for msg in scene.scenario_events:
                rec.log("/events", rr.TextLog(f"[scenario] {msg}", level=rr.TextLogLevel.INFO))
        if len(cols["/world/ego"].steps) >= FLUSH_STEPS:
            self._flush()

    def on_plan(self, scene, plan) -> None:
        """The plan the policy made at `scene` (drawn in the world frame of that pose)."""
        if plan is None:
            return
        cols, ego, step = self.cols, scene.ego, scene.step
        world = lambda p: _xyz(from_ego_frame(np.asarray(p, dtype=float), ego.x, ego.y, ego.yaw).reshape(-1, 2),  # noqa: E731
                               0.2)
        here = np.array([[ego.x, ego.y, 0.2]], dtype=np.float32)
        cols["/world/plan/temporal"].add(step, 1, strips=[np.vstack([here, world(plan.temporal)])])
        cols["/world/plan/spatial"].add(step, 1, strips=[np.vstack([here, world(plan.spatial)])])
        modes = plan.modes
        if modes is not None and len(modes):
            modes = np.asarray(modes)
            cols["/world/plan/modes"].add(step, len(modes), strips=list(world(modes).reshape(len(modes), -1, 3)))
        futures = plan.agent_futures
        if futures is not None and len(futures):
            futures = np.asarray(futures)
            ids = plan.agent_ids if plan.agent_ids is not None else range(len(futures))
            cols["/world/forecasts"].add(step, len(futures), strips=list(world(futures).reshape(len(futures), -1, 3)),
                                         labels=[str(i) for i in ids])

    def on_end(self, result) -> None:
        self.close(result)

    # --- helpers ---------------------------------------------------------------------------
    def _time(self, step: int) -> None:
        self.rec.set_time("step", sequence=int(step))
        self.rec.set_time("sim_time", duration=round(step * STEP_S, 6))

    def _log_map(self, entry, map_data, route) -> None:
        rr, rec, layer = self.rr, self.rec, map_layer(map_data, route)
        rec.log("/world/map/drivable", rr.LineStrips3D([_xyz(r, 0.0) for r in layer.rings], colors=[(90, 90, 90)],
                                                       radii=[0.08]), static=True)
        rec.log("/world/map/lanes", rr.LineStrips3D([_xyz(ln, 0.01) for ln in layer.lanes], colors=layer.lane_colours,
                                                    radii=[0.04]), static=True)
        self._stop_lines = {s.id: s for s in map_data.stop_lines}
        if layer.stop_lines:
            rec.log("/world/map/stop_lines", rr.LineStrips3D([_xyz(seg, 0.03) for seg in layer.stop_lines],
                                                             colors=[(250, 250, 250)], radii=[0.15]), static=True)
        rec.log("/world/map/route", rr.LineStrips3D([_xyz(layer.route, 0.02)], colors=[(60, 160, 90)], radii=[0.25]),
                static=True)
        rec.log("/route", rr.TextDocument(f"route {entry.id}: {entry.scenario_type}, {route.length:.0f} m"), static=True)

    def _log_styles(self) -> None:
        """What does not change from step to step, logged once as static."""
        rr, rec = self.rr, self.rec
        rec.log("/world/ego", rr.Boxes3D.from_fields(colors=[KIND_COLOURS["ego"]], labels=[EGO_ID], fill_mode="solid"),
                static=True)
        rec.log("/world/agents", rr.Boxes3D.from_fields(fill_mode="solid"), static=True)
        rec.log("/world/view", rr.Points3D.from_fields(colors=[(0, 0, 0, 0)], radii=[0.01]), static=True)
        for entity, colour, radius in (("/world/plan/temporal", TEMPORAL_RED, 0.18),
                                       ("/world/plan/spatial", SPATIAL_SKY_BLUE, 0.12),
                                       ("/world/plan/modes", (160, 160, 160), 0.05),
                                       ("/world/forecasts", (250, 230, 120), 0.06)):
            rec.log(entity, rr.LineStrips3D.from_fields(colors=[colour], radii=[radius]), static=True)
        for k in METRICS:
            rec.log(f"/metrics/{k}", rr.SeriesLines(names=[k]), static=True)

    def _flush(self) -> None:
        for entity, c in self.cols.items():
            c.send(self.rr, self.rec, entity)

    def _log_event(self, e) -> None:
        self._logged.add((e.step, e.key, e.message))
        self.rec.log("/events", self.rr.TextLog(f"[{e.key}] {e.message}", level=self.rr.TextLogLevel.WARN))

    def _log_signals(self, signals) -> None:
        """Light states only when they change (the viewer holds the latest value)."""
        if signals == self._signals or not self._stop_lines:
            return
        self._signals = dict(signals)
        ids = [i for i in signals if i in self._stop_lines]
        if ids:
            pos = np.array([self._stop_lines[i].position for i in ids])
            self.rec.log("/world/signals", self.rr.Points3D(_xyz(pos, 0.5), radii=[0.9],
                                                            colors=[SIGNAL_COLOURS.get(signals[i], (200, 200, 200))
                                                                    for i in ids],
                                                            labels=[f"{i}: {signals[i]}" for i in ids]))

    def close(self, result=None) -> None:
        """Send what is buffered, write the footer and put the file under its name. Safe to call twice."""
        if self.rec is None:
            return
        rr, rec = self.rr, self.rec
        try:
            self._flush()
            for e in result.events if result is not None else ():  # those found when the route ended
                if (e.step, e.key, e.message) not in self._logged:
                    self._time(e.step)
                    self._log_event(e)
            if result is not None and result.failure:
                self._time(self._last_step)
                rec.log("/events", rr.TextLog(f"[failure] {result.failure} {result.error.strip()[-300:]}".strip(),
                                              level=rr.TextLogLevel.ERROR))
        finally:
            rec.disconnect()  # writes the footer; flush() alone does not
            self.rec = None
            if self.part.exists():
                os.replace(self.part, self.path)


def open_recording(folder: Path, route_id: str, rep: int) -> RerunRecorder:
    return RerunRecorder(Path(folder) / rrd_name(route_id, rep))


RERUN = Recording(observer=open_recording, summary=log_run_summary)  # run_routes(..., rerun=RERUN): --rerun
