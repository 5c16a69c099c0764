"""netconvert's outputs, converted once per input and kept in the user's network cache, shared by
the road templates (backends/sumo/netgen.py) and the CARLA towns (scenario/towns.py)."""

from __future__ import annotations

import contextlib
import functools
import hashlib
import subprocess
import tempfile
import warnings
from collections.abc import Callable
from pathlib import Path

from caad_sim.atomic import write_bytes_atomic, write_text_atomic
from caad_sim.paths import cache_dir


def netconvert_binary() -> str:
    import sumolib

    return sumolib.checkBinary("netconvert")


def _digest_file(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _cached(out: Path) -> bool:
    """A cached network is used only when its bytes are the ones written (the sidecar's sha256):
    a truncated or edited file is converted again, not trusted."""
    try:
        return out.is_file() and out.with_suffix(".sha256").read_text().strip() == _digest_file(out)
    except OSError:
        return False


def converted(stem: str, inputs: dict[str, bytes], options: tuple[str, ...],
              arguments: Callable[[dict[str, Path]], list[str]], what: str) -> Path:
    """The .net.xml netconvert makes of `inputs` (file suffix -> bytes) with `options`, from the
    cache when the same bytes, options and SUMO version were converted before. `arguments` gives
    netconvert's input arguments for the files written; `what` names the road in an error."""
    import sumo

    key = hashlib.sha256()
    for data in inputs.values():  # in the caller's order: the digest names the file, so it must not change
        key.update(data)
    key.update(" ".join(options).encode())
    key.update(str(getattr(sumo, "__version__", "")).encode())
    out = cache_dir() / f"{stem}_{key.hexdigest()[:20]}.net.xml"
    if _cached(out):
        return out
    with tempfile.TemporaryDirectory(prefix="caad-net-") as tmp:
        paths = {}
        for suffix, data in inputs.items():
            paths[suffix] = Path(tmp) / f"net.{suffix}"
            paths[suffix].write_bytes(data)
        target = Path(tmp) / "net.net.xml"
        cmd = [netconvert_binary(), *arguments(paths), "-o", str(target), *options]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0 or not target.exists():
            raise RuntimeError(f"netconvert failed for {what}: {proc.stderr.strip()[-500:]}")
        # Atomic publish, the net before its digest: parallel workers never see a half-written file
        data = target.read_bytes()
        write_bytes_atomic(out, data)
        write_text_atomic(out.with_suffix(".sha256"), hashlib.sha256(data).hexdigest() + "\n")
    return out


NETS_KEPT = 16  # parsed networks a process keeps (a worker runs many routes on few networks)


@contextlib.contextmanager
def quiet_sumolib():
    """sumolib warns, when it first searches lanes by position, that the optional rtree is not
    installed; its brute-force search is fast enough for a route's few dozen points."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*rtree.*", category=UserWarning)
        yield


@functools.lru_cache(maxsize=NETS_KEPT)
def read_net(path: str):
    """A .net.xml as sumolib reads it, internal lanes included, once per process."""
    import sumolib

    with quiet_sumolib():
        return sumolib.net.readNet(path, withInternal=True)


def lane_kind(lane) -> str:
    """A sumolib lane's kind, from what it allows (a template's lanes and a town's, typemapped, alike)."""
    fn = lane.getEdge().getFunction()
    if fn in ("walkingarea", "crossing"):
        return "sidewalk"
    if lane.allows("passenger"):
        return "driving"
    if lane.allows("pedestrian") and not lane.allows("bicycle"):
        return "sidewalk"
    if lane.allows("bicycle"):
        return "bike"
    return "parking"
