"""`caad-sim train`: the CaAD reference planner, by imitation or GRPO."""

from __future__ import annotations

from caad_sim.cli.common import _error, _positive


def cmd_train(args) -> int:
    if args.stage == "rl":
        from caad_sim.train.grpo import load_rl_config, train_rl

        if not args.init:
            return _error("--init: expected the imitation checkpoint that GRPO post-trains (--stage rl)")
        cfg = load_rl_config(args.rl_config)
        cfg = cfg.model_copy(update={k: v for k, v in (("seed", args.seed), ("steps", args.steps),
                                                       ("futures", args.futures)) if v is not None})
        if args.steps is not None:  # --steps is the budget, over an `epochs` in the YAML
            cfg = cfg.model_copy(update={"epochs": None})
        result = train_rl(args.data, args.init, args.out, cfg, progress=not args.quiet)
        print(result["report"])
        return 0
    from caad_sim.train.imitation import train

    result = train(args.data, args.config, args.out, progress=not args.quiet, seed=args.seed, epochs=args.epochs,
                   init=args.init)
    print(result["report"])
    return 0


def add(sub) -> None:
    tr = sub.add_parser("train", help="train the CaAD reference planner by imitation",
                        description="Train on one or more data folders from `caad-sim collect`, selecting the epoch "
                                    "on a held-out part of their routes; writes a checkpoint folder (config.json, "
                                    "model.safetensors), the loss curves (PNG and Rerun) and the held-out errors. "
                                    "--stage rl post-trains --init with GRPO, selecting the step by the held-out "
                                    "reward.")
    tr.add_argument("--data", required=True, nargs="+", metavar="DIR", help="data folder(s)")
    from caad_sim.model.config import PRESETS  # pydantic only: the parser is built before every command

    tr.add_argument("--config", default="caad-small", metavar="NAME|FILE",
                    help=f"a named configuration ({', '.join(PRESETS)}) or a YAML file of TrainConfig fields "
                         "(default: caad-small)")
    tr.add_argument("--out", required=True, help="the checkpoint folder to write")
    tr.add_argument("--seed", type=int, help="training seed (default: the config's)")
    tr.add_argument("--epochs", type=_positive, help="epochs (default: the config's)")
    tr.add_argument("--init", metavar="DIR", help="start from this checkpoint's weights (same model config); "
                    "with --stage rl, the checkpoint GRPO post-trains")
    tr.add_argument("--stage", choices=["il", "rl"], default="il",
                    help="il: imitation (default); rl: GRPO post-training of --init's ego policy with CaAD's reward "
                         "(docs/training.md, \"GRPO\")")
    tr.add_argument("--rl-config", metavar="FILE.yaml", help="--stage rl: a YAML file of RLConfig fields")
    tr.add_argument("--steps", type=_positive, help="--stage rl: GRPO steps (default: the RL config's)")
    tr.add_argument("--futures", choices=["predicted", "logged"],
                    help="--stage rl: score each mode's rollouts against the joint head's agent futures of that "
                         "mode (predicted, the paper's appendix) or the logged ones (its NAVSIM section)")
    tr.add_argument("--quiet", action="store_true", help="no progress bar")
    tr.set_defaults(func=cmd_train)

