"""What caad-sim tells its user while it works: log messages (the standard `logging` module, logger
"caad_sim") and progress bars that do not tear when a message arrives mid-run.

The library itself only logs; the `caad-sim` command decides where messages go (`configure`). A
program that imports caad-sim configures logging as it likes, and hears nothing below WARNING
until it does.
"""

from __future__ import annotations

import logging
import sys
from collections.abc import Iterator
from contextlib import contextmanager

ROOT = "caad_sim"


class _StderrHandler(logging.StreamHandler):
    """Writes to whatever sys.stderr is at the time of the message (pytest swaps it per test)."""

    @property
    def stream(self):
        return sys.stderr

    @stream.setter
    def stream(self, _):  # StreamHandler.__init__ assigns it
        pass


def configure() -> None:
    """The command line's logging: 'caad-sim: <message>' on stderr, INFO and up (`--quiet` only
    drops the progress bar: a note such as what an engine leaves out is still worth a line)."""
    logger = logging.getLogger(ROOT)
    for h in [h for h in logger.handlers if isinstance(h, _StderrHandler)]:
        logger.removeHandler(h)
    handler = _StderrHandler()
    handler.setFormatter(logging.Formatter("caad-sim: %(message)s"))
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)
    logger.propagate = False


@contextmanager
def progress(enabled: bool, **bar) -> Iterator:
    """A tqdm bar (or None when not enabled) while caad-sim's log messages are written above it."""
    if not enabled:
        yield None
        return
    from tqdm import tqdm
    from tqdm.contrib.logging import logging_redirect_tqdm

    with logging_redirect_tqdm(loggers=[logging.getLogger(ROOT)]), tqdm(dynamic_ncols=True, **bar) as b:
        yield b
