"""Files on disk: reading a bounded text file, and writing one atomically."""

from __future__ import annotations

import errno
import os
import stat
import tempfile
from pathlib import Path

from .errors import DocumentError

__all__ = ["MAX_BYTES", "NotRegularFileError", "WriteError", "output_target", "read_text", "write_atomic"]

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


class WriteError(OSError):
    """A file that was not written: its text is the message alone (no ``[Errno n]``), ``errno`` kept when known."""

    def __str__(self) -> str:
        return self.strerror or super().__str__()


class NotRegularFileError(WriteError):
    """The output path is (or links to) a device, FIFO, socket or folder: it is never replaced by a file."""


_KINDS = (
    (stat.S_ISDIR, "a folder"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISFIFO, "a FIFO (named pipe)"),
    (stat.S_ISSOCK, "a socket"),
)


def output_target(path) -> Path:
    """The file that writing to ``path`` replaces: ``path``, or the file a symbolic link there points to.

    A symbolic link is followed (the link stays, its target gets the new data).
    Raises :class:`NotRegularFileError` when that target exists and is not a
    regular file (a device, FIFO, socket or folder): replacing it with a regular
    file would destroy it, so it is refused. Does not open the file (a FIFO would block).
    """
    given = os.path.abspath(os.fspath(path))
    target = os.path.realpath(given)
    try:
        mode = os.stat(target).st_mode
    except FileNotFoundError:
        return Path(target)
    except OSError as exc:
        raise WriteError(exc.errno, f"cannot reach the file: {exc.strerror or exc}") from None
    if not stat.S_ISREG(mode):
        kind = next((text for test, text in _KINDS if test(mode)), "a special file")
        where = f"it is a symbolic link to {target}, {kind}" if os.path.islink(given) else f"it is {kind}"
        raise NotRegularFileError(None, f"{where}, not a regular file; not replaced")
    return Path(target)


def _new_file_mode(path: Path) -> int:
    """The permissions the file should end with: the old file's, else ``0o666`` less the umask."""
    try:
        return path.stat().st_mode & 0o777
    except OSError:
        mask = os.umask(0)
        os.umask(mask)
        return 0o666 & ~mask


#: The random part ``tempfile`` puts in a name, and the dots and ``.tmp`` around it.
_TEMP_OVERHEAD = 8 + len("..") + len(".tmp")


def _temp_prefix(path: Path) -> str:
    """``.`` and as much of the file's name as keeps the temporary name within the folder's name limit."""
    try:
        name_max = os.pathconf(path.parent, "PC_NAME_MAX")
    except (OSError, ValueError, AttributeError):
        name_max = 255
    stem = path.name[:32]
    while stem and len(os.fsencode(stem)) + _TEMP_OVERHEAD > name_max:
        stem = stem[:-1]
    return f".{stem}."


def _write_all(fd: int, raw: bytes) -> None:
    view = memoryview(raw)
    while view:
        view = view[os.write(fd, view) :]


def _fsync_folder(folder: Path) -> None:
    """Make the rename itself durable (where the system lets a folder be opened)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def write_atomic(path, data: str | bytes) -> None:
    """Write ``data`` (text as UTF-8) to ``path`` through a temporary file in the same folder and ``os.replace``.

    Every file the editor writes goes through here (documents, recovery files,
    DXF, SVG, CSV, PNG). The temporary file (``.`` + the start of the name + a
    random part + ``.tmp``, always within the folder's name limit) is written in
    full, ``fsync``-ed and given the old file's permissions before the rename,
    and removed if anything fails, so ``path`` is always either the old or the
    new file: a full disk leaves the old file byte for byte. A symbolic link is
    followed: its target is replaced and the link kept. A path that is (or links
    to) anything but a regular file is refused (:func:`output_target`). Any
    failure is a :class:`WriteError` (an ``OSError``) with a message for the user.
    """
    path = output_target(path)
    folder = path.parent
    if not folder.is_dir():
        raise WriteError(errno.ENOENT, f"the folder {folder} does not exist")
    mode = _new_file_mode(path)
    raw = data.encode("utf-8") if isinstance(data, str) else bytes(data)
    try:
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=_temp_prefix(path), suffix=".tmp")
    except OSError as exc:
        raise WriteError(exc.errno, f"cannot create a file in {folder}: {exc.strerror or exc}") from None
    kept = "the old file is unchanged" if path.exists() else "nothing was written"
    try:
        try:
            _write_all(fd, raw)
            os.fsync(fd)
        finally:
            os.close(fd)
        try:
            os.chmod(tmp, mode)
        except OSError:  # pragma: no cover - e.g. a file system without permissions
            pass
        os.replace(tmp, path)
        tmp = None
    except OSError as exc:
        raise WriteError(exc.errno, f"{exc.strerror or exc}; {kept}") from None
    finally:
        if tmp is not None:
            try:
                os.unlink(tmp)
            except OSError:
                pass
    _fsync_folder(folder)
