"""Figure processes started ahead of need: ``hexrotor-bringup --record`` draws the bag's figures in them.

Importing matplotlib and the analysis (and loading the compiled kernels the series needs)
costs a process about a second; drawing a figure a few tenths. The bringup starts the
workers at niceness 10, so they import while the graph flies (yielding to it) and are idle
by the time the bag is closed: at its own start (``--multi-process``), or, in one process
(the default), once the first tick is out (:meth:`FigureWorkers.start`; before it,
their imports only took CPU from the graph's start-up on two cores); then (back at niceness 0 where
the system lets a process raise its priority again) each reads the bag with
:func:`hexrotor_control.tools.analysis.bag_metrics.read_bag`, as a user's ``hexrotor-analyze`` would,
and draws its share of the figures, in parallel. The PNGs are those ``hexrotor-analyze``
draws from the same bag, byte for byte (:func:`~hexrotor_control.tools.analysis.figures.figures`
draws each figure alone).

One job per worker, as a JSON line on its stdin; the answer is a JSON line on its stdout::

    python -m hexrotor_control.tools.bringup.figure_workers   # {"bag": ..., "namespace": "", "out": ..., "names": [...], "tables": true}
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

#: Niceness of the figure workers: while the graph runs they only import, and yield to every node
WORKER_NICENESS = 10


class FigureWorkers:
    """``n`` figure processes, started now or by :meth:`start` (see module docstring).

    Parameters
    ----------
    n : int
        Worker processes (the figures are shared out between them).
    start : bool
        Start them now (else :meth:`start`, or :meth:`draw` at the latest).
    """

    def __init__(self, n: int = 2, start: bool = True) -> None:
        self.n = n
        self.procs: list[subprocess.Popen] = []
        if start:
            self.start()

    def start(self) -> None:
        """Start the workers (once; a later call does nothing)."""
        from hexrotor_control.tools.bringup.processes import start_process

        if self.procs:
            return
        cmd = [sys.executable, "-m", "hexrotor_control.tools.bringup.figure_workers"]
        self.procs = [start_process(cmd, dict(os.environ), WORKER_NICENESS, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True) for _ in range(self.n)]

    def draw(self, bag: Path, namespace: str, out: Path, names: tuple[str, ...] | list[str], timeout: float = 300.0) -> list[Path]:
        """The figures ``names`` of ``bag`` (and its tables) drawn into ``out``, shared out in turn; their paths, in ``names``' order.

        Raises
        ------
        RuntimeError
            A worker that failed (its message; the traceback went to stderr).
        """
        self.start()
        shares = [list(names[i :: len(self.procs)]) for i in range(len(self.procs))]
        for i, (p, share) in enumerate(zip(self.procs, shares)):
            job = {"bag": str(bag), "namespace": namespace, "out": str(out), "names": share, "tables": i == 0}
            p.stdin.write(json.dumps(job) + "\n")
            p.stdin.flush()
        done: dict[str, Path] = {}
        errors = []
        for p in self.procs:
            reply, _ = p.communicate(timeout=timeout)  # (closes its stdin: it takes one job)
            try:
                answer = json.loads(reply.strip().splitlines()[-1])
            except (IndexError, json.JSONDecodeError):
                answer = {"error": f"figure worker (pid {p.pid}) exited with code {p.returncode} without an answer"}
            if "error" in answer:
                errors.append(answer["error"])
            done.update((Path(f).name, Path(f)) for f in answer.get("figures", []))
        if errors:
            raise RuntimeError("; ".join(errors))
        return [done[n] for n in names if n in done]

    def close(self) -> None:
        """Stop the workers that are still running (a bringup that ends without figures)."""
        for p in self.procs:
            if p.poll() is None:
                p.kill()
                p.wait()


def _warm() -> None:
    """What drawing needs, loaded before the job comes: matplotlib, the analysis, the kernels the series and the metrics call."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot  # noqa: F401

    from hexrotor_control.tools.analysis import bag_metrics, figures  # noqa: F401
    from hexrotor_sim.plant.rotation import quat_to_euler, rotate

    quat_to_euler(0.0, 0.0, 0.0, 1.0)
    rotate((0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0))
    _first_drawing()


def _first_drawing() -> None:
    """A throwaway figure drawn and saved (into memory) as the figures are: a process's first drawing loads the fonts, the 3-D axes and the PNG writer.

    Nothing of it reaches a figure of the job (each is a figure of its own, :func:`~hexrotor_control.tools.analysis.figures.figures`):
    the PNGs are the same bytes (``test_provenance`` compares them with ``hexrotor-analyze``'s).
    """
    import io

    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(4.0, 3.0))
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    ax3.plot([0.0, 1.0], [0.0, 1.0], [0.0, 1.0], label="path")
    ax3.set_xlabel("x (m)")
    ax3.legend()
    ax = fig.add_subplot(1, 2, 2)
    ax.plot([0.0, 1.0], [1.0, 0.0], "--", label="reference")
    ax.set_xlabel("t (s)")
    ax.set_title("warm-up")
    ax.grid(True)
    ax.legend()
    fig.tight_layout()
    fig.savefig(io.BytesIO(), format="png", dpi=100)
    plt.close(fig)


def main() -> int:
    """One worker: warm up, take one job from stdin, answer on stdout."""
    _warm()
    line = sys.stdin.readline()
    if not line.strip():
        return 0  # closed without a job
    job = json.loads(line)
    try:
        os.setpriority(os.PRIO_PROCESS, 0, 0)  # drawing is the bringup's critical path now (where permitted: lowering niceness needs privilege)
    except OSError:
        pass
    try:
        from hexrotor_control.tools.analysis.bag_metrics import read_bag, write_tables
        from hexrotor_control.tools.analysis.figures import figures

        out = Path(job["out"])
        out.mkdir(parents=True, exist_ok=True)
        runs = [read_bag(job["bag"], job["namespace"])]
        if job["tables"]:
            write_tables(runs, out)
        paths = figures(runs, out, job["names"])
    except Exception as exc:  # noqa: BLE001 - reported to the bringup, which exits non-zero
        import traceback

        traceback.print_exc()
        print(json.dumps({"error": f"{type(exc).__name__}: {exc}"}), flush=True)
        return 1
    print(json.dumps({"figures": [str(p) for p in paths]}), flush=True)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except KeyboardInterrupt:  # the user's Ctrl-C reaches the whole process group: the bringup reports it
        sys.exit(130)
