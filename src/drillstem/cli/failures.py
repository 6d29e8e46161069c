"""Failures around a command rather than in its input: an output that cannot be written (disk
full, read-only folder, a folder where a file should be), stdout full or closed. Each ends in
one ``error:`` line naming the path (or ``stdout``) and the reason, exit 2, no traceback."""

from __future__ import annotations

import errno
import os
import sys

from .._atomic import OutputError


class Stdout:
    """``sys.stdout`` as it is at each call (test runners swap it), with a failed write or
    flush (``/dev/full``, a closed pipe) raised as :class:`OutputError` about ``stdout``."""

    def write(self, text: str) -> int:
        try:
            return sys.stdout.write(text)
        except OSError as exc:
            raise _stdout_error(exc) from None

    def flush(self) -> None:
        try:
            sys.stdout.flush()
        except OSError as exc:
            raise _stdout_error(exc) from None
        except ValueError:  # closed by the test runner
            pass

    def isatty(self) -> bool:
        return sys.stdout.isatty()

    def fileno(self) -> int:
        return sys.stdout.fileno()

    @property
    def encoding(self) -> str:
        return getattr(sys.stdout, "encoding", None) or "utf-8"


STDOUT = Stdout()


def _stdout_error(exc: OSError) -> OutputError:
    reason = "Broken pipe: the reader closed it" if exc.errno == errno.EPIPE else exc.strerror
    return OutputError(exc.errno or errno.EIO, reason or type(exc).__name__, "stdout")


def silence_stdout() -> None:
    """Point file descriptor 1 at /dev/null so that the interpreter's own flush at exit does
    not fail a second time (and print a traceback of its own)."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):  # a test runner's stdout has no descriptor
        pass
