"""Keep a CPU out of idle for the wall-clock loops: a busy loop at ``SCHED_IDLE`` priority.

``python -m hexrotor_control.tools.bringup.keep_awake`` (started by the bringup on the CPU of the 250 Hz chain,
see :meth:`hexrotor_control.tools.bringup.spec.GraphSpec.awake_cpus`).

A CPU with nothing to run halts. On a virtual machine a halted vCPU gives its physical CPU
back to the host. When its timer fires, the host has to schedule it again, and on a busy host
that takes up to a millisecond or more, on every tick. This loop gives the CPU something to
run in between. ``SCHED_IDLE`` is the lowest priority there is: any other thread that wakes
on the CPU preempts it at once, so it costs the loops nothing but the CPU time they would not
have used. An unprivileged process may lower its own priority this way. It is what
``idle=poll`` or a disabled C-state does on a real vehicle computer, for one CPU, while the
graph runs. It ends with the bringup (it gets SIGTERM when its parent dies).
"""

from __future__ import annotations

import os
import signal
import sys


def make_idle_priority() -> bool:
    """Move this process to ``SCHED_IDLE``; False where the platform has no such policy."""
    if not hasattr(os, "SCHED_IDLE"):
        return False
    os.sched_setscheduler(0, os.SCHED_IDLE, os.sched_param(0))
    return True


def main(argv: list[str] | None = None) -> int:
    """Spin at ``SCHED_IDLE`` until interrupted (exit 0), or exit 2 where that policy does not exist."""
    signal.signal(signal.SIGINT, signal.default_int_handler)  # stopped by SIGINT even if started with it ignored (a background job)
    try:  # from before the priority changes: a stopper that waits for SCHED_IDLE and sends SIGINT then gets exit 0
        if not make_idle_priority():
            print("[ERROR] this platform has no SCHED_IDLE: not keeping a CPU awake", file=sys.stderr)
            return 2
        while True:
            pass
    except KeyboardInterrupt:
        return 0


if __name__ == "__main__":
    sys.exit(main())
