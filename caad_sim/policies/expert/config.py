"""Every tunable of the expert, in one frozen config (`ExpertConfig`), one section per planning step.

The defaults are the expert every shipped number was measured with. A policy config in
`policies/` may set any of them under `params.config` (`params: {config: {gaps: {box_margin:
0.5}}}`), and a factory of your own may build `ExpertPolicy(config={...})` (`caad-sim run --policy
my_pkg:make_expert`); an unknown key or a value out of its range is refused with one line naming
the file and the field. What is not a tunable stays a constant of its module: the 0.1 s rollout
step, the 4 s label times, the leaderboard's link kinds."""

from __future__ import annotations

from typing import Annotated

from pydantic import ConfigDict, Field

from caad_sim.policies.expert.skills import ExpertSkills
from caad_sim.policies.idm import IDMParams
from caad_sim.scenario.models import Strict, rng

M = Annotated[float, rng(0.0, 1000.0)]  # metres, seconds, m/s, m/s^2
ACCEL = Annotated[float, rng(-20.0, 20.0)]


class Section(Strict):
    model_config = ConfigDict(extra="forbid", frozen=True)


class IDM(Section):
    """An intelligent driver model's parameters (policies/idm.py)."""
    min_gap: M = 2.0
    headway: M = 1.2
    accel: M = 2.0
    decel: M = 3.5
    exponent: M = 10.0

    def params(self) -> IDMParams:
        return IDMParams(self.min_gap, self.headway, self.accel, self.decel, self.exponent)


class Reference(Section):
    """The reference path and the speed along it (context.py)."""
    look_behind: M = 4.0  # m of reference path behind the ego
    look_ahead: M = 90.0  # m ahead
    max_lat_accel: M = 2.0  # m/s^2 the curve speed is capped by
    gap_lat_accel: M = 4.5  # m/s^2 in a curve while taking a gap in a blind flow (nuPlan's comfort bound: 4.89)
    drivable_tolerance: M = 0.3  # m, nuPlan's drivable-area tolerance


class Proposals(Section):
    """PDM-Closed's proposals: lateral offsets times speed fractions (proposals.py)."""
    nudge: M = 1.0  # m, the lateral offsets' unit
    speed_fractions: tuple[float, ...] = (1.0, 0.8, 0.6, 0.4, 0.2)  # of the target speed


class Scoring(Section):
    """The proposals' score (scoring.py)."""
    ego_margin: tuple[float, float] = (0.4, 0.2)  # m added to the ego's length and width: room for tracking error
    ttc_horizons: tuple[int, ...] = (5, 10)  # steps: 0.5 s and 1.0 s
    weights: tuple[float, float, float, float] = (5.0, 5.0, 2.0, 2.0)  # progress, TTC, lane, comfort (Term order)


class Prediction(Section):
    """The agents' forecasts (prediction.py)."""
    max_lane_dist: M = 2.5  # m from a lane centre to count as on it
    max_heading_diff: M = 0.2  # rad: a car turned further from its lane (a cut-in) is forecast straight on
    braking: ACCEL = -1.0  # m/s^2 of measured acceleration: the driver is stopping for its light, not running it
    slow: M = 3.0  # m/s: below this, a car before a red line is taken to stop at it
    max_stop_decel: M = 6.0  # m/s^2: a car that would need more cannot stop at the line any more
    signal_s: M = 8.0  # s: a blinker this far (at the car's speed) from the lane's end announces that junction's turn
    signal_m: M = 10.0  # m more (SUMO blinks 7 s before the junction; a blinker farther off is a lane change)
    turning: M = 0.35  # rad: a link that turns less is not a turn the blinker can mean
    merge_s: M = 2.0  # s over which a car on a lane that ends beside another is forecast to merge


class RightOfWay(Section):
    """Lights, stop signs and giving way (right_of_way.py)."""
    yield_horizon: M = 7.0  # s of constant-velocity prediction for right-of-way checks
    yield_margin: M = 1.5  # s
    foe_comfort_decel: M = 3.0  # m/s^2 a foe may be asked to brake at, to give way to us on the junction
    foe_stop_buffer: M = 5.0  # m it keeps from our path when it does
    light_decel: M = 3.5  # m/s^2: a yellow light we can stop for with this, we stop for


class Passing(Section):
    """Lane changes and passes, into the opposite lane too (passing.py)."""
    return_m: M = 10.0  # m past the last obstacle where we are back in our lane
    accel: M = 2.0  # m/s^2 we pull out with
    spare_s: M = 3.0  # s to spare before the next oncoming car reaches the end of the pass
    oncoming_standoff: M = 5.0  # m short of the end of our pass where an oncoming driver braking for us stops
    oncoming_reaction_s: M = 0.5  # s before it brakes
    gap_hold_s: M = 3.0  # s an oncoming gap, once judged long enough, stays ours
    oncoming_comfort_decel: M = 4.0  # m/s^2 an oncoming driver may be asked to brake at


class Gaps(Section):
    """Gap acceptance against the blind flows (gaps.py)."""
    horizon: M = 10.0  # s: long enough to be past a junction, or up to the flow's speed after a merge
    dt: Annotated[float, Field(gt=0.0, le=1.0)] = 0.1  # s: a fast flow's car moves 1.7 m a sample
    go_accel: M = 3.0  # m/s^2: full throttle (the bicycle model's limit)
    phase_accels: tuple[float, ...] = (-4.0, -3.0, -2.0, -1.0, 0.0, 1.0, 2.0)  # m/s^2 held before the start
    phase_times: tuple[float, ...] = (0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0)  # s they are held for
    corridor_margin: M = 0.3  # m beside our box within which a driver is on our path
    cross_margin: M = 0.5  # m kept along the route from a driver joining ahead of us
    box_margin: M = 0.35  # m kept between our box and a crossing or oncoming driver's, at the start of a plan
    keep_slack: M = 0.3  # m of that margin a plan under way may use up
    follower_margin: M = 1.5  # m kept ahead of a driver behind us in our lane ...
    follower_headway: M = 0.3  # ... plus this many seconds of its speed
    aligned: M = 0.6  # rad between a driver's heading and the route's: it goes our way
    wait_buffer: M = 4.5  # m more than the margin, where we wait (room to be at gap speed when the gap comes)
    keep_gain: M = 5.0  # m more progress at the horizon for which a profile replaces the one the last step chose
    line_lookahead: M = 60.0  # m ahead of our front bumper searched for the waiting line
    wait_idm: IDM = IDM(min_gap=0.3, headway=0.5, accel=2.0, decel=3.5)  # the approach to the waiting line


class Planner(Section):
    """The orchestrator (planner.py)."""
    idm: IDM = IDM()  # the rollouts' car following
    agent_range: M = 70.0  # m (plus 4 s of our travel) within which agents are forecast
    gap_override: M = 0.5  # m/s^2 below the free-road acceleration: something other than the gap holds us back
    static_standoff: M = 5.0  # m of extra room kept behind parked cars and props, to steer round them
    path_trace_m: M = 12.0  # m: a rollout shorter than this hands the plan's path to the path trace
    path_trace_speed: M = 3.0  # m/s: 4 s of it covers path_trace_m


class ExpertConfig(Section):
    reference: Reference = Reference()
    proposals: Proposals = Proposals()
    scoring: Scoring = Scoring()
    prediction: Prediction = Prediction()
    right_of_way: RightOfWay = RightOfWay()
    passing: Passing = Passing()
    gaps: Gaps = Gaps()
    planner: Planner = Planner()


DEFAULT = ExpertConfig()


class ExpertParams(ExpertSkills):
    """What a policy config file of kind `expert` (or `expert-plan`) may set: the skills, and the tunables."""
    config: ExpertConfig = DEFAULT
