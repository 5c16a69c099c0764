"""The CaAD reference planner on the vectorised Observation: features, network, losses, the
checkpoint format, and the Policy that drives with it (`policy.py`). Imports torch when a model is
built or loaded; nothing outside this package and `train/` needs it."""
