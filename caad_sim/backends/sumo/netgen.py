"""RoadLayout -> plain XML (nodes, edges, connections) -> netconvert, cached by content hash."""

from __future__ import annotations

import hashlib
import os
import subprocess
import tempfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

import platformdirs

from caad_sim.atomic import write_bytes_atomic, write_text_atomic
from caad_sim.scenario.roads import RoadLayout

NETCONVERT_OPTIONS = (
    "--no-turnarounds", "true",
    "--offset.disable-normalization", "true",  # keep our coordinates: the ego's frame math relies on them
    "--junctions.corner-detail", "5",
    "--default.junctions.radius", "8",  # town-like kerb radii: SUMO's 4 m corners are too tight for a car
    # CARLA's light groups: one approach green at a time, 10 s green, 3 s yellow, 2 s all red
    "--tls.layout", "incoming",
    "--tls.green.time", "10",
    "--tls.yellow.time", "3",
    "--tls.allred.time", "2",
    "--no-warnings", "true",
)


def cache_dir() -> Path:
    """Where generated networks are kept: CAAD_SIM_CACHE, else the platform's user cache folder
    (~/.cache/caad-sim on Linux, honouring XDG_CACHE_HOME)."""
    root = os.environ.get("CAAD_SIM_CACHE") or platformdirs.user_cache_dir("caad-sim", appauthor=False)
    path = Path(root) / "nets"
    path.mkdir(parents=True, exist_ok=True)
    return path


def check_cache_dir() -> Path:
    """The network cache, made and written once in the main process before any route: an unusable
    one is the environment's fault, bad input here, not a crash charged to every route."""
    from caad_sim.core.errors import SpecError

    var = "CAAD_SIM_CACHE" if os.environ.get("CAAD_SIM_CACHE") else "XDG_CACHE_HOME (the network cache)"
    try:
        path = cache_dir()
        fd, probe = tempfile.mkstemp(dir=path, prefix=".write-test.")
        os.close(fd)
        os.unlink(probe)
    except OSError as e:
        raise SpecError(var, "cache", f"a folder caad-sim can create and write ({e.strerror}: {e.filename})") from None
    return path


def _digest_file(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _cached(out: Path) -> bool:
    """A cached network is used only when its bytes are the ones written (the sidecar's sha256):
    a truncated or edited file is converted again, not trusted."""
    try:
        return out.is_file() and out.with_suffix(".sha256").read_text().strip() == _digest_file(out)
    except OSError:
        return False


def _fmt(v: float) -> str:
    return f"{float(v):.3f}"


def plain_xml(layout: RoadLayout) -> dict[str, str]:
    nodes = ["<nodes>"]
    for n in layout.nodes:
        nodes.append(f'  <node id="{n["id"]}" x="{_fmt(n["x"])}" y="{_fmt(n["y"])}" type="{n["type"]}"/>')
    nodes.append("</nodes>")
    edges = ["<edges>"]
    for e in layout.edges.values():
        shape = " ".join(f"{_fmt(x)},{_fmt(y)}" for x, y in e.shape)
        edges.append(f'  <edge id="{e.id}" from="{e.from_node}" to="{e.to_node}" priority="{e.priority}" '
                     f'numLanes="{len(e.lanes)}" speed="{_fmt(e.speed)}" shape="{shape}">')
        for i, lane in enumerate(e.lanes):
            allow = f" allow={quoteattr(lane.allow)}" if lane.allow else ""
            edges.append(f'    <lane index="{i}" width="{_fmt(lane.width)}"{allow}/>')
        edges.append("  </edge>")
    edges.append("</edges>")
    cons = ["<connections>"]
    for c in layout.connections:
        cons.append(f'  <connection from="{c["from"]}" to="{c["to"]}" fromLane="{c["fromLane"]}" toLane="{c["toLane"]}"/>')
    cons.append("</connections>")
    return {"nod": "\n".join(nodes) + "\n", "edg": "\n".join(edges) + "\n", "con": "\n".join(cons) + "\n"}


def netconvert_binary() -> str:
    import sumolib

    return sumolib.checkBinary("netconvert")


def build_network(layout: RoadLayout) -> Path:
    """The .net.xml for a layout, from the cache when the same inputs were converted before."""
    import sumo

    files = plain_xml(layout)
    key = hashlib.sha256()
    for k in ("nod", "edg", "con"):
        key.update(files[k].encode())
    key.update(" ".join(NETCONVERT_OPTIONS).encode())
    key.update(str(getattr(sumo, "__version__", "")).encode())
    digest = key.hexdigest()[:20]
    out = cache_dir() / f"{layout.template}_{digest}.net.xml"
    if _cached(out):
        return out
    with tempfile.TemporaryDirectory(prefix="caad-net-") as tmp:
        paths = {}
        for k, text in files.items():
            paths[k] = Path(tmp) / f"net.{k}.xml"
            paths[k].write_text(text)
        target = Path(tmp) / "net.net.xml"
        cmd = [netconvert_binary(), "-n", str(paths["nod"]), "-e", str(paths["edg"]), "-x", str(paths["con"]),
               "-o", str(target), *NETCONVERT_OPTIONS]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0 or not target.exists():
            raise RuntimeError(f"netconvert failed for a {layout.template} road: {proc.stderr.strip()[-500:]}")
        # Atomic publish, the net before its digest: parallel workers never see a half-written file
        data = target.read_bytes()
        write_bytes_atomic(out, data)
        write_text_atomic(out.with_suffix(".sha256"), hashlib.sha256(data).hexdigest() + "\n")
    return out
