"""Atomic output files: a result file is either the complete new file or the
previous one, never a truncated mix.

    check_target(path, "-o")            # before a long computation
    with atomic_open(path) as f:        # a temporary file next to path
        f.write(...)                    # flushed, fsync'ed, renamed over path

The text goes to a temporary file in the target's directory (so the final
os.replace is a rename within one file system, atomic on POSIX and
Windows); on success it is flushed, fsync'ed and renamed over the target,
and the directory entry is fsync'ed.  On any exception (a full disk, an
error of the caller, KeyboardInterrupt from SIGINT) the temporary file is
removed and the previous target is left untouched.  A new file gets the
permissions open() would give it (0666 minus the umask); a replaced file
keeps its own.

Which files are replaced.  Only regular files: a path naming a device, a
FIFO or a socket is refused (a rename would replace the node itself: run
as root, ``-o /dev/full`` would turn /dev/full into a CSV); standard output
is ``-o -`` in the command line.  A symbolic link is followed: its final
target is replaced atomically (the temporary file beside the target) and
the link is kept; a dangling link is refused.  SIGTERM and SIGHUP while
writing remove the temporary file and exit with 128 + the signal number.
Several outputs of one command (``atomic_files``) are all written and
fsync'ed before any of them replaces its target.
"""
from __future__ import annotations

import contextlib
import os
import secrets
import signal
import stat
import tempfile
import threading

from . import errors
from ._native import lib

__all__ = ["check_target", "check_directory", "atomic_open", "atomic_files", "write_text",
           "resolve_target"]


def _io_error(message):
    return errors.WrIOError(message, lib.WR_EIO)


def _probe(directory, what, path):
    """Create and remove a file in `directory`: the only test of writability
    that holds for root, ACLs and read-only mounts alike."""
    try:
        fd, tmp = tempfile.mkstemp(dir=directory, prefix=".wheelrail-probe-")
    except OSError as e:
        raise _io_error(f"{what} {path!s}: cannot create files in {directory!s}: "
                        f"{e.strerror or e}") from None
    os.close(fd)
    os.unlink(tmp)


def check_target(path, what="output"):
    """Raise WrIOError (naming `what` and the path) unless `path` can be
    written atomically: not a directory, in an existing directory where
    files can be created.  Returns the path."""
    p = os.fspath(path)
    if p == "":
        raise _io_error(f"{what}: empty file name")
    if os.path.isdir(p):
        raise _io_error(f"{what} {p}: is a directory (give a file name)")
    directory = os.path.dirname(resolve_target(p, what))
    if not os.path.isdir(directory):
        raise _io_error(f"{what} {p}: directory {directory} does not exist")
    _probe(directory, what, p)
    return path


def check_directory(path, what="output directory"):
    """Raise WrIOError unless `path` is, or can be created as, a directory
    in which files can be created.  Returns the path."""
    p = os.path.abspath(os.fspath(path))
    probe = p
    while not os.path.exists(probe):
        parent = os.path.dirname(probe)
        if parent == probe:
            break
        probe = parent
    if not os.path.isdir(probe):
        raise _io_error(f"{what} {os.fspath(path)}: {probe} is not a directory")
    _probe(probe, what, os.fspath(path))
    return path


def _umask():
    try:  # Linux: read it without changing it (os.umask is process-wide)
        with open("/proc/self/status", encoding="ascii") as f:
            for line in f:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    old = os.umask(0o022)
    os.umask(old)
    return old


def resolve_target(path, what="output"):
    """The file that writing `path` replaces: the path itself, or the
    final target of a symbolic link (the link is kept and its target
    replaced).  Refused (WrIOError naming `what`): a dangling link (the
    file it names would be created wherever the link points: ambiguous),
    and a target that exists but is no regular file (a device, a FIFO, a
    socket, a directory: a rename would replace the node itself)."""
    p = os.path.abspath(os.fspath(path))
    real = os.path.realpath(p)
    if os.path.islink(p) and not os.path.lexists(real):
        raise _io_error(f"{what} {os.fspath(path)}: a symbolic link to {os.readlink(p)}, "
                        "which does not exist (create the file or remove the link)")
    try:
        st = os.stat(real)
    except FileNotFoundError:
        return real
    except OSError as e:
        raise _io_error(f"{what} {os.fspath(path)}: {e.strerror or e}") from None
    if not stat.S_ISREG(st.st_mode):
        kind = ("a directory (give a file name)" if stat.S_ISDIR(st.st_mode) else
                "a FIFO" if stat.S_ISFIFO(st.st_mode) else
                "a device" if stat.S_ISCHR(st.st_mode) or stat.S_ISBLK(st.st_mode) else
                "not a regular file")
        raise _io_error(f"{what} {os.fspath(path)}: is {kind}; only a regular file is "
                        "replaced (use '-o -' for standard output)")
    return real


class _Pending:
    """One output being written: a temporary file beside its target."""

    def __init__(self, path, what):
        self.target = resolve_target(path, what)
        self.directory, name = os.path.split(self.target)
        try:
            self.mode_bits = stat.S_IMODE(os.stat(self.target).st_mode)
        except FileNotFoundError:
            self.mode_bits = 0o666 & ~_umask()
        self.tmp, self.file, fd = None, None, -1
        # The name is known before the file exists, so an interrupt (SIGINT)
        # at any point after this line leaves no temporary file behind
        # (tempfile.mkstemp creates the file before its caller has the name).
        for _ in range(100):
            tmp = os.path.join(self.directory, f".{name}.{secrets.token_hex(6)}.tmp")
            self.tmp = tmp
            try:
                fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
                break
            except FileExistsError:
                self.tmp = None
        else:
            raise _io_error(f"{self.target}: no free temporary name in {self.directory}")
        self.fd = fd

    def open(self, mode, encoding, newline):
        try:
            if hasattr(os, "fchmod"):  # POSIX; 0600 would hide results from others
                os.fchmod(self.fd, self.mode_bits)
            kw = {} if mode == "wb" else {"encoding": encoding, "newline": newline}
            self.file = os.fdopen(self.fd, mode, **kw)
        finally:
            if self.file is None:
                os.close(self.fd)
        return self.file

    def finish(self):
        """Flush and fsync: the data are on disk (a full disk fails here)."""
        self.file.flush()
        os.fsync(self.file.fileno())
        self.file.close()

    def commit(self):
        os.replace(self.tmp, self.target)
        self.tmp = None
        _sync_directory(self.directory)

    def discard(self):
        if self.file is not None and not self.file.closed:
            with contextlib.suppress(OSError):
                self.file.close()
        if self.tmp is not None:
            with contextlib.suppress(OSError):
                os.unlink(self.tmp)
            self.tmp = None


class _Terminated(SystemExit):
    """SIGTERM or SIGHUP while an output was being written."""


def _on_signal(signum, frame):
    raise _Terminated(128 + signum)


@contextlib.contextmanager
def _signals_end_cleanly():
    """Within the block, SIGTERM and SIGHUP (left at their default, which
    kills the process on the spot) raise SystemExit(128 + signal) instead,
    so that the temporary files are removed on the way out.  Only in the
    main thread (signal handlers can be set nowhere else) and only where
    the program has not set handlers of its own."""
    saved = {}
    if threading.current_thread() is threading.main_thread():
        for name in ("SIGTERM", "SIGHUP"):
            sig = getattr(signal, name, None)
            if sig is not None and signal.getsignal(sig) == signal.SIG_DFL:
                saved[sig] = signal.signal(sig, _on_signal)
    try:
        yield
    finally:
        for sig, old in saved.items():
            signal.signal(sig, old)


@contextlib.contextmanager
def atomic_files():
    """Several outputs replaced together:

        with atomic_files() as open_output:
            a = open_output("fitted.toml")
            b = open_output("fitted.png", "wb")
            ...

    Each file is written to a temporary file beside its target; when the
    block ends without an exception, all are flushed and fsync'ed first
    and only then renamed over their targets, so that a full disk (or any
    error) leaves every previous output untouched."""
    pending = []

    def open_output(path, mode="w", encoding="utf-8", newline="", what="output"):
        if mode not in ("w", "wb"):
            raise ValueError(f"mode = {mode!r}: expected 'w' or 'wb'")
        p = _Pending(path, what)
        pending.append(p)
        return p.open(mode, encoding, newline)

    with _signals_end_cleanly():
        try:
            yield open_output
            for p in pending:
                p.finish()
            for p in pending:
                p.commit()
        finally:
            for p in pending:
                p.discard()


@contextlib.contextmanager
def atomic_open(path, mode="w", encoding="utf-8", newline=""):
    """Open a temporary file beside `path` for writing ("w" text or "wb");
    on a clean exit it replaces `path`, on an exception it is removed."""
    with atomic_files() as open_output:
        yield open_output(path, mode, encoding, newline)


def _sync_directory(directory):
    """Make the rename durable (POSIX; a no-op where directories cannot be opened)."""
    try:
        dfd = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(dfd)
    except OSError:
        pass
    finally:
        os.close(dfd)


def write_text(path, text, encoding="utf-8"):
    """Write `text` to `path` atomically (see the module docstring)."""
    with atomic_open(path, "w", encoding=encoding, newline="") as f:
        f.write(text)
    return path
