"""`caad-sim replay`: open a results folder's recordings in the Rerun viewer (native or web, bound to
127.0.0.1), or render one frame headless to a PNG."""

from __future__ import annotations

import glob
import os
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

from caad_sim.core.errors import SpecError
from caad_sim.viz.recorder import APP_ID, NOTIFICATION_STRIP, blueprint, rrd_name

SUMMARY_RRD = "summary.rrd"  # the run recording: scores, abilities, per-route table

WEB_PORT, GRPC_PORT = 9090, 9876


def find_recordings(result_dir: str | Path, route: str | None = None, rep: int | None = None) -> list[Path]:
    """The recordings `caad-sim replay` opens: the run recording (summary.rrd) first when there is
    one and no route was named, then each route's, repetitions in order."""
    folder = Path(result_dir)
    if not folder.is_dir():
        raise SpecError(folder, "RESULT_DIR", "a results folder written by `caad-sim run ... --rerun`")
    if route is not None:
        paths = [folder / rrd_name(route, rep)] if rep is not None else sorted(
            folder.glob(f"{glob.escape(rrd_name(route, 0))[:-len('0.rrd')]}*.rrd"), key=_rep_of)
        paths = [p for p in paths if p.exists()]
        if not paths:
            from caad_sim.metrics.record import route_id_of

            have = ", ".join(sorted({route_id_of(p.name) for p in folder.glob("RouteScenario_*.rrd")})) or "none"
            raise SpecError(folder, "--route", f"a route with a recording (have: {have})",
                            route if rep is None else f"{route} rep {rep}")
        return [check_recording(p) for p in paths]
    paths = sorted(folder.glob("RouteScenario_*_rep*.rrd"), key=lambda p: (p.name[:p.name.rfind("_rep")], _rep_of(p)))
    if not paths:
        raise SpecError(folder, "RESULT_DIR", "a folder holding RouteScenario_<id>_rep<k>.rrd files "
                        "(run with --rerun to write them)")
    summary = folder / SUMMARY_RRD
    return ([check_recording(summary)] if summary.exists() else []) + [check_recording(p) for p in paths]


def _rep_of(path: Path) -> int:
    tail = path.stem[path.stem.rfind("_rep") + 4:]
    return int(tail) if tail.isdigit() else -1


VULKAN_HINT = "headless rendering needs a Vulkan driver: apt-get install mesa-vulkan-drivers libvulkan1"


def vulkan_driver() -> str | None:
    """The first Vulkan driver manifest (ICD) the loader would find, or None. Linux only: macOS and
    Windows render through Metal and DirectX."""
    if not sys.platform.startswith("linux"):
        return "native"
    import ctypes.util

    if not ctypes.util.find_library("vulkan"):
        return None
    listed = [f for var in ("VK_DRIVER_FILES", "VK_ICD_FILENAMES") for f in os.environ.get(var, "").split(os.pathsep) if f]
    data_dirs = [os.environ.get("XDG_DATA_HOME", str(Path.home() / ".local/share")),
                 *os.environ.get("XDG_DATA_DIRS", "/usr/local/share:/usr/share").split(os.pathsep), "/etc"]
    found = [f for f in listed if Path(f).is_file()]
    found += [str(p) for d in data_dirs if d for p in sorted(Path(d, "vulkan", "icd.d").glob("*.json"))]
    return found[0] if found else None


RRD_MAGIC = b"RRF2"


def check_recording(path: Path, full: bool = False) -> Path:
    """Refuse an empty, foreign or (with `full`, read to the end) damaged .rrd file in one line."""
    expected = "a complete Rerun recording written by `caad-sim run --rerun`"
    try:
        with open(path, "rb") as f:
            head = f.read(4)
    except OSError as e:
        raise SpecError(path, "<file>", f"{expected} ({e.strerror})") from None
    if head != RRD_MAGIC:
        raise SpecError(path, "<file>", f"{expected} (it is {'empty' if not head else 'not an .rrd file'})")
    if full:
        import warnings

        import rerun as rr

        try:
            with warnings.catch_warnings():  # a cut file also warns of a missing footer: one line is ours to say
                warnings.simplefilter("ignore")
                for _ in rr.chunk.RrdReader(path).stream().to_chunks():
                    pass
        except Exception as e:
            raise SpecError(path, "<file>", f"{expected} (it is damaged or cut short: {str(e)[:120]})") from None
    return path


def viewer_binary() -> str:
    """The viewer shipped inside the rerun-sdk wheel (called directly: killing the `rerun` Python
    wrapper would orphan it)."""
    import rerun_cli

    exe = Path(rerun_cli.__file__).parent / ("rerun.exe" if sys.platform.startswith("win") else "rerun")
    if not exe.exists():
        raise SpecError(exe, "rerun-sdk", "the rerun-sdk wheel with its bundled viewer (pip install rerun-sdk==0.41.0)")
    return str(exe)


def open_viewer(paths: list[Path], web: bool = False) -> int:
    exe = viewer_binary()
    if web:
        print(f"caad-sim: web viewer on http://127.0.0.1:{WEB_PORT} (Ctrl-C to stop)", file=sys.stderr)
        args = [exe, "--web-viewer", "--bind", "127.0.0.1", "--web-viewer-port", str(WEB_PORT),
                "--port", str(GRPC_PORT), *map(str, paths)]
    else:
        if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            raise SpecError("replay", "display", "a graphical session (DISPLAY or WAYLAND_DISPLAY); "
                            "use --web for the browser viewer or --screenshot FILE.png")
        args = [exe, "--bind", "127.0.0.1", *map(str, paths)]
    from caad_sim.runner.pool import die_with_parent

    parent = os.getpid()  # the viewer goes when we go, SIGKILL included: it never serves on alone
    proc = subprocess.Popen(args, preexec_fn=(lambda: die_with_parent(parent, signal.SIGTERM)) if os.name == "posix" else None)
    previous = signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    try:
        return proc.wait()
    except KeyboardInterrupt:
        return 130
    finally:  # never leave the viewer (and its ports) behind us
        signal.signal(signal.SIGTERM, previous)
        if proc.poll() is None:
            proc.terminate()
            try:
                proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                proc.kill()


def event_steps(path: Path, level: str = "WARN") -> list[tuple[int, str]]:
    """(step, text) of the recording's event-log rows at `level` (WARN: infractions), in order."""
    import rerun as rr

    rows = []
    for chunk in rr.chunk.RrdReader(path).stream().filter(content="/events").to_chunks():
        if chunk.is_static:
            continue
        batch = chunk.to_record_batch()
        one = lambda v: v[0] if isinstance(v, list) and v else v  # noqa: E731
        for s, lv, text in zip(batch.column("step").to_pylist(), batch.column("TextLog:level").to_pylist(),
                               batch.column("TextLog:text").to_pylist()):
            if one(lv) == level:
                rows.append((int(s), str(one(text))))
    return sorted(rows)


def last_step(path: Path) -> int:
    import rerun as rr

    last = 0
    for chunk in rr.chunk.RrdReader(path).stream().filter(content="/world/ego").to_chunks():
        if not chunk.is_static:
            last = max(last, max(chunk.to_record_batch().column("step").to_pylist()))
    return int(last)


def _cut_at(path: Path, step: int, out: Path, width: int) -> None:
    """A copy of the recording up to `step`, with a blueprint whose time cursor follows the end:
    the viewer then shows that very step."""
    import pyarrow.compute as pc
    import rerun as rr

    def cut(chunk):
        if chunk.is_static or "step" not in chunk.timeline_names:
            return [chunk]
        batch = chunk.to_record_batch()
        batch = batch.filter(pc.less_equal(batch.column("step"), step))
        if not batch.num_rows:
            return []
        got = rr.chunk.Chunk.from_record_batch(batch)
        return got if isinstance(got, list) else [got]

    rec = rr.RecordingStream(APP_ID, recording_id=f"screenshot_{path.stem}", send_properties=False)
    rec.set_log_time_enabled(False)
    rec.save(str(out), default_blueprint=blueprint(screenshot_width=width))
    rec.send_chunks(c for chunk in rr.chunk.RrdReader(path).stream().to_chunks() for c in cut(chunk))
    rec.disconnect()


def _crop_strip(raw: Path, png: Path, logical_width: int) -> None:
    """Cut the notification strip off the right of a rendered frame (the viewer renders at its
    own pixel scale, 2x here)."""
    from PIL import Image

    with Image.open(raw) as img:
        keep = round(img.width * (logical_width - NOTIFICATION_STRIP) / logical_width)
        img.crop((0, 0, keep, img.height)).save(png)


def first_infraction_step(path: Path) -> int | None:
    """The step of the recording's first infraction other than a min-speed one, else of its first
    min-speed one, else None."""
    warn = event_steps(path)
    serious = [s for s, text in warn if not text.startswith("[min_speed_infractions]")]
    first = serious or [s for s, _ in warn]
    return first[0] if first else None


def pick_route_recording(paths: list[Path]) -> Path:
    """The recording a screenshot or video takes when no route was named: the first route run with
    an infraction other than a min-speed one, else with any infraction, else the first."""
    routes = [p for p in paths if p.name != SUMMARY_RRD]
    any_warning = None
    for p in routes:  # in folder order, reading each recording's event log until one decides
        texts = [text for _, text in event_steps(p)]
        if any(not t.startswith("[min_speed_infractions]") for t in texts):
            return p
        if texts and any_warning is None:
            any_warning = p
    return any_warning or routes[0]


def screenshot(path: Path, png: str | Path, step: int | None = None, size: str = "1280x720",
               renderer: str = "auto") -> int:
    """Render the recording at `step` (default: the first infraction other than a min-speed one,
    else the first min-speed one, else the last step) to `png`: with the Rerun viewer where a
    Vulkan driver exists, else (or with renderer="topdown") with the matplotlib top-down frame."""
    check_recording(path, full=True)
    if step is None:
        step = first_infraction_step(path)
        step = last_step(path) if step is None else step
    png = Path(png).resolve()
    width, height = _size(size)
    if renderer == "topdown" or (renderer == "auto" and vulkan_driver() is None):
        from caad_sim.viz.frames import read_recording, render_png

        layer, frames = read_recording(path)
        frame = min(frames, key=lambda f: abs(f.step - step))
        render_png(layer, frame, png, size=(width, height), title=path.stem)
        why = "" if renderer == "topdown" else " (no Vulkan driver: the top-down renderer drew it)"
        print(f"caad-sim: {png} ({path.name}, step {frame.step}){why}", file=sys.stderr)
        return 0
    if vulkan_driver() is None:  # the viewer would fail after seconds with a wgpu trace
        raise SpecError(png, "--screenshot", f"a machine that can render ({VULKAN_HINT}), or --renderer topdown")
    png.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="caad-sim-shot-") as tmp:
        cut, raw = Path(tmp) / "frame.rrd", Path(tmp) / "frame.png"
        _cut_at(path, step, cut, width)
        # fed on stdin: a file argument is loaded lazily and the frame would be taken before the data
        try:
            with open(cut, "rb") as f:
                proc = subprocess.run([viewer_binary(), "--headless", "--bind", "127.0.0.1", "--screenshot-to", str(raw), "--window-size",
                                       f"{width + NOTIFICATION_STRIP}x{height}", "-"],
                                      stdin=f, capture_output=True, text=True, timeout=SCREENSHOT_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            raise SpecError(png, "--screenshot", f"a frame rendered by the Rerun viewer within "
                            f"{SCREENSHOT_TIMEOUT_S} s (it hung; --renderer topdown draws without it)") from None
        if proc.returncode != 0 or not raw.exists():
            tail = (proc.stderr or proc.stdout).strip().splitlines()[-1:] or [""]
            hint = f" ({VULKAN_HINT})" \
                if "render context" in (proc.stderr + proc.stdout) or proc.returncode == 102 else ""
            raise SpecError(png, "--screenshot", f"a frame rendered by the Rerun viewer{hint}", tail[0][-200:])
        _crop_strip(raw, png, width + NOTIFICATION_STRIP)
    print(f"caad-sim: {png} ({path.name}, step {step})", file=sys.stderr)
    return 0


SCREENSHOT_TIMEOUT_S = 120


def _size(size: str) -> tuple[int, int]:
    try:
        width, height = (int(v) for v in size.lower().split("x"))
    except ValueError:
        raise SpecError("replay", "--size", "WIDTHxHEIGHT in pixels, e.g. 1280x720", size) from None
    if not (64 <= width <= 4096 and 64 <= height <= 4096):
        raise SpecError("replay", "--size", "a width and height from 64 to 4096 pixels", size)
    return width, height


def video(path: Path, out: str | Path, every: int = 1, fps: int = 10, size: str = "640x640", progress: bool = True) -> int:
    """An MP4 of the whole recording from the top-down renderer (every `every`-th step at `fps`)."""
    from caad_sim.viz.frames import read_recording, write_video

    out = Path(out).resolve()
    if out.suffix.lower() != ".mp4":
        raise SpecError(out, "--video", "a file name ending in .mp4", out.name)
    if every < 1 or not 1 <= fps <= 60:
        raise SpecError(out, "--every/--fps", "--every of 1 or more and --fps from 1 to 60", f"{every}/{fps}")
    width, height = _size(size)
    if width % 16 or height % 16:  # H.264 in yuv420p: ffmpeg would rescale silently
        raise SpecError(out, "--size", "a width and height that are multiples of 16 for a video", size)
    layer, frames = read_recording(path)
    write_video(layer, frames, out, fps=fps, every=every, size=(width, height), title=path.stem, progress=progress)
    seconds = len(frames[::every]) / fps
    print(f"caad-sim: {out} ({path.name}, {len(frames)} steps, {seconds:.1f} s of video)", file=sys.stderr)
    return 0
