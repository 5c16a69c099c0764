"""Writes maps/carla/ from the shared reference: the public CARLA towns' OpenDRIVE files (gzipped,
as they are) and the geometry of the Bench2Drive routes laid in them, in CARLA's frame (a
maintainer tool: the product ships what it writes and never reads the shared folder).

    python tools/make_town_data.py ../shared/maps/carla ../shared/reference/bench2drive220_geometry.json
"""

from __future__ import annotations

import gzip
import json
import sys
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "maps" / "carla"


def main(maps: str, geometry: str) -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    towns = sorted(p.stem for p in Path(maps).glob("*.xodr"))
    for town in towns:
        data = (Path(maps) / f"{town}.xodr").read_bytes()
        # mtime 0: the same map gives the same bytes, so the package does not change on a rerun
        (OUT / f"{town}.xodr.gz").write_bytes(gzip.compress(data, compresslevel=9, mtime=0))
    routes = [r for r in json.loads(Path(geometry).read_text()) if r["town"] in towns]
    text = json.dumps({"frame": "CARLA (x forward east, y south: left-handed), metres",
                       "routes": {r["id"]: {k: r[k] for k in ("town", "type", "wps", "trigger", "params")}
                                  for r in routes}}, indent=None, separators=(",", ":"))
    (OUT / "routes.json.gz").write_bytes(gzip.compress(text.encode(), compresslevel=9, mtime=0))
    print(f"{len(towns)} towns, {len(routes)} routes -> {OUT}")


if __name__ == "__main__":
    main(*sys.argv[1:3])
