"""Monte Carlo campaigns: a base scenario, distributions over what varies, N samples, a seed.

A campaign file (YAML, ``docs/campaigns.md``)::

    name: helix_uncertainty
    base: helix                        # shipped scenario name, or a path relative to this file
    samples: 1000
    seed: 1
    pairs: [[ta_smrc, ga_stsmc], [smc, smc], [pid, pid]]
    success: {pos_max: 0.1, att_max_deg: 5.0}
    set:                               # fixed changes to the base (dotted paths)
      constants.dA: 0.5
    vary:                              # distributions (dotted paths into the scenario)
      vehicle.mass_scale: {uniform: [0.8, 1.2]}
      vehicle.inertia_scale: {uniform: [0.7, 1.3], size: 3}
      wind.velocity: {normal: [0.0, 1.0], size: 3}
      faults: {choice: [[], [{rotor: 1, time: 5.0, efficiency: 0.5}]]}

Sample ``i`` is drawn from its own generator, ``numpy.random.default_rng([seed, i])``, so
a sample is the same whatever the batch, the worker or the backend that runs it, and every
sample is an ordinary scenario (``Campaign.sample_dict``) that can be written to a file and
flown through the node graph.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any, Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from hexrotor_sim.scenarios.schema import Scenario, ScenarioError, _format, from_dict, scenario_dir

LAWS = {"position": ("ta_smrc", "smc", "pid"), "attitude": ("ga_stsmc", "smc", "pid")}


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class Distribution(_Strict):
    """One of ``uniform: [lo, hi]``, ``normal: [mean, std]``, ``lognormal: [mu, sigma]``, ``choice: [values]``; ``size`` for a vector."""

    uniform: tuple[float, float] | None = None
    normal: tuple[float, float] | None = None
    lognormal: tuple[float, float] | None = None
    choice: list[Any] | None = None
    size: int | None = Field(None, ge=1, le=100)

    @model_validator(mode="after")
    def _one(self) -> Distribution:
        kinds = [k for k in ("uniform", "normal", "lognormal", "choice") if getattr(self, k) is not None]
        if len(kinds) != 1:
            raise ValueError(f"give exactly one of uniform, normal, lognormal, choice (got {kinds or 'none'})")
        if self.uniform is not None and not self.uniform[0] <= self.uniform[1]:
            raise ValueError(f"uniform: [lo, hi] needs lo <= hi, got {list(self.uniform)}")
        for k in ("normal", "lognormal"):
            v = getattr(self, k)
            if v is not None and v[1] < 0:
                raise ValueError(f"{k}: the spread must be >= 0, got {v[1]}")
        if self.choice is not None and not self.choice:
            raise ValueError("choice: needs at least one value")
        return self

    def draw(self, rng: np.random.Generator) -> Any:
        """One value (a list when ``size`` is given)."""
        n = self.size
        if self.choice is not None:
            idx = rng.integers(len(self.choice), size=n)
            return copy.deepcopy(self.choice[int(idx)] if n is None else [self.choice[int(i)] for i in idx])
        if self.uniform is not None:
            x = rng.uniform(*self.uniform, size=n)
        elif self.normal is not None:
            x = rng.normal(*self.normal, size=n)
        else:
            x = rng.lognormal(*self.lognormal, size=n)
        return float(x) if n is None else [float(v) for v in x]


class Success(_Strict):
    """A sample succeeds when it does not diverge and its errors after the transient stay below these."""

    pos_max: float = Field(0.1, gt=0.0)  # m, largest of the three axes' max error
    att_max_deg: float = Field(5.0, gt=0.0)  # deg, largest of the three axes' max error


class CampaignSpec(_Strict):
    """The campaign file, validated."""

    name: str
    description: str = ""
    base: str
    samples: int = Field(ge=1, le=1_000_000)
    seed: int = Field(0, ge=0)
    params: str = "bounded"
    pairs: list[tuple[Literal["ta_smrc", "smc", "pid"], Literal["ga_stsmc", "smc", "pid"]]] = [("ta_smrc", "ga_stsmc")]
    success: Success = Success()
    set: dict[str, Any] = {}
    vary: dict[str, Distribution] = {}
    batch_size: int = Field(250, ge=1, le=100_000)


def _set_path(d: dict, path: str, value: Any) -> None:
    keys = path.split(".")
    for k in keys[:-1]:
        d = d.setdefault(k, {})
        if not isinstance(d, dict):
            raise ScenarioError(f"campaign: {path!r} goes through a value that is not a mapping")
    d[keys[-1]] = value


class Campaign:
    """A validated campaign and its base scenario, able to make any of its samples.

    Parameters
    ----------
    spec : CampaignSpec
        The campaign.
    folder : Path
        Where relative paths (the base scenario) are resolved.
    """

    def __init__(self, spec: CampaignSpec, folder: Path = Path("."), path: Path | None = None) -> None:
        self.spec = spec
        self.path = path
        base = Path(spec.base)
        path = base if base.suffix else scenario_dir() / f"{spec.base}.yaml"
        if base.suffix and not base.is_absolute():
            path = folder / base
        try:
            self.base = yaml.safe_load(path.read_text(encoding="utf-8"))
        except (OSError, yaml.YAMLError) as exc:
            raise ScenarioError(f"campaign {spec.name!r}: cannot read the base scenario {path}: {exc}") from None
        self.scenario(0)  # a sample must be a valid scenario: refuse a bad path or value now

    def sample_dict(self, i: int) -> dict:
        """Sample ``i`` as a scenario mapping (the base with ``set`` and one draw of ``vary``)."""
        rng = np.random.default_rng([self.spec.seed, i])
        d = copy.deepcopy(self.base)
        for path, value in self.spec.set.items():
            _set_path(d, path, copy.deepcopy(value))
        for path, dist in self.spec.vary.items():
            _set_path(d, path, dist.draw(rng))
        d["name"] = f"{self.spec.name}_{i:05d}"
        d["description"] = f"sample {i} of campaign {self.spec.name} (seed {self.spec.seed})"
        if "odometry_noise" in d and "odometry_noise.seed" not in self.spec.vary:
            d["odometry_noise"] = {**d["odometry_noise"], "seed": int(rng.integers(2**31))}
        return d

    def scenario(self, i: int) -> Scenario:
        """Sample ``i`` as a validated scenario."""
        try:
            return from_dict(self.sample_dict(i), f"campaign {self.spec.name!r} sample {i}")
        except ScenarioError:
            raise
        except (TypeError, ValueError) as exc:
            raise ScenarioError(f"campaign {self.spec.name!r} sample {i}: {exc}") from None


def campaign_dir() -> Path:
    """Folder of the campaigns shipped with the package."""
    return scenario_dir().parent / "campaigns"


def load_campaign(path: str | Path) -> Campaign:
    """Read and validate a campaign file (or a shipped campaign by name)."""
    p = Path(path)
    if not p.suffix and not p.exists():
        p = campaign_dir() / f"{path}.yaml"
    try:
        data = yaml.safe_load(p.read_text(encoding="utf-8"))
    except OSError as exc:
        raise ScenarioError(f"cannot read campaign {p}: {exc}") from None
    except yaml.YAMLError as exc:
        raise ScenarioError(f"campaign {p} is not valid YAML: {exc}") from None
    if not isinstance(data, dict):
        raise ScenarioError(f"invalid campaign {p}: top level must be a mapping")
    try:
        spec = CampaignSpec.model_validate(data)
    except ValidationError as exc:
        raise ScenarioError(_format(exc, str(p)).replace("invalid scenario", "invalid campaign")) from None
    return Campaign(spec, p.parent, p.resolve())


# ---------------------------------------------------------------------------- running
#: Metrics kept per sample (the rest of a run's metrics are not needed for the table).
KEPT = ("pos_max_x", "pos_max_y", "pos_max_z", "pos_rms_x", "pos_rms_y", "pos_rms_z")
KEPT += ("att_max_roll_deg", "att_max_pitch_deg", "att_max_yaw_deg", "rotor_saturated_frac", "limit_cycle")


def run_chunk(path: str, indices: list[int], batched: bool = True) -> list[dict]:
    """Fly samples ``indices`` of the campaign file ``path`` with every law pair; one row per sample and pair.

    The scenarios are built once for all pairs. Module-level and taking only plain arguments,
    so a process pool, Dask or Ray can call it; ``batched=False`` flies them one at a time
    with :func:`~hexrotor_control.runner.run.simulate` (the reference the batch is checked against).
    """
    from hexrotor_control.laws.loops import LoopConfig
    from hexrotor_control.runner.batch import simulate_batch
    from hexrotor_control.runner.run import simulate

    camp = load_campaign(path)
    scenarios = [camp.scenario(i) for i in indices]
    rows = []
    for pair in camp.spec.pairs:
        cfg = LoopConfig.from_file(camp.spec.params, *pair)
        results = simulate_batch(scenarios, cfg) if batched else [simulate(sc, cfg) for sc in scenarios]
        for i, res in zip(indices, results):
            rows.append(_row(camp, i, pair, res))
    return rows


def _row(camp: Campaign, i: int, pair: tuple[str, str], res) -> dict:  # noqa: ANN001
    m = res.metrics
    row = {"sample": i, "position": pair[0], "attitude": pair[1], "status": res.status, **{k: float(m.get(k, np.nan)) for k in KEPT}}
    row["pos_max"] = max(row["pos_max_x"], row["pos_max_y"], row["pos_max_z"]) if res.ok else float("inf")
    row["att_max_deg"] = max(row["att_max_roll_deg"], row["att_max_pitch_deg"], row["att_max_yaw_deg"]) if res.ok else float("inf")
    s = camp.spec.success
    row["success"] = bool(res.ok and row["pos_max"] <= s.pos_max and row["att_max_deg"] <= s.att_max_deg)
    return row


def tasks(camp: Campaign) -> list[list[int]]:
    """The campaign's sample indices cut into batches of ``batch_size``."""
    n, size = camp.spec.samples, camp.spec.batch_size
    return [list(range(a, min(a + size, n))) for a in range(0, n, size)]


def run(path: str | Path, workers: int = 1, backend: str = "local", progress: bool = True, address: str | None = None) -> list[dict]:
    """Every sample of the campaign with every pair; rows sorted by pair and sample.

    ``backend``: ``local`` (a process pool of ``workers``), ``dask`` (a ``distributed``
    LocalCluster of ``workers``, or the scheduler at ``address``) or ``ray`` (``ray.init``
    with ``workers`` CPUs, or the cluster at ``address``).
    """
    camp = load_campaign(path)
    path = str(camp.path)
    jobs = tasks(camp)
    bar = _progress(camp.spec.samples * len(camp.spec.pairs), progress)
    rows: list[dict] = []
    if backend == "local" and workers <= 1:
        for idx in jobs:
            out = run_chunk(path, idx)
            rows += out
            bar.update(len(out))
    elif backend == "local":
        from concurrent.futures import ProcessPoolExecutor, as_completed

        with ProcessPoolExecutor(max_workers=workers) as pool:
            futures = [pool.submit(run_chunk, path, idx) for idx in jobs]
            for f in as_completed(futures):
                out = f.result()
                rows += out
                bar.update(len(out))
    elif backend == "dask":
        from dask.distributed import Client, LocalCluster, as_completed

        cluster = None if address else LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        try:
            with Client(address or cluster) as client:
                futures = [client.submit(run_chunk, path, idx, pure=False) for idx in jobs]
                for f in as_completed(futures):
                    out = f.result()
                    rows += out
                    bar.update(len(out))
        finally:
            if cluster is not None:
                cluster.close()
    elif backend == "ray":
        import ray

        ray.init(address=address, num_cpus=None if address else workers, include_dashboard=False, ignore_reinit_error=True)
        try:
            remote = ray.remote(run_chunk)
            pending = [remote.remote(path, idx) for idx in jobs]
            while pending:
                done, pending = ray.wait(pending, num_returns=1)
                out = ray.get(done[0])
                rows += out
                bar.update(len(out))
        finally:
            ray.shutdown()
    else:
        raise ValueError(f"unknown backend {backend!r} (local, dask, ray)")
    bar.close()
    order = {tuple(p): k for k, p in enumerate(camp.spec.pairs)}
    return sorted(rows, key=lambda r: (order[(r["position"], r["attitude"])], r["sample"]))


def _progress(total: int, enabled: bool):  # noqa: ANN202
    from tqdm import tqdm

    return tqdm(total=total, unit="sample", disable=not enabled, dynamic_ncols=True)


# ---------------------------------------------------------------------------- output
def summary(camp: Campaign, rows: list[dict]) -> list[dict]:
    """Per pair: samples, success rate, diverged, error percentiles (of the samples that did not diverge)."""
    out = []
    for pair in camp.spec.pairs:
        mine = [r for r in rows if (r["position"], r["attitude"]) == tuple(pair)]
        ok = [r for r in mine if r["status"] == "ok"]
        pos = np.array([r["pos_max"] for r in ok])
        att = np.array([r["att_max_deg"] for r in ok])
        pct = lambda a, q: float(np.percentile(a, q)) if len(a) else float("nan")  # noqa: E731
        out.append(
            {
                "position": pair[0],
                "attitude": pair[1],
                "samples": len(mine),
                "success": sum(r["success"] for r in mine) / max(len(mine), 1),
                "diverged": len(mine) - len(ok),
                **{f"pos_p{q}": pct(pos, q) for q in (50, 90, 99)},
                "pos_worst": float(pos.max()) if len(pos) else float("nan"),
                **{f"att_p{q}": pct(att, q) for q in (50, 90, 99)},
                "att_worst": float(att.max()) if len(att) else float("nan"),
            }
        )
    return out


def table(camp: Campaign, rows: list[dict]) -> str:
    """The summary as a markdown table."""
    s = camp.spec.success
    lines = [
        f"Success: did not diverge, max position error <= {s.pos_max:g} m and max attitude error <= {s.att_max_deg:g} deg "
        f"(after the {camp.scenario(0).metrics.transient:g} s transient). Percentiles over the samples that did not diverge.",
        "",
        "| position | attitude | samples | success | diverged | max pos. error p50 / p90 / p99 / worst (m) | max att. error p50 / p90 / p99 / worst (deg) |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in summary(camp, rows):
        lines.append(
            f"| {r['position']} | {r['attitude']} | {r['samples']} | {r['success']:.1%} | {r['diverged']} "
            f"| {r['pos_p50']:.4f} / {r['pos_p90']:.4f} / {r['pos_p99']:.4f} / {r['pos_worst']:.4f} "
            f"| {r['att_p50']:.3f} / {r['att_p90']:.3f} / {r['att_p99']:.3f} / {r['att_worst']:.3f} |"
        )
    return "\n".join(lines)


def worst(camp: Campaign, rows: list[dict], k: int = 3) -> dict[tuple[str, str], list[int]]:
    """Per pair, the ``k`` worst samples (diverged first, then by max position error)."""
    out = {}
    for pair in camp.spec.pairs:
        mine = [r for r in rows if (r["position"], r["attitude"]) == tuple(pair)]
        mine.sort(key=lambda r: (r["status"] == "ok", -r["pos_max"] if r["status"] == "ok" else 0.0))
        out[tuple(pair)] = [r["sample"] for r in mine[:k]]
    return out
