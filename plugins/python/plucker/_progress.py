"""What plucker's steps say while they run, on Python's logging: the "plucker" logger.

Every step (triangulate, refine, detect_lines, match_lines, map_lines) takes `progress=`, a callable
`progress(stage, done, total)`, e.g. ("triangulate lines", 120, 400); without one, the step logs on
logging.getLogger("plucker") as the command line prints on a log file:

    INFO   one line when each stage ends ("triangulate lines 400/400  0.3 s") and every 10 s while
           a long one runs, then the step's summary (what the CLI prints after it)
    DEBUG  every update the step forwards (at most ten a second)

Nothing shows until logging is set up, as for any library: `logging.basicConfig(level=logging.INFO)`
(a notebook too), or a handler on the "plucker" logger alone.
"""

from __future__ import annotations

import logging
import time

logger = logging.getLogger("plucker")

LOG_INTERVAL = 10.0  # seconds between two INFO lines of one long stage, as the CLI's log-file lines


class StepLogger:
    """The progress callable a step uses when it is given none (made by the step, one per call)."""

    def __init__(self, step: str, log: logging.Logger = logger):
        self.step = step
        self.log = log
        self.start = time.monotonic()
        self.stage = None
        self.last = None  # (done, total) of the stage's last update
        self.logged = False  # that update has had its INFO line
        self.logged_at = self.start

    def _line(self, done: int, total: int) -> None:
        self.log.info("%s: %s %d/%d  %.1f s", self.step, self.stage, done, total, time.monotonic() - self.start)
        self.logged = True
        self.logged_at = time.monotonic()

    def _end_stage(self) -> None:
        if self.stage is not None and self.last is not None and not self.logged:
            self._line(*self.last)

    def __call__(self, stage: str, done: int, total: int) -> None:
        if stage != self.stage:
            self._end_stage()
            self.stage, self.logged, self.logged_at = stage, False, time.monotonic()
        self.last = (done, total)
        self.logged = False
        self.log.debug("%s: %s %d/%d", self.step, stage, done, total)
        if done >= total or time.monotonic() - self.logged_at >= LOG_INTERVAL:
            self._line(done, total)

    def finish(self, summary: str = "") -> None:
        """The step has returned: the last stage's line, then the step's summary."""
        self._end_stage()
        log_summary(self.step, summary, self.log)


def log_summary(step: str, summary: str, log: logging.Logger = logger) -> None:
    """A step's summary, one INFO record per line, each prefixed by the step's name."""
    for line in summary.splitlines():
        if line.strip():
            log.info("%s: %s", step, line.rstrip())
