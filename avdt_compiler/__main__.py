"""`python -m avdt_compiler` runs the command line."""

import sys

from .commands import main

sys.exit(main())
