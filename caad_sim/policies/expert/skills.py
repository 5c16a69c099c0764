"""What the expert can do, one switch a skill: the params of the `expert` and `expert-plan` kinds.
The full expert has them all; the validity ladder (docs/validity.md) takes one away at a time and
checks that the score of the ability it serves falls.

Perception (`Perception.see`) changes what the expert is shown, before any of its planning:
- `reaction_delay`: the other road users as they were that many seconds ago (the ego's own state
  stays current: a late reaction to others, not a late actuator);
- `perception_range`: only those within that many metres of the ego;
- `sees_vulnerable`: pedestrians and cyclists are not seen at all when False.
The others switch one planning step off (policies/expert/planner.py): lights and stop signs,
lane changes and passes (nudges inside the lane stay), yielding at junctions, and the gap
acceptance against blind flows, whose drivers are then not planned against at all."""

from __future__ import annotations

from collections import deque
from dataclasses import replace
from typing import Annotated

import numpy as np
from pydantic import Field

from caad_sim.scenario.models import Strict

VULNERABLE_KINDS = ("pedestrian", "bicycle")


class ExpertSkills(Strict):
    reaction_delay: Annotated[float, Field(ge=0.0, le=3.0, allow_inf_nan=False, strict=True)] = 0.0
    perception_range: Annotated[float | None, Field(gt=0.0, allow_inf_nan=False, strict=True)] = None
    sees_vulnerable: bool = True
    obeys_signals: bool = True
    changes_lanes: bool = True
    yields: bool = True
    takes_gaps: bool = True


class Perception:
    """The scene as a less able driver perceives it (ExpertSkills' first three fields)."""

    def __init__(self, skills: ExpertSkills):
        self.skills = skills
        self.past: deque = deque()  # (time, agents) of the last reaction_delay seconds

    def see(self, scene):
        k = self.skills
        agents = scene.agents
        if k.reaction_delay > 0.0:
            self.past.append((scene.time, agents))
            while len(self.past) > 1 and self.past[1][0] <= scene.time - k.reaction_delay + 1e-9:
                self.past.popleft()
            agents = self.past[0][1]  # the newest that is at least the delay old (the first, at the start)
        keep = np.ones(len(agents.ids), dtype=bool)
        if k.perception_range is not None:
            keep &= np.hypot(agents.x - scene.ego.x, agents.y - scene.ego.y) <= k.perception_range
        if not k.sees_vulnerable:
            keep &= ~np.isin(agents.kind, VULNERABLE_KINDS)
        if agents is scene.agents and keep.all():
            return scene
        return replace(scene, agents=agents.select(keep))
