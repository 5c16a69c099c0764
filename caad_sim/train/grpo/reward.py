"""CaAD's continuous reward on the rollouts: each row's map from its Observation, the rollouts and
futures upsampled to the scorer's 0.1 s, and a cache of the rows' maps."""

from __future__ import annotations

import numpy as np
import shapely

from caad_sim import EGO_LENGTH
from caad_sim.core.observation import LIGHT_STATES, STOP_KINDS
from caad_sim.core.types import LANE_KINDS
from caad_sim.metrics.criteria import RunningStop
from caad_sim.metrics.pdms import AgentFutures, EgoTrajectories, PDMMap, PDMParams, caad_reward, lane_polygon
from caad_sim.train.grpo.config import DT, LANE_WIDTH, ON_ROUTE_M, STATIC, STEPS_05
from caad_sim.vehicle.bicycle import BicycleState
from caad_sim.vehicle.tracker import track_trajectory

# ---------------------------------------------------------------------------------------------
# the reward of rollouts in an Observation's ego frame


def row_map(cols: dict, i: int) -> PDMMap:
    kinds = np.asarray(cols["map_kind"][i])
    polys, mask = np.asarray(cols["map_polylines"][i], dtype=float), np.asarray(cols["map_mask"][i], dtype=bool)
    route = np.asarray(cols["route"][i], dtype=float)[np.asarray(cols["route_mask"][i], dtype=bool)]
    route = np.vstack([[0.0, 0.0], route[1:]]) if len(route) > 1 else np.array([[0.0, 0.0], [2.0, 0.0]])
    route_line = shapely.LineString(route)
    lanes, on_route, areas = [], [], []
    for k in range(len(kinds)):
        pts = polys[k][mask[k]]
        if kinds[k] < 0 or len(pts) < 2:
            continue
        poly = lane_polygon(pts, LANE_WIDTH)
        if kinds[k] == LANE_KINDS.index("driving"):
            lanes.append(poly)
            near = shapely.distance(route_line, shapely.points(pts)) < ON_ROUTE_M
            on_route.append(bool(near.mean() >= 0.5))
        if kinds[k] in (LANE_KINDS.index("driving"), LANE_KINDS.index("parking")):
            areas.append(poly)
    corridor = lane_polygon(route, LANE_WIDTH)  # the route itself is always drivable and on-route
    lanes.append(corridor)
    on_route.append(True)
    junctions = row_junctions(cols, i)  # drivable, and the scorer's intersections
    return PDMMap.from_polygons(lanes, on_route, shapely.union_all(areas + [corridor] + junctions), junctions, route)


def row_junctions(cols: dict, i: int) -> list:
    """The junction areas of row i (Observation v2's outlines) as polygons; none in layout-1 rows."""
    if "junctions" not in cols:
        return []
    outlines = np.asarray(cols["junctions"][i], dtype=float)[np.asarray(cols["junctions_mask"][i], dtype=bool)]
    polys = [shapely.make_valid(shapely.Polygon(pts)) for pts in outlines if len(np.unique(pts, axis=0)) >= 3]
    return [p for p in polys if p.area > 0.0]


def _upsample(points05: np.ndarray, start: np.ndarray) -> np.ndarray:
    """(..., 8, 2) at 0.5 s with the (..., 2) start -> (..., 41, 2) at 0.1 s, linearly."""
    start = np.broadcast_to(start, points05.shape[:-2] + (2,))
    full = np.concatenate([start[..., None, :], points05], -2)
    t01 = np.arange(STEPS_05 * 5 + 1) * DT
    k = np.minimum((t01 / 0.5 + 1e-9).astype(int), STEPS_05 - 1)
    w = ((t01 - k * 0.5) / 0.5)[:, None]
    return full[..., k, :] * (1.0 - w) + full[..., k + 1, :] * w


def _kinematics(xy: np.ndarray, yaw0: np.ndarray, v0: np.ndarray):
    """Heading, speed and longitudinal acceleration of (..., T, 2) positions at DT."""
    d = np.diff(xy, axis=-2)
    speed = np.linalg.norm(d, axis=-1) / DT
    speed = np.concatenate([np.asarray(v0)[..., None], speed], -1)
    heading = np.arctan2(d[..., 1], d[..., 0])
    heading = np.concatenate([np.broadcast_to(np.asarray(yaw0)[..., None], heading[..., :1].shape), heading], -1)
    # where it does not move, the last heading it had (step 0 holds its own)
    last = np.maximum.accumulate(np.where(speed > 0.2, np.arange(heading.shape[-1]), 0), axis=-1)
    heading = np.unwrap(np.take_along_axis(heading, last, -1), axis=-1)
    accel = np.gradient(speed, DT, axis=-1)
    return heading, speed, accel


def ran_red_light(traj: np.ndarray, cols: dict, i: int, pdm_map: PDMMap) -> np.ndarray:
    """(...) bool: trajectories (..., T, 2) of row i whose front bumper passes the stop line of a red
    light ahead on the route (the Observation's next stop line: its light and its distance along
    the route from the ego's centre), as Bench2Drive's RunningRedLight counts it."""
    if int(cols["traffic_light"][i]) != LIGHT_STATES.index("red") or float(cols["stop_distance"][i]) < 0.0:
        return np.zeros(traj.shape[:-2], dtype=bool)
    s, _ = pdm_map.centreline.project(traj, extend=True)
    return (s + 0.5 * EGO_LENGTH > float(cols["stop_distance"][i])).any(-1)


def ran_stop_sign(traj: np.ndarray, plan05: np.ndarray, cols: dict, i: int, pdm_map: PDMMap) -> np.ndarray:
    """(...) bool: driven trajectories (..., T, 2) at DT whose front bumper passes the stop sign's
    line ahead before their plan (..., 8, 2) at 0.5 s has stood: a step of the plan under
    RunningStop's 0.1 m/s. The stand is read off the plan, not the driven speed: held to one plan,
    the tracker does not settle within a half-second hold (it creeps at about 0.8 m/s), where in
    closed loop the policy replans from the stand. A row whose ego is already within the sign's
    4 m zone may have stopped there before (the Observation does not say), so it is not judged;
    nor is one standing now."""
    none = np.zeros(traj.shape[:-2], dtype=bool)
    d = float(cols["stop_distance"][i])
    if int(cols["stop_kind"][i]) != STOP_KINDS.index("stop_sign") or d < 0.0:
        return none
    if d - 0.5 * EGO_LENGTH <= RunningStop.ZONE_LENGTH or float(cols["ego_status"][i][0]) < RunningStop.SPEED_THRESHOLD:
        return none
    s, _ = pdm_map.centreline.project(traj, extend=True)
    past = s + 0.5 * EGO_LENGTH > d
    crossed_at = np.where(past.any(-1), np.argmax(past, axis=-1) * DT, np.inf)  # s, when the front first passes
    steps = np.diff(np.concatenate([np.zeros(plan05.shape[:-2] + (1, 2)), plan05], -2), axis=-2)
    stands = np.linalg.norm(steps, axis=-1) / 0.5 < RunningStop.SPEED_THRESHOLD
    stood_by = np.where(stands.any(-1), (np.argmax(stands, axis=-1) + 1) * 0.5, np.inf)  # s, the first stand's end
    return np.isfinite(crossed_at) & (stood_by > crossed_at + 1e-9)


def expert_progress(cols: dict, i: int, pdm_map: PDMMap) -> float | None:
    """Metres along the route the expert's logged plan of row i makes in the horizon (None without it)."""
    if "gt_temporal" not in cols:
        return None
    s, _ = pdm_map.centreline.project(np.asarray(cols["gt_temporal"][i], dtype=float)[[-1]], extend=True)
    return float(max(s[0], 0.0))


def rollout_rewards(traj05: np.ndarray, agents05: np.ndarray, agents_valid: np.ndarray, cols: dict, i: int,
                    pdm_map: PDMMap, params: PDMParams):
    """CaAD's reward and at-fault infraction (M, G) of rollouts (M, G, 8, 2) of row i, those of
    mode m against agents' futures (M, A, 8, 2) with (M, A, 8) validity, all in the row's ego frame
    at 0.5 s. Each rollout is first driven by the open-loop tracker on the bicycle model from the
    row's speed, acceleration and steering, and scored as driven (as `caad-sim pdms` scores a
    plan). One scorer call: each mode is a scene of its own. EP is each rollout's progress
    against the expert's logged plan of the row (within each mode's G rollouts where the row has
    none). A rollout that runs a red light or a stop sign scores 0 and counts as an infraction, as
    a collision does; the junction areas are drivable and are the scorer's intersections."""
    M, G = traj05.shape[:2]
    status = np.asarray(cols["ego_status"][i], dtype=float)  # speed, acc_lon, acc_lat, yaw_rate, steer, limit
    start = BicycleState(0.0, 0.0, 0.0, float(status[0]), float(status[4]), float(status[1]))
    times = np.arange(STEPS_05 + 1) * 0.5
    flat = traj05.reshape(M * G, STEPS_05, 2)
    # each sample as the ego would drive it: tracked on the bicycle model, as `caad-sim pdms` scores a plan
    x, y, yaw, speed, accel, _ = np.stack([track_trajectory(times, np.vstack([np.zeros(2), t]), start,
                                                            STEPS_05 * 5, DT) for t in flat], 1)
    scene = np.repeat(np.arange(M), G)
    ego = EgoTrajectories(x, y, yaw, speed, accel, scene=scene)
    ego_xy = np.stack([x, y], -1)
    A = agents05.shape[1]
    now = np.asarray(cols["agents"][i], dtype=float)[:A, -1]  # x, y, cos, sin, speed, length, width
    keep = agents_valid[0, :, 0] & (now[:, 5] > 0)
    n = int(keep.sum())
    if n == 0:
        futures = AgentFutures.empty(ego_xy.shape[1])
    else:
        a_xy = _upsample(agents05[:, keep].reshape(M * n, STEPS_05, 2), np.tile(now[keep, :2], (M, 1)))
        a_yaw, a_speed, _ = _kinematics(a_xy, np.tile(np.arctan2(now[keep, 3], now[keep, 2]), M),
                                        np.tile(now[keep, 4], M))
        valid = np.concatenate([np.ones((M * n, 1), dtype=bool), agents_valid[:, keep].reshape(M * n, STEPS_05)], 1)
        present = valid[:, np.minimum((np.arange(a_xy.shape[1]) + 4) // 5, STEPS_05)]
        kinds = np.tile(np.asarray(cols["agents_kind"][i])[:A][keep], M)
        futures = AgentFutures(a_xy[..., 0], a_xy[..., 1], a_yaw, a_speed, np.tile(now[keep, 5], M),
                               np.tile(now[keep, 6], M), kinds != STATIC, present, scene=np.repeat(np.arange(M), n))
    ref = expert_progress(cols, i, pdm_map)
    res = caad_reward(ego, futures, pdm_map, params, groups=scene,
                      progress_ref=None if ref is None else np.full(M * G, ref))
    driven = ego_xy.reshape(M, G, -1, 2)
    ran = ran_red_light(driven, cols, i, pdm_map) | ran_stop_sign(driven, traj05, cols, i, pdm_map)
    return np.where(ran, 0.0, res.score.reshape(M, G)), (res.nc < 1.0).reshape(M, G) | ran


def mode_futures(out: dict, batch: dict, joint: bool, futures: str):
    """The agents' futures each mode's rollouts are scored against: (B, A, M, 8, 2) and (B, A, M, 8)."""

    if futures == "logged" or not joint:
        if futures == "predicted":  # the Base model: each agent's most likely marginal mode, in every plan mode
            from caad_sim.model.network import likely_futures

            f = likely_futures(out)
            valid = batch["agent_valid"][..., None].expand(*f.shape[:3])
        else:
            f, valid = batch["agent_future"], batch["agent_future_mask"]
        M = out["joint_ego_mu"].shape[1] if joint else out["plan_temporal"].shape[1]
        return f[:, :, None].expand(-1, -1, M, -1, -1), valid[:, :, None].expand(-1, -1, M, -1)
    f = out["joint_agent_traj"]
    return f, batch["agent_valid"][:, :, None, None].expand(*f.shape[:4])


class RewardCache:
    """Each row's map, built once."""

    def __init__(self, cols: dict):
        self.cols = cols
        self.maps: dict = {}

    def map(self, i: int) -> PDMMap:
        if i not in self.maps:
            self.maps[i] = row_map(self.cols, i)
        return self.maps[i]
