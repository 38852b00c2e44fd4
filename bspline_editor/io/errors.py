"""The one error of reading a file: :class:`DocumentError`."""

from __future__ import annotations

__all__ = ["DocumentError"]


class DocumentError(ValueError):
    """A file that is not a valid bspline-editor document (or other input file); the message says what and where."""
