"""What every benchmark section measures with: the machine, a scenario of another length, memory, best of n."""

from __future__ import annotations

import os
import platform
import resource
import time
from importlib import metadata
from pathlib import Path

import yaml

from hexrotor_sim.scenarios.schema import load, scenario_dir

#: Messages per topic the graph and the floor may differ by, besides one per start-up re-send of tick 0.
START_UP_MESSAGES = 10


def machine() -> dict[str, str]:
    """What the figures were measured on."""
    cpu = platform.processor() or "?"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass

    def ver(name: str) -> str:
        try:
            return metadata.version(name)
        except metadata.PackageNotFoundError:
            return "-"

    try:
        from rclpy.utilities import get_rmw_implementation_identifier

        rmw = get_rmw_implementation_identifier()
    except Exception:  # noqa: BLE001 - no ROS here: reported, not fatal
        rmw = "-"
    return {
        "cpu": cpu,
        "cores": str(os.cpu_count()),
        "os": f"{platform.system()} {platform.release()}",
        "python": platform.python_version(),
        "numpy": ver("numpy"),
        "numba": ver("numba"),
        "rclpy": ver("ros-jazzy-rclpy"),
        "rmw": rmw,
    }


def scenario_file(folder: Path, duration: float, base: str = "helix") -> str:
    """The shipped ``base`` scenario with another duration, written into ``folder``."""
    data = yaml.safe_load((scenario_dir() / f"{base}.yaml").read_text(encoding="utf-8"))
    data["name"] = f"{base}_{duration:g}s"
    data["duration"] = float(duration)
    path = folder / f"{data['name']}.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    load(path)
    return str(path)


def rss_mb() -> float:
    """Resident memory of this process now, MB."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def best_of(n: int, fn) -> float:  # noqa: ANN001
    """Smallest wall time of ``n`` calls of ``fn``, s."""
    best = float("inf")
    for _ in range(n):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best

