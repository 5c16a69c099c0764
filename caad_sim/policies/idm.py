"""The Intelligent Driver Model, vectorised (PDM-Closed's parameters, research pdms_caad A')."""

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
