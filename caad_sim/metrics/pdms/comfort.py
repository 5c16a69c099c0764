"""nuPlan's comfort: the signals of a trajectory (Savitzky-Golay as nuPlan smooths them), the bounds
test of PDMS and the continuous comfort of CaAD's reward."""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy.signal import savgol_filter

from caad_sim.core.comfort import COMFORT_BOUNDS
from caad_sim.metrics.pdms.base import EgoTrajectories


@lru_cache(maxsize=32)
def _savgol_matrix(T: int, window: int, poly: int, deriv: int, dt: float) -> np.ndarray:
    """scipy's savgol_filter (edges fitted, mode 'interp') over T samples as the (T, T) linear map
    it is: one matrix product filters a whole batch."""
    return savgol_filter(np.eye(T), window_length=window, polyorder=poly, deriv=deriv, delta=dt, axis=0)


def comfort_signals(ego: EgoTrajectories, dt: float) -> dict[str, np.ndarray]:
    """NAVSIM v1.1's comfort signals (B, T): Savitzky-Golay fits as its pdm_comfort_metrics does
    (accelerations over the whole horizon, jerks from accelerations smoothed over 8 steps, yaw
    rate and acceleration over 5 steps), accelerations rounded to 8 decimals."""
    T = ego.shape[1]
    ay = ego.accel_lat if ego.accel_lat is not None else np.zeros(ego.shape)

    def smooth(x, window, poly=2):
        return np.round(x @ _savgol_matrix(T, min(window, T), poly, 0, dt).T, 8)

    def deriv(x, window, poly, order):
        return x @ _savgol_matrix(T, min(window, T), poly, order, dt).T

    heading = np.unwrap(ego.yaw, axis=-1)
    return {
        "lon_accel": smooth(ego.accel_lon, T),
        "lat_accel": smooth(ay, T),
        "jerk": deriv(smooth(np.hypot(ego.accel_lon, ay), 8), T, 2, 1),
        "lon_jerk": deriv(smooth(ego.accel_lon, 8), T, 2, 1),
        "yaw_rate": deriv(heading, 5, 2, 1),
        "yaw_accel": deriv(heading, 5, 3, 2),
    }


def comfortable(signals: dict[str, np.ndarray]) -> np.ndarray:
    """(B,) 1 where every signal keeps strictly within its bounds at every step."""
    ok = [((signals[k] > lo) & (signals[k] < hi)).all(axis=-1) for k, (lo, hi) in COMFORT_BOUNDS.items()]
    return np.all(ok, axis=0).astype(float)


def comfort_continuous(signals: dict[str, np.ndarray]) -> np.ndarray:
    """(B,) CaAD's comfort: min over the signals of exp(-Δ/α), Δ the largest excess over a bound and
    α that bound's magnitude (a signal at twice its bound scores e^-1)."""
    worst = np.zeros(next(iter(signals.values())).shape[0])
    for k, (lo, hi) in COMFORT_BOUNDS.items():
        x = signals[k]
        excess = np.maximum(np.maximum((x - hi) / abs(hi), (lo - x) / abs(lo)), 0.0).max(axis=-1)
        worst = np.maximum(worst, excess)
    return np.exp(-worst)
