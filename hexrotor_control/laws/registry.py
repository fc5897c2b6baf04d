"""The law registry: every control law the loops fly, one :class:`Law` entry each. No ROS import.

An entry names the law (its parameter group and the nodes' ``controller`` value), its loop
(``position`` or ``attitude``), its class, its kernel code, what it can do (anti-windup, a
sliding surface, adaptive gains) and one line of description and citation for the help
texts. Everything that lists laws reads it: the loops (:mod:`hexrotor_control.laws.loops`:
the class by name, the nodes' ``controller`` choices, the parameter groups), the kernels'
dispatch codes and the anti-windup flag packed into the loops' constants
(:mod:`~hexrotor_control.laws.position_kernel`, :mod:`~hexrotor_control.laws.attitude_kernel`),
the campaign files' ``pairs`` (:mod:`hexrotor_control.runner.campaign_spec`), the tuning
space and every command's ``--position-controller`` / ``--attitude-controller`` choices and
help.

Compiled and Python laws. The loops' tick kernels dispatch on an integer code to the laws'
compiled steps (``position_law``, ``attitude_law``); a shipped law's entry carries its code.
A law registered at run time has no branch in that cached dispatch: its entry's ``code`` is
None and the loops fly it through the same tick kernels in two phases (the kernel's
reference part, the law's ``update`` in Python, the kernel's output part: one composition),
and :func:`hexrotor_control.runner.compiled.supported` sends its runs to the runner's
Python loop. Adding a law (``docs/controllers.md``, "Adding a law"): a module with the law's
class (contract below), one :func:`register` line, the law's YAML group in a parameter file.

The class contract: ``PARAMS`` (its :class:`~hexrotor_control.laws.params.ParamSpec`
tuple); ``__init__(params, gravity=..., batch=None)`` (position) or
``__init__(params, inertia=..., batch=None)`` (attitude); ``update(dt, position, velocity,
ref)`` -> specific force (position, ``ref`` a
:class:`~hexrotor_control.laws.types.PositionReference`) or ``update(dt, eta, omega, eta_d,
eta_d_dot, eta_d_ddot)`` -> torque (attitude), arrays (3,) or (B, 3) for a batch;
``freeze_adaptation(mask)`` (anti-windup), ``reset()`` and ``debug()``; a
``sliding_surface`` attribute when the entry says it has one.
"""

from __future__ import annotations

import enum
import importlib
from collections.abc import Iterator, Mapping
from dataclasses import dataclass

from hexrotor_control.laws.params import ParameterError, ParamSpec

POSITION, ATTITUDE = "position", "attitude"
LOOPS = (POSITION, ATTITUDE)
#: the kernel code packed for a law without a compiled kernel (the ticks' dispatch gives NaN for it)
NO_KERNEL = -2


class Can(enum.Flag):
    """What a law can do, beyond its contract."""

    NOTHING = 0
    #: saturation (tilt and thrust limits, rotors) freezes its adaptation or integral
    ANTI_WINDUP = enum.auto()
    #: it has a sliding surface (``sliding_surface``, recorded and published)
    SLIDING_SURFACE = enum.auto()
    #: it adapts online (a disturbance estimate, adaptive gains)
    ADAPTIVE = enum.auto()


@dataclass(frozen=True)
class Law:
    """One control law as the loops, the kernels and the commands know it.

    Parameters
    ----------
    name : str
        The law's name: its parameter group (``ta_smrc.c1``) and the nodes' ``controller`` value.
    loop : str
        ``position`` (state and reference -> specific force) or ``attitude`` (attitude and
        filtered setpoint -> torque).
    cls : type or str
        The law's class (the contract in the module docstring), or where it is,
        ``"module:Class"``: imported at its first use, so a command lists the laws without
        loading their compiled kernels.
    code : int or None
        Its branch in the tick kernels' dispatch (``position_law`` / ``attitude_law``); None:
        no compiled kernel, flown from Python between the kernels' two phases.
    can : Can
        Its capabilities (anti-windup, sliding surface, adaptive), ``|``-combined.
    description, citation : str
        One line each for the help texts.
    """

    name: str
    loop: str
    cls: type | str
    code: int | None = None
    can: Can = Can.NOTHING
    description: str = ""
    citation: str = ""

    @property
    def anti_windup(self) -> bool:
        """Saturation freezes its adaptation or integral (the loops feed it back)."""
        return bool(self.can & Can.ANTI_WINDUP)

    @property
    def sliding_surface(self) -> bool:
        """It has a sliding surface."""
        return bool(self.can & Can.SLIDING_SURFACE)

    @property
    def adaptive(self) -> bool:
        """It adapts online."""
        return bool(self.can & Can.ADAPTIVE)

    @property
    def law_class(self) -> type:
        """The law's class (imported on first use when ``cls`` says where it is)."""
        if isinstance(self.cls, str):
            module, name = self.cls.split(":")
            return getattr(importlib.import_module(module), name)
        return self.cls

    @property
    def params(self) -> tuple[ParamSpec, ...]:
        """The law's parameters (its class's ``PARAMS``)."""
        return self.law_class.PARAMS

    @property
    def compiled(self) -> bool:
        """True when the tick kernels have a branch for it."""
        return self.code is not None

    def summary(self) -> str:
        """``name: description (citation)``, for a help text."""
        return f"{self.name}: {self.description}" + (f" ({self.citation})" if self.citation else "")


_LAWS: dict[str, dict[str, Law]] = {POSITION: {}, ATTITUDE: {}}


def register(law: Law) -> Law:
    """Add ``law`` to its loop's laws (after the shipped ones); returns it. A name or a kernel code already taken is refused."""
    if law.loop not in _LAWS:
        raise ValueError(f"law {law.name!r}: loop must be one of {LOOPS}, got {law.loop!r}")
    laws = _LAWS[law.loop]
    if law.name in laws:
        raise ValueError(f"a {law.loop} law {law.name!r} is registered already")
    if law.code is not None and any(other.code == law.code for other in laws.values()):
        raise ValueError(f"{law.loop} law {law.name!r}: kernel code {law.code} is taken")
    laws[law.name] = law
    return law


def unregister(loop: str, name: str) -> None:
    """Remove a law registered with :func:`register` (a test's toy law)."""
    del _LAWS[loop][name]


def laws(loop: str) -> dict[str, Law]:
    """The laws of ``loop`` by name, in registration order (the shipped ones first)."""
    return dict(_LAWS[loop])


def names(loop: str) -> tuple[str, ...]:
    """The names of ``loop``'s laws: the nodes' ``controller`` choices and the commands'."""
    return tuple(_LAWS[loop])


def get(loop: str, name: str) -> Law:
    """The entry of law ``name`` of ``loop``; :class:`~hexrotor_control.laws.params.ParameterError` naming the known ones otherwise."""
    try:
        return _LAWS[loop][name]
    except KeyError:
        raise ParameterError(f"unknown {loop} law {name!r}; known: {', '.join(_LAWS[loop])}") from None


def codes(loop: str) -> dict[str, int]:
    """The compiled laws of ``loop``: name -> kernel code."""
    return {n: law.code for n, law in _LAWS[loop].items() if law.code is not None}


def code(loop: str, name: str) -> int:
    """The kernel code of a compiled law (the tick kernels' dispatch constants)."""
    c = get(loop, name).code
    if c is None:
        raise ValueError(f"{loop} law {name!r} has no compiled kernel")
    return c


def help_text(loop: str) -> str:
    """One line per law for a command's ``--position-controller`` / ``--attitude-controller`` help."""
    return f"{loop} law; " + "; ".join(law.summary() for law in _LAWS[loop].values())


class Classes(Mapping):
    """Name -> class of ``loop``'s laws, read from the registry at each use (a law registered later is in it)."""

    def __init__(self, loop: str) -> None:
        self.loop = loop

    def __getitem__(self, name: str) -> type:
        return _LAWS[self.loop][name].law_class

    def __iter__(self) -> Iterator[str]:
        return iter(_LAWS[self.loop])

    def __len__(self) -> int:
        return len(_LAWS[self.loop])


_PAPER, _SMC = "Han et al., Actuators 2025", "conventional sliding mode, linear surface and boundary layer"
_AW, _SURF, _ADAPT = Can.ANTI_WINDUP, Can.SLIDING_SURFACE, Can.ADAPTIVE
_TA, _GA, _BASE = "hexrotor_control.laws.ta_smrc:TaSmrc", "hexrotor_control.laws.ga_stsmc:GaStsmc", "hexrotor_control.laws.baselines:"
register(Law("ta_smrc", POSITION, _TA, 0, _AW | _SURF | _ADAPT, "terminal sliding mode, adaptive disturbance estimate", f"{_PAPER}, eqs. 16-20"))
register(Law("smc", POSITION, _BASE + "SmcPosition", 1, _SURF, _SMC, "baseline"))
register(Law("pid", POSITION, _BASE + "PidPosition", 2, _AW, "PID with acceleration feed-forward, integral held while limited", "baseline"))
register(Law("ga_stsmc", ATTITUDE, _GA, 0, _AW | _SURF | _ADAPT, "gain-adaptive super-twisting sliding mode", f"{_PAPER}, eqs. 33-36"))
register(Law("smc", ATTITUDE, _BASE + "SmcAttitude", 1, _SURF, _SMC, "baseline"))
register(Law("pid", ATTITUDE, _BASE + "PidAttitude", 2, _AW, "PID in angular-acceleration units, integral held while saturated", "baseline"))

#: the paper's comparison: the proposed pair and the two baselines' (the pairs compared, tuned and reproduced)
PAPER_PAIRS: tuple[tuple[str, str], ...] = (("ta_smrc", "ga_stsmc"), ("smc", "smc"), ("pid", "pid"))
