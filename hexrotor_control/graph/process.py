"""Process running: executors, :func:`freeze_heap`, :func:`spin_process`, :func:`run_node` and its SIGINT handling.

The node base classes are in :mod:`hexrotor_control.graph.node`.
"""

from __future__ import annotations

import gc
import json
import os
import signal
import sys
import threading
import time
from collections.abc import Callable

import rclpy
from rclpy.context import Context
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from hexrotor_control.graph.parameters import StartupError


# ------------------------------------------------------------------------ main
def freeze_heap() -> None:
    """Move every object alive now out of the cyclic garbage collector's reach (``gc.freeze``).

    What a node builds at start-up (sympy, pydantic, the node) lives for the whole run; frozen,
    a full collection no longer walks it mid-flight (a pause of several ms otherwise). Called
    once the nodes are built: by a node process (:func:`spin_process`) and by an in-process
    graph (:class:`hexrotor_control.tools.bringup.composed.InProcessGraph`).
    """
    gc.collect()
    gc.freeze()


def make_executor(kind: str, context: Context | None = None):  # noqa: ANN201
    """``events`` (rclpy.experimental.EventsExecutor) or ``single`` (SingleThreadedExecutor)."""
    if kind == "events":
        from rclpy.experimental import EventsExecutor

        return EventsExecutor(context=context)
    if kind == "single":
        return SingleThreadedExecutor(context=context)
    raise ValueError(f"unknown executor {kind!r} (events, single)")


#: Executor of a node process: the EventsExecutor, unless ``HEXROTOR_EXECUTOR=single``.
NODE_EXECUTOR_ENV = "HEXROTOR_EXECUTOR"


def process_executor():  # noqa: ANN201
    """The executor a node process spins on (see :data:`NODE_EXECUTOR_ENV`)."""
    return make_executor(os.environ.get(NODE_EXECUTOR_ENV, "events"))


def spin_process(node: Node, done: Callable[[], bool] | None = None) -> None:
    """Spin ``node`` alone in this process until shutdown (or ``done()``): the process executor, heap frozen first.

    ``EventsExecutor.spin()`` busy-waits in Jazzy (a core per node); ``spin_once`` sleeps.
    """
    executor = process_executor()
    executor.add_node(node)
    freeze_heap()
    while rclpy.ok() and not (done is not None and done()):
        executor.spin_once(timeout_sec=0.5)


def run_node(factory: Callable[..., Node], argv: list[str] | None = None) -> int:
    """Standard node main: init, construct, spin until shutdown, exit code (2 on a start-up error).

    Started with the single argument :data:`ARGS_ON_STDIN`, the process (its imports done)
    waits for its arguments as a JSON list on stdin: ``hexrotor-bringup --single-process``
    starts the recorder so at its own start, while it imports and builds the graph.

    A node class with ``drains_on_stop`` (every graph node) takes SIGINT and SIGTERM itself instead
    of through rclpy's shutdown: its ``request_stop()`` is called (a second signal: again), and
    the node ends its own run by setting ``exit_code`` (the recorder once it has taken what was
    still on its way to it: :class:`hexrotor_control.graph.nodes.recorder_node.RecorderNode`).
    Before the node is destroyed, while its context is still up, a node with
    ``wait_delivered()`` waits until its readers have acknowledged what it published
    (:meth:`hexrotor_control.graph.node.GraphNode.wait_delivered`).
    """
    args = sys.argv if argv is None else argv
    drains = bool(getattr(factory, "drains_on_stop", False))
    previous = _sigint_through_rclpy()
    built: list[Node] = []
    previous_term = _stop_signals_to(built) if drains else None
    if args[1:] == [ARGS_ON_STDIN]:  # started ahead of need, its imports done: the arguments come when the graph is ready for it
        try:
            line = sys.stdin.readline()
        except KeyboardInterrupt:
            line = ""
        if not line.strip():
            _restore_sigint(previous)
            return 0  # stopped, or nothing to start: a clean exit
        args = [args[0], *json.loads(line)]
    try:
        rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO if drains else None)
    except Exception as exc:  # RCLError: an unreadable or malformed --params-file, a bad --ros-args
        print(f"[ERROR] cannot start: {str(exc).removeprefix('failed to initialize rcl: ')}", file=sys.stderr)
        _restore_sigint(previous)
        return 2
    files = [args[i + 1] for i, a in enumerate(args[:-1]) if a == "--params-file"]
    node = None
    code = 0
    try:
        node = factory()
        node.built_at = time.monotonic()
        built.append(node)
        spin_process(node, lambda: getattr(node, "exit_code", None) is not None)  # a node ends its own run (the sim at the end)
        code = int(getattr(node, "exit_code", None) or 0)
    except StartupError as exc:
        where = f" (parameter files: {', '.join(files)})" if files and "parameter '" in str(exc) else ""
        print(f"[ERROR] {exc}{where}", file=sys.stderr)
        code = 2
    except (KeyboardInterrupt, ExternalShutdownException):
        code = 0
    except Exception as exc:
        if str(exc).startswith("error creating node"):  # the middleware refused the participant (secure mode without its plugins)
            print(f"[ERROR] cannot start: {exc}", file=sys.stderr)
            code = 2
        elif rclpy.ok():
            raise
        else:
            # SIGINT/SIGTERM during start-up: rclpy's handler shut the context down under the
            # constructor (its next create_timer or create_publisher fails); that is a stop, not a crash
            code = 0
    finally:
        if node is not None:
            if rclpy.ok() and hasattr(node, "wait_delivered") and not node.wait_delivered():
                print(f"[WARN] {node.get_name()}: left with samples its readers had not acknowledged", file=sys.stderr)
            if hasattr(node, "write_stats"):
                node.write_stats()
            node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
        _restore_sigint(previous)
        if previous_term is not None:
            signal.signal(signal.SIGTERM, previous_term)
    return code


#: A node process's only argument when it is started ahead of need: its ``--ros-args`` then come as one JSON list on stdin
ARGS_ON_STDIN = "--args-on-stdin"


def _stop_signals_to(built: list[Node]) -> object:
    """SIGINT and SIGTERM call ``request_stop()`` of the node in ``built`` (before it is built: a clean stop); the previous SIGTERM handler."""
    if threading.current_thread() is not threading.main_thread():
        return None

    def on_stop(signum: int, frame: object) -> None:
        if not built:
            raise KeyboardInterrupt  # still starting: nothing to finish (run_node: exit 0)
        built[0].request_stop()

    signal.signal(signal.SIGINT, on_stop)
    return signal.signal(signal.SIGTERM, on_stop)


def _sigint_through_rclpy() -> object:
    """Let SIGINT end a node through rclpy's handler only, never as a ``KeyboardInterrupt``.

    rclpy's handler (installed by ``rclpy.init``, which chains to the Python one set here)
    shuts the context down, so the spin loop ends between callbacks. Python's default
    handler would also raise ``KeyboardInterrupt`` at whatever line is running: between the
    recorder's write of a message and its count, that left a bag whose ``metadata.yaml``
    counted one message less than its MCAP held. Returns the previous handler (None off the
    main thread, where nothing is changed).
    """
    if threading.current_thread() is not threading.main_thread():
        return None
    return signal.signal(signal.SIGINT, _sigint_noted)


def _sigint_noted(signum: int, frame: object) -> None:
    """The Python side of SIGINT in a node process: nothing; rclpy's handler has shut the context down."""


def _restore_sigint(previous: object) -> None:
    if previous is not None and threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, previous)
