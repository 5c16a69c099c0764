kind: expert
description: The expert seeing other road users as they were 1.0 s ago (validity ladder, docs/validity.md).
params:
  reaction_delay: 1.0
