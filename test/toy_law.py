"""A toy law pair, added the way a new law is (``docs/controllers.md``, "Adding a law"): this module, a registry line each (in ``test_registry``), their YAML.

``toy_pd`` in both loops: PD on the error with the reference's feed-forward, nothing adapted.
"""

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from hexrotor_control.laws.params import ParamSpec, resolve
from hexrotor_control.laws.types import PositionReference


class ToyPdPosition:
    """``u = a_d - kp e - kd de + g e3`` (specific force, world)."""

    name = "toy_pd"
    PARAMS = (
        ParamSpec("kp", (4.0, 4.0, 6.0), 0.0, 1e3, "1/s^2", "proportional gain"),
        ParamSpec("kd", (4.0, 4.0, 5.0), 0.0, 1e3, "1/s", "derivative gain"),
    )

    def __init__(self, params: Mapping[str, Any] | None = None, gravity: float = 9.8, batch: int | None = None) -> None:
        p = resolve(self.PARAMS, params, self.name)
        self.kp, self.kd, self.g, self.batch = np.array(p["kp"]), np.array(p["kd"]), gravity, batch

    def update(self, dt: float, position: np.ndarray, velocity: np.ndarray, ref: PositionReference) -> np.ndarray:
        u = ref.acceleration - self.kp * (position - ref.position) - self.kd * (velocity - ref.velocity)
        u[..., 2] += self.g
        return u

    def freeze_adaptation(self, frozen: bool | np.ndarray) -> None:
        """Nothing adapts."""

    def reset(self) -> None:
        """No state."""

    def debug(self) -> dict[str, np.ndarray]:
        return {}


class ToyPdAttitude:
    """``tau = I (eta_dd_d - kp e - kd de)``, the yaw error wrapped."""

    name = "toy_pd"
    PARAMS = (
        ParamSpec("kp", (25.0, 25.0, 49.0), 0.0, 1e5, "1/s^2", "proportional gain"),
        ParamSpec("kd", (10.0, 10.0, 14.0), 0.0, 1e4, "1/s", "derivative gain"),
    )

    def __init__(self, params: Mapping[str, Any] | None = None, inertia: Sequence[float] = (0.035, 0.035, 0.06), batch: int | None = None) -> None:
        p = resolve(self.PARAMS, params, self.name)
        self.kp, self.kd, self.inertia, self.batch = np.array(p["kp"]), np.array(p["kd"]), np.asarray(inertia, dtype=float), batch

    def update(self, dt, eta, omega, eta_d, eta_d_dot, eta_d_ddot) -> np.ndarray:  # noqa: ANN001
        e = eta - eta_d
        e[..., 2] = (e[..., 2] + np.pi) % (2.0 * np.pi) - np.pi
        return self.inertia * (eta_d_ddot - self.kp * e - self.kd * (omega - eta_d_dot))

    def freeze_adaptation(self, frozen: bool | np.ndarray) -> None:
        """Nothing adapts."""

    def reset(self) -> None:
        """No state."""

    def debug(self) -> dict[str, np.ndarray]:
        return {}
