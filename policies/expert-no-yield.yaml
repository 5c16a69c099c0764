kind: expert
description: The expert that never yields at junctions (validity ladder, docs/validity.md).
params:
  yields: false
