kind: expert
description: The expert ignoring traffic lights and stop signs (validity ladder, docs/validity.md).
params:
  obeys_signals: false
