"""Bench2Drive's Driving Smoothness ("Comfortness"), from the per-step metric_info frames.

`faithful` reproduces tools/efficiency_smoothness_benchmark.py as it runs: yaw rate read in deg/s
against rad/s bounds and "yaw acceleration" equal to the smoothed yaw rate, 20-frame chunks.
`corrected` uses rad/s, a real derivative for yaw acceleration and 1 s chunks (what the 20-frame
chunks mean at Bench2Drive's 20 Hz). Both use dt = 0.1 s, our true frame spacing.
"""

from __future__ import annotations

import numpy as np

from caad_sim import STEP_S
from caad_sim.core.comfort import COMFORT_BOUNDS

DT = STEP_S
_B = COMFORT_BOUNDS
BOUNDS = {  # under Bench2Drive's names
    "min_lon_accel": _B["lon_accel"][0], "max_lon_accel": _B["lon_accel"][1], "max_abs_lat_accel": _B["lat_accel"][1],
    "max_abs_mag_jerk": _B["jerk"][1], "max_abs_lon_jerk": _B["lon_jerk"][1], "max_abs_yaw_accel": _B["yaw_accel"][1],
    "max_abs_yaw_rate": _B["yaw_rate"][1],
}


def _sg(x, window, deriv=0):
    """Savitzky-Golay along the last axis (time), as Bench2Drive smooths each series."""
    m = x.shape[-1]
    if m < 3:
        return np.gradient(x, DT, axis=-1) if deriv and m > 1 else (np.zeros_like(x) if deriv else x)
    from scipy.signal import savgol_filter  # imported here: ~0.8 s, and only a run's summary needs it

    w = min(window, m)
    if w % 2 == 0:
        w -= 1
    return savgol_filter(x, w, min(2, w - 1), deriv=deriv, delta=DT, axis=-1)


def _series(frames: list[dict], corrected: bool) -> tuple[np.ndarray, ...]:
    """Longitudinal, lateral and magnitude of acceleration and the yaw rate, one value per frame."""
    acc = np.array([f["acceleration"][:2] for f in frames], dtype=float)
    fwd = np.array([f["forward_vector"][:2] for f in frames], dtype=float)
    right = np.array([f["right_vector"][:2] for f in frames], dtype=float)
    yaw_rate = np.array([f["angular_velocity"][2] for f in frames], dtype=float)
    if corrected:
        yaw_rate = np.deg2rad(yaw_rate)
    return (np.einsum("...j,...j->...", acc, fwd), np.einsum("...j,...j->...", acc, right),
            np.linalg.norm(acc, axis=-1), yaw_rate)


def comfortable(lon, lat, mag, yaw_rate, corrected: bool) -> np.ndarray:
    """Whether each chunk (a row; the last axis is time) passes every bound."""
    window = 7
    lon, lat, mag = _sg(lon, window), _sg(lat, window), _sg(mag, window)
    lon_jerk = _sg(lon, window, deriv=1)
    mag_jerk = _sg(mag, window, deriv=1)
    yaw_rate_s = _sg(np.unwrap(yaw_rate, axis=-1), window)
    yaw_acc = _sg(yaw_rate_s, window, deriv=1) if corrected else _sg(yaw_rate_s, window)
    b = BOUNDS
    ok = ((lon > b["min_lon_accel"]) & (lon < b["max_lon_accel"]) & (np.abs(lat) < b["max_abs_lat_accel"])
          & (np.abs(mag_jerk) < b["max_abs_mag_jerk"]) & (np.abs(lon_jerk) < b["max_abs_lon_jerk"])
          & (np.abs(yaw_acc) < b["max_abs_yaw_accel"]) & (np.abs(yaw_rate_s) < b["max_abs_yaw_rate"]))
    return np.all(ok, axis=-1)


def chunk_is_comfortable(frames: list[dict], corrected: bool) -> bool:
    lon, lat, mag, yaw_rate = _series(frames, corrected)
    return bool(comfortable(lon, lat, mag, yaw_rate, corrected))


def route_smoothness(metric_info: dict, corrected: bool = False) -> float:
    """Fraction of consecutive chunks (last partial one dropped) that pass every bound. The chunks
    are filtered together, one row each (savgol_filter along the last axis)."""
    frames = list(metric_info.values())
    per = 10 if corrected else 20
    if len(frames) <= per:
        return float(chunk_is_comfortable(frames, corrected)) if frames else 0.0
    n = len(frames) // per
    lon, lat, mag, yaw_rate = (x.reshape(n, per) for x in _series(frames[:n * per], corrected))
    return float(np.mean(comfortable(lon, lat, mag, yaw_rate, corrected)))
