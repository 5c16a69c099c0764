kind: expert
description: Privileged PDM-Closed-style expert (reads the Scene and MapData); the reference driver.
