"""Running a campaign (:mod:`~hexrotor_control.runner.campaign_spec`): its samples with every law pair, and the summary, table and worst samples.

Samples are flown in batches of one base by the batched runner, in this process, a process
pool, Dask or Ray (:func:`run`); :func:`run_chunk` is the one task every backend calls.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from hexrotor_control.runner.campaign_spec import Campaign, load_campaign
from hexrotor_control.runner.statistics import compare, p_value, rate, wilson

if TYPE_CHECKING:
    from hexrotor_control.laws.loops import LoopConfig
    from hexrotor_control.runner.run import RunResult
    from hexrotor_sim.scenarios.schema import Scenario


# ---------------------------------------------------------------------------- running
#: Metrics kept per sample (the rest of a run's metrics are not needed for the table).
KEPT = ("pos_max_x", "pos_max_y", "pos_max_z", "pos_rms_x", "pos_rms_y", "pos_rms_z")
KEPT += ("att_max_roll_deg", "att_max_pitch_deg", "att_max_yaw_deg", "rotor_saturated_frac", "limit_cycle")


#: One law pair's parameters, resolved (:func:`hexrotor_control.tools.run_config.resolve_campaign`): the preset's name in
#: the rows (None: the campaign's own preset, rows without a ``params`` column), the pair, its parameter files in order.
Flown = tuple[str | None, Sequence[str], tuple[Path, ...]]


def run_chunk(path: str, indices: list[int], flown: Sequence[Flown], batched: bool = True, compiled: bool | None = None) -> list[dict]:
    """Fly samples ``indices`` of the campaign file ``path`` with every pair of ``flown``; one row per sample, pair (and preset).

    The scenarios are built once for all pairs, and flown in groups of at most :func:`group_size`
    samples, each group with every pair (its disturbances, noise and references computed once
    for them): a sample's row does not depend on its group. Module-level and taking only plain arguments,
    so a process pool, Dask or Ray can call it; ``batched=False`` flies them one at a time
    with :func:`~hexrotor_control.runner.run.simulate` (the reference the batch is checked against).
    ``flown``: the pairs and their parameter files, each pair under each preset flown (a
    row names its preset when it has one, a ``params`` column). ``compiled``: the runners' loop
    (:func:`~hexrotor_control.runner.batch.simulate_batch`; False: the Python loop, the same rows).
    """
    from hexrotor_control.laws.loops import LoopConfig

    camp = load_campaign(path)
    scenarios = [camp.scenario(i) for i in indices]
    configs = [(label, pair, LoopConfig.from_files(files, *pair)) for label, pair, files in flown]
    most = group_size(scenarios[0], configs[0][2]) if batched and scenarios else max(len(indices), 1)
    size = -(-len(indices) // -(-len(indices) // most)) if indices else 1  # groups of equal size, none above ``most``
    out: list[list[dict]] = [[] for _ in configs]  # per preset and pair, in that order
    for a in range(0, len(indices), size):  # a group of samples with every pair, then the next group
        group = scenarios[a : a + size]
        shared: dict = {}  # the compiled loop's disturbances, noise and references, computed for the first pair, flown by all
        for rows, (preset, pair, cfg) in zip(out, configs):
            for i, res in zip(indices[a : a + size], fly(group, cfg, batched, compiled, shared, KEPT)):  # a row keeps KEPT only
                rows.append(_row(camp, i, pair, res, preset))
    return [r for rows in out for r in rows]


#: most bytes a group of samples flown together takes (:func:`group_size`): a worker's memory, which this VM makes costly to touch fresh
GROUP_BYTES = 1 << 27


def group_size(sc: Scenario, config: LoopConfig, dt: float = 1e-3) -> int:
    """How many samples of a chunk to fly as one batch at most: :data:`GROUP_BYTES` of inputs and series (:func:`run_chunk` evens the groups).

    A sample of ``ticks`` attitude ticks takes about ``8 ticks (54 + 12 + 18 sub)`` bytes: the
    recorder's 54 columns (:attr:`~hexrotor_control.runner.recorder.Recorder.FIELDS`), 12 of noise and
    the disturbances' 9 on the half-step grid of ``sub`` plant steps a tick (shared by the pairs).
    The samples' results do not depend on the batch they fly in.
    """
    from hexrotor_control.runner.recorder import Recorder

    sub = max(1, round(1.0 / (config.attitude_rate * dt)))
    ticks = max(1, round(sc.duration * config.attitude_rate))
    cols = sum(max(w, 1) for w in Recorder.FIELDS.values()) + 12 + 18 * sub
    return max(1, GROUP_BYTES // (8 * ticks * cols))


def fly(
    scenarios: Sequence[Scenario],
    config: LoopConfig,
    batched: bool = True,
    compiled: bool | None = None,
    shared: dict | None = None,
    metrics: Sequence[str] | None = None,
) -> list[RunResult]:
    """Fly samples of one base with one configuration: as one batch, or one at a time (``batched=False``).

    ``shared``, ``metrics``: :func:`~hexrotor_control.runner.batch.simulate_batch`'s (the inputs kept for the next
    pair; the metrics wanted, all by default).
    """
    from hexrotor_control.runner.batch import simulate_batch
    from hexrotor_control.runner.run import simulate

    if batched:
        return simulate_batch(scenarios, config, compiled=compiled, shared=shared, metrics=metrics)
    return [simulate(sc, config, compiled=compiled) for sc in scenarios]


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
    """The campaign's sample indices cut into batches of ``batch_size``, each within one base (one reference) unless ``mix_bases``."""
    size = camp.spec.batch_size
    if camp.spec.mix_bases:
        n = camp.spec.samples
        return [list(range(a, min(a + size, n))) for a in range(0, n, size)]
    return [list(range(a, min(a + size, first + n))) for _, first, n, _, _ in camp.bases for a in range(first, first + n, size)]


def run(
    camp: Campaign,
    flown: Sequence[Flown],
    workers: int = 1,
    backend: str = "local",
    progress: bool = True,
    address: str | None = None,
    compiled: bool | None = None,
) -> list[dict]:
    """Every sample of the campaign with every pair of ``flown``; rows sorted by preset, pair and sample.

    ``flown``: the pairs' parameter files, resolved (:data:`Flown`; several presets side by
    side give rows with a ``params`` column). ``backend``: ``local`` (a process pool of
    ``workers``), ``dask`` (a ``distributed`` LocalCluster of ``workers``, or the scheduler at
    ``address``) or ``ray`` (``ray.init`` with ``workers`` CPUs, or the cluster at
    ``address``). ``compiled``: as :func:`run_chunk`'s. The workers read the campaign from its
    file (plain arguments travel to any backend).
    """
    path = str(camp.path)
    flown = list(flown)
    jobs = tasks(camp)
    bar = _progress(camp.spec.samples * len(flown), progress)
    rows: list[dict] = []
    if backend == "local" and workers <= 1:
        for idx in jobs:
            out = run_chunk(path, idx, flown, True, compiled)
            rows += out
            bar.update(len(out))
    elif backend == "local":
        from concurrent.futures import ProcessPoolExecutor, as_completed

        with ProcessPoolExecutor(max_workers=workers) as pool:
            futures = [pool.submit(run_chunk, path, idx, flown, True, compiled) for idx in jobs]
            for f in as_completed(futures):
                out = f.result()
                rows += out
                bar.update(len(out))
    elif backend == "dask":
        from dask.distributed import Client, LocalCluster, as_completed

        cluster = None if address else LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        try:
            with Client(address or cluster) as client:
                futures = [client.submit(run_chunk, path, idx, flown, True, compiled, pure=False) for idx in jobs]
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
            pending = [remote.remote(path, idx, flown, True, compiled) for idx in jobs]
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
    porder = {label: k for k, label in enumerate(dict.fromkeys(label for label, _, _ in flown if label is not None))}
    return sorted(rows, key=lambda r: (porder.get(r.get("params"), 0), order[(r["position"], r["attitude"])], r["sample"]))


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
    k = sum(r["success"] for r in mine)
    lo, hi = wilson(k, len(mine))
    return {
        "samples": len(mine),
        "success": k / max(len(mine), 1),
        "successes": k,
        "success_lo": lo,
        "success_hi": hi,
        "diverged": len(mine) - len(ok),
        **{f"pos_p{q}": pct(pos, q) for q in (50, 90, 99)},
        "pos_worst": float(pos.max()) if len(pos) else float("nan"),
        **{f"att_p{q}": pct(att, q) for q in (50, 90, 99)},
        "att_worst": float(att.max()) if len(att) else float("nan"),
    }


def summary(camp: Campaign, rows: list[dict]) -> list[dict]:
    """Per pair (and preset, when the rows have one): samples, success rate (and its Wilson 95 % interval), diverged, error percentiles.

    The percentiles are over the samples that did not diverge.
    """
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
        f"(after the {' / '.join(f'{t:g}' for t in transients)} s transient), with its Wilson 95 % interval. "
        "Percentiles over the samples that did not diverge.",
        "",
    ]
    with_params = any("params" in r for r in rows)
    head = "| params " if with_params else ""
    cols = "| position | attitude | samples | success (95 % interval) | diverged "
    cols += "| max pos. error p50 / p90 / p99 / worst (m) | max att. error p50 / p90 / p99 / worst (deg) |"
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
    return "\n".join(lines + [""] + paired(camp, rows))


def paired(camp: Campaign, rows: list[dict]) -> list[str]:
    """Every two pairs of one preset compared on the same samples: exact McNemar on success, paired bootstrap of the max position error."""
    lines = [
        "Pairs compared sample by sample (the same samples): A only / B only = samples only A / only B met the bound; "
        "McNemar's exact two-sided p on them; the median over the samples of A's max position error minus B's "
        "(diverged: infinite) with its 95 % paired bootstrap interval (4000 resamples).",
        "",
        "| params | A | B | samples | A only | B only | McNemar p | median pos. error A - B (m), 95 % interval |",
        "|---|---|---|---|---|---|---|---|",
    ]
    presets = list(dict.fromkeys(r.get("params") for r in rows))
    pairs = [tuple(p) for p in camp.spec.pairs]
    for preset in presets:
        for i, a in enumerate(pairs):
            for b in pairs[i + 1 :]:
                c = compare(rows_of(rows, preset, a), rows_of(rows, preset, b))
                lines.append(
                    f"| {preset or camp.spec.params} | {'+'.join(a)} | {'+'.join(b)} | {c['samples']} | {c['a_only']} | {c['b_only']} | {p_value(c['p'])} "
                    f"| {c['median']:+.4f} ({c['lo']:+.4f} to {c['hi']:+.4f}) |"
                )
    return lines


def _line(r: dict, with_params: bool) -> str:
    return (
        (f"| {r['params']} " if with_params else "")
        + f"| {r['position']} | {r['attitude']} | {r['samples']} | {rate(r['successes'], r['samples'])} | {r['diverged']} "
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
