"""Reading the files users name: regular files only, a size cap, and allowed folders.

`read_file` is how mrctl reads a record, damper-test or case file: it refuses what is not
a regular file (a directory, a named pipe that would block, ``/dev/zero`` that never
ends, a socket) with a message saying which, refuses files above
`mrctl.limits.max_file_bytes`, and never quotes the content. `check_within` is the rule
for paths written inside files (a case file's ``excitation.file``): they must resolve,
symbolic links followed, inside one of the allowed folders.
"""

from __future__ import annotations

import contextvars
import errno
import os
import stat
from collections.abc import Iterable
from pathlib import Path

from . import limits
from .exceptions import (
    FileAccessError,
    FileMissingError,
    NotARegularFileError,
    PathNotAllowedError,
    SizeLimitError,
)

__all__ = ["read_file", "regular_file", "check_within", "file_kind", "ALLOW_PATHS"]

#: Folders the command line allows for this invocation (``mrctl --allow-path DIR``;
#: `mrctl.cases.load` reads it): a context variable, so that one invocation's choice
#: never leaks into the next. Here, not in `mrctl.cases`, so that the command line can
#: set it without importing the case machinery (numpy, scipy, the controllers).
ALLOW_PATHS: contextvars.ContextVar[tuple[str, ...]] = contextvars.ContextVar(
    "mrctl_allow_paths", default=())


def file_kind(mode: int) -> str:
    """What a ``st_mode`` is: ``"regular file"``, ``"directory"``, ``"named pipe (FIFO)"``,
    ``"character device"``, ``"block device"``, ``"socket"``."""
    for test, kind in ((stat.S_ISREG, "regular file"), (stat.S_ISDIR, "directory"),
                       (stat.S_ISFIFO, "named pipe (FIFO)"), (stat.S_ISCHR, "character device"),
                       (stat.S_ISBLK, "block device"), (stat.S_ISSOCK, "socket")):
        if test(mode):
            return kind
    return "special file"


def _path(path: object, argument: str, what: str) -> str:
    try:
        p = os.fspath(path)  # type: ignore[call-overload]
    except TypeError:
        raise FileAccessError(f"argument `{argument}` = {path!r}: a {what} path must be a "
                              "string or path-like", argument=argument, path=None,
                              reason="not a path") from None
    p = os.fsdecode(p)
    if "\x00" in p:
        raise FileAccessError(f"argument `{argument}`: a {what} path cannot hold a NUL "
                              "character", argument=argument, path=p, reason="not a path")
    return p


def _os_error(exc: OSError, p: str, argument: str, what: str) -> FileAccessError:
    if isinstance(exc, (FileNotFoundError, NotADirectoryError)):
        return FileMissingError(f"{what} not found: {p}", argument=argument, path=p,
                                reason="missing", filename=p)
    if isinstance(exc, PermissionError):
        return FileAccessError(f"{what} {p}: permission denied", argument=argument, path=p,
                               reason="permission denied")
    return FileAccessError(f"{what} {p}: cannot be read ({exc.strerror or exc})",
                           argument=argument, path=p, reason=exc.strerror or str(exc))


def _check_stat(st: os.stat_result, p: str, argument: str, what: str,
                size: bool = True) -> None:
    kind = file_kind(st.st_mode)
    if kind != "regular file":
        raise NotARegularFileError(f"{what} {p} is a {kind}, not a regular file",
                                   argument=argument, path=p, reason="not a regular file",
                                   kind=kind)
    if not size:
        return
    limit = limits.max_file_bytes
    if st.st_size > limit:
        raise SizeLimitError(
            f"{what} {p} is {limits.nbytes(st.st_size)}, above the limit of "
            f"{limits.nbytes(limit)} (mrctl.limits.max_file_bytes); raise it with "
            "mrctl.limits.override(max_file_bytes=...) or MRCTL_MAX_FILE_BYTES",
            argument=argument, path=p, limit="max_file_bytes", requested=st.st_size,
            maximum=limit)


def read_file(path: object, *, argument: str = "path", what: str = "file") -> bytes:
    """The bytes of the regular file ``path``, at most `mrctl.limits.max_file_bytes`.

    The file is opened without blocking (a FIFO is refused, not waited on) and checked
    on the open descriptor, so it cannot be swapped between the check and the read.

    Raises
    ------
    FileMissingError
        No such file (also a `FileNotFoundError`).
    NotARegularFileError
        A directory, named pipe, device or socket (``kind`` says which).
    SizeLimitError
        Larger than `mrctl.limits.max_file_bytes`.
    FileAccessError
        Permission denied, not a path, or another OS error.

    Examples
    --------
    >>> read_file("/dev/null", what="record file")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    mrctl.exceptions.NotARegularFileError: record file /dev/null is a character device, not a ...
    """
    p = _path(path, argument, what)
    try:
        st = os.stat(p)
    except OSError as exc:
        raise _os_error(exc, p, argument, what) from None
    _check_stat(st, p, argument, what)
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0) \
        | getattr(os, "O_BINARY", 0)
    try:
        fd = os.open(p, flags)
    except OSError as exc:
        raise _os_error(exc, p, argument, what) from None
    try:
        _check_stat(os.fstat(fd), p, argument, what)
        chunks: list[bytes] = []
        total, limit = 0, limits.max_file_bytes
        while True:
            chunk = os.read(fd, min(1 << 20, limit + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
            if total > limit:
                raise SizeLimitError(
                    f"{what} {p} grew above the limit of {limits.nbytes(limit)} while it "
                    "was read (mrctl.limits.max_file_bytes)", argument=argument, path=p,
                    limit="max_file_bytes", requested=total, maximum=limit)
    except OSError as exc:
        if exc.errno == errno.EISDIR:
            raise NotARegularFileError(f"{what} {p} is a directory, not a regular file",
                                       argument=argument, path=p, reason="not a regular file",
                                       kind="directory") from None
        raise _os_error(exc, p, argument, what) from None
    finally:
        os.close(fd)
    return b"".join(chunks)


def regular_file(path: object, *, argument: str = "path", what: str = "file",
                 size_limit: bool = True) -> str:
    """``path`` as a string if it names a regular file (symbolic links followed) of at
    most `mrctl.limits.max_file_bytes` (unless ``size_limit`` is false), for a reader
    that opens the file itself (h5py); the errors are those of `read_file`.

    Examples
    --------
    >>> regular_file("/tmp", what="result file")
    Traceback (most recent call last):
    ...
    mrctl.exceptions.NotARegularFileError: result file /tmp is a directory, not a regular file
    """
    p = _path(path, argument, what)
    try:
        st = os.stat(p)
    except OSError as exc:
        raise _os_error(exc, p, argument, what) from None
    _check_stat(st, p, argument, what, size_limit)
    return p


def check_within(path: object, roots: Iterable[object], *, argument: str,
                 what: str = "file") -> Path:
    """The resolved ``path`` (symbolic links followed) if it lies inside one of ``roots``
    (each resolved the same way), else a `PathNotAllowedError` that lists them.

    Examples
    --------
    >>> check_within("/etc/passwd", ["/tmp"], argument="excitation.file")
    Traceback (most recent call last):
    ...
    mrctl.exceptions.PathNotAllowedError: /etc/passwd is outside the folders a file may use ...
    """
    p = Path(_path(path, argument, what))
    try:
        resolved = p.resolve()
    except (OSError, RuntimeError) as exc:  # a symlink loop
        raise FileAccessError(f"{p} cannot be resolved ({exc})", argument=argument,
                              path=str(p), reason="cannot be resolved") from None
    allowed = []
    for r in roots:
        try:
            root = Path(_path(r, argument, "folder")).resolve()
        except (OSError, RuntimeError):
            continue
        allowed.append(root)
        if resolved == root or root in resolved.parents:
            return resolved
    names = ", ".join(str(r) for r in allowed) or "none"
    raise PathNotAllowedError(
        f"{p} is outside the folders a {what} may use ({names}); allow its folder "
        "explicitly (allow_paths=[...]; on the command line mrctl --allow-path DIR)",
        argument=argument, path=str(p), reason="outside the allowed folders",
        roots=[str(r) for r in allowed])
