"""Where the shipped data folders live: inside the wheel (caad_sim/_data) or, in a source checkout,
at the repository root."""

import os
from pathlib import Path

import platformdirs

_PKG = Path(__file__).resolve().parent


def data_dir(kind: str) -> Path:
    """kind: scenarios | routes | policies | maps."""
    for candidate in (_PKG / "_data" / kind, _PKG.parent / kind):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"caad-sim data folder '{kind}' is missing from the installation ({_PKG})")


def cache_dir() -> Path:
    """Where generated networks are kept: CAAD_SIM_CACHE, else the platform's user cache folder
    (~/.cache/caad-sim on Linux, honouring XDG_CACHE_HOME)."""
    root = os.environ.get("CAAD_SIM_CACHE") or platformdirs.user_cache_dir("caad-sim", appauthor=False)
    path = Path(root) / "nets"
    path.mkdir(parents=True, exist_ok=True)
    return path

