"""Signals in the main process: SIGTERM (what `timeout` and schedulers send) ends a run the way
Ctrl-C does, and neither can cut a results file in half."""

from __future__ import annotations

import signal
import threading
from contextlib import contextmanager


class Terminated(BaseException):
    """SIGTERM arrived: stop as on Ctrl-C, exit status 143."""


def _raise_terminated(*_):
    raise Terminated()


@contextmanager
def terminate_like_interrupt():
    """SIGTERM raises Terminated for the duration (main thread only; elsewhere a no-op)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGTERM, _raise_terminated)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


@contextmanager
def deferred_signals():
    """Hold SIGINT and SIGTERM until the block ends, then act on the first that came. Yields the
    list of signals caught so far, for a block that polls it (a wait in C code, such as Ray's,
    must not have an exception raised inside it)."""
    caught: list[int] = []
    if threading.current_thread() is not threading.main_thread():
        yield caught
        return
    previous = {sig: signal.signal(sig, lambda s, _f: caught.append(s)) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield caught
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
        if caught:
            handler = previous[caught[0]]
            if callable(handler):
                handler(caught[0], None)  # default_int_handler raises KeyboardInterrupt
            elif handler == signal.SIG_DFL:
                signal.raise_signal(caught[0])
