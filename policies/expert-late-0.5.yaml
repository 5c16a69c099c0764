kind: expert
description: The expert seeing other road users as they were 0.5 s ago (validity ladder, docs/validity.md).
params:
  reaction_delay: 0.5
