"""Thin front ends, one per console script: parse the arguments, resolve the run, call a library function, print. Nothing imports them.

:func:`add_law_arguments` is the laws' and the preset's arguments every command that flies one pair takes.
"""

from __future__ import annotations

import argparse

from hexrotor_control.laws import registry
from hexrotor_control.laws.params import DEFAULT_PRESET, PRESETS


def add_law_arguments(ap: argparse.ArgumentParser) -> None:
    """``--position-controller``, ``--attitude-controller`` (the registered laws, with their help) and ``--params``."""
    for loop in registry.LOOPS:
        ap.add_argument(f"--{loop}-controller", choices=registry.names(loop), help=registry.help_text(loop) + "; default: the preset's")
    ap.add_argument(
        "--params",
        help=f"parameter preset ({', '.join(PRESETS)}; tuned: the pair's own overlay), a params YAML, or several layered"
        f" left to right, a+b (b an overlay of hexrotor_control/config or a file); default: {DEFAULT_PRESET}, or a bag's own",
    )

