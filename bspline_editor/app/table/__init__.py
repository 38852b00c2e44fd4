"""The points and knots tables: models that follow the document row by row, and their dock."""

from .dock import TableDock
from .models import KnotsModel, PointsModel

__all__ = ["KnotsModel", "PointsModel", "TableDock"]
