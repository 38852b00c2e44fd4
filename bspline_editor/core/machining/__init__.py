"""From a curve to what a machine follows: its arc length (:mod:`.length`) and lines and circular
arcs within a tolerance (:mod:`.arcs`, :mod:`.lines_and_arcs`); the length kept up to date while a
curve is edited (:mod:`.running_length`); offsets within a tolerance, their loops trimmed
(:mod:`.offset`, :mod:`.offset_path`, :mod:`.offset_trim`). Pure numpy."""

from .arcs import Segment
from .lines_and_arcs import biarcs
from .length import arc_length, parameter_at_length, points_at_equal_length
from .offset import offset
from .running_length import CurveLength

__all__ = ["CurveLength", "Segment", "arc_length", "biarcs", "offset", "parameter_at_length", "points_at_equal_length"]
