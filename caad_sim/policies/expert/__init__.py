"""The privileged expert, in the spirit of PDM-Closed: proposals (paths x IDM target speeds),
rolled out with the ego's own bicycle model, scored together in one batched call."""

from caad_sim.policies.expert.planner import ExpertPlanPolicy, ExpertPolicy

__all__ = ["ExpertPlanPolicy", "ExpertPolicy"]
