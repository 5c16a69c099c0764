"""The training data: one Parquet file per route, one row per sampled step, every array a
fixed-size float32/int list column whose shape the schema's metadata records; a manifest.json
with the files' hashes, the collection settings and the caad-sim version."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from caad_sim.atomic import MANIFEST, file_hash, replacing
from caad_sim.core.errors import SpecError

DATA_VERSION = 1
LABEL_FIELDS = ("gt_temporal", "gt_spatial", "agent_future", "agent_future_mask", "ego_future", "ego_future_mask")


def write_table(rows: dict[str, np.ndarray], path: Path, meta: dict) -> None:
    """rows: name -> array (N, ...). Written atomically (a killed collection leaves no half file)."""
    arrays, fields, shapes = [], [], {}
    for name, a in rows.items():
        a = np.ascontiguousarray(a)
        shapes[name] = list(a.shape[1:])
        if a.ndim == 1:
            arr = pa.array(a)
        else:
            arr = pa.FixedSizeListArray.from_arrays(pa.array(a.reshape(-1)), int(np.prod(a.shape[1:])))
        arrays.append(arr)
        fields.append(name)
    table = pa.Table.from_arrays(arrays, names=fields)
    table = table.replace_schema_metadata({"caad_sim": json.dumps({"shapes": shapes, **meta})})
    with replacing(path) as tmp:
        pq.write_table(table, tmp, compression="zstd")


def read_table(path: Path) -> dict[str, np.ndarray]:
    try:
        table = pq.read_table(path)
        meta = json.loads(table.schema.metadata[b"caad_sim"])
    except Exception as e:
        raise SpecError(path, "<file>", f"a Parquet file written by `caad-sim collect` ({type(e).__name__}: {e})") from None
    out = {}
    for name, shape in meta["shapes"].items():
        col = table.column(name).combine_chunks()
        values = (col.flatten() if shape else col).to_numpy(zero_copy_only=False)
        out[name] = np.asarray(values).reshape(len(table), *shape)
    return out


def read_manifest(folder) -> dict:
    path = Path(folder) / MANIFEST
    if not path.is_file():
        raise SpecError(path, "<file>", "a data folder written by `caad-sim collect` (manifest.json missing)")
    try:
        m = json.loads(path.read_text())
    except json.JSONDecodeError as e:
        raise SpecError(path, "<root>", f"a JSON object ({e})") from None
    if not isinstance(m, dict) or m.get("data_version") != DATA_VERSION:
        raise SpecError(path, "data_version", str(DATA_VERSION), m.get("data_version") if isinstance(m, dict) else m)
    return m


def load_dataset(folders) -> tuple[dict[str, np.ndarray], np.ndarray, str]:
    """Every route file of one or more data folders, concatenated: (columns, route id per row,
    data hash). A file whose hash differs from its manifest is refused. A route the expert itself
    drove and did not complete (stuck at the cap, say) is left out: it is a demonstration of
    failing, and a stuck one is a thousand rows of one label. A student's failures stay: that is
    what DAgger collects them for."""
    parts, routes, digest = [], [], hashlib.sha256()
    for folder in folders:
        m = read_manifest(folder)
        by_expert = not (m.get("settings") or {}).get("student")
        for rid, info in sorted(m["routes"].items()):
            if by_expert and info.get("status", "Completed") != "Completed":
                continue
            path = Path(folder) / info["file"]
            if not path.is_file() or file_hash(path) != info["sha256"]:
                raise SpecError(path, "sha256", f"the file the manifest lists ({info['sha256'][:12]}...)",
                                "missing" if not path.is_file() else "a changed file")
            digest.update(info["sha256"].encode())
            t = read_table(path)
            parts.append(t)
            routes.append(np.full(len(t["step"]), rid, dtype=object))
    if not parts:
        raise SpecError(folders[0], "routes", "at least one collected route")
    cols = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    return cols, np.concatenate(routes), digest.hexdigest()
