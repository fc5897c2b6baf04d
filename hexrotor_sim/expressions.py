"""Time functions written as text in scenario files (``"2*exp(-0.1*t) + cos(t)"``).

An expression may use ``t`` (s), the scenario's named ``constants``, ``pi``, ``e`` and the
functions ``sin cos tan asin acos atan atan2 sinh cosh tanh exp log ln sqrt abs sign
Heaviside Min Max``. It is parsed once with sympy, differentiated symbolically (the
reference's velocity and acceleration are exact, not finite differences) and compiled to
plain ``math`` (scalar) and ``numpy`` (vectorised) functions.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import numpy as np
import sympy as sp
from sympy.parsing.sympy_parser import parse_expr, standard_transformations

T = sp.Symbol("t", real=True)

_FUNCS = {
    name: getattr(sp, name)
    for name in ("sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "log", "sqrt", "sign", "Heaviside", "Min", "Max")
}
_FUNCS.update({"ln": sp.log, "abs": sp.Abs, "pi": sp.pi, "e": sp.E})


class ExpressionError(ValueError):
    """An expression in a scenario cannot be parsed or uses an unknown name."""


def parse(text: str | float | int, constants: Mapping[str, float], where: str) -> sp.Expr:
    """Parse one expression of ``t``; raise :class:`ExpressionError` naming ``where``."""
    if isinstance(text, bool):
        raise ExpressionError(f"{where}: expected an expression or number, got {text!r}")
    if isinstance(text, (int, float)):
        return sp.Float(text)
    local = {**_FUNCS, **{k: sp.Float(v) for k, v in constants.items()}, "t": T}
    try:
        expr = parse_expr(
            str(text), local_dict=local, global_dict={"__builtins__": {}, **_sympy_core()}, transformations=standard_transformations, evaluate=True
        )
    except Exception as exc:  # sympy raises many types on bad text
        raise ExpressionError(f"{where}: cannot parse {text!r}: {exc}") from None
    if not isinstance(expr, sp.Expr):
        raise ExpressionError(f"{where}: {text!r} is not a scalar expression")
    unknown = {str(s) for s in expr.free_symbols} - {"t"}
    if unknown:
        raise ExpressionError(f"{where}: unknown name(s) {sorted(unknown)} in {text!r} (define them under 'constants')")
    return expr


def _sympy_core() -> dict:
    return {"Integer": sp.Integer, "Float": sp.Float, "Rational": sp.Rational, "Symbol": sp.Symbol}


class VectorFunction:
    """A vector of expressions of ``t`` with optional symbolic derivatives.

    Parameters
    ----------
    exprs : sequence of sympy expressions
        One per component.
    derivatives : int
        How many time derivatives to compile (0, 1 or 2).
    """

    def __init__(self, exprs: Sequence[sp.Expr], derivatives: int = 0) -> None:
        self.exprs = list(exprs)
        levels = [self.exprs]
        for _ in range(derivatives):
            levels.append([sp.diff(e, T) for e in levels[-1]])
        self.levels = levels
        self._scalar: list[Callable] = [sp.lambdify(T, lv, modules="math") for lv in levels]
        self._vector: list[Callable] = [sp.lambdify(T, lv, modules="numpy") for lv in levels]

    def __call__(self, t: float, order: int = 0) -> list[float]:
        """Components of the ``order``-th derivative at scalar time ``t``."""
        return [float(v) for v in self._scalar[order](t)]

    def sample(self, t: np.ndarray, order: int = 0) -> np.ndarray:
        """Vectorised evaluation, shape ``(len(t), n)``."""
        t = np.asarray(t, dtype=float)
        cols = self._vector[order](t)
        return np.column_stack([np.broadcast_to(np.asarray(c, dtype=float), t.shape) for c in cols])


def vector(texts: Sequence[str | float], constants: Mapping[str, float], where: str, derivatives: int = 0) -> VectorFunction:
    """Parse a list of expression strings into a :class:`VectorFunction`."""
    return VectorFunction([parse(x, constants, f"{where}[{i}]") for i, x in enumerate(texts)], derivatives)
