"""nuPlan's comfort bounds, one table for the three places that judge comfort: Bench2Drive's
Comfortness (metrics/comfort.py), NAVSIM's PDMS comfort term (metrics/pdms/comfort.py) and the
expert's comfort term (policies/expert/scoring.py). Strict: lo < value < hi at every step;
name -> (lo, hi) in m/s^2, m/s^3, rad/s and rad/s^2."""

COMFORT_BOUNDS = {
    "lon_accel": (-4.05, 2.40),
    "lat_accel": (-4.89, 4.89),
    "jerk": (-8.37, 8.37),
    "lon_jerk": (-4.13, 4.13),
    "yaw_rate": (-0.95, 0.95),
    "yaw_accel": (-1.93, 1.93),
}
