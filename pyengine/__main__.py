"""``python -m pyengine``: the ``episodic`` command line."""
import sys

from .cli import main

sys.exit(main())
