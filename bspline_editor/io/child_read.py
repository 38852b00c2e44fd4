"""The worker process's side of a background read (no Qt): run a reader, send its answer back through a pipe.

:func:`run_reader` is the target of the process the window starts for a large
file (:mod:`bspline_editor.app.files.background_read`). It calls ``reader(path)``
(a module-level function, e.g. :func:`bspline_editor.io.import_dxf`) and sends
``(value, error)``: a :class:`~bspline_editor.core.Curve` goes as the arrays and
numbers :meth:`~bspline_editor.core.Curve.construct_fast` takes (nothing
derived, no cache), an error as it is when it is a :class:`ValueError` (a
``DocumentError`` among them), else as a ``RuntimeError`` with its text.
"""

from __future__ import annotations

import copyreg

import numpy as np

from ..core import Curve

__all__ = ["portable_error", "run_reader"]


def _curve_parts(curve: Curve):
    weights = curve.given_weights  # None when the reader gave none: the curve comes back as it was made
    return Curve.construct_fast, (np.asarray(curve.points), curve.degree, np.asarray(curve.knots), curve.closed, None, weights)


def portable_error(error: BaseException) -> BaseException:
    """``error`` as it can cross the pipe: a :class:`ValueError` as it is, anything else as its text."""
    if isinstance(error, ValueError):
        return error
    return RuntimeError(f"{type(error).__name__}: {error}")


def run_reader(connection, reader, path: str) -> None:
    """In the worker process: ``reader(path)``, sent through ``connection`` as ``(value, error)``."""
    copyreg.pickle(Curve, _curve_parts)
    try:
        outcome = (reader(path), None)
    except BaseException as exc:  # noqa: BLE001 - whatever the reader raises is said to the user
        outcome = (None, portable_error(exc))
    try:
        connection.send(outcome)
    except Exception as exc:  # noqa: BLE001 - a value that cannot be sent
        connection.send((None, RuntimeError(f"the result cannot be handed over: {exc}")))
    connection.close()
