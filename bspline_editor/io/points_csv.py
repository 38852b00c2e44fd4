"""Sampled curve points as CSV: ``t,x,y`` rows that read back exactly."""

from __future__ import annotations

import io as _io

from ..core import Curve, sample_parameters  # sample_parameters: re-exported, public here too
from .files import write_atomic

__all__ = ["export_points_csv", "sample_parameters"]


def export_points_csv(curve: Curve, path, samples_per_span: int = 32) -> None:
    """Write sampled curve points as CSV (header ``t,x,y``), atomically.

    ``samples_per_span`` parameters per non-empty span of the domain, evenly
    spaced, the span's left end included and the domain's right end added once.
    Numbers are written with ``repr``, so they read back exactly.
    """
    if not isinstance(curve, Curve):
        raise ValueError(f"expected a Curve, got {type(curve).__name__}")
    if isinstance(samples_per_span, bool) or not isinstance(samples_per_span, int) or samples_per_span < 1:
        raise ValueError(f"samples_per_span must be an integer >= 1, got {samples_per_span!r}")
    t = sample_parameters(curve, samples_per_span)
    xy = curve.evaluate(t)
    out = _io.StringIO()
    out.write("t,x,y\n")
    for ti, (x, y) in zip(t.tolist(), xy.tolist()):
        out.write(f"{ti!r},{x!r},{y!r}\n")
    write_atomic(path, out.getvalue())
