"""`caad-sim train --stage rl`: CaAD's causality-aware policy alignment, GRPO on the ego policy.

For each training row and each joint scene mode m, G ego rollouts are drawn from the Gaussian
ego head N(mu_m, sigma_m) (sigma floored), and scored with CaAD's continuous reward
(metrics/pdms/, `caad_reward`) against the agents' futures of the same mode (the joint head's
prediction) or, with `futures: logged`, the logged ones. Advantages are z-scored within each
(row, mode) group and truncated (-1 for an at-fault collision, max(0, A) otherwise); the clipped
objective moves the ego policy, and the imitation loss (with its supervised forecasting) keeps the
model anchored. Model A, the Base model (no joint module), runs the same loop on its marginal
planning modes, around which it has no sigma: a fixed one (`base_sigma`) is used.

The map of a row is what its Observation holds (docs/training.md, "GRPO"): each driving lane
polyline widened to a lane's width, the on-route lanes those the route runs along, the drivable
area the union of the driving and parking lanes; rollouts and futures at 0.5 s are interpolated to
the scorer's 0.1 s, as NAVSIM interpolates its 2 Hz poses.

The parts: `config` (RLConfig), `objective` (advantages and the clipped objective), `reward` (the
rollouts' rewards against each mode's futures), `loop` (the GRPO step and the training loop)."""

from caad_sim.train.grpo.config import RLConfig, load_rl_config
from caad_sim.train.grpo.loop import grpo_step, heldout_reward, policy_heads, train_rl
from caad_sim.train.grpo.objective import clipped_objective, gaussian_logp, truncated_advantages
from caad_sim.train.grpo.reward import RewardCache, mode_futures, rollout_rewards, row_map

__all__ = ["RLConfig", "RewardCache", "clipped_objective", "gaussian_logp", "grpo_step", "heldout_reward", "load_rl_config", "mode_futures", "policy_heads", "rollout_rewards", "row_map", "train_rl", "truncated_advantages"]
