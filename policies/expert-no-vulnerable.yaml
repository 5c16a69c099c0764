kind: expert
description: The expert blind to pedestrians and cyclists (validity ladder, docs/validity.md).
params:
  sees_vulnerable: false
