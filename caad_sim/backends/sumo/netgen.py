"""RoadLayout -> plain XML (nodes, edges, connections) -> netconvert, cached by content hash."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

from caad_sim.paths import cache_dir
from caad_sim.scenario.netcache import converted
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


def build_network(layout: RoadLayout) -> Path:
    """The .net.xml for a layout: a CARLA town's converted net as it is, else the template's
    plain XML converted (both from the cache when the same inputs were converted before)."""
    if layout.net_file:
        return Path(layout.net_file)
    files = plain_xml(layout)
    return converted(layout.template, {f"{k}.xml": files[k].encode() for k in ("nod", "edg", "con")}, NETCONVERT_OPTIONS,
                     lambda p: ["-n", str(p["nod.xml"]), "-e", str(p["edg.xml"]), "-x", str(p["con.xml"])],
                     f"a {layout.template} road")
