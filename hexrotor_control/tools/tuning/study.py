"""One pair's Optuna study on the training campaign (:func:`run_study`) and what it leaves: the overlay, the best-so-far plot, the gains table.

The study lives in an Optuna storage (SQLite by default), so a re-run resumes it and several
processes share it (:func:`run_study`'s ``workers``). The objective is
:func:`hexrotor_control.tools.tuning.objective.evaluate`'s; what is tuned, and within which bounds,
:mod:`hexrotor_control.tools.tuning.space`'s. The result is one ROS parameter overlay per pair,
``hexrotor_control/config/tuned/<position>_<attitude>.yaml`` (:func:`write_overlay`).
"""

from __future__ import annotations

import datetime
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from hexrotor_control.laws.registry import PAPER_PAIRS
from hexrotor_control.tools.tuning.objective import INFEASIBLE, TERMS, _campaign, evaluate
from hexrotor_control.tools.tuning.space import NODES, Space, SpaceError, _specs, base_trees, overrides, start_values

PAIRS: tuple[tuple[str, str], ...] = PAPER_PAIRS


# ----------------------------------------------------------------------------- the study
def _optuna():  # noqa: ANN202
    try:
        import optuna
    except ImportError:
        raise SystemExit("hexrotor-tune needs Optuna: pip install optuna (requirements.txt)") from None
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    return optuna


def storage(url: str):  # noqa: ANN201
    """An Optuna storage for ``url``; SQLite waits for its lock instead of failing when workers write at once."""
    optuna = _optuna()
    if url.startswith("sqlite:///"):
        Path(url.removeprefix("sqlite:///")).parent.mkdir(parents=True, exist_ok=True)
        return optuna.storages.RDBStorage(url, engine_kwargs={"connect_args": {"timeout": 60}})
    return url


def _signature(space: Space) -> dict:
    return {
        "pair": list(space.pair),
        "preset": space.preset,
        "campaign": space.campaign,
        "dims": [[d.name, d.lo, d.hi, d.log] for d in space.dims],
        "choices": {k: list(v[3]) for k, v in space.choices.items()},
        "fixed": space.fixed,
        "constraints": [list(c) for c in space.constraints],
    }


def open_study(space: Space, url: str, name: str, seed: int):  # noqa: ANN201
    """Create or load the study; refuse to resume a study made with another space, preset or campaign."""
    import warnings

    optuna = _optuna()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)  # multivariate TPE: experimental in name only since Optuna 2.2
        sampler = optuna.samplers.TPESampler(seed=seed, multivariate=True, constant_liar=True)
    study = optuna.create_study(study_name=name, storage=storage(url), direction="minimize", load_if_exists=True, sampler=sampler)
    sig = _signature(space)
    have = study.user_attrs.get("space")
    if have is None:
        study.set_user_attr("space", sig)
        study.set_user_attr("seed", seed)
        study.set_user_attr("preset_objective", evaluate(space, None))  # the preset's own gains, the reference of the result
        study.enqueue_trial(start_values(space), user_attrs={"start": True})  # trial 0: the preset's gains, as near as the space gets
    elif have != sig:
        raise SpaceError(f"study {name!r} in {url} was made with another search space, preset or campaign; give another --study-name or --storage")
    elif study.user_attrs.get("seed") != seed:
        raise SpaceError(f"study {name!r} in {url} was made with seed {study.user_attrs.get('seed')}, not {seed}")
    return study


def _finished(study) -> list:  # noqa: ANN001
    optuna = _optuna()
    return [
        t
        for t in study.get_trials(deepcopy=False)
        if t.state in (optuna.trial.TrialState.COMPLETE, optuna.trial.TrialState.FAIL, optuna.trial.TrialState.PRUNED)
    ]


def _suggest(trial, space: Space) -> dict[str, Any]:  # noqa: ANN001
    values: dict[str, Any] = {}
    for d in space.dims:
        values[d.name] = trial.suggest_int(d.name, int(d.lo), int(d.hi), log=d.log) if d.integer else trial.suggest_float(d.name, d.lo, d.hi, log=d.log)
    for name, (_, _, _, vals) in space.choices.items():
        values[name] = trial.suggest_categorical(name, list(vals))
    return values


def _objective(space: Space):  # noqa: ANN202
    def run(trial) -> float:  # noqa: ANN001
        out = evaluate(space, _suggest(trial, space))
        for k, v in out.items():
            if k != "objective":
                trial.set_user_attr(k, v)
        return out["objective"]

    return run


def optimize(space: Space, url: str, name: str, seed: int, trials: int, progress: bool = True, position: int = 0) -> None:
    """Run trials in this process until the study has ``trials`` finished ones (resumes a stored study)."""
    optuna = _optuna()
    study = open_study(space, url, name, seed)
    done = len(_finished(study))
    if done >= trials:
        return
    from tqdm import tqdm

    bar = tqdm(total=trials, initial=done, desc=f"{space.pair[0]}+{space.pair[1]}", unit="trial", disable=not progress, position=position, dynamic_ncols=True)
    states = (optuna.trial.TrialState.COMPLETE, optuna.trial.TrialState.FAIL, optuna.trial.TrialState.PRUNED)

    def tick(study, trial) -> None:  # noqa: ANN001
        bar.n = min(len(_finished(study)), trials)
        best = study.best_value if any(t.state == optuna.trial.TrialState.COMPLETE for t in study.get_trials(deepcopy=False)) else math.nan
        bar.set_postfix_str(f"best {best:.3f}")
        bar.refresh()

    study.optimize(_objective(space), n_trials=trials - done, callbacks=[optuna.study.MaxTrialsCallback(trials, states=states), tick])
    bar.close()


def _worker(space: Space, url: str, name: str, seed: int, trials: int) -> None:
    optimize(space, url, name, seed, trials, progress=False)


def run_study(space: Space, url: str, name: str, seed: int, trials: int, workers: int = 1, progress: bool = True) -> Any:  # noqa: ANN401
    """Optimise with ``workers`` processes sharing the study; returns the study."""
    study = open_study(space, url, name, seed)  # made (and its start trial queued) once, before the workers
    if workers <= 1:
        optimize(space, url, name, seed, trials, progress)
        return study
    import multiprocessing as mp
    import time
    from concurrent.futures import ProcessPoolExecutor

    from tqdm import tqdm

    bar = tqdm(
        total=trials,
        initial=min(len(_finished(study)), trials),
        desc=f"{space.pair[0]}+{space.pair[1]}",
        unit="trial",
        disable=not progress,
        dynamic_ncols=True,
    )
    with ProcessPoolExecutor(max_workers=workers, mp_context=mp.get_context("spawn")) as pool:
        futures = [pool.submit(_worker, space, url, name, seed, trials) for _ in range(workers)]
        while not all(f.done() for f in futures):
            time.sleep(1.0)
            bar.n = min(len(_finished(study)), trials)
            bar.refresh()
        for f in futures:
            f.result()
    bar.n = min(len(_finished(study)), trials)
    bar.close()
    return study


def budget_trials(study, trials: int) -> list:  # noqa: ANN001
    """The first ``trials`` finished trials by number (the budget, even if parallel workers ran one more)."""
    return sorted(_finished(study), key=lambda t: t.number)[:trials]


def best_trial(study, trials: int):  # noqa: ANN001, ANN201
    """The best completed trial within the budget."""
    optuna = _optuna()
    done = [t for t in budget_trials(study, trials) if t.state == optuna.trial.TrialState.COMPLETE and t.value is not None]
    if not done:
        raise RuntimeError("no trial completed")
    return min(done, key=lambda t: (t.value, t.number))


# ----------------------------------------------------------------------------- output
def overlay_path(pair: Sequence[str], folder: str | Path | None = None) -> Path:
    """``<folder>/<position>_<attitude>.yaml`` (default folder: ``hexrotor_control/config/tuned``)."""
    from hexrotor_control.laws.params import config_dir

    return Path(folder or config_dir() / "tuned") / f"{pair[0]}_{pair[1]}.yaml"


def _round(v: Any) -> Any:  # noqa: ANN401
    if isinstance(v, float):
        return float(f"{v:.6g}")
    if isinstance(v, list):
        return [_round(x) for x in v]
    if isinstance(v, dict):
        return {k: _round(x) for k, x in v.items()}
    return v


def overlay(space: Space, values: Mapping[str, Any]) -> dict:
    """The ROS parameter overlay: ``/**/position_node`` and ``/**/attitude_node`` with the pair's laws and tuned values."""
    trees = base_trees(space)
    over = _round(overrides(space, values, trees))
    doc = {}
    for node in NODES:
        params: dict[str, Any] = {"controller": space.pair[0] if node == "position_node" else space.pair[1]}
        params.update(over.get(node, {}))
        doc[f"/**/{node}"] = {"ros__parameters": params}
    return doc


def write_overlay(space: Space, study, trials: int, seed: int, command: str, folder: str | Path | None = None) -> tuple[Path, dict]:  # noqa: ANN001
    """Write the pair's overlay with a header (command, budget, seed, objective, date); returns its path and the best values."""
    best = best_trial(study, trials)
    start_value = study.user_attrs.get("preset_objective", {}).get("objective", math.nan)
    values = {**best.params}
    doc = overlay(space, values)
    camp, _ = _campaign(space.campaign)
    layers = " + ".join(f"{p}.yaml" for p in ("paper", "bounded")[: 1 + (space.preset == "bounded")]) if space.preset in ("paper", "bounded") else space.preset
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    terms = ", ".join(f"{k} {best.user_attrs[k]:.3f}" for k in TERMS if k in best.user_attrs)
    header = [
        f"# Tuned gains of the pair {space.pair[0]} + {space.pair[1]}: an overlay on the `{space.preset}` preset",
        f"# ({layers} + this file; --params tuned picks it for this pair). Generated, do not edit: docs/tuning.md.",
        f"# Command: {command}",
        f"# Campaign: {space.campaign} ({camp.spec.samples} samples); search space: {space.source.name if space.source else '-'}",
        f"# Budget: {trials} trials, TPE sampler seed {seed}; best: trial {best.number}",
        f"# Objective (docs/tuning.md, lower is better): {best.value:.4f} ({terms}); the {space.preset} preset's gains: {start_value:.4f}",
        f"# Training success (0.1 m / 5 deg after the transient): {best.user_attrs.get('success', math.nan):.1%}",
        f"# Date: {date}",
    ]
    path = overlay_path(space.pair, folder)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(header) + "\n" + yaml.safe_dump(doc, sort_keys=False, default_flow_style=None), encoding="utf-8")
    return path, {"best": best, "start": start_value}


def plot_history(space: Space, study, trials: int, out: Path) -> Path:  # noqa: ANN001
    """The study's objective per trial and best so far (as Optuna's optimisation history), log scale."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    done = [t for t in budget_trials(study, trials) if t.value is not None]
    n = np.array([t.number for t in done])
    v = np.array([t.value for t in done])
    fig, ax = plt.subplots(figsize=(7, 4))
    feasible = v < INFEASIBLE
    ax.scatter(n[feasible], v[feasible], s=12, color="C0", alpha=0.6, label="trial")
    if (~feasible).any():
        ax.scatter(
            n[~feasible],
            np.full((~feasible).sum(), v[feasible].max() if feasible.any() else INFEASIBLE),
            s=12,
            marker="x",
            color="C3",
            label="infeasible (not to scale)",
        )
    ax.step(n, np.minimum.accumulate(v), where="post", color="C1", label="best so far")
    start = study.user_attrs.get("preset_objective", {}).get("objective")
    if start is not None:
        ax.axhline(start, color="k", ls=":", lw=1, label=f"{space.preset} preset's gains")
    ax.set_yscale("log")
    ax.set_xlabel("trial")
    ax.set_ylabel("objective (docs/tuning.md)")
    ax.set_title(f"{space.pair[0]} + {space.pair[1]}: {len(done)} trials, TPE seed {study.user_attrs.get('seed')}")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"history_{space.pair[0]}_{space.pair[1]}.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def gains_table(space: Space, values: Mapping[str, Any]) -> list[str]:
    """Markdown rows: every tuned parameter, its value in the base preset (and in ``paper``) and the tuned value."""
    from hexrotor_control.laws.params import load_ros_params, preset_paths, resolve

    specs = _specs()
    trees = base_trees(space)
    paper = {node: load_ros_params(preset_paths("paper"), node) for node in NODES}
    tuned = _round(overrides(space, values, trees))
    fmt = lambda v: "[" + ", ".join(f"{x:.4g}" for x in v) + "]" if isinstance(v, (list, tuple)) else (f"{v:.4g}" if isinstance(v, float) else str(v))  # noqa: E731
    out = [f"| node | parameter | paper.yaml (or the default) | {space.preset} | tuned | unit |", "|---|---|---|---|---|---|"]
    for node, groups in tuned.items():
        for group, entries in groups.items():
            decl = tuple(specs[node][group].values())
            base = resolve(decl, trees[node].get(group) or {}, group)
            printed = resolve(decl, paper[node].get(group) or {}, group)
            for name, v in entries.items():
                unit = specs[node][group][name].unit
                out.append(f"| {node} | {group}.{name} | {fmt(printed[name])} | {fmt(base[name])} | {fmt(v)} | {unit} |")
    return out


def write_summary(rows: Sequence[tuple[Space, Any, float, Path]], command: str, folder: Path) -> Path:
    """``summary.md`` in ``folder``: per pair (space, best trial, the preset's objective, overlay) the objectives, terms and tuned gains."""
    lines = [
        "# hexrotor-tune",
        "",
        f"Command: `{command}`",
        "",
        "| position | attitude | objective, preset's gains | objective, tuned | " + " | ".join(TERMS) + " | training success | best trial | overlay |",
        "|---" * (7 + len(TERMS)) + "|",
    ]
    for s, best, start, path in rows:
        u = best.user_attrs
        terms = " | ".join(f"{u.get(k, math.nan):.3f}" for k in TERMS)
        head = f"| {s.pair[0]} | {s.pair[1]} | {start:.3f} | {best.value:.3f} | {terms}"
        lines.append(f"{head} | {u.get('success', math.nan):.1%} | {best.number} | `{path.name}` |")
    for s, best, _, _ in rows:
        lines += ["", f"## {s.pair[0]} + {s.pair[1]}: tuned values against the {s.preset} preset's", "", *gains_table(s, best.params)]
    summary = folder / "summary.md"
    summary.parent.mkdir(parents=True, exist_ok=True)
    summary.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return summary
