"""Static top-down pictures of an episode for reports and docs (matplotlib): the drivable area, the
lane centrelines, the ego's path, every scenario actor's path, the background traffic faintly, and
numbered markers where the scenario's events happened."""

from __future__ import annotations

from collections import defaultdict

import numpy as np

from caad_sim.core.observer import EpisodeObserver

ROLE_STYLE = {"scenario": ("#d62728", 1.8), "flow": ("#9467bd", 1.0), "parked": ("#7f7f7f", 1.2),
              "background": ("#9ecae1", 0.7)}


class TrackRecorder(EpisodeObserver):
    """Collects what a picture needs while an episode runs."""

    def on_reset(self, entry, map_data, route, scene):
        self.entry, self.map, self.route = entry, map_data, route
        self.ego: list[tuple[float, float]] = []
        self.tracks: dict[str, list] = defaultdict(list)
        self.roles: dict[str, str] = {}
        self.kinds: dict[str, str] = {}
        self.marks: list[tuple[int, float, float, str]] = []

    def on_step(self, scene, plan, events, completion, penalty):
        ego = scene.ego
        self.ego.append((ego.x, ego.y))
        a = scene.agents
        for i, aid in enumerate(a.ids):
            self.tracks[aid].append((a.x[i], a.y[i], a.yaw[i], a.length[i], a.width[i]))
            self.roles[aid], self.kinds[aid] = str(a.role[i]), str(a.kind[i])
        for msg in scene.scenario_events:
            self.marks.append((scene.step, ego.x, ego.y, msg))
        for e in events:
            if e.key != "min_speed_infractions":
                self.marks.append((scene.step, e.x or ego.x, e.y or ego.y, f"{e.key}: {e.message[:60]}"))


def _box(ax, x, y, yaw, length, width, **kw):
    from matplotlib.patches import Polygon

    c, s = np.cos(yaw), np.sin(yaw)
    corners = np.array([[length / 2, width / 2], [length / 2, -width / 2], [-length / 2, -width / 2], [-length / 2, width / 2]])
    pts = corners @ np.array([[c, s], [-s, c]]) + [x, y]
    ax.add_patch(Polygon(pts, closed=True, **kw))


def draw(rec: TrackRecorder, path, title: str | None = None, margin: float = 25.0) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ego = np.array(rec.ego)
    lo = np.minimum(ego.min(axis=0), rec.route.points.min(axis=0)) - margin
    hi = np.maximum(ego.max(axis=0), rec.route.points.max(axis=0)) + margin
    span = hi - lo
    n_notes = min(len(rec.marks), 9)
    height = float(np.clip(8.0 * span[1] / span[0], 2.2, 7.0)) + 0.6 + 0.16 * n_notes
    fig, ax = plt.subplots(figsize=(8.5, height), dpi=110)
    area = rec.map.drivable_area
    for poly in getattr(area, "geoms", [area]):
        ax.fill(*poly.exterior.xy, color="#e6e6e6", zorder=0)
        for hole in poly.interiors:
            ax.fill(*hole.xy, color="white", zorder=0)
    for lane in rec.map.lanes.values():
        style = "-" if lane.kind == "driving" else ":"
        ax.plot(lane.centreline[:, 0], lane.centreline[:, 1], style, color="#bdbdbd", lw=0.6, zorder=1)
    for sl in rec.map.stop_lines:
        n = np.array([-np.sin(sl.heading), np.cos(sl.heading)]) * sl.width / 2
        ax.plot(*np.array([sl.position - n, sl.position + n]).T, color="black", lw=2, zorder=2)
    ax.plot(rec.route.points[:, 0], rec.route.points[:, 1], color="#2ca02c", lw=6, alpha=0.15, zorder=2,
            label="route")
    for aid, tr in rec.tracks.items():
        role = rec.roles[aid]
        colour, lw = ROLE_STYLE.get(role, ROLE_STYLE["background"])
        track = np.array(tr)
        moved = np.ptp(track[:, 0]) + np.ptp(track[:, 1]) > 1.0
        if moved:
            ax.plot(track[:, 0], track[:, 1], color=colour, lw=lw, alpha=0.9 if role != "background" else 0.5, zorder=3)
        if role not in ("background", "flow"):  # a flow's cars are many: their tracks say enough
            _box(ax, *track[0], facecolor=colour, edgecolor="black", lw=0.5, alpha=0.8, zorder=4)
    ax.plot(ego[:, 0], ego[:, 1], color="#1f77b4", lw=2.2, zorder=5, label="ego path")
    ax.plot(*ego[0], "o", color="#1f77b4", ms=7, zorder=6)
    for k, (_, x, y, _) in enumerate(rec.marks[:9], start=1):
        ax.plot(x, y, "*", color="#ff7f0e", ms=13, mec="black", mew=0.6, zorder=7)
        ax.annotate(str(k), (x, y), xytext=(4, 4), textcoords="offset points", fontsize=8, weight="bold", zorder=8)
    notes = "\n".join(f"{k}. t={step / 10:.1f} s  {msg}" for k, (step, _, _, msg) in enumerate(rec.marks[:9], start=1))
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.plot([], [], color=ROLE_STYLE["scenario"][0], label="scenario actors")
    if "flow" in rec.roles.values():
        ax.plot([], [], color=ROLE_STYLE["flow"][0], label="actor flow (blind)")
    ax.plot([], [], color=ROLE_STYLE["background"][0], label="background traffic")
    ax.legend(loc="upper right", fontsize=7, ncols=2)
    ax.set_title(title or f"route {rec.entry.id}: {rec.entry.scenario_type}", fontsize=10)
    fig.tight_layout(rect=(0, 0.16 * n_notes / height + 0.02, 1, 1))
    if notes:
        fig.text(0.01, 0.01, notes, fontsize=6.5, va="bottom", family="monospace")
    fig.savefig(path)
    plt.close(fig)
