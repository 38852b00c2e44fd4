"""Files on disk: reading a bounded text file, and writing one atomically."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from .errors import DocumentError

__all__ = ["MAX_BYTES", "read_text", "write_atomic"]

#: No document or input file larger than this is read.
MAX_BYTES = 10 * 1024 * 1024


def read_text(path, what: str = "document", max_bytes: int | None = None) -> str:
    """The UTF-8 text of the file at ``path`` (at most ``max_bytes``, by default :data:`MAX_BYTES`);
    any problem is a :class:`DocumentError` naming the file and, for a file too large, the limit."""
    limit = MAX_BYTES if max_bytes is None else max_bytes
    megabytes = f"{limit / (1024 * 1024):g} MB"
    path = Path(path)
    name = str(path)
    try:
        if not path.exists():
            raise DocumentError(f"{name}: no such file")
        if not path.is_file():
            raise DocumentError(f"{name}: not a file")
        size = path.stat().st_size
        if size > limit:
            raise DocumentError(
                f"{name}: the file is {size / 1e6:.1f} MB, larger than the {megabytes} a {what} may have"
            )
        with open(path, "rb") as f:
            raw = f.read(limit + 1)
    except DocumentError:
        raise
    except OSError as exc:
        raise DocumentError(f"{name}: cannot read the file: {exc.strerror or exc}") from None
    if len(raw) > limit:
        raise DocumentError(f"{name}: the file is larger than the {megabytes} a {what} may have")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise DocumentError(f"{name}: not UTF-8 text (bad byte at offset {exc.start})") from None
    if not text.strip():
        raise DocumentError(f"{name}: the file is empty")
    return text


def _new_file_mode(path: Path) -> int:
    """The permissions the file should end with: the old file's, else ``0o666`` less the umask."""
    try:
        return path.stat().st_mode & 0o777
    except OSError:
        mask = os.umask(0)
        os.umask(mask)
        return 0o666 & ~mask


def write_atomic(path, data: str | bytes) -> None:
    """Write ``data`` (text as UTF-8) to ``path`` through a temporary file in the same folder and ``os.replace``.

    The temporary file is flushed and ``fsync``-ed before the rename, and removed
    if anything fails, so ``path`` is always either the old or the new file.
    """
    path = Path(os.path.realpath(path))  # through a symbolic link: replace the file it points to
    folder = path.parent
    mode = _new_file_mode(path)
    raw = data.encode("utf-8") if isinstance(data, str) else data
    tmp = None
    try:
        with tempfile.NamedTemporaryFile("wb", dir=folder, prefix=f".{path.name}.", suffix=".tmp", delete=False) as f:
            tmp = f.name
            f.write(raw)
            f.flush()
            os.fsync(f.fileno())
        try:
            os.chmod(tmp, mode)
        except OSError:  # pragma: no cover - e.g. a file system without permissions
            pass
        os.replace(tmp, path)
        tmp = None
    finally:
        if tmp is not None:
            try:
                os.unlink(tmp)
            except OSError:
                pass
