"""hexrotor-tune: tune one controller pair's gains on the training campaign, with Optuna.

Every pair is tuned by the same procedure (``docs/tuning.md``): the same training campaign
(``campaigns/train.yaml``) flown by the batched runner, the same objective
(:func:`~hexrotor_control.tools.tuning.objective.objective`), the same trial budget and the same
TPE sampler seed. What is tuned, and within which bounds, is data
(``hexrotor_control/config/tuning_space.yaml``, read by :mod:`~hexrotor_control.tools.tuning.space`):
per law, the parameters with ``[lo, hi]`` and log or linear scale, each range checked against
the parameter's declared :class:`~hexrotor_control.laws.params.ParamSpec` range, so a law that
declares a new parameter is tuned by naming it there.

The study lives in an Optuna storage (SQLite by default), so a re-run resumes it and
``--workers N`` processes share it. The result is one ROS parameter overlay per pair,
``hexrotor_control/config/tuned/<position>_<attitude>.yaml``, layered after the preset the
pair was tuned on (``bounded``): the ``tuned`` preset (:data:`hexrotor_control.laws.params.PRESETS`).

Usage::

    hexrotor-tune --all --trials 120 --seed 17 --workers 2
    hexrotor-tune --pair smc,smc --trials 120 --seed 17 --storage sqlite:///runs/tune/tune.db
"""

from __future__ import annotations

import math
import shlex
import sys
from pathlib import Path

from hexrotor_control.laws import registry
from hexrotor_control.runner.campaign_spec import load_campaign
from hexrotor_control.tools.tuning.space import SpaceError, base_trees, load_space
from hexrotor_control.tools.tuning.study import PAIRS, plot_history, run_study, write_overlay, write_summary
from hexrotor_sim.scenarios.schema import ScenarioError


def _pairs(text: str) -> list[tuple[str, str]]:
    out = []
    for item in text.split("|") if "|" in text else [text]:
        parts = [p.strip() for p in item.replace("+", ",").split(",") if p.strip()]
        if len(parts) != 2:
            raise SpaceError(f"--pair wants position,attitude (e.g. ta_smrc,ga_stsmc), got {item!r}")
        for loop, name in zip(registry.LOOPS, parts):
            if name not in registry.names(loop):
                raise SpaceError(f"--pair: unknown {loop} law {name!r}; known: {', '.join(registry.names(loop))}")
        out.append((parts[0], parts[1]))
    return out


def main(argv: list[str] | None = None) -> int:
    """Entry point ``hexrotor-tune``."""
    import argparse

    ap = argparse.ArgumentParser(prog="hexrotor-tune", description=__doc__.split("\n\n")[0])
    which = ap.add_mutually_exclusive_group(required=True)
    laws = "; ".join(f"{loop}: {', '.join(registry.names(loop))}" for loop in registry.LOOPS)
    which.add_argument("--pair", help=f"position,attitude laws, e.g. ta_smrc,ga_stsmc (several: 'smc,smc|pid,pid'); {laws}")
    which.add_argument("--all", action="store_true", help=f"the pairs {', '.join(f'{p},{a}' for p, a in PAIRS)}, one after the other")
    ap.add_argument("--trials", type=int, default=100, help="trial budget per pair, the start trial (the preset's gains) included")
    ap.add_argument("--seed", type=int, default=17, help="TPE sampler seed (the same for every pair)")
    ap.add_argument("--space", help="search space file (default: hexrotor_control/config/tuning_space.yaml)")
    ap.add_argument("--campaign", help="training campaign (default: the space file's, 'train')")
    ap.add_argument("--storage", default="sqlite:///runs/tune/tune.db", help="Optuna storage URL (SQLite by default; any RDB or journal URL Optuna takes)")
    ap.add_argument("--study-name", default="{position}_{attitude}", help="study name; {position} and {attitude} are the pair's laws")
    ap.add_argument("--workers", type=int, default=1, help="processes sharing each study (trials in parallel)")
    ap.add_argument("--out", help="folder of the overlays (default: hexrotor_control/config/tuned)")
    ap.add_argument("--plots", default="runs/tune", help="folder of the best-so-far plots and summary.md")
    ap.add_argument("--no-progress", action="store_true")
    a = ap.parse_args(argv)
    if a.trials < 1:
        ap.error("--trials must be >= 1")
    command = "hexrotor-tune " + " ".join(shlex.quote(x) for x in (sys.argv[1:] if argv is None else argv))
    try:
        pairs = list(PAIRS) if a.all else _pairs(a.pair)
        spaces = [load_space(p, a.space) for p in pairs]
        from hexrotor_control.laws.params import TUNED_BASE

        for s in spaces:
            if a.campaign:
                s.campaign = a.campaign
            load_campaign(s.campaign)
            base_trees(s)  # the preset must exist for the pair
            if a.out is None and s.preset != TUNED_BASE:
                raise SpaceError(f"the tuned preset layers its overlays on {TUNED_BASE!r} (params.TUNED_BASE), the space on {s.preset!r}: give --out")
        rows = []
        for s in spaces:
            name = a.study_name.format(position=s.pair[0], attitude=s.pair[1])
            if len(spaces) > 1 and "{" not in a.study_name:
                name = f"{name}_{s.pair[0]}_{s.pair[1]}"
            study = run_study(s, a.storage, name, a.seed, a.trials, a.workers, not a.no_progress)
            path, info = write_overlay(s, study, a.trials, a.seed, command, a.out)
            plot = plot_history(s, study, a.trials, Path(a.plots))
            best = info["best"]
            success = best.user_attrs.get("success", math.nan)
            print(f"{s.pair[0]} + {s.pair[1]}: objective {info['start']:.4f} ({s.preset} preset) -> {best.value:.4f} (trial {best.number} of {a.trials})")
            print(f"training success {success:.1%}")
            print(f"written: {path}\nwritten: {plot}")
            rows.append((s, best, info["start"], path))
        print(f"written: {write_summary(rows, command, Path(a.plots))}")
    except (SpaceError, ScenarioError, FileNotFoundError, RuntimeError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
