"""Input files: the one way every reader of the package (track, vehicle,
layout, defect files, measured CSV tables) gets the bytes of a file.

    raw = read_bytes(path, "measured profile")       # bytes, at most the cap
    text = read_text(path, "measured profile")       # UTF-8, a BOM dropped

Rules, each a WrIOError or WrValueError that names the file:
- the path is a str, bytes or os.PathLike (an int would be taken by open()
  as a file descriptor: refused);
- only a regular file is read.  The file is opened with O_NONBLOCK and
  checked with fstat before any read, so a FIFO without a writer, a
  terminal or a device such as /dev/zero is refused at once instead of
  blocking or growing without end;
- at most ``limit`` bytes (a size above it is refused before reading; a
  file that grows while read is cut at limit + 1 and refused too);
- text is UTF-8; a decode error names the file and the byte offset, and a
  leading byte-order mark is dropped (spreadsheets write one).
"""
from __future__ import annotations

import os
import stat

from . import errors
from ._native import lib
from .memory import require

__all__ = ["CONFIG_MAX", "DATA_MAX", "read_bytes", "read_text"]

#: cap of a configuration file (track, vehicle, layout, defect list): a few kB
#: in practice; the C track reader has the same cap
CONFIG_MAX = 16 << 20
#: cap of a data table (measured profile, receptance CSV): a million lines
DATA_MAX = 64 << 20
#: memory per byte of a data table once parsed into Python lists of floats
#: (a 15-byte line "0.1234,0.00056" becomes two floats in a list: ~200 bytes)
DATA_EXPANSION = 16

_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO (named pipe)"),
          (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
          (stat.S_ISSOCK, "a socket"))


def _io(message):
    return errors.WrIOError(message, lib.WR_EIO)


def _kind(mode):
    for test, name in _KINDS:
        if test(mode):
            return name
    return "not a regular file"


def check_path(path, what):
    """The path as given, or WrIOError unless it is a str, bytes or PathLike."""
    if isinstance(path, (bool, int)) or not isinstance(path, (str, bytes, os.PathLike)):
        raise _io(f"{what}: {path!r} is not a file name (give a path)")
    if os.fspath(path) in ("", b""):
        raise _io(f"{what}: empty file name")
    return path


def _read_at_most(fd, n, what, name):
    chunks, size = [], 0
    try:
        while size < n:
            chunk = os.read(fd, min(1 << 20, n - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
    except OSError as e:
        raise _io(f"{what} {name}: {e.strerror or e}") from None
    return chunks, size


def read_bytes(path, what="file", limit=CONFIG_MAX, expansion=1) -> bytes:
    """The bytes of the regular file `path`, at most `limit` (see the module
    doc).  `expansion`: the bytes of memory the caller's parsed form takes
    per byte of file; size x expansion is checked against the memory limit
    (wheelrail.memory) before reading."""
    check_path(path, what)
    name = os.fsdecode(path)
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0)
    try:
        fd = os.open(path, flags)
    except OSError as e:
        raise _io(f"{what} {name}: {e.strerror or e}") from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise _io(f"{what} {name}: is {_kind(st.st_mode)}: expected a regular file")
        if st.st_size > limit:
            raise errors.WrValueError(f"{what} {name}: {st.st_size} bytes, larger than the "
                                      f"{limit} bytes such a file may have", lib.WR_EINVAL)
        require(st.st_size * expansion, f"reading {what} {name} ({st.st_size} bytes)")
        chunks, size = _read_at_most(fd, limit + 1, what, name)
    finally:
        os.close(fd)
    if size > limit:
        raise errors.WrValueError(f"{what} {name}: grew past {limit} bytes while read",
                                  lib.WR_EINVAL)
    return b"".join(chunks)


def decode(raw: bytes, what: str, name) -> str:
    """UTF-8 text of `raw` without a leading byte-order mark; a decode
    error is a WrValueError naming the file and the offset."""
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise errors.WrValueError(f"{what} {os.fsdecode(name)}: not UTF-8 text (byte "
                                  f"{e.start}: {raw[e.start:e.start + 1]!r})",
                                  lib.WR_EINVAL) from None
    return text[1:] if text.startswith("\ufeff") else text


def read_text(path, what="file", limit=CONFIG_MAX, expansion=1) -> str:
    """The UTF-8 text of the regular file `path` (see read_bytes)."""
    return decode(read_bytes(path, what, limit, expansion), what, path)
