"""``python -m bspline_editor.bench``: the core benchmark, or with ``--drag`` the window's drag benchmark, or
with ``--import`` the import benchmark (the window's event loop while a large file is read), or with
``--import-points`` File ▸ Import points… of a large file end to end, or with ``--drawing`` (also beside ``--drag``)
the drags, pan, zoom and opening of a drawing of many curves, or with ``--erbs`` ERBS sampling against
the B-spline of the same knots (with ``--erbs --drag`` a blending spline's local-point drag against the
B-spline's control-point drag), or with ``--length`` what the length readouts add to a drag step, or with
``--joins`` the deviation between two 1000-point curves."""

from __future__ import annotations

import sys


def main(argv=None) -> int:
    """Dispatch: ``--drag`` goes to :func:`.drag.main` (imported lazily: it needs Qt), anything else to :func:`.core.main`."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if "--erbs" in argv and "--drag" in argv:
        from . import erbs_drag

        return erbs_drag.main(argv)
    if "--erbs" in argv:
        from . import erbs

        return erbs.main([a for a in argv if a != "--erbs"])
    if "--joins" in argv:
        from . import joins

        return joins.main([a for a in argv if a != "--joins"])
    if "--import-points" in argv:
        from . import import_points_end_to_end

        return import_points_end_to_end.main([a for a in argv if a != "--import-points"])
    if "--import" in argv:
        from . import import_read

        return import_read.main([a for a in argv if a != "--import"])
    if "--drawing" in argv:
        from . import drawing

        return drawing.main(argv)
    if "--length" in argv:
        from . import length_readout

        return length_readout.main([a for a in argv if a != "--length"])
    if "--drag" in argv:
        from . import drag

        return drag.main([a for a in argv if a != "--drag"])
    from . import core

    return core.main(argv)


if __name__ == "__main__":
    sys.exit(main())
