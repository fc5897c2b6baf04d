"""A campaign's files (:func:`write`): its table, its rows, its error CDFs and its worst samples as scenario files.

Under the output folder: ``summary.md`` (the table), ``samples.csv`` (one row per sample and
pair), ``error_cdf.png`` and the worst samples as scenario files (``worst/<pair>/``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from hexrotor_control.runner.campaign import groups, rows_of, table, worst
from hexrotor_control.runner.campaign_spec import Campaign


def write(camp: Campaign, rows: list[dict], out: Path, k: int = 3) -> list[Path]:
    """Table (md), rows (csv), plots (png) and the worst samples as scenario files under ``out``."""
    import csv

    out.mkdir(parents=True, exist_ok=True)
    written = []
    md = out / "summary.md"
    md.write_text(f"# Campaign {camp.spec.name}\n\n{camp.spec.description}\n\n{table(camp, rows)}\n", encoding="utf-8")
    written.append(md)
    with open(out / "samples.csv", "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    written.append(out / "samples.csv")
    written += plots(camp, rows, out)
    for key, idx in worst(camp, rows, k).items():
        folder = out / "worst" / "/".join((*(Path(x).stem for x in key[:-2]), f"{key[-2]}_{key[-1]}"))
        folder.mkdir(parents=True, exist_ok=True)
        for i in idx:
            p = folder / f"{camp.spec.name}_{i:05d}.yaml"
            p.write_text(yaml.safe_dump(camp.sample_dict(i), sort_keys=False), encoding="utf-8")
            written.append(p)
    return written


def plots(camp: Campaign, rows: list[dict], out: Path) -> list[Path]:
    """Distribution plots per pair (and preset): empirical CDFs of the max position and attitude errors."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    styles = ("-", "--", ":", "-.")
    presets = list(dict.fromkeys(r.get("params") for r in rows))
    for preset, pair in groups(camp, rows):
        everyone = rows_of(rows, preset, pair)
        mine = [r for r in everyone if r["status"] == "ok"]
        label = f"{pair[0]} + {pair[1]}" + ("" if preset is None else f" ({preset})")
        color = f"C{camp.spec.pairs.index(pair) if pair in camp.spec.pairs else 0}"
        ls = styles[presets.index(preset) % len(styles)]
        for ax, key in zip(axes, ("pos_max", "att_max_deg")):
            x = np.sort([r[key] for r in mine])
            if len(x):
                ax.step(x, np.arange(1, len(x) + 1) / len(everyone), where="post", label=label, color=color, ls=ls)
    s = camp.spec.success
    for ax, label, lim in zip(axes, ("max position error (m)", "max attitude error (deg)"), (s.pos_max, s.att_max_deg)):
        ax.axvline(lim, color="k", ls=":", lw=1, label="success bound")
        ax.set_xscale("log")
        ax.set_xlabel(label)
        ax.set_ylabel("fraction of samples")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"{camp.spec.name}: {camp.spec.samples} samples per pair (diverged samples never reach 1)")
    fig.tight_layout()
    path = out / "error_cdf.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return [path]
