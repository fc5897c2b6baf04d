"""Fly a margin search and read the margins off it.

Each axis (:mod:`~hexrotor_control.tools.margins.axes`) is a campaign of ``K`` samples at
every level, flown with every pair under every preset by the campaign runner on any backend
(:func:`hexrotor_control.runner.campaign.run`: a process pool, Dask or Ray). A sample is the
same draws at every level, so each sample has a *breaking level*: the last level of the ramp
up to which it met the bound at every level. The margin of a pair is the largest level that at
least 95 % of the samples reach (:data:`SHARE`); its 95 % interval is the percentile bootstrap
of that margin over the samples (2000 resamples, seed 0), on the levels of the ramp.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from hexrotor_control.runner.campaign import run
from hexrotor_control.runner.statistics import wilson
from hexrotor_control.tools.margins.axes import AXES, Axis, campaign_file
from hexrotor_control.tools.run_config import resolve_campaign

SHARE = 0.95  # the share of the samples that must meet the bound
PAIRS = [["ta_smrc", "ga_stsmc"], ["smc", "smc"], ["pid", "pid"]]
SUCCESS = {"pos_max": 0.1, "att_max_deg": 5.0}


@dataclass
class Margin:
    """One pair's result on one axis under one preset."""

    axis: str
    preset: str
    pair: tuple[str, str]
    passed: np.ndarray  # (levels, K) bool: sample k met the bound at level i
    levels: tuple[float, ...]

    @property
    def rates(self) -> np.ndarray:
        """Share of the samples that met the bound, per level."""
        return self.passed.mean(axis=1)

    def intervals(self) -> list[tuple[float, float]]:
        """Wilson 95 % interval of each level's success rate."""
        k = self.passed.shape[1]
        return [wilson(int(n), k) for n in self.passed.sum(axis=1)]

    @property
    def breaking(self) -> np.ndarray:
        """Per sample, the index of the last level up to which it met the bound at every level (-1: not even at the first)."""
        return np.cumprod(self.passed, axis=0).sum(axis=0) - 1

    def index(self, breaking: np.ndarray | None = None) -> int:
        """Index of the margin on the ramp: the last level at least :data:`SHARE` of the samples reach (-1: none)."""
        b = self.breaking if breaking is None else breaking
        ok = [i for i in range(len(self.levels)) if (b >= i).mean() >= SHARE - 1e-12]
        return max(ok) if ok else -1

    def interval(self, resamples: int = 2000, seed: int = 0) -> tuple[int, int]:
        """95 % percentile bootstrap interval of :meth:`index`, resampling the samples."""
        b = self.breaking
        rng = np.random.default_rng(seed)
        draws = np.array([self.index(b[rng.integers(len(b), size=len(b))]) for _ in range(resamples)])
        return int(np.quantile(draws, 0.025, method="lower")), int(np.quantile(draws, 0.975, method="higher"))


def rows_to_margins(axis: Axis, path: Path, rows: list[dict], samples: int) -> list[Margin]:
    """The flown rows of one axis's campaign as one :class:`Margin` per (preset, pair)."""
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    where = {}  # campaign sample index -> (level index, sample's identity)
    first, parts = 0, len(data["bases"]) // len(axis.levels)
    for b, base in enumerate(data["bases"]):
        for j in range(base["samples"]):
            where[first + j] = (b // parts, base["seed_index"] + j)
        first += base["samples"]
    out: dict[tuple, Margin] = {}
    for r in rows:
        key = (r.get("params"), (r["position"], r["attitude"]))
        m = out.setdefault(key, Margin(axis.name, key[0], key[1], np.zeros((len(axis.levels), samples), dtype=bool), axis.levels))
        level, k = where[r["sample"]]
        m.passed[level, k] = r["success"]
    return list(out.values())


def search(
    presets: Sequence[str],
    axes: Sequence[str],
    samples: int,
    folder: Path,
    workers: int = 2,
    backend: str = "local",
    address: str | None = None,
    seed: int = 11,
    pairs: list[list[str]] | None = None,
    progress: bool = False,
) -> tuple[list[Margin], float]:
    """Fly every axis's ramp with every pair under every preset; the margins and the wall time (s).

    The axes' campaign files are written to ``folder`` (each an ordinary campaign: a sample
    can be written out and flown through the node graph).
    """
    margins: list[Margin] = []
    t0 = time.monotonic()
    for name in axes:
        axis = AXES[name]
        path = campaign_file(axis, samples, seed, pairs or PAIRS, SUCCESS, folder)
        camp, flown = resolve_campaign(path, list(presets))
        rows = run(camp, flown, workers, backend, progress, address)
        margins += rows_to_margins(axis, path, rows, samples)
    return margins, time.monotonic() - t0
