"""Where the shipped data folders live: inside the wheel (caad_sim/_data) or, in a source checkout,
at the repository root."""

from pathlib import Path

_PKG = Path(__file__).resolve().parent


def data_dir(kind: str) -> Path:
    """kind: scenarios | routes | policies."""
    for candidate in (_PKG / "_data" / kind, _PKG.parent / kind):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"caad-sim data folder '{kind}' is missing from the installation ({_PKG})")
