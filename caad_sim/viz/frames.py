"""Top-down frames that follow the ego, drawn with matplotlib (no GPU, no Vulkan): the video of a
recorded route (`caad-sim replay --video`), a screenshot where the Rerun viewer cannot render, the
report's thumbnails and the gym env's `render_mode="rgb_array"`.

A frame is read either from a recording (.rrd, the entities `viz/recorder.py` writes) or from a
live scene; both give the same `MapLayer` and `Frame`, drawn by one `FrameRenderer`."""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from caad_sim import STEP_S
from caad_sim.geometry.frames import from_ego_frame

KIND_COLOURS = {  # RGB, the recording's and the frames' colours of each agent kind
    "ego": (30, 200, 90),
    "car": (70, 110, 220),
    "truck": (110, 80, 200),
    "bus": (150, 70, 190),
    "bicycle": (240, 170, 30),
    "pedestrian": (245, 120, 40),
    "emergency": (235, 40, 200),
    "static": (140, 140, 140),
}
LANE_COLOURS = {"driving": (200, 200, 200), "parking": (150, 150, 110), "bike": (120, 170, 120),
                "sidewalk": (110, 110, 110)}
TEMPORAL_RED = (230, 30, 30)
FRAME_HALF_SIZE = 30.0  # m either side of the ego that a frame shows (the viewer's camera tracks 7 m: recorder.VIEW_HALF_SIZE)


def agent_colours(agents) -> np.ndarray:
    """(N, 3) uint8: each agent's kind colour, an emergency vehicle with its lights on in magenta."""
    colours = np.array([KIND_COLOURS.get(k, KIND_COLOURS["static"]) for k in agents.kind], dtype=np.uint8).reshape(-1, 3)
    if len(agents):
        colours[np.asarray(agents.emergency_lights, dtype=bool)] = KIND_COLOURS["emergency"]
    return colours


@dataclass
class MapLayer:
    """What never moves: drivable-area rings, lane centrelines (with their kind's colour), stop-line
    segments and the route, all (K, 2) arrays in the world frame."""
    rings: list[np.ndarray]
    lanes: list[np.ndarray]
    lane_colours: list[tuple[int, int, int]]
    stop_lines: list[np.ndarray]
    route: np.ndarray


def map_layer(map_data, route) -> MapLayer:
    area = map_data.drivable_area
    rings = [np.asarray(r.coords)[:, :2] for p in getattr(area, "geoms", [area]) for r in (p.exterior, *p.interiors)]
    lanes = list(map_data.lanes.values())
    stops = []
    for s in map_data.stop_lines:
        n = np.array([-math.sin(s.heading), math.cos(s.heading)]) * s.width / 2
        stops.append(np.array([s.position - n, s.position + n]))
    return MapLayer(rings, [np.asarray(ln.centreline)[:, :2] for ln in lanes],
                    [LANE_COLOURS.get(ln.kind, LANE_COLOURS["driving"]) for ln in lanes], stops,
                    np.asarray(route.points)[:, :2])


@dataclass
class Frame:
    """One step: boxes as (N, 5) rows of x, y, yaw, length, width; colours (N, 3) uint8; the plan as
    a (M, 2) world-frame polyline or None; the infraction messages logged at this step."""
    step: int
    ego: np.ndarray
    agents: np.ndarray
    colours: np.ndarray
    plan: np.ndarray | None = None
    events: list[str] = field(default_factory=list)
    ids: list[str] = field(default_factory=list)  # the agents' ids, in the order of `agents`


def frame_from_scene(scene, plan=None) -> Frame:
    ego, a = scene.ego, scene.agents
    boxes = np.column_stack([a.x, a.y, a.yaw, a.length, a.width]) if len(a) else np.zeros((0, 5))
    line = None
    if plan is not None:
        line = np.vstack([[ego.x, ego.y], from_ego_frame(np.asarray(plan.temporal, dtype=float), ego.x, ego.y, ego.yaw)])
    return Frame(int(scene.step), np.array([[ego.x, ego.y, ego.yaw, ego.length, ego.width]]), boxes,
                 agent_colours(a), line, ids=[str(i) for i in a.ids])


# --- reading a recording -------------------------------------------------------------------------

def _yaw(quaternions: np.ndarray) -> np.ndarray:
    q = np.asarray(quaternions, dtype=float).reshape(-1, 4)  # x, y, z, w about the vertical axis
    return 2.0 * np.arctan2(q[:, 2], q[:, 3])


def _boxes(centers, half_sizes, quaternions) -> np.ndarray:
    c = np.asarray(centers, dtype=float).reshape(-1, 3)
    h = np.asarray(half_sizes, dtype=float).reshape(-1, 3)
    return np.column_stack([c[:, 0], c[:, 1], _yaw(quaternions), 2 * h[:, 0], 2 * h[:, 1]]) if len(c) else np.zeros((0, 5))


def _rgb(packed) -> np.ndarray:
    v = np.asarray(packed if packed is not None else [], dtype=np.uint32)
    return np.column_stack([(v >> 24) & 255, (v >> 16) & 255, (v >> 8) & 255]).astype(np.uint8).reshape(-1, 3)


def read_recording(path: str | Path) -> tuple[MapLayer, list[Frame]]:
    """The map and every step's frame of a recording written by `caad-sim run --rerun`."""
    import rerun as rr

    from caad_sim.viz.replay import check_recording

    path = check_recording(Path(path), full=True)
    static: dict[str, dict] = {}
    rows: dict[str, dict[int, dict]] = {"/world/ego": {}, "/world/agents": {}, "/world/plan/temporal": {}}
    events: dict[int, list[str]] = {}
    for chunk in rr.chunk.RrdReader(path).stream().to_chunks():
        entity, batch = chunk.entity_path, chunk.to_record_batch()
        cols = {f.name: batch.column(f.name).to_pylist() for f in batch.schema if ":" in f.name}
        if chunk.is_static:
            static.setdefault(entity, {}).update({k: v[0] for k, v in cols.items() if v and v[0] is not None})
        elif entity in rows:
            for i, s in enumerate(batch.column("step").to_pylist()):
                rows[entity][int(s)] = {k: v[i] for k, v in cols.items()}
        elif entity == "/events":
            for s, level, text in zip(batch.column("step").to_pylist(), cols["TextLog:level"], cols["TextLog:text"]):
                level, text = (x[0] if isinstance(x, list) and x else x for x in (level, text))
                if level == "WARN" and not str(text).startswith("[min_speed_infractions]"):
                    events.setdefault(int(s), []).append(str(text))
    strips = lambda e: [np.asarray(s, dtype=float)[:, :2] for s in static.get(e, {}).get("LineStrips3D:strips") or []]  # noqa: E731
    lanes = strips("/world/map/lanes")
    lane_rgb: list[tuple[int, int, int]] = [(int(rgb[0]), int(rgb[1]), int(rgb[2])) for rgb in _rgb(static.get("/world/map/lanes", {}).get("LineStrips3D:colors"))]
    route = strips("/world/map/route")
    layer = MapLayer(strips("/world/map/drivable"), lanes,
                     lane_rgb if len(lane_rgb) == len(lanes) else [LANE_COLOURS["driving"]] * len(lanes),
                     strips("/world/map/stop_lines"), route[0] if route else np.zeros((0, 2)))
    frames, plan = [], None
    for s in sorted(rows["/world/ego"]):
        e, a = rows["/world/ego"][s], rows["/world/agents"].get(s, {})
        got = rows["/world/plan/temporal"].get(s)
        if got and got.get("LineStrips3D:strips"):
            plan = np.asarray(got["LineStrips3D:strips"][0], dtype=float)[:, :2]
        boxes = _boxes(a.get("Boxes3D:centers") or [], a.get("Boxes3D:half_sizes") or [], a.get("Boxes3D:quaternions") or [])
        colours = _rgb(a.get("Boxes3D:colors"))
        if len(colours) != len(boxes):
            colours = np.tile(np.array(KIND_COLOURS["car"], dtype=np.uint8), (len(boxes), 1))
        ids = [str(i) for i in (a.get("Boxes3D:labels") or [])]
        frames.append(Frame(s, _boxes(e["Boxes3D:centers"], e["Boxes3D:half_sizes"], e["Boxes3D:quaternions"]),
                            boxes, colours, plan, events.get(s, []), ids if len(ids) == len(boxes) else []))
    return layer, frames


# --- drawing -------------------------------------------------------------------------------------

def _corners(boxes: np.ndarray) -> np.ndarray:
    """(N, 4, 2) corners of oriented boxes."""
    x, y, yaw, length, width = (boxes[:, i] for i in range(5))
    c, s = np.cos(yaw), np.sin(yaw)
    local = np.array([[0.5, 0.5], [0.5, -0.5], [-0.5, -0.5], [-0.5, 0.5]])
    lx, ly = local[None, :, 0] * length[:, None], local[None, :, 1] * width[:, None]
    return np.stack([x[:, None] + lx * c[:, None] - ly * s[:, None], y[:, None] + lx * s[:, None] + ly * c[:, None]], axis=-1)


class FrameRenderer:
    """One matplotlib figure kept open: the map is drawn once, each frame moves the boxes, the plan
    and the window. `render` returns (height, width, 3) uint8."""

    def __init__(self, layer: MapLayer, size: tuple[int, int] = (640, 640), half_view: float = FRAME_HALF_SIZE,
                 title: str = ""):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.collections import LineCollection, PolyCollection
        from matplotlib.figure import Figure

        self.size, self.half, self.title = size, half_view, title
        dpi = 100
        self.fig = Figure(figsize=(size[0] / dpi, size[1] / dpi), dpi=dpi, facecolor="#2b2b2b")
        self.canvas = FigureCanvasAgg(self.fig)
        ax = self.ax = self.fig.add_axes((0, 0, 1, 1))
        ax.set_facecolor("#2b2b2b")
        ax.set_axis_off()
        ax.set_aspect("equal")
        rgb = lambda c: tuple(v / 255 for v in c)  # noqa: E731
        ax.add_collection(LineCollection(layer.rings, colors="#8a8a8a", linewidths=1.2, zorder=1))
        ax.add_collection(LineCollection(layer.lanes, colors=[rgb(c) for c in layer.lane_colours], linewidths=0.6,
                                         linestyles=(0, (4, 4)), zorder=1))
        if layer.stop_lines:
            ax.add_collection(LineCollection(layer.stop_lines, colors="white", linewidths=2.5, zorder=2))
        if len(layer.route):
            ax.plot(layer.route[:, 0], layer.route[:, 1], color=rgb((60, 160, 90)), lw=5, alpha=0.35, zorder=2)
        self.agents = PolyCollection([], edgecolors="black", linewidths=0.4, zorder=4)
        self.ego = PolyCollection([], facecolors=[rgb(KIND_COLOURS["ego"])], edgecolors="white", linewidths=0.8, zorder=6)
        ax.add_collection(self.agents)
        ax.add_collection(self.ego)
        (self.plan,) = ax.plot([], [], color=rgb(TEMPORAL_RED), lw=2.0, zorder=5)
        self.text = ax.text(0.015, 0.985, "", transform=ax.transAxes, va="top", ha="left", color="white",
                            fontsize=8, family="monospace", zorder=9)
        self.note = ax.text(0.015, 0.015, "", transform=ax.transAxes, va="bottom", ha="left", color="#ffb347",
                            fontsize=8, family="monospace", zorder=9)

    def render(self, frame: Frame, note: str = "") -> np.ndarray:
        self.agents.set_verts(list(_corners(frame.agents)))
        self.agents.set_facecolor(frame.colours.astype(float) / 255 if len(frame.colours) else [])
        self.ego.set_verts(list(_corners(frame.ego)))
        if frame.plan is not None:
            self.plan.set_data(frame.plan[:, 0], frame.plan[:, 1])
        else:
            self.plan.set_data([], [])
        x, y = frame.ego[0, 0], frame.ego[0, 1]
        w, h = self.size
        hx, hy = (self.half * w / h, self.half) if w >= h else (self.half, self.half * h / w)
        self.ax.set_xlim(x - hx, x + hx)
        self.ax.set_ylim(y - hy, y + hy)
        self.text.set_text(f"{self.title}\nt = {frame.step * STEP_S:5.1f} s  step {frame.step}".strip())
        self.note.set_text(note or "\n".join(m[:70] for m in frame.events[:3]))
        self.canvas.draw()
        return np.asarray(self.canvas.buffer_rgba())[:, :, :3].copy()


def render_png(layer: MapLayer, frame: Frame, png: str | Path, size=(640, 640), title: str = "", note: str = "") -> Path:
    from PIL import Image

    from caad_sim.atomic import replacing

    png = Path(png)
    png.parent.mkdir(parents=True, exist_ok=True)
    with replacing(png) as tmp:
        Image.fromarray(FrameRenderer(layer, size, title=title).render(frame, note)).save(tmp, format="PNG")
    return png


def write_video(layer: MapLayer, frames: list[Frame], out: str | Path, fps: int = 10, every: int = 1,
                size=(640, 640), title: str = "", progress: bool = True) -> Path:
    """An H.264 MP4 of the frames (every `every`-th step, at `fps`; 10 fps with every=1 is real
    time), encoded by the ffmpeg that imageio-ffmpeg ships."""
    import imageio_ffmpeg

    from caad_sim import logs
    from caad_sim.atomic import replacing

    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    renderer = FrameRenderer(layer, size, title=title)
    picked = frames[::max(1, every)]
    notes: list[str] = []
    with replacing(out) as tmp:  # a killed encoder leaves no half video under the name
        writer = imageio_ffmpeg.write_frames(tmp, size, fps=fps, codec="libx264", pix_fmt_out="yuv420p",
                                             macro_block_size=16, ffmpeg_log_level="error",
                                             output_params=["-f", "mp4"])
        writer.send(None)
        try:
            with logs.progress(progress, total=len(picked), unit="frame", desc=out.name) as bar:
                for f in _with_events(frames, every):
                    notes = (notes + f.events)[-3:]  # an infraction stays on screen while the next ones come
                    writer.send(renderer.render(f, "\n".join(m[:70] for m in notes)))
                    if bar:
                        bar.update(1)
        finally:
            writer.close()
    return out


def _with_events(frames: list[Frame], every: int) -> Iterator[Frame]:
    """Every `every`-th frame, each carrying the infractions of the steps skipped before it."""
    pending: list[str] = []
    for i, f in enumerate(frames):
        pending += f.events
        if i % max(1, every) == 0:
            yield Frame(f.step, f.ego, f.agents, f.colours, f.plan, pending, f.ids)
            pending = []
