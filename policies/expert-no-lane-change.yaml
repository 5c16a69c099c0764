kind: expert
description: The expert that never leaves its lane (validity ladder, docs/validity.md).
params:
  changes_lanes: false
