"""``python -m flightdyn`` runs the command line."""

import sys

from flightdyn.cli import main

sys.exit(main())
