"""Time functions written as text in scenario files (``"2*exp(-0.1*t) + cos(t)"``).

An expression may use ``t`` (s), the scenario's named ``constants``, ``pi``, ``e`` and the
functions ``sin cos tan asin acos atan atan2 sinh cosh tanh exp log ln sqrt abs sign
Heaviside Min Max``. It is parsed once with sympy, differentiated symbolically (the
reference's velocity and acceleration are exact, not finite differences) and compiled to
plain ``math`` (scalar) and ``numpy`` (vectorised) functions. The compiled functions are
kept on disk (:mod:`hexrotor_sim.scenarios.expression_cache`): a process whose expressions
are there loads them without importing sympy.
"""

from __future__ import annotations

import ast
import copy
import math
import re
from collections.abc import Callable, Mapping, Sequence
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

from hexrotor_sim.scenarios import expression_cache

if TYPE_CHECKING:
    import sympy as sp

# sympy is imported where an expression is parsed: a process whose expressions are all in the
# disk cache (:mod:`hexrotor_sim.scenarios.expression_cache`) never imports it
_FUNC_NAMES = ("sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "log", "sqrt", "sign", "Heaviside", "Min", "Max")
_NAMES = (*_FUNC_NAMES, "ln", "abs", "pi", "e")


@lru_cache(maxsize=1)
def _sympy() -> tuple:
    """sympy, its names of the functions an expression may use, and the symbol ``t``."""
    import sympy as sp

    funcs = {name: getattr(sp, name) for name in _FUNC_NAMES}
    funcs.update({"ln": sp.log, "abs": sp.Abs, "pi": sp.pi, "e": sp.E})
    return sp, funcs, sp.Symbol("t", real=True)


class ExpressionError(ValueError):
    """An expression in a scenario cannot be parsed or uses an unknown name."""


#: Longest expression text accepted (a scenario is data, not a program).
MAX_LENGTH = 1000
#: Largest constant exponent: ``9**9**9`` would otherwise be expanded exactly by sympy.
MAX_EXPONENT = 1e4
_OPS = {ast.Add: float.__add__, ast.Sub: float.__sub__, ast.Mult: float.__mul__, ast.Div: float.__truediv__, ast.Pow: float.__pow__}
_UNARY = {ast.USub: float.__neg__, ast.UAdd: float.__pos__}
_MATH = {
    **{n: getattr(math, n) for n in ("sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "log", "sqrt")},
    "ln": math.log,
    "abs": abs,
    "sign": lambda x: math.copysign(1.0, x) if x else 0.0,
    "Heaviside": lambda x, h=0.5: 1.0 if x > 0 else (0.0 if x < 0 else h),
    "Min": min,
    "Max": max,
}
assert set(_MATH) == set(_NAMES) - {"pi", "e"}, "the checker's functions and sympy's must be the same list"


def _check_syntax(text: str, constants: Mapping[str, float], where: str, symbolic: Sequence[str] = ()) -> None:
    """Refuse anything but numbers, known names, + - * / ** and calls of the known functions.

    The text is checked on Python's own syntax tree before sympy sees it, so a scenario file
    cannot reach attributes, strings, lambdas or other Python (sympy's parser evaluates).
    ``symbolic``: names known without a value (as ``t``).
    """
    if len(text) > MAX_LENGTH:
        raise ExpressionError(f"{where}: expression longer than {MAX_LENGTH} characters")
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except (SyntaxError, ValueError, RecursionError, MemoryError) as exc:
        raise ExpressionError(f"{where}: cannot parse {text!r}: {getattr(exc, 'msg', exc)}") from None

    values = {"pi": math.pi, "e": math.e, **{k: float(v) for k, v in constants.items()}}
    names = {*_NAMES, *values, *symbolic, "t"}

    def const(node: ast.AST) -> float | None:
        """Value of a constant-only subtree (float arithmetic), None when it depends on ``t``.

        A constant part that overflows or leaves the reals is refused here: sympy would try
        to evaluate it exactly (``exp(exp(exp(100)))`` does not finish).
        """
        if isinstance(node, ast.Constant):
            return float(node.value)
        if isinstance(node, ast.Name):
            return values.get(node.id)
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in _MATH:
            args = [const(a) for a in node.args]
            if any(a is None for a in args):
                return None
            try:
                v = float(_MATH[node.func.id](*args))
            except (OverflowError, ValueError, TypeError, ZeroDivisionError):
                v = math.nan
            if not math.isfinite(v):
                raise ExpressionError(f"{where}: {ast.unparse(node)} is not a finite real number in {text!r}")
            return v
        if isinstance(node, ast.UnaryOp):
            v = const(node.operand)
            return None if v is None else _UNARY[type(node.op)](v)
        if isinstance(node, ast.BinOp):
            a, b = const(node.left), const(node.right)
            if a is None or b is None:
                return None
            try:
                v = _OPS[type(node.op)](a, b)
            except (OverflowError, ZeroDivisionError):
                v = math.nan
            if isinstance(v, complex) or not math.isfinite(v):
                raise ExpressionError(f"{where}: {ast.unparse(node)} is not a finite real number in {text!r}")
            return v
        return None

    def visit(node: ast.AST) -> None:
        if isinstance(node, ast.Expression):
            visit(node.body)
        elif isinstance(node, ast.Constant):
            if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
                raise ExpressionError(f"{where}: {node.value!r} is not a number in {text!r}")
        elif isinstance(node, ast.Name):
            if node.id not in names:
                raise ExpressionError(f"{where}: unknown name(s) [{node.id!r}] in {text!r} (define them under 'constants')")
        elif isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
            visit(node.operand)
        elif isinstance(node, ast.BinOp) and type(node.op) in _OPS:
            if isinstance(node.op, ast.Pow):
                e = const(node.right)
                if e is not None and not abs(e) <= MAX_EXPONENT:
                    raise ExpressionError(f"{where}: exponent {e:g} larger than {MAX_EXPONENT:g} in {text!r}")
            visit(node.left)
            visit(node.right)
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and not node.keywords:
            if node.func.id not in _MATH:
                raise ExpressionError(f"{where}: unknown function {node.func.id!r} in {text!r}")
            for a in node.args:
                if isinstance(a, ast.Starred):
                    raise ExpressionError(f"{where}: '*' arguments are not allowed in {text!r}")
                visit(a)
            const(node)
        else:
            what = type(getattr(node, "op", node)).__name__
            raise ExpressionError(f"{where}: {what} is not allowed in {text!r} (numbers, names, + - * / ** and functions only)")

    try:
        visit(tree)
    except RecursionError:
        raise ExpressionError(f"{where}: expression nested too deeply") from None


def parse(text: str | float | int, constants: Mapping[str, float], where: str, symbols: Mapping[str, sp.Symbol] | None = None) -> sp.Expr:
    """Parse one expression of ``t``; raise :class:`ExpressionError` naming ``where``.

    ``symbols``: constants that stay these symbols (by name) instead of being folded in as
    numbers (the syntax check knows their names, without values).
    """
    if isinstance(text, bool):
        raise ExpressionError(f"{where}: expected an expression or number, got {text!r}")
    sp, funcs, t = _sympy()
    from sympy.parsing.sympy_parser import parse_expr, standard_transformations

    if isinstance(text, (int, float)):
        return sp.Float(text)
    symbols = symbols or {}
    local = {**funcs, **{k: sp.Float(v) for k, v in constants.items()}, **symbols, "t": t}
    _check_syntax(str(text), constants, where, tuple(symbols))
    try:
        expr = parse_expr(
            str(text), local_dict=local, global_dict={"__builtins__": {}, **_sympy_core()}, transformations=standard_transformations, evaluate=True
        )
    except Exception as exc:  # sympy raises many types on bad text
        raise ExpressionError(f"{where}: cannot parse {text!r}: {exc}") from None
    if not isinstance(expr, sp.Expr):
        raise ExpressionError(f"{where}: {text!r} is not a scalar expression")
    if expr.has(sp.zoo, sp.oo, -sp.oo, sp.nan, sp.I):
        raise ExpressionError(f"{where}: {text!r} is not a finite real expression")
    unknown = {str(s) for s in expr.free_symbols - set(symbols.values())} - {"t"}
    if unknown:
        raise ExpressionError(f"{where}: unknown name(s) {sorted(unknown)} in {text!r} (define them under 'constants')")
    return expr


def _sympy_core() -> dict:
    sp = _sympy()[0]
    return {"Integer": sp.Integer, "Float": sp.Float, "Rational": sp.Rational, "Symbol": sp.Symbol}


def template(expr: sp.Expr, values: list[float]) -> sp.Expr:
    """``expr`` with each of its numbers (sympy ``Float``) replaced by an argument symbol, in tree order.

    A new number is appended to ``values``; a number already there gets its symbol again, so
    ``sin(1.3*t)`` twice stays one common subexpression. Two expressions that differ only in
    their numbers (a campaign's samples) get the same template, so one compiled function
    serves them all.
    """
    sp = _sympy()[0]
    if isinstance(expr, sp.Float):
        v = float(expr)
        if v not in values:
            values.append(v)
        return sp.Symbol(f"_c{values.index(v)}", real=True)
    if not expr.args:
        return expr
    return expr.func(*(template(a, values) for a in expr.args), evaluate=False)


@lru_cache(maxsize=512)
def _compiled(levels: tuple[tuple[sp.Expr, ...], ...], k: int, params: tuple[sp.Symbol, ...] = ()) -> tuple[list[Callable], list[Callable]]:
    """Scalar (``math``) and vectorised (``numpy``) functions of ``(t, c0 .. c{k-1}, *params)``, one per level."""
    sp, _, t = _sympy()
    args = (t, *(sp.Symbol(f"_c{i}", real=True) for i in range(k)), *params)
    return [sp.lambdify(args, list(lv), modules="math", cse=True) for lv in levels], [sp.lambdify(args, list(lv), modules="numpy", cse=True) for lv in levels]


#: Compiled functions by their source: one set of function objects per source, made by sympy now or from the disk cache
#: (:func:`sample_many` and a batch take equal functions by identity)
_SHARED: dict[tuple[str, ...], tuple[list[Callable], list[Callable]]] = {}


def _shared(scalar: list[Callable], vector: list[Callable]) -> tuple[list[Callable], list[Callable]]:
    parts = [expression_cache.describe(f) for f in (*scalar, *vector)]
    if any(p is None for p in parts):
        return scalar, vector
    return _SHARED.setdefault(tuple(p["source"] for p in parts), (scalar, vector))


class VectorFunction:
    """A vector of expressions of ``t`` with optional symbolic derivatives.

    Each level (the expressions, then their derivatives) is compiled as a template whose
    numbers are arguments (:func:`template`): the exact doubles are passed in, and
    expressions of the same shape share one compiled function, so :func:`sample_many`
    evaluates a whole batch of them in one call.

    Parameters
    ----------
    exprs : sequence of sympy expressions
        One per component.
    derivatives : int
        How many time derivatives to compile (0, 1 or 2).
    params : sequence of sympy symbols, optional
        Symbols of ``exprs`` that are arguments too, after the numbers (constants not folded
        in: :func:`vector`'s ``fold=False``); their values are :meth:`with_params`'s.
    """

    def __init__(self, exprs: Sequence[sp.Expr], derivatives: int = 0, params: Sequence[sp.Symbol] = ()) -> None:
        sp, _, t = _sympy()
        exprs = list(exprs)
        levels = [exprs]
        for _ in range(derivatives):
            levels.append([sp.diff(e, t) for e in levels[-1]])
        values: list[float] = []
        params = tuple(params)
        key = tuple(tuple(template(e, values) for e in lv) for lv in levels)  # hashable: equal templates share compiled functions
        self._symbolic: list = [(exprs, levels)]  # one list shared by the copies (with_params)
        #: components, levels (the expressions, then each derivative) and params
        self.size, self.orders, self.nparams = len(exprs), len(levels), len(params)
        #: the arguments after ``t``: the numbers of the templates, then the params' values (nan until given)
        self.values = (*values, *(math.nan for _ in params))
        self._scalar, self._vector = _shared(*_compiled(key, len(values), params))

    @classmethod
    def from_cache(cls, entry: dict, symbolic: Callable[[], VectorFunction]) -> VectorFunction:
        """The function of a disk-cache entry (:mod:`~hexrotor_sim.scenarios.expression_cache`): no sympy until :attr:`exprs` is asked, from ``symbolic()``."""
        out = cls.__new__(cls)
        out._symbolic = [symbolic]
        out.size, out.orders, out.nparams = int(entry["size"]), int(entry["orders"]), int(entry["params"])
        out.values = (*(float(v) for v in entry["values"]), *(math.nan for _ in range(out.nparams)))
        if len(entry["scalar"]) != out.orders or len(entry["vector"]) != out.orders:
            raise ValueError("cache entry: one function per level")
        sources = tuple(p["source"] for p in (*entry["scalar"], *entry["vector"]))
        if sources not in _SHARED:
            _SHARED[sources] = ([expression_cache.function(p) for p in entry["scalar"]], [expression_cache.function(p) for p in entry["vector"]])
        out._scalar, out._vector = _SHARED[sources]
        return out

    def _parsed(self) -> tuple:
        got = self._symbolic[0]
        if callable(got):
            got = self._symbolic[0] = got()._symbolic[0]
        return got

    @property
    def exprs(self) -> list:
        """The sympy expressions, one per component (parsed when first asked if the functions came from the disk cache)."""
        return self._parsed()[0]

    @property
    def levels(self) -> list:
        """The expressions, then each derivative's."""
        return self._parsed()[1]

    def with_params(self, values: Sequence[float]) -> VectorFunction:
        """A copy with its ``params`` set to ``values`` (sharing the parsed and compiled parts)."""
        out = copy.copy(self)
        n = len(self.values) - self.nparams
        out.values = (*self.values[:n], *(float(v) for v in values))
        return out

    def __call__(self, t: float, order: int = 0) -> list[float]:
        """Components of the ``order``-th derivative at scalar time ``t``."""
        return [float(v) for v in self._scalar[order](t, *self.values)]

    def sample(self, t: np.ndarray, order: int = 0) -> np.ndarray:
        """Vectorised evaluation, shape ``(len(t), n)``."""
        t = np.asarray(t, dtype=float)
        out = np.empty((t.shape[0], self.size))
        self.sample_into(t, out, order)
        return out

    def sample_into(self, t: np.ndarray, out: np.ndarray, order: int = 0) -> None:
        """:meth:`sample` written into ``out`` (``(len(t), n)``, e.g. columns of a larger array)."""
        sample_many([self], t, out.T[None], order)


def sample_many(fns: Sequence[VectorFunction], t: np.ndarray, out: np.ndarray, order: int = 0) -> None:
    """Evaluate functions of one template (the same compiled functions) at ``t`` in one call: ``out[g, j, i]`` is ``fns[g]``'s component ``j`` at ``t[i]``.

    One function alone goes through here too (:meth:`VectorFunction.sample_into`), so a
    batch gives each function the same bits as evaluating it on its own.
    """
    f0 = fns[0]
    if any(f._vector is not f0._vector for f in fns[1:]):  # equal keys share the compiled functions
        raise ValueError("sample_many needs functions of one template (equal keys)")
    vals = np.array([f.values for f in fns], dtype=float).reshape(len(fns), len(f0.values))
    comps = f0._vector[order](np.asarray(t, dtype=float)[None, :], *(vals[:, i : i + 1] for i in range(vals.shape[1])))
    for j, c in enumerate(comps):
        out[:, j] = c


_NAME = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")


def vector(texts: Sequence[str | float], constants: Mapping[str, float], where: str, derivatives: int = 0, fold: bool = True) -> VectorFunction:
    """Parse a list of expression strings into a :class:`VectorFunction`.

    The same texts with the same values of the constants they name give the same function
    (parsed once: a campaign's samples share their unvaried expressions, the reference's
    symbolic derivatives among them).

    ``fold=False``: the constants the texts name stay symbols, arguments of the compiled
    function (:meth:`VectorFunction.with_params`), instead of being folded in by sympy; the
    texts are then parsed once whatever the constants' values (a campaign's samples vary them).
    The numbers differ in the last bits from the folded form's: sympy distributes a folded
    number (``kw*(0.2 + 0.2*sin(t))`` becomes ``0.2*kw + 0.2*kw*sin(t)``), the argument form
    evaluates the text's own order.
    """
    names = {n for x in texts if isinstance(x, str) for n in _NAME.findall(x)}
    used = tuple(sorted((k, float(v).hex()) for k, v in constants.items() if k in names))  # hex: -0.0 is not 0.0
    typed = tuple((type(x).__name__, x) for x in texts)
    if fold or not used:
        return _vector(typed, used, where, derivatives)
    _check_syntax_all(typed, constants, where)  # the constant parts with their values (finite)
    return _unfolded(typed, tuple(k for k, _ in used), where, derivatives).with_params([constants[k] for k, _ in used])


def _check_syntax_all(texts: tuple[tuple[str, str | float], ...], constants: Mapping[str, float], where: str) -> None:
    """:func:`_check_syntax` of each text with these constants' values (their constant parts must be finite)."""
    for i, (_, x) in enumerate(texts):
        if isinstance(x, str):
            _check_syntax(x, constants, f"{where}[{i}]")


def _cached(key: tuple, build: Callable[[], VectorFunction]) -> VectorFunction:
    """The function of ``key`` from the disk cache, else ``build()`` (sympy) and into the cache."""
    entry = expression_cache.load(key)
    if entry is not None:
        try:
            return VectorFunction.from_cache(entry, build)
        except (ImportError, AttributeError, KeyError, TypeError, ValueError, SyntaxError, IndexError):  # an entry that cannot be used: a miss
            pass
    fn = build()
    expression_cache.store(key, fn.size, fn.orders, fn.values, fn.nparams, fn._scalar, fn._vector)
    return fn


@lru_cache(maxsize=1024)
def _unfolded(texts: tuple[tuple[str, str | float], ...], names: tuple[str, ...], where: str, derivatives: int) -> VectorFunction:
    """:func:`vector`'s ``fold=False``: the texts parsed with the constants ``names`` as symbols (their params)."""
    return _cached(("unfolded", texts, names, derivatives), lambda: _unfolded_sympy(texts, names, where, derivatives))


def _unfolded_sympy(texts: tuple[tuple[str, str | float], ...], names: tuple[str, ...], where: str, derivatives: int) -> VectorFunction:
    sp = _sympy()[0]
    symbols = {k: sp.Symbol(f"_k{i}", real=True) for i, k in enumerate(names)}
    exprs = [parse(x, {}, f"{where}[{i}]", symbols) for i, (_, x) in enumerate(texts)]
    try:
        return VectorFunction(exprs, derivatives, params=tuple(symbols.values()))
    except (RecursionError, KeyError, TypeError, ValueError, ArithmeticError) as exc:  # sympy on pathological input
        raise ExpressionError(f"{where}: cannot compile {[x for _, x in texts]!r}: {type(exc).__name__}: {exc}") from None


@lru_cache(maxsize=4096)
def _vector(texts: tuple[tuple[str, str | float], ...], constants: tuple[tuple[str, str], ...], where: str, derivatives: int) -> VectorFunction:
    """:func:`vector` of typed texts (``True`` is not ``1``) and the constants they name (values as ``float.hex``)."""
    return _cached(("folded", texts, constants, derivatives), lambda: _vector_sympy(texts, constants, where, derivatives))


def _vector_sympy(texts: tuple[tuple[str, str | float], ...], constants: tuple[tuple[str, str], ...], where: str, derivatives: int) -> VectorFunction:
    constants = {k: float.fromhex(v) for k, v in constants}
    texts = [x for _, x in texts]
    exprs = [parse(x, constants, f"{where}[{i}]") for i, x in enumerate(texts)]
    try:
        return VectorFunction(exprs, derivatives)
    except (RecursionError, KeyError, TypeError, ValueError, ArithmeticError) as exc:  # sympy on pathological input
        raise ExpressionError(f"{where}: cannot compile {list(texts)!r}: {type(exc).__name__}: {exc}") from None
