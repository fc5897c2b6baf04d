"""The reproduction's jobs (:func:`jobs`), one job flown through the graph and scored from its bag (:func:`run_job`), all of them (:func:`reproduce`).

Every run flies the real nodes (sim, trajectory, position, attitude, recorder) in lockstep
in one process with the EventsExecutor, is recorded to a rosbag2 MCAP bag, and is scored
*from the bag* with :mod:`hexrotor_control.tools.analysis.bag_metrics`. Two worker processes,
each with its own ROS domain id, share the runs.
"""

from __future__ import annotations

import json
import os
import time
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context
from pathlib import Path

from hexrotor_control.tools.reproduce import readings
from hexrotor_control.tools.reproduce.report import PAIRS, ROBUSTNESS, SCENARIOS, Job, Outcome, report


def preset_resolves(preset: str, position_controller: str | None, attitude_controller: str) -> bool:
    """True when the shipped preset exists for this law pair (``tuned`` has one overlay per pair, where tuned)."""
    from hexrotor_control.laws.params import preset_paths

    try:
        try:
            preset_paths(preset, position_controller, attitude_controller)  # a per-pair preset (tuned)
        except TypeError:  # a preset_paths without pairs: only whole presets
            preset_paths(preset)
    except FileNotFoundError:
        return False
    return True


#: the paper's section models (``docs/scenarios.md``), flown with Table 3: job prefix, scenario, position-node overrides
SECTION_JOBS = (
    ("section", "position", "position_point_mass", {"position_node": {"limits.enabled": False}}),
    ("section_limits", "position", "position_point_mass", {}),
    ("section", "attitude", "attitude_rotational_only", {}),
)


def jobs() -> list[Job]:
    """Every run of the report, in a fixed order."""
    out: list[Job] = []
    for preset in ("paper", "bounded", "tuned"):
        for sc in SCENARIOS:
            for pc, ac in PAIRS:
                # the position law of an attitude-only run is not flown; a per-pair preset (tuned) still picks its overlay by it
                pcs = None if sc == "attitude" and preset != "tuned" else pc
                if preset_resolves(preset, pcs, ac):
                    out.append(Job(f"{preset}__{sc}__{pc}_{ac}", f"claims_{preset}", sc, preset, pcs, ac, label=f"{pc}+{ac}"))
    # the paper's section models, and the model changes between them and the truthful plant (claims.NEEDS)
    for prefix, sc, scenario, params in SECTION_JOBS:
        for pc, ac in PAIRS:
            pcs = None if sc == "attitude" else pc
            out.append(Job(f"{prefix}__{sc}__{pc}_{ac}", prefix, scenario, "paper", pcs, ac, params, f"{pc}+{ac}"))
    # the attitude node refuses setpoints steeper than its failsafe.setpoint_tilt_max_deg (60): raised with the limit
    tilt = {"position_node": {"limits.tilt_max_deg": 80.0, "limits.thrust_max_ratio": 1.0}, "attitude_node": {"failsafe.setpoint_tilt_max_deg": 89.0}}
    for pc, ac in PAIRS:
        out.append(Job(f"need_tilt80__position__{pc}_{ac}", "needs", "position", "paper", pc, ac, tilt, f"{pc}+{ac}"))
    # rotor limits off: the plant's rotors (the scenario's vehicle.rotor_speed_max) and the controllers' (rotor_speed_max) at 5000 rad/s
    rotors = {"position_node": {"rotor_speed_max": 5000.0}, "attitude_node": {"rotor_speed_max": 5000.0}}
    both = {node: {**tilt[node], **rotors[node]} for node in rotors}
    for pc, ac in PAIRS:
        out.append(Job(f"need_rotors__position__{pc}_{ac}", "needs", "position_rotors_unbounded", "paper", pc, ac, rotors, f"{pc}+{ac}"))
        out.append(Job(f"need_tilt80_rotors__position__{pc}_{ac}", "needs", "position_rotors_unbounded", "paper", pc, ac, both, f"{pc}+{ac}"))
        out.append(Job(f"need_rotors__attitude__{pc}_{ac}", "needs", "attitude_rotors_unbounded", "paper", None, ac, rotors, f"{pc}+{ac}"))
    for scenario in ("attitude", "attitude_rotational_only", "attitude_rotors_unbounded"):
        e = {"attitude_node": {"ga_stsmc.k1_switch": "e"}}
        if scenario == "attitude_rotors_unbounded":
            e = {"position_node": dict(rotors["position_node"]), "attitude_node": {**e["attitude_node"], **rotors["attitude_node"]}}
        out.append(Job(f"need_eswitch__{scenario}__ta_smrc_ga_stsmc", "needs", scenario, "paper", None, "ga_stsmc", e, "ga_stsmc, k1 switch on e"))
    # the readings the text leaves open (readings.RUN_READINGS), every combination on both models
    for name, scenario, pc, ac, params, label in readings.job_specs():
        out.append(Job(name, "readings", scenario, "paper", pc, ac, params, label))
    ab = "bounded"
    abl = [
        ("adaptation on (bounded preset)", {}),
        ("d_hat off (k = 0)", {"position_node": {"ta_smrc.k": 0.0}}),
        ("k1, k2 fixed (gamma1 = gamma2 = 0)", {"attitude_node": {"ga_stsmc.gamma1": 0.0, "ga_stsmc.gamma2": 0.0}}),
        ("both off", {"position_node": {"ta_smrc.k": 0.0}, "attitude_node": {"ga_stsmc.gamma1": 0.0, "ga_stsmc.gamma2": 0.0}}),
    ]
    for sc in ("helix", "position"):
        for i, (label, params) in enumerate(abl):
            out.append(Job(f"ablation_adapt__{sc}__{i}", "ablation_adaptation", sc, ab, "ta_smrc", "ga_stsmc", params, label))
    for eps in (0.01, 0.1, 0.5, 2.0):
        out.append(
            Job(
                f"ablation_eps__{eps}",
                "ablation_singularity",
                "helix",
                ab,
                "ta_smrc",
                "ga_stsmc",
                {"position_node": {"ta_smrc.singularity_eps": eps}},
                f"singularity_eps = {eps} m",
            )
        )
    for reps in (0.0, 1.0, 5.0):
        out.append(
            Job(
                f"ablation_reach__{reps}",
                "ablation_reaching",
                "helix",
                ab,
                "ta_smrc",
                "ga_stsmc",
                {"position_node": {"ta_smrc.reaching_eps": reps}},
                f"reaching_eps = {reps} m/s",
            )
        )
    for delta in (0.001, 0.01, 0.05, 0.2):
        for sc in ("helix", "attitude"):
            pcs = None if sc == "attitude" else "ta_smrc"
            out.append(
                Job(
                    f"ablation_delta__{sc}__{delta}",
                    "ablation_delta",
                    sc,
                    ab,
                    pcs,
                    "ga_stsmc",
                    {"attitude_node": {"ga_stsmc.delta": delta}},
                    f"delta = {delta} rad/s",
                )
            )
    for case in ROBUSTNESS:
        for pc, ac in PAIRS:
            out.append(Job(f"robust__{case}__{pc}_{ac}", "robustness", case, ab, pc, ac, label=f"{pc}+{ac}"))
    return out


def _worker_init(domain_base: int, counter) -> None:  # noqa: ANN001
    """Worker ``i`` (in start order, from a shared counter) flies in ROS domain ``domain_base + i``."""
    with counter.get_lock():
        i = counter.value
        counter.value += 1
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    os.environ["HEXROTOR_DOMAIN"] = str(domain_base + i)


def run_job(job: Job, bags: str) -> Outcome:
    """Fly one job through the node graph with recording, score it from its bag."""
    import rclpy
    from rclpy.context import Context

    from hexrotor_control.tools.analysis.bag_metrics import read_bag
    from hexrotor_control.tools.bringup.composed import InProcessGraph
    from hexrotor_control.tools.bringup.report import traffic
    from hexrotor_control.tools.bringup.spec import GraphSpec

    t0 = time.monotonic()
    ctx = Context()
    rclpy.init(context=ctx, domain_id=int(os.environ.get("HEXROTOR_DOMAIN", "77")))
    spec = GraphSpec(
        job.scenario,
        job.position_controller,
        job.attitude_controller,
        job.preset,
        record=bags,
        bag_name=job.name,
        parameters={k: dict(v) for k, v in job.parameters.items()},
    )
    graph = InProcessGraph([spec], ctx, "events")
    try:
        ok = graph.spin_until_done(timeout=900)
        failure = graph.sims[0].failure
        stats = graph.stats()
    finally:
        graph.close()
        rclpy.shutdown(context=ctx)
    _, same, bag = traffic(stats)
    run = read_bag(bag)
    status = failure or ("ok" if ok else "timed out")
    return Outcome(job, status, run.metrics, bag, same, time.monotonic() - t0)


def reproduce(out: Path, workers: int = 2, domain_base: int = 120, only: str | None = None) -> int:
    """Fly every job (or those whose name contains one of the comma-separated ``only``) on ``workers`` processes; the exit code.

    Writes the bags, ``runs.json``, the figures and the report ``<out>.md``.
    With ``only``: the jobs and ``runs.json``, no report.
    """
    from hexrotor_control.tools.analysis.bag_metrics import read_bag, write_tables
    from hexrotor_control.tools.analysis.figures import figures

    bags = out / "bags"
    bags.mkdir(parents=True, exist_ok=True)
    wanted = [w for w in (only or "").split(",") if w]
    todo = [j for j in jobs() if not wanted or any(w in j.name for w in wanted)]
    for j in todo:
        old = bags / j.name
        if old.exists():
            import shutil

            shutil.rmtree(old)
    t0 = time.monotonic()
    outcomes: list[Outcome] = []
    # spawn, never fork: a forked child of a process with live DDS threads can deadlock
    ctx = get_context("spawn")
    with ProcessPoolExecutor(max_workers=workers, initializer=_worker_init, initargs=(domain_base, ctx.Value("i", 0)), mp_context=ctx) as ex:
        futures = [ex.submit(run_job, j, str(bags)) for j in todo]
        for i, f in enumerate(futures, 1):
            o = f.result()
            outcomes.append(o)
            print(f"[{i}/{len(todo)}] {o.job.name}: {o.status} ({o.seconds:.1f} s)", flush=True)
    wall = time.monotonic() - t0
    (out / "runs.json").write_text(
        json.dumps([{"name": o.job.name, "status": o.status, "bag": Path(o.bag).name, "metrics": o.metrics} for o in outcomes], indent=1, default=str) + "\n"
    )
    if only:
        return 0
    groups: dict[str, list[str]] = {}
    for group, preset, scs in (
        ("helix", "bounded", "helix"),
        ("position", "bounded", "position"),
        ("attitude", "bounded", "attitude"),
        ("helix_table3_as_printed", "paper", "helix"),
        ("position_table3_as_printed", "paper", "position"),
        ("attitude_table3_as_printed", "paper", "attitude"),
        ("position_section_model", "section", "position"),
        ("attitude_section_model", "section", "attitude"),
    ):
        d = out / group
        d.mkdir(exist_ok=True)
        runs = [read_bag(bags / f"{preset}__{scs}__{pc}_{ac}") for pc, ac in PAIRS]
        write_tables(runs, d)  # what hexrotor-analyze writes for these bags: metrics.md/csv/json
        groups[group] = [p.name for p in figures(runs, d)]
    fail = [read_bag(bags / f"robust__{c}__ta_smrc_ga_stsmc") for c in ("helix_rotor1_fail_realloc", "helix_rotor1_fail_no_realloc")]
    for r, name in zip(fail, ("re-allocation", "no re-allocation")):
        r.label = f"TA-SMRC+GA-STSMC, {name}"
    d = out / "rotor_failure"
    d.mkdir(exist_ok=True)
    groups["rotor_failure"] = [p.name for p in figures(fail, d) if p.name in ("tracking.png", "attitude.png", "rotors.png", "trajectory_3d.png")]
    text = report(outcomes, out, wall, groups)
    Path(f"{out}.md").write_text(text + "\n", encoding="utf-8")
    print(text)
    print(f"\nreport: {out}.md ({wall / 60:.1f} min)")
    return 0 if all(o.traffic_ok for o in outcomes) else 1
