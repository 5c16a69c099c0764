type: HighwayCutIn
summary: >
  On the motorway, a vehicle coming down the on-ramp times its arrival with the ego's and cuts
  into its lane just ahead of it, slower than the ego.
road: {template: highway, lanes: 2, speed_limit: 25.0, ramp_speed_limit: 20.0, weave_length: 150, ego_on: main, ego_lane: 0}
background: {vehicles_per_hour: 200}
actors:
  # highway_cut_in.py: other_actor_location about 22 m past the trigger on the ramp;
  # SyncArrivalWithAgent to 10 m past the merge; CutIn left at 80 % (0.3 s, 2 s, 3 s)
  - {behaviour: ramp_cut_in, path: [ramp_0, weave_0], ahead: 22, lead: 10, speed_perc: 80}
flags: {timeout_scenario: true}
