kind: expert
description: "The expert without gap acceptance, blind flows not planned against (validity ladder, docs/validity.md)."
params:
  takes_gaps: false
