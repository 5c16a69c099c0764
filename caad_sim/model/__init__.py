"""The CaAD reference planner on the vectorised Observation: features, network, losses and the
checkpoint format. Imports torch; nothing outside `policies/caad.py` and `train/` needs it."""
