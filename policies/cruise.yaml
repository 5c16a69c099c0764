kind: cruise
description: Follows the route at a fixed 8 m/s and ignores everything (a blind lower bound).
params: {speed: 8.0}
