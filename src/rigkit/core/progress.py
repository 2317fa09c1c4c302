"""One progress protocol and one stage timer for every pipeline.

The protocol
------------
Every long-running library function takes ``progress=None``: a callable
``progress(message: str) -> None``. It is called with the name of each stage
as the stage starts (``"tetrahedralise"``, ``"refine 2/3"``) and may be called
with finer messages inside a stage (``"bounds 3/15 bones"``). It returns
nothing and must not raise. The command line passes a function that shows the
message on its progress bar; the web studio passes one that stores it as the
session's status.

:class:`Stages` is the one stage timer: a pipeline opens each stage with
:meth:`Stages.stage`, which reports it to ``progress`` and times it, and puts
:attr:`Stages.timings` into its result's statistics.
"""

from __future__ import annotations

import time
from contextlib import contextmanager
from typing import Callable, Optional

#: the type of a ``progress`` argument
ProgressFn = Optional[Callable[[str], None]]


class Stages:
    """Time named stages and report each to an optional ``progress(message)`` callback.

    Parameters
    ----------
    progress : callable(str) or None
        Called with the stage name as each stage starts, and with
        :meth:`report`'s messages.

    Examples
    --------
    >>> seen = []
    >>> st = Stages(seen.append)
    >>> with st.stage("factor"):
    ...     pass
    >>> st.start("solve"); st.report("solve 1/2"); st.stop()
    >>> seen
    ['factor', 'solve', 'solve 1/2']
    >>> sorted(st.timings)
    ['factor', 'solve']
    >>> sorted(st.finish())
    ['factor', 'solve', 'total']
    """

    def __init__(self, progress: ProgressFn = None):
        self.progress = progress
        self.timings: dict[str, float] = {}
        self._name: str | None = None
        self._t = 0.0
        self._t0 = time.perf_counter()

    def report(self, message: str) -> None:
        """Pass ``message`` to the progress callback (if any)."""
        if self.progress is not None:
            self.progress(message)

    def start(self, name: str) -> None:
        """End the running stage (if any) and start ``name``; a repeated name adds up."""
        self.stop()
        self.report(name)
        self._name, self._t = name, time.perf_counter()

    def stop(self) -> None:
        """End the running stage (if any)."""
        if self._name is not None:
            self.timings[self._name] = self.timings.get(self._name, 0.0) + time.perf_counter() - self._t
            self._name = None

    @contextmanager
    def stage(self, name: str):
        """Context manager: :meth:`start` on entry, :meth:`stop` on exit."""
        self.start(name)
        try:
            yield self
        finally:
            self.stop()

    def finish(self) -> dict:
        """Stop and return the timings, with ``total`` (seconds since construction)."""
        self.stop()
        self.timings["total"] = time.perf_counter() - self._t0
        return self.timings
