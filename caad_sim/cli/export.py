"""`caad-sim export`: a checkpoint's plan as an ONNX graph, which `caad` then runs in ONNX Runtime."""

from __future__ import annotations


def cmd_export(args) -> int:
    from caad_sim.model.export import export

    path = export(args.checkpoint)
    print(f"wrote {path}: `--policy caad --checkpoint {args.checkpoint}` now runs it in ONNX Runtime")
    return 0


def add(sub) -> None:
    ex = sub.add_parser("export", help="write a checkpoint's plan as plan.onnx, which runs about twice as fast",
                        description="Export a CaAD checkpoint's network and plan choice to DIR/plan.onnx (torch.export "
                                    "with the agent and map slots dynamic; 10-20 s), checked against the network "
                                    "before it is written. `--policy caad` runs a folder's plan.onnx in ONNX Runtime "
                                    "when it was exported from the folder's own config and weights, and the network "
                                    "traced with TorchScript otherwise (docs/policies.md). Needs the export extra: "
                                    "pip install 'caad-sim[export]'.")
    ex.add_argument("checkpoint", metavar="DIR", help="a checkpoint folder (config.json, model.safetensors)")
    ex.set_defaults(func=cmd_export)
