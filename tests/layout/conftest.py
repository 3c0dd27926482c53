"""The layout tests import their helpers from `fakes.py` next to them."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
