"""Parameter declaration: :class:`~hexrotor_control.laws.params.ParamSpec` -> ROS descriptors with ranges, checked values."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, ParameterType
from rclpy.node import Node

from hexrotor_control.laws.params import ParameterError, ParamSpec


class StartupError(RuntimeError):
    """A node cannot start (bad parameter, missing scenario); the message says why."""


# ------------------------------------------------------------------- parameters
def declare(node: Node, specs: Sequence[ParamSpec], prefix: str = "") -> dict[str, Any]:
    """Declare ``specs`` as ROS parameters (with descriptors and ranges) and return checked values.

    Scalars carry their range in the descriptor, so ``ros2 param describe`` shows it and
    rclpy refuses out-of-range values at declaration; arrays, strings and choices are
    checked by :meth:`ParamSpec.check`. Either way the error names the parameter.
    """
    group = prefix.rstrip(".")
    out: dict[str, Any] = {}
    for s in specs:
        name = f"{prefix}{s.name}"
        d = s.default
        desc = ParameterDescriptor(name=name, description=f"{s.description}" + (f" [{s.unit}]" if s.unit else ""))
        finite = math.isfinite(s.lo) and math.isfinite(s.hi)
        if isinstance(d, bool):
            desc.type = ParameterType.PARAMETER_BOOL
        elif isinstance(d, str):
            desc.type = ParameterType.PARAMETER_STRING
            if s.choices:
                desc.additional_constraints = "one of: " + ", ".join(s.choices)
        elif isinstance(d, tuple):
            desc.type = ParameterType.PARAMETER_DOUBLE_ARRAY
            desc.additional_constraints = f"{len(d)} values, each in [{s.lo}, {s.hi}]"
        elif isinstance(d, int):
            desc.type = ParameterType.PARAMETER_INTEGER
            if finite:
                desc.integer_range = [IntegerRange(from_value=int(s.lo), to_value=int(s.hi), step=1)]
        else:
            desc.type = ParameterType.PARAMETER_DOUBLE
            if finite:
                desc.floating_point_range = [FloatingPointRange(from_value=float(s.lo), to_value=float(s.hi), step=0.0)]
        default = list(d) if isinstance(d, tuple) else d
        try:
            value = node.declare_parameter(name, default, desc).value
        except Exception as exc:  # rclpy raises several types; all mean "this parameter is bad"
            raise StartupError(f"parameter '{name}': {exc}") from None
        if isinstance(d, tuple):
            value = tuple(value)
        try:
            out[s.name] = s.check(value, group)
        except ParameterError as exc:
            raise StartupError(str(exc)) from None
    return out


def declare_groups(node: Node, groups: dict[str, Sequence[ParamSpec]]) -> dict[str, dict[str, Any]]:
    """Declare every parameter of every group (``group.name``)."""
    return {g: declare(node, specs, f"{g}.") for g, specs in groups.items()}
