"""Puts the repository root on ``sys.path``, so that a benchmark can import ``tests._peers``.

A benchmark is run as a script from the repository root (``python benchmarks/bench_cable.py``,
as benchmarks/README.md documents), and Python then puts only ``benchmarks/`` on ``sys.path``.
The case builders and peer harnesses it shares with the tests live in ``tests/_peers``, which is
not installed (the package installs ``src/`` only), so the root is added here, once, for every
benchmark: each imports this module before ``tests._peers``.
"""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))
