"""The old home of the core tests' helpers, kept only for ``tests/test_io.py`` (outside the core's tests):
everything is in :mod:`oracles_core` now, and the generators' own tests are in
``test_core_knot_generators.py``. Import from ``oracles_core``; this file goes when nothing imports it.
"""

from oracles_core import *  # noqa: F401,F403
from oracles_core import __all__  # noqa: F401
