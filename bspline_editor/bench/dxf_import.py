"""The DXF import benchmark: :func:`~bspline_editor.io.import_dxf` of a closed spline of ``10^4`` control points.

``import_closed_ms()`` writes ``examples.wave(10^4, 3, closed=True)`` with
:func:`~bspline_editor.io.export_dxf` (a clamped SPLINE with flag 1, as the editor
writes every closed curve) and returns the median wall time, in milliseconds, of
reading it back as the closed curve (the figure the bench JSON reports as
``import_dxf_closed_10k_ms``; target below 1000). ``python -m
bspline_editor.bench.dxf_import [--quick] [--no-xdata] [N ...]`` prints the figures
for other sizes as JSON; ``--no-xdata`` reads the file without the editor's XDATA,
as one from another program (the seam solved for by ``closed_from_clamped``).
"""

from __future__ import annotations

import json
import os
import sys
import tempfile

from .timing import median_ms

__all__ = ["TARGET_MS", "import_closed_ms", "main"]

#: Target of ``import_closed_ms()`` for ``10^4`` points, in milliseconds.
TARGET_MS = 1000.0


def _write(n: int, path: str, xdata: bool) -> None:
    from .. import examples, io

    io.export_dxf(examples.wave(n, 3, closed=True), path)
    if not xdata:
        import ezdxf

        from ..io.dxf_knots import APPID

        doc = ezdxf.readfile(path)
        for spline in doc.modelspace().query("SPLINE"):
            spline.discard_xdata(APPID)
        doc.saveas(path)


def import_closed_ms(n: int = 10_000, repeats: int = 5, xdata: bool = True) -> float:
    """Median milliseconds of ``import_dxf`` of the closed ``wave(n, 3)`` over ``repeats`` runs (file written once)."""
    from .. import io

    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "closed.dxf")
        _write(n, path, xdata)
        (curve,) = io.import_dxf(path)  # warm-up, and the work is what it should be
        if not (curve.closed and curve.n == n):
            raise AssertionError(f"the closed spline came back with closed={curve.closed}, n={curve.n}")
        return median_ms(lambda: io.import_dxf(path), repeats)


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    repeats = 2 if "--quick" in argv else 5
    xdata = "--no-xdata" not in argv
    sizes = [int(a) for a in argv if a.isdigit()] or [10_000]
    print(json.dumps({f"import_dxf_closed_{n}_ms": round(import_closed_ms(n, repeats, xdata), 3) for n in sizes}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
