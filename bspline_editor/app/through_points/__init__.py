"""The through-points mode: the curve interpolates data points that the user drags, adds and deletes.

* :mod:`.mode` -- the controller: follows the document, turns the user's actions into steps;
* :mod:`.items` -- the data points, the parameter ticks and the compared curves in the plots;
* :mod:`.panel` -- the side menu's "Curve from points" group.

The rules themselves are Qt-free: :mod:`bspline_editor.editing.through_points`.
"""

from .mode import ThroughPointsMode

__all__ = ["ThroughPointsMode"]
