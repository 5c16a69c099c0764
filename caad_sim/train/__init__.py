"""Training the CaAD reference planner: closed-loop data collection from the expert (with control
noise and DAgger), the columnar dataset, and imitation."""
