"""`python -m caad_sim` is the `caad-sim` command."""

import sys

from caad_sim.cli.main import main

sys.exit(main())
