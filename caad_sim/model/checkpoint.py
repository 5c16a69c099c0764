"""The checkpoint format: a folder with model.safetensors (weights only) and config.json (format
version, model class and hyper-parameters, the Observation version, normalisation, provenance).

Loading never unpickles: safetensors is a JSON header plus raw buffers, and `torch.load` is not
used on user files. Every mismatch is one SpecError naming the file, before any route runs."""

from __future__ import annotations

import hashlib
import json
import struct
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from pydantic import Field

from caad_sim.atomic import write_text_atomic
from caad_sim.core.errors import SpecError
from caad_sim.core.observation import LAYOUT, V1, V2
from caad_sim.model.config import LAYOUT_1, LEGACY, ModelConfig
from caad_sim.model.features import NORM
from caad_sim.scenario.models import Strict
from caad_sim.scenario.validation import validated

FORMAT = "caad-sim-checkpoint"
# 2: the driving head, speed anchors, the robust joint loss and the collision re-score are in the
# config; 3: the Observation layout the model reads (`model.observation`)
FORMAT_VERSION = 3
READS = (1, 2, 3)
CONFIG, WEIGHTS = "config.json", "model.safetensors"
MODEL_CLASSES = ("CaADPlanner",)
MAX_HEADER = 16 * 1024 * 1024
MAX_WEIGHTS = 4 * 1024 ** 3  # a CaAD planner is a few MB; a file this big is not one
MAX_CONFIG = 16 * 1024 ** 2  # config.json is a few kB


if TYPE_CHECKING:  # a type checker sees strings; pydantic refuses any other value
    FormatName = str
    ModelClass = str
else:
    FormatName = Literal[FORMAT]
    ModelClass = Literal[MODEL_CLASSES]


class CheckpointConfig(Strict):
    format: FormatName
    format_version: int = Field(strict=True)
    model_class: ModelClass
    model: ModelConfig
    observation_version: str
    normalisation: dict[str, float]
    provenance: dict[str, Any] = {}


LIMITS = {CONFIG: (MAX_CONFIG, "a config file"), WEIGHTS: (MAX_WEIGHTS, "weights")}


def checked_size(path: Path) -> int:
    """The size of a checkpoint's file (config.json or the weights), refused above its limit before
    anything reads it."""
    limit, what = LIMITS[path.name]
    size = path.stat().st_size
    if size > limit:
        raise SpecError(path, "<file>", f"{what} of at most {limit >> 20} MiB", f"{size} bytes")
    return size


def _safetensors_header(path: Path) -> dict:
    """The header of a safetensors file, read by hand first so that a pickle, a zip (torch.save)
    or a truncated file is named as such rather than as a parser's message."""
    try:
        total = checked_size(path)
        with open(path, "rb") as f:  # the header only: the weights are read once, by load_file
            raw = f.read(8)
            if len(raw) == 8:
                raw += f.read(min(struct.unpack("<Q", raw)[0], MAX_HEADER))
    except OSError as e:
        raise SpecError(path, "<file>", f"a readable safetensors file ({e.strerror})") from None
    looks_pickled = raw[:2] == b"PK" or (raw[:1] == b"\x80" and raw[1:2] in (b"\x02", b"\x03", b"\x04", b"\x05"))
    pickled = SpecError(path, "<file>", "a safetensors file (this is a pickle or torch.save archive; caad-sim never "
                        "unpickles: convert it with safetensors.torch.save_file)")
    if len(raw) < 8:
        raise SpecError(path, "<header>", "a safetensors file (8-byte header length missing: truncated?)")
    (n,) = struct.unpack("<Q", raw[:8])
    if n > MAX_HEADER or 8 + n > len(raw) or 8 + n > total:
        if looks_pickled:
            raise pickled
        raise SpecError(path, "<header>", f"a safetensors header of at most {min(total, 8 + MAX_HEADER) - 8} bytes "
                        "(truncated or not a safetensors file)", n)
    try:
        header = json.loads(raw[8 : 8 + n])
    except (UnicodeDecodeError, json.JSONDecodeError):
        if looks_pickled:
            raise pickled from None
        raise SpecError(path, "<header>", "a JSON safetensors header (corrupt file)") from None
    if not isinstance(header, dict):
        raise SpecError(path, "<header>", "a JSON object")
    size = total - 8 - n
    for name, t in header.items():
        if name == "__metadata__":
            continue
        off = t.get("data_offsets") if isinstance(t, dict) else None
        if not (isinstance(off, list) and len(off) == 2 and 0 <= off[0] <= off[1] <= size):
            raise SpecError(path, name, f"data within the file's {size} bytes of tensor data (truncated?)", off)
    return header


def read_config(folder) -> CheckpointConfig:
    folder = Path(folder)
    if not folder.is_dir():
        raise SpecError(folder, "--checkpoint", f"a checkpoint folder with {CONFIG} and {WEIGHTS}")
    path = folder / CONFIG
    if not path.is_file():
        raise SpecError(path, "<file>", f"the checkpoint's {CONFIG} (missing)")
    checked_size(path)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise SpecError(path, "<root>", f"a JSON object ({e})") from None
    if not isinstance(doc, dict):
        raise SpecError(path, "<root>", "a JSON object", type(doc).__name__)
    if doc.get("format_version") not in READS:
        raise SpecError(path, "format_version", f"one of {list(READS)} (the format versions this caad-sim reads)",
                        doc.get("format_version"))
    if doc["format_version"] == 1 and isinstance(doc.get("model"), dict):  # drives as it was trained to
        m = doc["model"]
        doc = {**doc, "model": {**LEGACY, "drive": "joint" if m.get("joint", True) else "marginal", **m}}
    if doc["format_version"] in (1, 2) and isinstance(doc.get("model"), dict):
        doc = {**doc, "model": {**LAYOUT_1, **doc["model"]}}
    cfg = validated(CheckpointConfig, doc, path)
    if LAYOUT.get(cfg.observation_version) != cfg.model.observation:
        read = [v for v, layout in LAYOUT.items() if layout == cfg.model.observation]
        raise SpecError(path, "observation_version", f"one of {read}, the Observations of the layout this model reads "
                        f"(model.observation {cfg.model.observation})", cfg.observation_version)
    if cfg.normalisation != NORM:
        raise SpecError(path, "normalisation", f"the constants this model reads, {NORM}", cfg.normalisation)
    return cfg


def content_digest(folder) -> str:
    """sha256 of a checkpoint's config and weights (a missing file counts as empty): what
    identifies a checkpoint for --resume and for a worker's cache of traced models, not its path."""
    digest = hashlib.sha256()
    for name in (CONFIG, WEIGHTS):
        path = Path(folder) / name
        if not path.is_file():
            continue
        checked_size(path)  # refused before it is read: a run digests the checkpoint before it loads it
        with open(path, "rb") as f:  # in chunks: the weights are never all in memory for this
            while chunk := f.read(1 << 20):
                digest.update(chunk)
    return digest.hexdigest()


def load(folder, map_location: str = "cpu"):
    """(model in eval mode, CheckpointConfig) from a checkpoint folder; every tensor checked by name,
    shape and dtype against the model the config describes."""
    import torch
    from safetensors.torch import load_file

    from caad_sim.model.network import CaADPlanner

    cfg = read_config(folder)
    path = Path(folder) / WEIGHTS
    if not path.is_file():
        raise SpecError(path, "<file>", f"the checkpoint's {WEIGHTS} (missing)")
    header = _safetensors_header(path)
    model = CaADPlanner(cfg.model)
    want = model.state_dict()
    have = {k: v for k, v in header.items() if k != "__metadata__"}
    missing, extra = sorted(set(want) - set(have)), sorted(set(have) - set(want))
    if missing:
        raise SpecError(path, missing[0], f"the tensors of {cfg.model_class} with this config "
                        f"({len(missing)} missing)")
    if extra:
        raise SpecError(path, extra[0], f"only the tensors of {cfg.model_class} (an unexpected tensor)")
    for name, t in have.items():
        if list(t.get("shape", [])) != list(want[name].shape):
            raise SpecError(path, name, f"shape {list(want[name].shape)}", t.get("shape"))
        if t.get("dtype") != "F32":
            raise SpecError(path, name, "dtype F32", t.get("dtype"))
    try:
        state = load_file(str(path), device=map_location)
    except Exception as e:  # the header checks above catch what a user can do by accident
        raise SpecError(path, "<file>", f"a readable safetensors file ({e})") from None
    for name, v in state.items():
        if not torch.isfinite(v).all():
            raise SpecError(path, name, "finite weights (NaN or inf found)")
    model.load_state_dict(state)
    return model.eval(), cfg


@contextmanager
def held_out_folder(out):
    """`out` held for one trainer (a lock inside it) for the block, and refused when it already
    holds a checkpoint: two trainers on one --out would replace each other's weights."""
    from caad_sim.atomic import FolderLock

    out = Path(out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise SpecError(out, "--out", f"a folder caad-sim can create and write ({e.strerror})") from None
    with FolderLock(out / ".lock", "checkpoint folder"):
        if (out / CONFIG).exists():
            raise SpecError(out, "--out", "a folder without a checkpoint (this one holds one; nothing is overwritten)")
        yield out


def save(folder, model, provenance: dict) -> Path:
    """Write model.safetensors and config.json (nothing else) to `folder`."""
    from safetensors.torch import save_file

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    state = {k: v.detach().contiguous().float() for k, v in model.state_dict().items()}
    # one metadata key: safetensors keeps metadata in a hash map, so two keys come out in either order
    save_file(state, str(folder / WEIGHTS), metadata={"format": f"{FORMAT}/{FORMAT_VERSION}"})
    cfg = {"format": FORMAT, "format_version": FORMAT_VERSION, "model_class": type(model).__name__,
           "model": model.cfg.model_dump(), "observation_version": V2 if model.cfg.observation == 2 else V1,
           "normalisation": NORM, "provenance": provenance}
    write_text_atomic(folder / CONFIG, json.dumps(cfg, indent=2, sort_keys=True) + "\n")
    return folder

