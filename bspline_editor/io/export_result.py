"""What an export wrote: :class:`ExportResult`, shared by the DXF and SVG writers."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["ExportResult"]


@dataclass(frozen=True)
class ExportResult:
    """One written file: ``path``; ``kind`` (``"DXF spline"``, ``"DXF polyline"``, ``"SVG path"``);
    ``exact`` (the file holds the curve itself, to rounding); ``max_deviation`` the *measured*
    largest distance between the curve and what was written, in the curve's units (0.0 when
    exact); ``tolerance`` the tolerance it had to meet (``None`` when exact); ``count`` and
    ``items``: what the file holds, e.g. ``10`` ``"control points"``."""

    path: str
    kind: str
    exact: bool
    max_deviation: float
    tolerance: float | None
    count: int
    items: str

    def summary(self) -> str:
        """One line for the status bar and the command line."""
        if self.exact:
            return f"{self.kind}, exact: {self.count} {self.items}"
        return (
            f"{self.kind}: {self.count} {self.items}, measured deviation {self.max_deviation:.3g} "
            f"(tolerance {self.tolerance:.3g})"
        )
