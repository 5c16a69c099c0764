"""A checkpoint made worse on purpose, for the gate's power study (docs/ci.md): every learned
weight tensor of a checkpoint plus Gaussian noise of `--scale` times that tensor's own standard deviation (seeded).

    python tools/perturb_checkpoint.py --scale 0.1 --seed 0 --out ckpt/caad_noise0.1
"""

from __future__ import annotations

import argparse

import torch

from caad_sim.model import checkpoint
from caad_sim.model.policy import shipped_checkpoint


def perturbed(source, scale: float, seed: int):
    model, cfg = checkpoint.load(source)
    gen = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        for _, t in sorted(model.named_parameters()):  # the learned weights; the plan anchors stay
            if t.numel() > 1:
                t.add_(torch.randn(t.shape, generator=gen) * float(t.std()) * scale)
    return model, cfg


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--checkpoint", default=None, help="the checkpoint folder to perturb (default: the shipped one)")
    ap.add_argument("--scale", type=float, required=True, help="noise std as a share of each tensor's std")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    source = args.checkpoint or shipped_checkpoint()
    model, cfg = perturbed(source, args.scale, args.seed)
    provenance = {**cfg.provenance, "perturbed": {"from": str(args.checkpoint or "shipped"), "scale": args.scale,
                                                  "seed": args.seed}}
    checkpoint.save(args.out, model, provenance)
    print(args.out)


if __name__ == "__main__":
    main()
