"""`caad-sim train --stage rl`: CaAD's causality-aware policy alignment, GRPO on the ego policy.

The policy is the driving head's mode choice and trajectory. For each training row G samples are
drawn: a mode from the head's classifier, then a trajectory around that mode's mu with noise
correlated over the 4 s horizon (sigma floored; the marginal head, which has no sigma, uses a fixed
`base_sigma`). Each is driven by the open-loop tracker on the bicycle model and scored as driven
with CaAD's continuous reward (metrics/pdms/, `caad_reward`) against the agents' futures of its
mode (the joint head's prediction) or, with `futures: logged`, the logged ones; EP is measured against the expert's logged plan of the row, and running the row's red light
scores 0. Advantages are z-scored within the row's group and truncated (-1 for an at-fault
collision or a red light, max(0, A) otherwise); the clipped objective moves the classifier and the
trajectories, and the imitation loss (with its supervised forecasting) keeps the model anchored.

The map of a row is what its Observation holds (docs/training.md, "GRPO"): each driving lane
polyline widened to a lane's width, the on-route lanes those the route runs along, the drivable
area the union of the driving and parking lanes; the futures at 0.5 s are interpolated to the
scorer's 0.1 s, as NAVSIM interpolates its 2 Hz poses.

The parts: `config` (RLConfig), `objective` (advantages and the clipped objective), `reward` (the
rollouts' rewards against each mode's futures), `loop` (the GRPO step and the training loop)."""

from caad_sim.train.grpo.config import RLConfig, load_rl_config
from caad_sim.train.grpo.loop import grpo_step, heldout_reward, policy_heads, train_rl
from caad_sim.train.grpo.objective import clipped_objective, correlated_logp, time_correlation, truncated_advantages
from caad_sim.train.grpo.reward import RewardCache, mode_futures, rollout_rewards, row_map

__all__ = ["RLConfig", "RewardCache", "clipped_objective", "correlated_logp", "grpo_step", "heldout_reward", "load_rl_config", "mode_futures", "policy_heads", "rollout_rewards", "row_map", "time_correlation", "train_rl", "truncated_advantages"]
