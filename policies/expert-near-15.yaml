kind: expert
description: The expert seeing road users within 15 m only (validity ladder, docs/validity.md).
params:
  perception_range: 15.0
