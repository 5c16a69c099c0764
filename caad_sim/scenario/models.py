"""Typed, strict models of the files users write: route sets and scenario files (pydantic v2).

Every key is known (a misspelt one is refused, not defaulted), every number is finite and in a
range; validation.py turns a mistake into one SpecError naming the file, the field and what was
expected. The builders read these models (no raw mapping), so each default lives here, once."""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated, Any, Literal, get_args

from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Discriminator,
    Field,
    Tag,
    field_validator,
    model_validator,
)

from caad_sim.core.types import DEFAULT_SPEED_LIMIT
from caad_sim.scenario.abilities import SCENARIO_TYPES

# Route ids and towns become parts of file names (RouteScenario_<id>_rep0_<town>_...): a safe
# character set, no path separators, no leading dot.
ID_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,63}$"
TOWN_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9.-]{0,31}$"
NAME_PATTERN = ID_PATTERN  # a route set's name: part of the default results folder
PARAM_REF = r"^\$[a-z_][a-z0-9_]*$"

# The closed vocabularies come from their one source (abilities.py); a type checker sees
# them as the strings they are, pydantic as the Literal that refuses anything else.
if TYPE_CHECKING:
    ScenarioTypeName = str
else:
    ScenarioTypeName = Literal[tuple(SCENARIO_TYPES)]


def rng(lo: float, hi: float) -> Any:
    """The constraint of a finite float in [lo, hi], as `Annotated[float, rng(lo, hi)]` (numeric
    strings as Bench2Drive's XML writes them are accepted)."""
    return Field(ge=lo, le=hi, allow_inf_nan=False)


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", populate_by_name=True)


# ----------------------------------------------------------------------------- route sets

class Span(Strict):
    """A value drawn uniformly from [from, to] (a walker's speed, an idle time)."""
    lo: Annotated[float, rng(0.0, 1000.0)] = Field(alias="from")
    hi: Annotated[float, rng(0.0, 1000.0)] = Field(alias="to")

    @model_validator(mode="after")
    def _ordered(self):
        if self.lo > self.hi:
            raise ValueError(f"'from' ({self.lo:g}) must not exceed 'to' ({self.hi:g})")
        return self


class Interval(Span):
    """A gap drawn uniformly from [from, to] metres (Bench2Drive's source_dist_interval)."""
    lo: Annotated[float, rng(3.0, 1000.0)] = Field(alias="from")
    hi: Annotated[float, rng(3.0, 1000.0)] = Field(alias="to")


class Location(Strict):
    """A CARLA world location (carried for reference; caad-sim builds its own roads)."""
    x: Annotated[float, rng(-1e5, 1e5)]
    y: Annotated[float, rng(-1e5, 1e5)]
    z: Annotated[float, rng(-1e4, 1e4)]


class RouteParams(Strict):
    """Bench2Drive's scenario parameters, as its route XML names them."""
    distance: Annotated[float, rng(0.0, 500.0)] | None = None
    speed: Annotated[float, rng(0.0, 200.0)] | None = None  # km/h
    flow_speed: Annotated[float, rng(0.0, 60.0)] | None = None  # m/s
    frequency: Annotated[float, rng(3.0, 1000.0)] | Interval | None = None
    source_dist_interval: Interval | None = None
    direction: Literal["left", "right", "opposite"] | None = None
    offset: Annotated[float, rng(-5.0, 5.0)] | None = None
    crossing_angle: Annotated[float, rng(-90.0, 90.0)] | None = None
    bicycle_speed: Annotated[float, rng(0.0, 60.0)] | None = None  # km/h
    bicycle_drive_distance: Annotated[float, rng(0.0, 1000.0)] | None = None
    behind_vehicle_distance: Annotated[float, rng(0.0, 100.0)] | None = None
    front_vehicle_distance: Annotated[float, rng(0.0, 100.0)] | None = None
    blocker_model: Annotated[str, Field(pattern=r"^[a-z0-9_.]{1,64}$")] | None = None
    start_actor_flow: Location | None = None
    end_actor_flow: Location | None = None
    other_actor_location: Location | None = None
    end_location: Location | None = None


class RouteEntryModel(Strict):
    id: Annotated[str, Field(pattern=ID_PATTERN)]
    scenario_type: ScenarioTypeName
    town: Annotated[str, Field(pattern=TOWN_PATTERN)] = "Town12"
    weather_id: Annotated[int, Field(strict=True, ge=0, le=1000)] = 0
    length_m: Annotated[float, rng(20.0, 1000.0)]
    turn_deg: Annotated[float, rng(-180.0, 180.0)] = 0.0
    trigger_at_m: Annotated[float, rng(0.0, 1000.0)] = 10.0
    params: RouteParams = Field(default_factory=RouteParams)
    seed: Annotated[int, Field(strict=True, ge=0, le=2**31 - 1)] | None = None

    @field_validator("id", mode="before")
    @classmethod
    def _id_text(cls, v):
        return str(v) if isinstance(v, int) and not isinstance(v, bool) else v

    @field_validator("length_m", "turn_deg", "trigger_at_m", mode="before")
    @classmethod
    def _a_number(cls, v):  # route geometry is numbers, not text
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise ValueError("a number")
        return v

    @model_validator(mode="after")
    def _trigger_on_route(self):
        if self.trigger_at_m > self.length_m:
            raise ValueError(f"trigger_at_m ({self.trigger_at_m:g}) must lie on the route (length_m {self.length_m:g})")
        return self


class RouteSetModel(Strict):
    name: Annotated[str, Field(pattern=NAME_PATTERN)] | None = None
    description: str = ""
    routes: Annotated[list[dict], Field(min_length=1, max_length=100_000)]


# ------------------------------------------------------------------------------ scenarios

def _known_param(v: str) -> str:
    if v[1:] not in RouteParams.model_fields:
        raise ValueError(f"'$name' of a Bench2Drive route parameter ({', '.join(RouteParams.model_fields)})")
    return v


Ref = Annotated[str, Field(pattern=PARAM_REF), AfterValidator(_known_param)]  # '$name': the route's parameter


Side = Literal["left", "right"] | Ref
Gap = Annotated[float, rng(3.0, 1000.0)] | Interval | Ref
# a template's edge names, or (roads carla) the SUMO edge ids of a CARLA town: "-83", "12#1", ...
EdgeList = Annotated[list[Annotated[str, Field(pattern=r"^[A-Za-z0-9_.#+-]{1,64}$")]], Field(min_length=1, max_length=64)]


class LaneChange(Strict):
    after_m: Annotated[float, rng(0.0, 1000.0)]
    to: Annotated[int, Field(ge=0, le=5)]
    length: Annotated[float, rng(1.0, 500.0)] = 30.0


if TYPE_CHECKING:
    RouteParamName = str
else:
    RouteParamName = Literal[tuple(RouteParams.model_fields)]


class LaneChoice(Strict):
    """The ego's start lane chosen by a route parameter: {param: direction, left: 0, right: 1, default: 0}."""
    param: RouteParamName
    left: Annotated[int, Field(ge=0, le=5)] | None = None
    right: Annotated[int, Field(ge=0, le=5)] | None = None
    opposite: Annotated[int, Field(ge=0, le=5)] | None = None
    default: Annotated[int, Field(ge=0, le=5)] = 0


# The road templates (roads.py lays each out; `template` picks the block's schema). The defaults
# are the templates' own.
DEFAULT_LANE_WIDTH = 3.5  # m
FRONT_MARGIN = 60.0  # m of road beyond the route's end
Lanes = Annotated[int, Field(strict=True, ge=1, le=6)]
LaneIndex = Annotated[int, Field(strict=True, ge=0, le=5)]
Turn = Literal["left", "right", "straight", "route"]


class TownRoad(Strict):
    """What the road and junction templates share: the ego's lanes and the lanes beside them."""
    lanes: Lanes = 1
    lane_width: Annotated[float, rng(2.5, 5.0)] = DEFAULT_LANE_WIDTH
    speed_limit: Annotated[float, rng(1.0, 45.0)] = DEFAULT_SPEED_LIMIT
    sidewalk: bool = False
    parking_lane: bool = False  # on the right of the ego's lanes
    bike_lane: bool = False
    left_parking_lane: bool = False  # on the left of the ego's lanes


class RoadTemplate(TownRoad):
    """A straight or bent road, `lanes` the ego's way and `opposite_lanes` the other (0: one-way)."""
    template: Literal["road"]
    opposite_lanes: Annotated[int, Field(strict=True, ge=0, le=6)] = 1
    curve: Literal["route"] | Annotated[float, rng(-180.0, 180.0)] = "route"  # route: the route's turn_deg
    curve_radius: Annotated[float, rng(5.0, 2000.0)] = 40.0
    front_margin: Annotated[float, rng(0.0, 1000.0)] = FRONT_MARGIN
    opposite_parking_lane: bool = False
    ego_lane: Literal["parking"] | LaneIndex | LaneChoice = 0
    lane_changes: Annotated[list[LaneChange], Field(max_length=8)] = []


class JunctionTemplate(TownRoad):
    """A four-way (or, with `arms`, three-way) junction; the major road runs W-E."""
    template: Literal["junction"]
    control: Literal["priority", "priority_stop", "traffic_light", "allway_stop", "right_before_left"] = "priority"
    approach: Annotated[float, rng(0.0, 1000.0)] | None = None  # m to the junction (default: 0.45 of the route, >= 15)
    arm_length: Annotated[float, rng(0.0, 2000.0)] = 0.0  # at least (the template makes each arm long enough)
    ego_approach: Literal["N", "S", "E", "W"] | None = None  # default: W on the major road (ego_major), else S
    ego_major: bool = False
    ego_turn: Turn = "route"  # route: from the route's turn_deg
    arms: Annotated[list[Literal["N", "S", "E", "W"]], Field(min_length=2, max_length=4)] = ["N", "E", "S", "W"]


class Motorway(Strict):
    """What the highway templates share: the motorway's lanes (their number each template's own)."""
    lane_width: Annotated[float, rng(2.5, 5.0)] = 3.5
    speed_limit: Annotated[float, rng(1.0, 45.0)] = 25.0


class HighwayTemplate(Motorway):
    """A motorway with an on-ramp: main_in (N lanes) -> weave (N+1) -> main_out (N)."""
    template: Literal["highway"]
    lanes: Lanes = 2
    ramp_speed_limit: Annotated[float, rng(1.0, 45.0)] = 16.7
    weave_length: Annotated[float, rng(10.0, 2000.0)] = 120.0
    ramp_length: Annotated[float, rng(10.0, 2000.0)] | None = None  # default: 0.35 of the route, >= 40 m
    ramp_angle_deg: Annotated[float, rng(0.0, 70.0)] | Literal["route"] = 8.0  # route: the ramp meets the motorway at minus the route's turn
    ego_on: Literal["main", "ramp"] = "ramp"
    merge_at: Annotated[float, rng(0.0, 2000.0)] | None = None  # m into the weave (default: 0.45 of it)
    ego_end_lane: LaneIndex = 0  # the motorway lane a ramp start ends on
    ego_lane: LaneIndex = 0


class HighwayExitTemplate(Motorway):
    """A motorway with an exit ramp the route takes."""
    template: Literal["highway_exit"]
    lanes: Lanes = 3
    exit_speed_limit: Annotated[float, rng(1.0, 45.0)] = 16.7
    approach: Annotated[float, rng(0.0, 1000.0)] | None = None  # m to the exit (default: 0.6 of the route, >= 50)
    exit_angle_deg: Annotated[float, rng(0.0, 90.0)] = 10.0
    ego_lane: LaneIndex = 1
    lane_changes: Annotated[list[LaneChange], Field(max_length=8)] = []


ROAD_TEMPLATES: dict[str, type[Strict]] = {get_args(m.model_fields["template"].annotation)[0]: m for m in
                                          (RoadTemplate, JunctionTemplate, HighwayTemplate, HighwayExitTemplate)}
TEMPLATE_NAMES = tuple(ROAD_TEMPLATES)
ROAD_TAGS = {m.__name__: m for m in ROAD_TEMPLATES.values()}  # the union's tags


def _template_tag(v: Any) -> str | None:
    name = v.get("template") if isinstance(v, dict) else getattr(v, "template", None)
    return ROAD_TEMPLATES[name].__name__ if name in ROAD_TEMPLATES else None


# Tagged by class name: an error's location then reads road.<field>, as a class name is not a key
RoadBlock = Annotated[Annotated[RoadTemplate, Tag("RoadTemplate")] | Annotated[JunctionTemplate, Tag("JunctionTemplate")]
                      | Annotated[HighwayTemplate, Tag("HighwayTemplate")]
                      | Annotated[HighwayExitTemplate, Tag("HighwayExitTemplate")], Discriminator(_template_tag)]


class StopFront(Strict):
    """HardBreakRoute's StopFrontVehicles / StartFrontVehicles: at the trigger every background
    vehicle ahead of the ego on its road brakes to a stop, stands `hold_s` and drives on."""
    hold_s: Annotated[float, rng(0.0, 200.0)] = 10.0
    decel: Annotated[float, rng(0.5, 12.0)] = 6.0  # m/s^2


class OppositeNear(Strict):
    """ChangeOppositeBehavior(spawn_dist) once the ego is near the scenario (HazardAtSideLaneTwoWays)."""
    within_m: Annotated[float, rng(0.0, 200.0)] = 50.0  # of the first scenario actor ahead...
    idle_s: Annotated[float, rng(0.0, 60.0)] = 5.0  # ...and this long after
    spawn_dist: Annotated[float, rng(10.0, 300.0)] | Ref = 40.0


class Activity(Strict):
    """Bench2Drive's BackgroundActivity (scenario_runner/srunner/scenarios/background_activity.py):
    traffic kept around the ego instead of inserted at the network's edges. The defaults are
    upstream's parameters."""
    road_front: Annotated[int, Field(ge=0, le=6)] = 2  # vehicles ahead of the ego in each lane
    road_back: Annotated[int, Field(ge=0, le=6)] = 2  # and behind
    spawn_dist: Annotated[float, rng(5.0, 100.0)] = 15.0  # m between them
    radius_per_mps: Annotated[float, rng(0.0, 10.0)] = 1.7  # m the road radii grow per m/s of the ego's speed
    opposite: bool = True  # traffic on the opposite lanes
    opposite_spawn_dist: Annotated[float, rng(10.0, 300.0)] = 40.0
    opposite_source_dist: Annotated[float, rng(20.0, 300.0)] = 80.0  # m ahead of the ego where it comes from
    junction: bool = True  # sources on the other entries of each junction on the route
    junction_source_dist: Annotated[float, rng(10.0, 200.0)] = 40.0  # m before the junction
    junction_spawn_dist: Annotated[float, rng(5.0, 100.0)] = 15.0
    junction_source_prob: Annotated[float, rng(0.0, 1.0)] = 0.8
    junction_max_actors: Annotated[int, Field(ge=0, le=20)] = 6  # alive per source
    junction_detection: Annotated[float, rng(0.0, 300.0)] = 30.0  # m (plus 1.5 m per m/s) before the junction it activates
    # The hooks upstream's scenarios call when they start (at the trigger):
    # LeaveSpaceInFront: the vehicles ahead in the ego's lane move on until the nearest is this
    # many m past the farthest scenario actor ahead
    leave_space_m: Annotated[float, rng(0.0, 500.0)] | None = None
    remove_ego_lane: bool = False  # RemoveRoadLane: the ego's lane is emptied and gets no more vehicles
    clear_ego_entry: bool = False  # HandleJunctionScenario(clear_ego_entry): none ahead of the ego before the junction
    stop_front: StopFront | None = None  # StopFrontVehicles
    opposite_near: OppositeNear | None = None  # ChangeOppositeBehavior(spawn_dist) near the scenario


DEFAULT_VEHICLES_PER_HOUR = 300.0  # the flow model's density when a file gives neither model


class Background(Strict):
    vehicles_per_hour: Annotated[float, rng(0.0, 5000.0)] | None = None  # the flow model: inserted at the network's edges
    activity: Activity | None = None  # the activity model (replaces the flows)

    @model_validator(mode="after")
    def _one_model(self):
        if self.activity is not None and self.vehicles_per_hour:
            raise ValueError("give either vehicles_per_hour (flows) or activity, not both")
        return self


class Flags(Strict):
    timeout_scenario: bool = False
    opposite_lane_allowed: bool = False
    end_after_trigger_m: Annotated[float, rng(0.0, 1000.0)] | None = None
    # the scenario ends this many m past its farthest actor (upstream's WaitUntilInFrontPosition(end_wp))
    end_past_actors_m: Annotated[float, rng(0.0, 1000.0)] | None = None


class NearTrigger(Strict):
    """Upstream's InTriggerDistanceToLocation (or, with tta_s, InTimeToArrivalToLocation as well,
    whichever comes first) on a reference point, then Idle(idle_s)."""
    within_m: Annotated[float, rng(0.0, 200.0)] = 50.0
    tta_s: Annotated[float, rng(0.0, 20.0)] | None = None
    idle_s: Annotated[float, rng(0.0, 60.0)] = 5.0


class ObstacleItem(Strict):
    kind: Literal["car", "truck", "police", "bicycle", "cone", "sign", "barrier", "advertisement", "debris"] = "car"
    ahead: Annotated[float, rng(-200.0, 500.0)] | Ref = 0.0
    sign: Annotated[float, rng(-1.0, 1.0)] = 1.0
    ahead_offset: Annotated[float, rng(-200.0, 500.0)] = 0.0
    lateral: Annotated[float, rng(-10.0, 10.0)] | Ref = 0.3
    yaw_deg: Annotated[float, rng(-180.0, 180.0)] = 0.0
    door: bool = False


class ObstacleSpec(Strict):
    behaviour: Literal["obstacle"]
    distance: Annotated[float, rng(0.0, 500.0)] | Ref = 40.0
    direction: Side = "right"
    items: Annotated[list[ObstacleItem], Field(min_length=1, max_length=32)] = [ObstacleItem()]
    along: Literal["route", "start_lane"] = "route"
    release_after_s: Annotated[float, rng(0.0, 200.0)] | None = None  # a blocker drives off this long after...
    release_within_m: Annotated[float, rng(0.0, 200.0)] = 13.0  # ...the ego first comes this close
    door_opens: NearTrigger = Field(default_factory=lambda: NearTrigger(within_m=20.0, idle_s=0.0))  # when a `door: true` item opens (VehicleOpensDoorTwoWays: TTA 3 s or 10 m)
    from_: Literal["trigger", "start", "junction_exit"] = Field("trigger", alias="from")


class CrossingSpec(Strict):
    behaviour: Literal["crossing"]
    kind: Literal["pedestrian", "bicycle"] = "pedestrian"
    after_junction: Annotated[float, rng(-100.0, 200.0)] | None = None
    before_junction: Annotated[float, rng(0.0, 200.0)] | None = None  # m before the route's first junction (a crosswalk at its entry)
    distance: Annotated[float, rng(0.0, 500.0)] | Ref = 40.0
    direction: Side | Literal["outside_of_turn"] = "right"  # outside_of_turn: a right turn's walker comes from the left
    crossing_angle: Annotated[float, rng(-90.0, 90.0)] | Ref = 0.0
    speed: Annotated[float, rng(0.1, 15.0)] | Ref | Span | None = None  # a span: drawn for each walker
    idle_s: Annotated[float, rng(0.0, 30.0)] | Span = 0.0  # each walker's wait after the trigger (drawn for each)
    start_gap: Annotated[float, rng(0.0, 200.0)] | Ref = 22.0
    start_tta_s: Annotated[float, rng(0.0, 20.0)] | None = None  # time-to-arrival trigger (upstream's reaction time)
    start_tta_per_5deg_s: Annotated[float, rng(0.0, 2.0)] = 0.0
    start_within_m: Annotated[float, rng(0.0, 100.0)] = 6.0
    start_lateral: Annotated[float, rng(0.0, 30.0)] = 5.0
    end_lateral: Annotated[float, rng(0.0, 30.0)] = 6.0
    count: Annotated[int, Field(ge=1, le=20)] = 1


class CutInSpec(Strict):
    behaviour: Literal["cut_in"]
    direction: Side = "right"
    lateral: Annotated[float, rng(0.0, 10.0)] = 3.5
    distance: Annotated[float, rng(0.0, 500.0)] | Ref = 30.0
    speed: Annotated[float, rng(0.0, 45.0)] | Ref = 6.0
    duration: Annotated[float, rng(0.5, 20.0)] = 2.5
    start_gap: Annotated[float, rng(0.0, 200.0)] | Ref = 16.0
    ahead: Annotated[float, rng(-200.0, 500.0)] = 0.0  # m beyond `distance` where it stands (StaticCutIn: behind two parked cars)
    start_tta_s: Annotated[float, rng(0.0, 20.0)] | None = None  # time-to-arrival trigger, as the crossing's
    start_within_m: Annotated[float, rng(0.0, 100.0)] = 10.0


class SideRidersSpec(Strict):
    behaviour: Literal["side_riders"]
    distance: Annotated[float, rng(0.0, 500.0)] | Ref = 40.0
    speed_kmh: Annotated[float, rng(0.0, 60.0)] | Ref = 11.0
    drive_distance: Annotated[float, rng(0.0, 1000.0)] | Ref = 80.0
    count: Annotated[int, Field(ge=1, le=10)] = 2


class EmergencyVehicleSpec(Strict):
    behaviour: Literal["emergency_vehicle"]
    distance: Annotated[float, rng(0.0, 500.0)] | Ref = 27.0
    speed: Annotated[float, rng(1.0, 45.0)] | Ref = 16.0
    # upstream's AdaptiveConstantVelocityAgent: the ego's speed plus this (m/s), every step, instead of `speed`
    speed_over_ego: Annotated[float, rng(0.0, 30.0)] | None = None


class ControlLossSpec(Strict):
    behaviour: Literal["control_loss"]
    at: Annotated[list[Annotated[float, rng(0.0, 1000.0)]], Field(min_length=1, max_length=10)] = [14.0, 48.0, 74.0]  # m past the trigger
    within_m: Annotated[float, rng(0.0, 50.0)] = 2.0
    # upstream's 0.055 +- 0.015 of full lock and 0.03 +- 0.01 of full throttle, as rad (of the
    # bicycle model's 0.7 rad lock) and m/s^2 (of about 3.3 m/s^2 at full throttle)
    steer_mean: Annotated[float, rng(0.0, 0.5)] = 0.0385
    steer_std: Annotated[float, rng(0.0, 0.5)] = 0.0105
    accel_mean: Annotated[float, rng(0.0, 5.0)] = 0.1
    accel_std: Annotated[float, rng(0.0, 5.0)] = 0.03


class PriorityRunnerSpec(Strict):
    behaviour: Literal["priority_runner"]
    kind: Literal["car", "emergency"] = "car"
    direction: Literal["left", "right", "opposite"] | Ref = "right"
    speed: Annotated[float, rng(1.0, 45.0)] | Ref = 16.7
    stand_m: Annotated[float, rng(0.0, 200.0)] = 30.0  # m before the junction where it stands from the trigger on
    start_tta_s: Annotated[float, rng(0.0, 20.0)] = 2.2  # it starts on the ego's time to arrival at the crossing point...
    start_within_m: Annotated[float, rng(0.0, 100.0)] = 12.0  # ...or distance to it


class RampCutInSpec(Strict):
    behaviour: Literal["ramp_cut_in"]
    path: Annotated[list[Annotated[str, Field(pattern=r"^[A-Za-z0-9_]{1,40}$")]], Field(min_length=1, max_length=4)] = \
        ["ramp_0", "weave_0"]  # lanes it drives, the last the one it merges into
    ahead: Annotated[float, rng(-100.0, 300.0)] = 22.0  # m past the trigger where it waits (other_actor_location)
    lead: Annotated[float, rng(0.0, 100.0)] = 10.0  # m past the merge it reaches with the ego at the merge
    speed_perc: Annotated[float, rng(10.0, 200.0)] = 80.0
    same_lane_s: Annotated[float, rng(0.0, 20.0)] = 0.3
    change_s: Annotated[float, rng(0.5, 20.0)] = 2.0
    other_lane_s: Annotated[float, rng(0.0, 60.0)] = 3.0


class DriveOffSpec(Strict):
    behaviour: Literal["drive_off"]
    ahead: Annotated[float, rng(-50.0, 50.0)] = 0.0  # m along its lane from beside the ego's start
    drive_m: Annotated[float, rng(1.0, 1000.0)] = 50.0


class ActorFlowSpec(Strict):
    behaviour: Literal["actor_flow"]
    edges: EdgeList
    lane: Annotated[int, Field(ge=0, le=15)] = 0
    lanes: Annotated[list[Annotated[int, Field(ge=0, le=15)]], Field(min_length=1, max_length=64)] | None = None
    source_m: Annotated[float, rng(0.0, 2000.0)] = 0.0  # m along the first edge's lane where its vehicles enter
    speed: Annotated[float, rng(0.0, 45.0)] | Ref = 10.0
    gap: Gap = Interval(lo=15.0, hi=25.0)
    vtype: Literal["sc_car", "sc_bicycle", "emergency", "bg_car", "bg_truck", "bg_bicycle"] = "sc_car"
    prefill: bool = True
    brake_for_ego: bool = False
    blind: bool = False  # Bench2Drive's ActorFlow: constant speed, ignores the ego until it hits it
    wakes: bool = True  # a blind flow drives as SUMO's drivers do once it hit the ego (BicycleFlow: never)

    @model_validator(mode="after")
    def _lane_per_edge(self):
        if self.blind and self.brake_for_ego:
            raise ValueError("a flow is either 'blind' or brakes for the ego ('brake_for_ego'), not both")
        if self.lanes is not None and len(self.lanes) != len(self.edges):
            raise ValueError(f"'lanes' gives one lane per edge ({len(self.edges)} edges, {len(self.lanes)} lanes)")
        return self


class OppositeFlowSpec(Strict):
    behaviour: Literal["opposite_flow"]
    edges: EdgeList
    lane: Annotated[int, Field(ge=0, le=15)] = 0
    lanes: Annotated[list[Annotated[int, Field(ge=0, le=15)]], Field(min_length=1, max_length=64)] | None = None
    at: Annotated[float, rng(0.0, 500.0)] | Ref = 0.0  # m past the trigger: the reference point (the obstacle)
    start: NearTrigger = Field(default_factory=NearTrigger)
    gap: Gap = Interval(lo=20.0, hi=100.0)  # upstream's `frequency` default


class FrozenLight(Strict):
    """One entry of a traffic light's frozen sequence: the ego's light, every other red, for `s` seconds (none: for good)."""
    ego: Literal["red", "green"]
    s: Annotated[float, rng(0.0, 200.0)] | None = None


class TrafficLightSpec(Strict):
    behaviour: Literal["traffic_light"]
    state: Literal["red", "green"] = "red"
    initial: Literal["red", "green"] | None = None
    hold_s: Annotated[float, rng(0.0, 200.0)] | Ref = 12.0
    green_with: EdgeList | None = None
    red_s: Annotated[float, rng(0.0, 200.0)] | Ref = 0.0
    ego_green: Literal["g", "G"] = "g"
    freeze: Annotated[list[FrozenLight], Field(max_length=8)] | None = None
    from_start: bool = False  # the freeze from the route's first step, not the trigger


class InvadingFlowSpec(Strict):
    behaviour: Literal["invading_flow"]
    lane: Annotated[str, Field(pattern=r"^[A-Za-z0-9_]{1,40}$")] = "road_back_0"
    offset: Annotated[float, rng(-5.0, 5.0)] | Ref = 0.25
    speed: Annotated[float, rng(0.0, 45.0)] | Ref | None = None  # default: the ego lane's speed limit
    distance: Annotated[float, rng(0.0, 500.0)] | Ref = 100.0
    gap: Annotated[float, rng(5.0, 500.0)] = 40.0  # m between its cars at the source


ActorSpec = Annotated[
    ObstacleSpec | CrossingSpec | CutInSpec | SideRidersSpec | EmergencyVehicleSpec | ControlLossSpec
    | PriorityRunnerSpec | ActorFlowSpec | OppositeFlowSpec | TrafficLightSpec | InvadingFlowSpec | DriveOffSpec
    | RampCutInSpec, Field(discriminator="behaviour")]
ACTOR_MODELS: dict[str, type[Strict]] = {get_args(m.model_fields["behaviour"].annotation)[0]: m
                                         for m in get_args(get_args(ActorSpec)[0])}
BEHAVIOUR_NAMES = tuple(ACTOR_MODELS)


class ScenarioFile(Strict):
    type: ScenarioTypeName
    summary: str = ""
    road: RoadBlock
    ego: Annotated[dict, Field(max_length=0)] = {}  # reserved
    background: Background = Field(default_factory=Background)
    actors: Annotated[list[ActorSpec], Field(max_length=32)] = []
    signal: Annotated[dict, Field(max_length=0)] = {}  # reserved
    flags: Flags = Field(default_factory=Flags)

    @field_validator("road", mode="before")
    @classmethod
    def _known_template(cls, v):  # one clear line instead of the union's
        if isinstance(v, dict) and v.get("template") not in ROAD_TEMPLATES:
            raise ValueError(f"road.template must be one of {', '.join(TEMPLATE_NAMES)}, got {v.get('template')!r}")
        return v

    @field_validator("actors", mode="before")
    @classmethod
    def _known_behaviour(cls, v):  # one clear line instead of the union's eleven
        for i, a in enumerate(v if isinstance(v, list) else []):
            if isinstance(a, dict) and a.get("behaviour") not in BEHAVIOUR_NAMES:
                raise ValueError(f"actors[{i}].behaviour must be one of {', '.join(BEHAVIOUR_NAMES)}, "
                                 f"got {a.get('behaviour')!r}")
        return v
