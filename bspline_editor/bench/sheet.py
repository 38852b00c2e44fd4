"""A drawing sheet of the make-up of QCAD's DIN 7200 template, for the drawing benchmark.

The issue's real case, QCAD's DIN 7200 template (1 404 lines, 260 splines, 50 circles: about 1 700
curves), is not on this machine (no QCAD package, no download). :func:`write_sheet` writes a DXF of
the same make-up with ezdxf, the same every time (a fixed seed): an A0 frame's border ticks as 1 404
short LINEs, 260 open cubic SPLINEs of 6 to 12 control points (smooth random profiles, as a drawing's
contours), and 50 CIRCLEs. It is a stand-in of the same counts and kinds, not the template: the
figures it gives are said as such.

The drawing benchmark (``--sheet``) opens it as File ▸ Import DXF does (a new window to its first
paint) and drags a control point of its largest spline, side by side with that spline alone.
"""

from __future__ import annotations

__all__ = ["LINES", "SPLINES", "CIRCLES", "write_sheet"]

LINES, SPLINES, CIRCLES = 1404, 260, 50
#: The sheet's size (A0 landscape, millimetres).
WIDTH, HEIGHT = 1189.0, 841.0


def write_sheet(path: str) -> int:
    """Write the sheet to ``path`` (a DXF R2010); the number of entities written."""
    import ezdxf
    import numpy as np

    rng = np.random.default_rng(7200)
    doc = ezdxf.new("R2010")
    msp = doc.modelspace()
    for i in range(LINES // 2):  # the border's ticks, top and bottom
        x = 10.0 + (WIDTH - 20.0) * i / (LINES // 2 - 1)
        msp.add_line((x, 10.0), (x, 14.0))
        msp.add_line((x, HEIGHT - 14.0), (x, HEIGHT - 10.0))
    for _ in range(SPLINES):
        m = int(rng.integers(6, 13))
        start = np.array([60.0 + rng.random() * (WIDTH - 200.0), 60.0 + rng.random() * (HEIGHT - 200.0)])
        points = start + np.cumsum(rng.normal(0.0, 12.0, (m, 2)), axis=0)
        msp.add_open_spline([(float(x), float(y), 0.0) for x, y in points], degree=3)
    for _ in range(CIRCLES):
        centre = (60.0 + rng.random() * (WIDTH - 120.0), 60.0 + rng.random() * (HEIGHT - 120.0))
        msp.add_circle(centre, float(rng.uniform(3.0, 30.0)))
    doc.saveas(path)
    return LINES + SPLINES + CIRCLES
