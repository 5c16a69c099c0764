"""The Intelligent Driver Model, vectorised (PDM-Closed's parameters, research pdms_caad A')."""

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class IDMParams:
    min_gap: float = 1.0  # m
    headway: float = 1.5  # s
    accel: float = 1.5  # m/s^2
    decel: float = 3.0  # m/s^2
    exponent: float = 10.0


def idm_accel(v, v0, gap, dv, p: IDMParams = IDMParams()):
    """IDM acceleration for speed v, desired speed v0, bumper gap, approach rate dv = v - v_lead."""
    v = np.asarray(v, dtype=float)
    s_star = p.min_gap + v * p.headway + v * dv / (2.0 * np.sqrt(p.accel * p.decel))
    gap = np.maximum(np.asarray(gap, dtype=float), p.min_gap)
    free = 1.0 - (v / np.maximum(v0, 0.1)) ** p.exponent
    a = p.accel * (free - (np.maximum(s_star, 0.0) / gap) ** 2)
    return np.minimum(np.maximum(a, -p.decel * 3.0), p.accel)


def idm_accel_scalar(v: float, v0: float, gap: float, dv: float, p: IDMParams = IDMParams()) -> float:
    """idm_accel of one sample, on Python floats, for a loop that calls it once per sample: the same
    operations in the same order, so the same number to the last bit as idm_accel on that one
    sample (tests/test_vehicle.py), at a fifth of the cost."""
    s_star = p.min_gap + v * p.headway + v * dv / (2.0 * math.sqrt(p.accel * p.decel))
    gap = max(gap, p.min_gap)
    free = 1.0 - (v / max(v0, 0.1)) ** p.exponent
    a = p.accel * (free - (max(s_star, 0.0) / gap) ** 2)
    return min(max(a, -p.decel * 3.0), p.accel)
