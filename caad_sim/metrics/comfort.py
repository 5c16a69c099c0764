"""Bench2Drive's Driving Smoothness ("Comfortness"), from the per-step metric_info frames.

`faithful` reproduces tools/efficiency_smoothness_benchmark.py as it runs: yaw rate read in deg/s
against rad/s bounds and "yaw acceleration" equal to the smoothed yaw rate, 20-frame chunks.
`corrected` uses rad/s, a real derivative for yaw acceleration and 1 s chunks (what the 20-frame
chunks mean at Bench2Drive's 20 Hz). Both use dt = 0.1 s, our true frame spacing.
"""

from __future__ import annotations

import numpy as np
from scipy.signal import savgol_filter

DT = 0.1
BOUNDS = {
    "min_lon_accel": -4.05, "max_lon_accel": 2.40, "max_abs_lat_accel": 4.89, "max_abs_mag_jerk": 8.37,
    "max_abs_lon_jerk": 4.13, "max_abs_yaw_accel": 1.93, "max_abs_yaw_rate": 0.95,
}


def _sg(x, window, deriv=0):
    if len(x) < 3:
        return np.gradient(x, DT) if deriv and len(x) > 1 else (np.zeros_like(x) if deriv else x)
    w = min(window, len(x))
    if w % 2 == 0:
        w -= 1
    return savgol_filter(x, w, min(2, w - 1), deriv=deriv, delta=DT)


def chunk_is_comfortable(frames: list[dict], corrected: bool) -> bool:
    acc = np.array([f["acceleration"][:2] for f in frames])
    fwd = np.array([f["forward_vector"][:2] for f in frames])
    right = np.array([f["right_vector"][:2] for f in frames])
    yaw_rate = np.array([f["angular_velocity"][2] for f in frames], dtype=float)
    if corrected:
        yaw_rate = np.deg2rad(yaw_rate)
    window = 7
    lon = _sg(np.einsum("ij,ij->i", acc, fwd), window)
    lat = _sg(np.einsum("ij,ij->i", acc, right), window)
    mag = _sg(np.linalg.norm(acc, axis=1), window)
    lon_jerk = _sg(lon, window, deriv=1)
    mag_jerk = _sg(mag, window, deriv=1)
    yaw_rate_s = _sg(np.unwrap(yaw_rate), window)
    yaw_acc = _sg(yaw_rate_s, window, deriv=1) if corrected else _sg(yaw_rate_s, window)
    b = BOUNDS
    return bool(
        np.all((lon > b["min_lon_accel"]) & (lon < b["max_lon_accel"]))
        and np.all(np.abs(lat) < b["max_abs_lat_accel"])
        and np.all(np.abs(mag_jerk) < b["max_abs_mag_jerk"])
        and np.all(np.abs(lon_jerk) < b["max_abs_lon_jerk"])
        and np.all(np.abs(yaw_acc) < b["max_abs_yaw_accel"])
        and np.all(np.abs(yaw_rate_s) < b["max_abs_yaw_rate"])
    )


def route_smoothness(metric_info: dict, corrected: bool = False) -> float:
    """Fraction of consecutive chunks (last partial one dropped) that pass every bound."""
    frames = list(metric_info.values())
    per = 10 if corrected else 20
    if len(frames) <= per:
        return float(chunk_is_comfortable(frames, corrected)) if frames else 0.0
    n = len(frames) // per
    return float(np.mean([chunk_is_comfortable(frames[k * per:(k + 1) * per], corrected) for k in range(n)]))
