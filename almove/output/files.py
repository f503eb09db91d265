"""Writing output files atomically: a run that fails leaves an existing file as it was and
never a partial one.

Atomicity is for regular files: a path that exists and is something else (a named pipe, a
device such as /dev/stdout or /dev/null) is written into directly, never replaced; a symbolic
link to a regular file is kept, and the file it points to replaced.
"""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import TextIO


def _mode_for(path: Path) -> int:
    """The permissions the file would have had if written in place: an existing file's, else
    the umask's (mkstemp makes its files private)."""
    try:
        return path.stat().st_mode & 0o777
    except FileNotFoundError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def _kind(path: Path) -> int | None:
    """The file type bits of what ``path`` names (following symbolic links), None if nothing."""
    try:
        return stat.S_IFMT(os.stat(path).st_mode)
    except (FileNotFoundError, NotADirectoryError):
        return None


def _open(fd_or_path, binary: bool):
    if binary:
        return open(fd_or_path, "wb")
    return open(fd_or_path, "w", encoding="utf-8", newline="\n")


@contextlib.contextmanager
def atomic_file(path: str | Path, binary: bool = False) -> Iterator:
    """A file written beside ``path`` and renamed over it only when the block succeeds; for a
    path that exists and is not a regular file, that file itself. An OSError names ``path``,
    never the temporary file."""
    path = Path(path)
    try:
        kind = _kind(path)
        if kind == stat.S_IFDIR:
            raise IsADirectoryError(21, os.strerror(21))
        if kind is not None and kind != stat.S_IFREG:
            with _open(path, binary) as out:  # a pipe or a device: nothing to replace
                yield out
            return
        # Through a symbolic link, the file it points to is replaced, never the link itself.
        yield from _through_temporary(path.resolve() if path.is_symlink() else path, binary)
    except OSError as e:
        raise OSError(e.errno, e.strerror, str(path)) from None


def _through_temporary(path: Path, binary: bool) -> Iterator:
    fd, temp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent or ".")
    try:
        with _open(fd, binary) as out:
            yield out
        os.chmod(temp, _mode_for(path))
        os.replace(temp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temp)
        raise


def atomic_text(path: str | Path) -> contextlib.AbstractContextManager[TextIO]:
    return atomic_file(path)


def atomic_binary(path: str | Path) -> contextlib.AbstractContextManager:
    return atomic_file(path, binary=True)
