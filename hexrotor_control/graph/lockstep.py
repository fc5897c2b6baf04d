"""The lockstep rule shared by the controller nodes.

A node acts on the odometry sample whose stamp lies on its period grid. Its answer is
cached with the stamp: when the simulator re-sends the same tick (because a late node
missed it), the node publishes the cached answer again instead of computing twice, so the
controllers' internal state advances exactly once per tick.
"""

from __future__ import annotations

import time
from collections.abc import Iterable


class TickCache:
    """Remember the last tick answered and how to publish that answer again."""

    def __init__(self, period_ns: int) -> None:
        self.period_ns = period_ns
        self.last_ns: int | None = None
        self._replay: list[tuple[object, object]] = []  # the last answer's (publisher, message) pairs

    def on_grid(self, ns: int) -> bool:
        """True when ``ns`` is a tick of this loop."""
        return ns % self.period_ns == 0

    def answered(self, ns: int) -> bool:
        """True (and the cached answer is re-published) when ``ns`` was answered already."""
        if self.last_ns is not None and ns <= self.last_ns:
            if ns == self.last_ns:
                for pub, msg in self._replay:
                    pub.publish(msg)
            return True
        return False

    def due(self, ns: int) -> bool:
        """True when ``ns`` is a tick of this loop not answered yet (a re-sent one is replayed)."""
        return self.on_grid(ns) and not self.answered(ns)

    def pending(self, ns: int) -> bool:
        """True when ``ns`` is a tick of this loop not answered yet; never replays (for a second input, not a re-sent tick)."""
        return self.on_grid(ns) and (self.last_ns is None or ns > self.last_ns)

    def answer(self, ns: int, messages: Iterable[tuple[object, object]]) -> None:
        """Publish the answer to tick ``ns`` (``(publisher, message)`` pairs) and keep it for replay.

        Each pair is published as it comes out of ``messages``: given a generator, the first
        message (the one a deadline hangs on) is out before the later ones are even built.
        """
        batch = []
        for pub, msg in messages:
            pub.publish(msg)
            batch.append((pub, msg))
        self.last_ns = ns
        self._replay = batch


class InputWait:
    """Lockstep: a tick waits for an input, at most ``limit`` s of wall time once it has been flowing.

    Before the input's first message waiting is start-up (nodes start in any order), not
    loss. After ``limit`` the input is *absent*: ticks stop waiting for it until it is back,
    and graph time moves on, so the input's age crosses its failsafe timeout.
    """

    def __init__(self, limit: float) -> None:
        self.limit = limit
        self.flowing = False
        self.absent = False
        self._since: float | None = None
        self._overdue = False  # the last check found the wait past its limit

    def arrived(self) -> bool:
        """A message of the input came; True when it had been given up on (it is back)."""
        self.flowing = True
        back, self.absent = self.absent, False
        return back

    def blocks(self, present: bool) -> bool:
        """True while the tick must wait (the input for this tick is not ``present`` and not given up on)."""
        if present or self.absent:
            self._since, self._overdue = None, False
            return False
        if self._since is None:
            self._since = time.monotonic()
        return True

    def expired(self) -> bool:
        """True (once) when the current wait has lasted ``limit`` at two checks in a row: the input is now absent.

        The first check past the limit only marks the wait: a process that was not run for
        longer than ``limit`` (a loaded machine) has its timers served before the messages
        that came meanwhile, so the input may be waiting in the queue; the executor takes it
        before the next check, and lockstep stays deterministic.
        """
        if self._since is None or not self.flowing or time.monotonic() - self._since < self.limit:
            self._overdue = False
            return False
        if not self._overdue:
            self._overdue = True
            return False
        self._overdue = False
        self.absent = True
        return True
