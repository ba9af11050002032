"""``python -m minidiarc.bench [--quick] [--json]``."""

import sys

from .command import main

sys.exit(main())
