"""hexrotor-tune's objective: the one objective of every pair over a training campaign, and one evaluation of it.

``docs/tuning.md`` states the objective; :func:`evaluate` flies the campaign with the batched
runner under the base preset overlaid by a trial's values.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from hexrotor_control.runner.campaign import tasks
from hexrotor_control.runner.campaign_spec import Campaign, load_campaign
from hexrotor_control.tools.tuning.space import Space, _merged, _specs, base_trees, holds, overrides

#: Normalisation of the error terms: 0.1 m of position error and 5 deg of attitude error count 1.
POS_SCALE, ATT_SCALE = 0.1, 5.0
#: Per-sample cap on a normalised error (a diverged sample counts this much in both).
CAP = 20.0
#: Quantile of the per-sample errors that enters the objective.
QUANTILE = 90.0
#: Chatter: weight, scale and per-sample cap of the rotor commands' total variation rate ((rad/s)/s, docs/metrics.md).
TV_WEIGHT, TV_SCALE, TV_CAP = 0.25, 2000.0, 50.0
#: Weight of the mean fraction of the time a rotor is saturated.
SAT_WEIGHT = 2.0
#: Weight of the fraction of samples that diverged.
DIV_WEIGHT = 5.0
#: Weight of the fraction of samples that fail the success rule (diverged, or beyond POS_SCALE or ATT_SCALE, the rule's bounds).
FAIL_WEIGHT = 5.0
#: The objective's terms, in the order of the docs.
TERMS = ("position", "attitude", "chatter", "saturation", "divergence", "failures")
#: Value of a parameter combination that is not allowed (a constraint, a law that refuses it).
INFEASIBLE = 1000.0


def sample_errors(results: Sequence) -> dict[str, np.ndarray]:
    """Per sample: largest position (m) and attitude (deg) error after the transient, rotor TV rate, saturated fraction, diverged."""
    ok = np.array([r.ok for r in results])
    m = [r.metrics for r in results]
    get = lambda keys: np.array([max(float(x.get(k, np.nan)) for k in keys) if r.ok else np.inf for x, r in zip(m, results)])  # noqa: E731
    return {
        "pos_max": get(("pos_max_x", "pos_max_y", "pos_max_z")),
        "att_max_deg": get(("att_max_roll_deg", "att_max_pitch_deg", "att_max_yaw_deg")),
        "tv_rate": np.array([float(x.get("rotor_tv_rate", np.nan)) if r.ok else np.nan for x, r in zip(m, results)]),
        "saturated": np.array([float(x.get("rotor_saturated_frac", np.nan)) if r.ok else 1.0 for x, r in zip(m, results)]),
        "diverged": ~ok,
    }


def objective(errors: Mapping[str, np.ndarray]) -> dict[str, float]:
    """The one objective of every pair (lower is better), with its terms; ``docs/tuning.md`` states it.

    ``J = q90(min(e_p / 0.1 m, 20)) + q90(min(e_a / 5 deg, 20)) + 0.25 mean(min(TV / 2000, 50))
    + 2 mean(saturated) + 5 diverged + 5 failed``, where per sample e_p and e_a are the largest per-axis
    max position and attitude errors after the transient, TV the rotor commands' total
    variation rate and saturated the fraction of the time a rotor is at a limit; a diverged
    sample counts 20 in both error terms, its TV as the cap (50), saturated 1; ``failed`` is the
    fraction of samples that fail the success rule (diverged, e_p > 0.1 m or e_a > 5 deg).
    """
    div = np.asarray(errors["diverged"], dtype=bool)
    ep = np.where(div, CAP, np.minimum(np.nan_to_num(errors["pos_max"] / POS_SCALE, nan=CAP), CAP))
    ea = np.where(div, CAP, np.minimum(np.nan_to_num(errors["att_max_deg"] / ATT_SCALE, nan=CAP), CAP))
    tv = np.where(div, TV_CAP, np.minimum(np.nan_to_num(errors["tv_rate"] / TV_SCALE, nan=TV_CAP), TV_CAP))
    terms = {
        "position": float(np.percentile(ep, QUANTILE)),
        "attitude": float(np.percentile(ea, QUANTILE)),
        "chatter": TV_WEIGHT * float(np.mean(tv)),
        "saturation": SAT_WEIGHT * float(np.mean(np.nan_to_num(errors["saturated"], nan=1.0))),
        "divergence": DIV_WEIGHT * float(np.mean(div)),
        "failures": FAIL_WEIGHT * float(np.mean(div | (ep > 1.0) | (ea > 1.0))),  # e / bound > 1: the success rule fails
    }
    return {"objective": sum(terms.values()), **terms}


# ----------------------------------------------------------------------------- evaluation
_CACHE: dict[str, tuple[Campaign, list[list]]] = {}


def _campaign(name: str) -> tuple[Campaign, list[list]]:
    """The training campaign and its scenarios, batched by base (built once per process)."""
    if name not in _CACHE:
        camp = load_campaign(name)
        _CACHE[name] = (camp, [[camp.scenario(i) for i in idx] for idx in tasks(camp)])
    return _CACHE[name]


def evaluate(space: Space, values: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Fly the training campaign with the base preset overlaid by ``values`` (None: the base preset itself).

    Returns the objective and its terms, and ``infeasible`` (the reason) when a constraint
    fails or a law refuses the combination: then the objective is :data:`INFEASIBLE`.
    """
    from hexrotor_control.laws.loops import AttitudeLoop, LoopConfig, PositionLoop
    from hexrotor_control.runner.campaign import fly
    from hexrotor_sim.plant.vehicle import nominal_airframe

    trees = base_trees(space)
    over = overrides(space, values or {}, trees) if values is not None else {}
    merged = _merged(trees, over)
    for node, group, expr in space.constraints:
        from hexrotor_control.laws.params import resolve

        vals = resolve(tuple(_specs()[node][group].values()), merged[node].get(group) or {}, group)
        if not holds(expr, vals):
            return {"objective": INFEASIBLE, "infeasible": f"{node}.{group}: {expr} does not hold"}
    try:
        cfg = LoopConfig.from_trees(merged["position_node"], merged["attitude_node"])
        PositionLoop(cfg, nominal_airframe())
        AttitudeLoop(cfg, nominal_airframe())
    except ValueError as exc:
        return {"objective": INFEASIBLE, "infeasible": str(exc)}
    camp, batches = _campaign(space.campaign)
    results = [r for scenarios in batches for r in fly(scenarios, cfg)]
    err = sample_errors(results)
    out: dict[str, Any] = objective(err)
    out["success"] = float(np.mean((~err["diverged"]) & (err["pos_max"] <= camp.spec.success.pos_max) & (err["att_max_deg"] <= camp.spec.success.att_max_deg)))
    out["samples"] = len(results)
    return out
