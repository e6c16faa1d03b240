"""Makes `tests/catalogue.py` importable as `catalogue` (and `tests.catalogue`) everywhere,
and keeps unified-planning's engine credits out of the captured output: UP keeps the stream
it was handed first, which pytest closes after the test that first printed credits."""

import sys
from pathlib import Path

from unified_planning.environment import get_environment

_TESTS = Path(__file__).resolve().parent
for _path in (str(_TESTS), str(_TESTS.parent)):
    if _path not in sys.path:
        sys.path.insert(0, _path)

get_environment().credits_stream = None
