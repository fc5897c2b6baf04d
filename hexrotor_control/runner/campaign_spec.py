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
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from hexrotor_control.laws import registry
from hexrotor_sim.scenarios.schema import Scenario, ScenarioError, _format, from_dict, scenario_dir


def laws() -> dict[str, tuple[str, ...]]:
    """The law names a campaign's ``pairs`` may use, by loop (:mod:`~hexrotor_control.laws.registry`)."""
    return {loop: registry.names(loop) for loop in registry.LOOPS}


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
    #: sample j of this base draws from ``default_rng([seed, seed_index + j])`` (default: its campaign index): bases with one
    #: seed_index share their draws (common random numbers, e.g. the levels of a margin search)
    seed_index: int | None = Field(None, ge=0)


class CampaignSpec(_Strict):
    """The campaign file, validated."""

    name: str
    description: str = ""
    base: str | None = None
    bases: list[BaseSpec] = []
    samples: int = Field(0, ge=0, le=1_000_000)
    seed: int = Field(0, ge=0)
    params: str = "bounded"
    pairs: list[tuple[str, str]] = [("ta_smrc", "ga_stsmc")]
    success: Success = Success()
    set: dict[str, Any] = {}
    vary: dict[str, Distribution] = {}
    batch_size: int = Field(250, ge=1, le=100_000)
    #: batches may hold samples of several bases (which must then share the reference and the duration)
    mix_bases: bool = False

    @field_validator("pairs")
    @classmethod
    def _registered(cls, pairs: list[tuple[str, str]]) -> list[tuple[str, str]]:
        for pair in pairs:
            for loop, name in zip(registry.LOOPS, pair):
                if name not in registry.names(loop):
                    raise ValueError(f"unknown {loop} law {name!r} in {list(pair)}; known: {', '.join(registry.names(loop))}")
        return pairs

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
        d = d[int(k)] if isinstance(d, list) and k.isdigit() and int(k) < len(d) else d.setdefault(k, {}) if isinstance(d, dict) else None
        if not isinstance(d, (dict, list)):
            raise ScenarioError(f"campaign: {path!r} goes through a value that is not a mapping or a list")
    last = keys[-1]
    if isinstance(d, list):  # an item of a list (``faults.0.rotor``)
        if not (last.isdigit() and int(last) < len(d)):
            raise ScenarioError(f"campaign: {path!r} names no item of a list of {len(d)}")
        d[int(last)] = value
    else:
        d[last] = value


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
        self._draws: dict[int, int | None] = {}  # per base's first sample: its seed_index
        first = 0
        for entry in entries:
            self.bases.append((entry.scenario, first, entry.samples, self._read(entry.scenario, folder), entry.set))
            self._draws[first] = entry.seed_index
            first += entry.samples
        self.base = self.bases[0][3]
        firsts = [self.scenario(first) for _, first, _, _, _ in self.bases]  # a sample must be a valid scenario: refuse a bad path or value now
        if spec.mix_bases and any((sc.reference, sc.duration) != (firsts[0].reference, firsts[0].duration) for sc in firsts):
            raise ScenarioError(f"campaign {spec.name!r}: mix_bases needs bases of one reference and one duration")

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
        name, first, _, base, own = self._entry(i)
        draws = self._draws[first] if self.multi_base else None
        rng = np.random.default_rng([self.spec.seed, i if draws is None else draws + i - first])
        d = copy.deepcopy(base)
        for path, value in (*self.spec.set.items(), *own.items()):
            _set_path(d, path, copy.deepcopy(value))
        for path, dist in self.spec.vary.items():
            _set_path(d, path, dist.draw(rng))
        d["name"] = f"{self.spec.name}_{i:05d}"
        d["description"] = f"sample {i} of campaign {self.spec.name} (seed {self.spec.seed})" + (f", base {name}" if self.multi_base else "")
        if "odometry_noise" in d and "odometry_noise.seed" not in self.spec.vary:
            d["odometry_noise"] = {**d["odometry_noise"], "seed": int(rng.integers(2**31))}
        dryden = d.get("wind", {}).get("dryden") if isinstance(d.get("wind"), dict) else None
        if isinstance(dryden, dict) and "wind.dryden.seed" not in self.spec.vary:  # each sample its own turbulence
            d["wind"]["dryden"] = {**dryden, "seed": int(rng.integers(2**31))}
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
