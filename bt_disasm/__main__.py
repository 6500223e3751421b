"""``python -m bt_disasm``: the same command line as ``bt-disasm``."""

import sys

from bt_disasm.cli import main

sys.exit(main())
