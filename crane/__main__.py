"""``python -m crane``: see :mod:`crane.cli.main`."""
import sys

from crane.cli.main import main

sys.exit(main())
