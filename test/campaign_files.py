"""Pieces of the small campaigns the campaign and tune tests fly, and writing one to a file."""

from pathlib import Path

import yaml

#: Short samples: 3 s flights, errors counted after a 1 s transient.
SHORT = {"duration": 3.0, "metrics.transient": 1.0}
#: Vehicle spread: mass within +-20 %, each axis' inertia within +-30 %.
VEHICLE = {"vehicle.mass_scale": {"uniform": [0.8, 1.2]}, "vehicle.inertia_scale": {"uniform": [0.7, 1.3], "size": 3}}


def write_campaign(path: Path, data: dict) -> Path:
    """Write the campaign mapping ``data`` to ``path`` as YAML, its keys in their order (the order of the draws)."""
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path
