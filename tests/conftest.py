"""Test setup: Qt runs offscreen so that a plain ``pytest`` works without a screen."""

import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
