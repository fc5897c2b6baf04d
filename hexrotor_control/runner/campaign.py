"""Monte Carlo campaigns: a base scenario (or several), distributions over what varies, N samples, a seed.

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

Instead of ``base``, ``bases`` lists several base scenarios, each with its own sample count
and fixed changes (``bases: [{scenario: train/helix, samples: 6, set: {...}}, ...]``):
samples ``0 .. n0-1`` come from the first, the next ``n1`` from the second, and so on. A
batch flies one base (one reference, one duration), and every row says which base it is.

Sample ``i`` is drawn from its own generator, ``numpy.random.default_rng([seed, i])``, so
a sample is the same whatever the batch, the worker or the backend that runs it, and every
sample is an ordinary scenario (``Campaign.sample_dict``) that can be written to a file and
flown through the node graph.
"""

from __future__ import annotations

import copy
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from hexrotor_sim.scenarios.schema import Scenario, ScenarioError, _format, from_dict, scenario_dir

if TYPE_CHECKING:
    from hexrotor_control.laws.loops import LoopConfig
    from hexrotor_control.runner.run import RunResult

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


class BaseSpec(_Strict):
    """One base scenario of a multi-base campaign: ``samples`` of them, with ``set`` applied after the campaign's ``set``."""

    scenario: str
    samples: int = Field(ge=1, le=1_000_000)
    set: dict[str, Any] = {}


class CampaignSpec(_Strict):
    """The campaign file, validated."""

    name: str
    description: str = ""
    base: str | None = None
    bases: list[BaseSpec] = []
    samples: int = Field(0, ge=0, le=1_000_000)
    seed: int = Field(0, ge=0)
    params: str = "bounded"
    pairs: list[tuple[Literal["ta_smrc", "smc", "pid"], Literal["ga_stsmc", "smc", "pid"]]] = [("ta_smrc", "ga_stsmc")]
    success: Success = Success()
    set: dict[str, Any] = {}
    vary: dict[str, Distribution] = {}
    batch_size: int = Field(250, ge=1, le=100_000)

    @model_validator(mode="after")
    def _bases(self) -> CampaignSpec:
        if (self.base is None) == (not self.bases):
            raise ValueError("give exactly one of base (one scenario) and bases (a list of {scenario, samples, set})")
        total = sum(b.samples for b in self.bases)
        if self.bases and self.samples not in (0, total):
            raise ValueError(f"samples ({self.samples}) must be the sum of the bases' samples ({total}), or left out")
        if self.bases:
            object.__setattr__(self, "samples", total)
        elif self.samples < 1:
            raise ValueError("samples: must be >= 1")
        return self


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
        entries = spec.bases or [BaseSpec(scenario=spec.base, samples=spec.samples)]
        #: per base: (name, first sample, number of samples, scenario mapping, its own ``set``)
        self.bases: list[tuple[str, int, int, dict, dict]] = []
        first = 0
        for entry in entries:
            self.bases.append((entry.scenario, first, entry.samples, self._read(entry.scenario, folder), entry.set))
            first += entry.samples
        self.base = self.bases[0][3]
        for _, first, _, _, _ in self.bases:
            self.scenario(first)  # a sample must be a valid scenario: refuse a bad path or value now

    def _read(self, name: str, folder: Path) -> dict:
        base = Path(name)
        path = base if base.suffix else scenario_dir() / f"{name}.yaml"
        if base.suffix and not base.is_absolute():
            path = folder / base
        try:
            return yaml.safe_load(path.read_text(encoding="utf-8"))
        except (OSError, yaml.YAMLError) as exc:
            raise ScenarioError(f"campaign {self.spec.name!r}: cannot read the base scenario {path}: {exc}") from None

    @property
    def multi_base(self) -> bool:
        """True when the campaign lists several bases (``bases``): rows then carry a ``base`` column."""
        return bool(self.spec.bases)

    def base_of(self, i: int) -> str:
        """Name of the base scenario sample ``i`` is made from."""
        return self._entry(i)[0]

    def _entry(self, i: int) -> tuple[str, int, int, dict, dict]:
        if not self.multi_base:
            return self.bases[0]  # any i: draw i of the one base (beyond ``samples`` too, as before)
        if not 0 <= i < self.spec.samples:
            raise IndexError(f"campaign {self.spec.name!r} has samples 0..{self.spec.samples - 1}, not {i}")
        return next(e for e in self.bases if e[1] <= i < e[1] + e[2])

    def sample_dict(self, i: int) -> dict:
        """Sample ``i`` as a scenario mapping (its base with ``set``, the base's ``set`` and one draw of ``vary``)."""
        name, _, _, base, own = self._entry(i)
        rng = np.random.default_rng([self.spec.seed, i])
        d = copy.deepcopy(base)
        for path, value in (*self.spec.set.items(), *own.items()):
            _set_path(d, path, copy.deepcopy(value))
        for path, dist in self.spec.vary.items():
            _set_path(d, path, dist.draw(rng))
        d["name"] = f"{self.spec.name}_{i:05d}"
        d["description"] = f"sample {i} of campaign {self.spec.name} (seed {self.spec.seed})" + (f", base {name}" if self.multi_base else "")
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


def run_chunk(path: str, indices: list[int], batched: bool = True, params: Sequence[str] | None = None) -> list[dict]:
    """Fly samples ``indices`` of the campaign file ``path`` with every law pair; one row per sample, pair (and preset).

    The scenarios are built once for all pairs. Module-level and taking only plain arguments,
    so a process pool, Dask or Ray can call it; ``batched=False`` flies them one at a time
    with :func:`~hexrotor_control.runner.run.simulate` (the reference the batch is checked against).
    ``params``: fly each of these presets (or parameter files) instead of the campaign's
    ``params``; each row then says which (a ``params`` column).
    """
    from hexrotor_control.laws.loops import LoopConfig

    camp = load_campaign(path)
    scenarios = [camp.scenario(i) for i in indices]
    rows = []
    for preset in params or [camp.spec.params]:
        for pair in camp.spec.pairs:
            cfg = LoopConfig.from_file(preset, *pair)
            for i, res in zip(indices, fly(scenarios, cfg, batched)):
                rows.append(_row(camp, i, pair, res, preset if params else None))
    return rows


def fly(scenarios: Sequence[Scenario], config: LoopConfig, batched: bool = True) -> list[RunResult]:
    """Fly samples of one base with one configuration: as one batch, or one at a time (``batched=False``)."""
    from hexrotor_control.runner.batch import simulate_batch
    from hexrotor_control.runner.run import simulate

    return simulate_batch(scenarios, config) if batched else [simulate(sc, config) for sc in scenarios]


def _row(camp: Campaign, i: int, pair: tuple[str, str], res: RunResult, preset: str | None = None) -> dict:
    m = res.metrics
    row: dict[str, Any] = {"sample": i}
    if camp.multi_base:
        row["base"] = camp.base_of(i)
    if preset is not None:
        row["params"] = preset
    row.update({"position": pair[0], "attitude": pair[1], "status": res.status, **{k: float(m.get(k, np.nan)) for k in KEPT}})
    row["pos_max"] = max(row["pos_max_x"], row["pos_max_y"], row["pos_max_z"]) if res.ok else float("inf")
    row["att_max_deg"] = max(row["att_max_roll_deg"], row["att_max_pitch_deg"], row["att_max_yaw_deg"]) if res.ok else float("inf")
    s = camp.spec.success
    row["success"] = bool(res.ok and row["pos_max"] <= s.pos_max and row["att_max_deg"] <= s.att_max_deg)
    return row


def tasks(camp: Campaign) -> list[list[int]]:
    """The campaign's sample indices cut into batches of ``batch_size``, each within one base (one reference)."""
    size = camp.spec.batch_size
    return [list(range(a, min(a + size, first + n))) for _, first, n, _, _ in camp.bases for a in range(first, first + n, size)]


def run(
    path: str | Path,
    workers: int = 1,
    backend: str = "local",
    progress: bool = True,
    address: str | None = None,
    params: Sequence[str] | None = None,
) -> list[dict]:
    """Every sample of the campaign with every pair; rows sorted by preset, pair and sample.

    ``backend``: ``local`` (a process pool of ``workers``), ``dask`` (a ``distributed``
    LocalCluster of ``workers``, or the scheduler at ``address``) or ``ray`` (``ray.init``
    with ``workers`` CPUs, or the cluster at ``address``). ``params``: presets to fly side
    by side instead of the campaign's ``params`` (rows then carry a ``params`` column).
    """
    camp = load_campaign(path)
    path = str(camp.path)
    params = list(params) if params else None
    for preset in params or [camp.spec.params]:
        for pair in camp.spec.pairs:
            _check_preset(preset, pair)  # refuse a missing overlay before flying anything
    jobs = tasks(camp)
    bar = _progress(camp.spec.samples * len(camp.spec.pairs) * len(params or [0]), progress)
    rows: list[dict] = []
    if backend == "local" and workers <= 1:
        for idx in jobs:
            out = run_chunk(path, idx, True, params)
            rows += out
            bar.update(len(out))
    elif backend == "local":
        from concurrent.futures import ProcessPoolExecutor, as_completed

        with ProcessPoolExecutor(max_workers=workers) as pool:
            futures = [pool.submit(run_chunk, path, idx, True, params) for idx in jobs]
            for f in as_completed(futures):
                out = f.result()
                rows += out
                bar.update(len(out))
    elif backend == "dask":
        from dask.distributed import Client, LocalCluster, as_completed

        cluster = None if address else LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        try:
            with Client(address or cluster) as client:
                futures = [client.submit(run_chunk, path, idx, True, params, pure=False) for idx in jobs]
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
            pending = [remote.remote(path, idx, True, params) for idx in jobs]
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
    porder = {p: k for k, p in enumerate(params or [])}
    return sorted(rows, key=lambda r: (porder.get(r.get("params"), 0), order[(r["position"], r["attitude"])], r["sample"]))


def _check_preset(preset: str, pair: tuple[str, str]) -> None:
    from hexrotor_control.laws.params import preset_paths

    preset_paths(preset, *pair)


def _progress(total: int, enabled: bool):  # noqa: ANN202
    from tqdm import tqdm

    return tqdm(total=total, unit="sample", disable=not enabled, dynamic_ncols=True)


# ---------------------------------------------------------------------------- output
def groups(camp: Campaign, rows: list[dict]) -> list[tuple[str | None, tuple[str, str]]]:
    """The (preset, pair) groups of the rows, in the campaign's order: preset None when the rows have no ``params`` column."""
    presets = list(dict.fromkeys(r.get("params") for r in rows)) or [None]
    return [(preset, tuple(pair)) for preset in presets for pair in camp.spec.pairs]


def rows_of(rows: list[dict], preset: str | None, pair: tuple[str, str], base: str | None = None) -> list[dict]:
    """The rows of one (preset, pair), and of one base when given (preset None: rows without a ``params`` column)."""
    return [r for r in rows if (r["position"], r["attitude"]) == pair and r.get("params") == preset and (base is None or r.get("base") == base)]


def _stats(mine: list[dict]) -> dict:
    ok = [r for r in mine if r["status"] == "ok"]
    pos = np.array([r["pos_max"] for r in ok])
    att = np.array([r["att_max_deg"] for r in ok])
    pct = lambda a, q: float(np.percentile(a, q)) if len(a) else float("nan")  # noqa: E731
    return {
        "samples": len(mine),
        "success": sum(r["success"] for r in mine) / max(len(mine), 1),
        "diverged": len(mine) - len(ok),
        **{f"pos_p{q}": pct(pos, q) for q in (50, 90, 99)},
        "pos_worst": float(pos.max()) if len(pos) else float("nan"),
        **{f"att_p{q}": pct(att, q) for q in (50, 90, 99)},
        "att_worst": float(att.max()) if len(att) else float("nan"),
    }


def summary(camp: Campaign, rows: list[dict]) -> list[dict]:
    """Per pair (and preset, when the rows have one): samples, success rate, diverged, error percentiles (of the samples that did not diverge)."""
    out = []
    for preset, pair in groups(camp, rows):
        head = {"position": pair[0], "attitude": pair[1]} if preset is None else {"params": preset, "position": pair[0], "attitude": pair[1]}
        out.append({**head, **_stats(rows_of(rows, preset, pair))})
    return out


def table(camp: Campaign, rows: list[dict]) -> str:
    """The summary as a markdown table; a multi-base campaign adds one row per base, pair and preset."""
    s = camp.spec.success
    transients = sorted({camp.scenario(first).metrics.transient for _, first, _, _, _ in camp.bases})
    lines = [
        f"Success: did not diverge, max position error <= {s.pos_max:g} m and max attitude error <= {s.att_max_deg:g} deg "
        f"(after the {' / '.join(f'{t:g}' for t in transients)} s transient). Percentiles over the samples that did not diverge.",
        "",
    ]
    with_params = any("params" in r for r in rows)
    head = "| params " if with_params else ""
    cols = "| position | attitude | samples | success | diverged | max pos. error p50 / p90 / p99 / worst (m) | max att. error p50 / p90 / p99 / worst (deg) |"
    lines += [
        f"{head}{cols}",
        "|---" * (7 + with_params) + "|",
    ]
    for r in summary(camp, rows):
        lines.append(_line(r, with_params))
    if camp.multi_base:
        lines += ["", "Per base scenario:", "", f"| base {head}{cols}"]
        lines.append("|---" * (8 + with_params) + "|")
        for name, _, _, _, _ in camp.bases:
            for preset, pair in groups(camp, rows):
                r = {"params": preset, "position": pair[0], "attitude": pair[1], **_stats(rows_of(rows, preset, pair, name))}
                lines.append(f"| {name} " + _line(r, with_params))
    return "\n".join(lines)


def _line(r: dict, with_params: bool) -> str:
    return (
        (f"| {r['params']} " if with_params else "")
        + f"| {r['position']} | {r['attitude']} | {r['samples']} | {r['success']:.1%} | {r['diverged']} "
        f"| {r['pos_p50']:.4f} / {r['pos_p90']:.4f} / {r['pos_p99']:.4f} / {r['pos_worst']:.4f} "
        f"| {r['att_p50']:.3f} / {r['att_p90']:.3f} / {r['att_p99']:.3f} / {r['att_worst']:.3f} |"
    )


def worst(camp: Campaign, rows: list[dict], k: int = 3) -> dict[tuple, list[int]]:
    """Per pair (per ``(preset, pair)`` when the rows have a preset), the ``k`` worst samples (diverged first, then by max position error)."""
    out = {}
    for preset, pair in groups(camp, rows):
        mine = rows_of(rows, preset, pair)
        mine.sort(key=lambda r: (r["status"] == "ok", -r["pos_max"] if r["status"] == "ok" else 0.0))
        out[pair if preset is None else (preset, *pair)] = [r["sample"] for r in mine[:k]]
    return out

