"""The benchmark's instruments: timing statistics, the ROS floor, the graph's timing report.

Speed goals are not asserted here (they live in ``hexrotor-bench``); these tests check that
what the benchmark measures is measured right.
"""

import sys

import numpy as np
import pytest

from hexrotor_control.graph.timing import Histogram, PeriodMonitor


def test_histogram_percentiles_match_numpy_to_a_microsecond():
    rng = np.random.default_rng(3)
    ns = rng.gamma(2.0, 400_000.0, 20_000).astype(int)  # ~0.8 ms mean, long tail
    h = Histogram()
    for x in ns:
        h.add(int(x))
    s = h.summary()
    assert s["n"] == len(ns)
    for q, key in ((50, "p50_us"), (99, "p99_us")):
        assert abs(s[key] - np.percentile(ns, q) / 1000.0) <= 1.0
    assert s["max_us"] == pytest.approx(ns.max() / 1000.0)
    assert s["mean_us"] == pytest.approx(ns.mean() / 1000.0)
    assert Histogram().summary()["n"] == 0 and np.isnan(Histogram().percentile(50))


def test_histogram_memory_is_fixed_and_overflow_keeps_the_max():
    h = Histogram(limit_us=1000)
    size = h.bins.nbytes
    for x in (5_000_000, 10, 2_000_000_000):
        h.add(x)
    assert h.bins.nbytes == size and h.n == 3
    assert h.summary()["max_us"] == 2_000_000.0 and h.percentile(99) == 2_000_000.0


def test_period_monitor_counts_jitter_and_skipped_ticks():
    m = PeriodMonitor(4_000_000)
    wall = 1_000_000_000
    ticks = [0, 4, 8, 12, 20, 24]  # ms of graph time: tick 16 skipped
    arrivals = [0, 4.0, 8.3, 12.0, 20.1, 23.9]  # ms of wall time
    for t, a in zip(ticks, arrivals):
        m.tick(t * 1_000_000, wall + int(a * 1_000_000))
    s = m.summary()
    assert s["missed"] == 1
    # intervals after start-up (from tick 4 on): 4.3, 3.7 (12 -> 8.3), skip, 3.8 -> jitter 300, 300, 200 us
    assert s["jitter"]["n"] == 3 and s["jitter"]["max_us"] == pytest.approx(300.0)


@pytest.mark.slow
def test_floor_sends_the_graphs_messages_per_tick(ros_context, domain_id):
    """The floor and the graph publish the same topics with the same counts per tick, in the same process."""
    from hexrotor_control.tools.bench import graph_sections as bench
    from hexrotor_control.tools.bench.transport_floor import run_in_process

    floor = run_in_process(ros_context, "events", 300)
    graph = bench.graph_in_process("helix", "events", domain_id, context=ros_context)
    fc, gc = bench.per_step_counts(floor, 300), bench.per_step_counts(graph, 2500)
    assert set(fc) == set(gc)
    for topic in gc:
        assert fc[topic] == pytest.approx(gc[topic], abs=0.02), topic
    ff, gf = bench.step_figures(floor, 250.0), bench.step_figures(graph, 250.0)
    assert ff["ticks"] == 300 and gf["ticks"] == 2500
    assert 0 < gf["p50_us"] <= gf["p99_us"] <= gf["max_us"] and ff["steps_per_s"] > 0


def test_bench_refuses_domain_ids_fast_dds_cannot_take():
    """Domain ids past 232 make Fast DDS exit(1) with its message on stdout only (the bench's bare 'sim process exited with code 1')."""
    from hexrotor_control.tools.bench.graph_sections import DOMAIN_SPAN, MAX_DOMAIN_ID, check_domains
    from hexrotor_control.tools.cli import bench

    assert check_domains(150) is None and check_domains(MAX_DOMAIN_ID - DOMAIN_SPAN + 1) is None
    why = check_domains(210)
    assert why and f"210-{210 + DOMAIN_SPAN - 1}" in why and f"0-{MAX_DOMAIN_ID - DOMAIN_SPAN + 1}" in why
    with pytest.raises(SystemExit) as exc:
        bench.main(["--domain-id", "210"])
    assert exc.value.code == 2


def test_floor_child_that_exits_1_is_reported_with_what_it_printed(tmp_path):
    """A bench child's stdout and stderr are both kept: Fast DDS's fatal port error goes to stdout."""
    from hexrotor_control.tools.bench.graph_sections import _processes

    stats = {"sim": tmp_path / "sim.json"}
    cmd = [sys.executable, "-c", "import sys; print('Calculated port number is too high', flush=True); sys.exit(1)"]
    with pytest.raises(RuntimeError, match=r"(?s)exited with code 1 \(domain 7\).*Calculated port number is too high"):
        _processes({"sim": cmd}, 7, stats, timeout=60)


def test_main_job_report_rows():
    from hexrotor_control.tools.bench.main_job import MAIN_JOB_LAYOUTS, main_job_section, main_job_summary

    def run(wall, first):
        phases = [{"phase": "start-up", "from_s": 0.0, "took_s": first}, {"phase": "flight", "from_s": first, "took_s": 2.0}]
        doc = {"wall_s": wall, "total_s": wall - 0.1, "rtf": 10.0 / wall, "sim_s": 10.0, "first_tick_s": first, "flight_s": 2.0}
        return {**doc, "phases": phases, "figures": 5}

    mj = {layout: {"runs": [run(5.0 + i, 1.2 + i), run(6.0 + i, 1.3 + i)]} for i, layout in enumerate(MAIN_JOB_LAYOUTS)}
    for res in mj.values():
        res["best"] = min(res["runs"], key=lambda d: d["wall_s"])
    rows = main_job_summary(mj)
    assert [ok for _, _, ok in rows] == [True, True, True, False]  # 2.00x, 1.2 s; 1.67x, 2.2 s
    assert rows[0][1].startswith("2.00x (5.00 s; runs 2.00x, 1.67x)")
    text = "\n".join(main_job_section(mj))
    assert "| single process | 5.00 | 2.00x | 1.20 | 2.00 (5.00x) | 1.80 | 5 |" in text
    assert "| start-up | 1.200 | 2.200 |" in text and "| interpreter's exit (after the last phase, measured from outside) | 0.100 | 0.100 |" in text


def test_the_runner_rows_of_the_report_state_the_targets_and_the_ratios():
    from hexrotor_control.tools.bench.report import _campaign_lines, _whole_run_lines, runner_summary

    m = {
        "core": {"runner_rtf": 600.0, "runner_python_rtf": 100.0},
        "whole_run": {"duration": 600.0, "compiled_s": 3.0, "python_s": 9.0, "compiled_rtf": 200.0, "python_rtf": 66.7},
        "campaign": {"workers": 2, "vehicle_s": 30000.0, "compiled_s": 15.0, "python_s": 30.0, "compiled_vs": 2000.0, "python_vs": 1000.0, "same_rows": True},
    }
    rows = runner_summary(m)
    assert [ok for _, _, ok in rows] == [True, True, False]  # 600x >= 300x, 200x >= 150x, 2,000 < 3,000
    assert "6.0x the Python loop's 100x" in rows[0][1] and "same rows: yes" in rows[2][1]
    assert "| compiled end to end | 3.00 | 200x |" in _whole_run_lines(m)
    assert "| Python (`--loop python`) | 30.0 | 1,000 |" in _campaign_lines(m)


def test_the_main_job_bench_compiles_the_package_first():
    """Section g reads the package's bytecode as a user's second run does, even where PYTHONDONTWRITEBYTECODE is set."""
    import importlib.util
    from pathlib import Path

    from hexrotor_control.tools.bench.main_job import compile_package
    from hexrotor_control.tools.bringup import spec
    from hexrotor_sim.scenarios import expression_cache

    cached = [Path(importlib.util.cache_from_source(m.__file__)) for m in (spec, expression_cache)]
    for f in cached:
        f.unlink(missing_ok=True)
    compile_package()
    assert all(f.exists() for f in cached)


def test_the_soak_section_counts_flights_with_a_loss_and_distinct_bags():
    from hexrotor_control.tools.bench.soak import SOAK_HEADING, section_of, soak_section, soak_summary, with_section

    def flight(layout, written, digest):
        return {
            "round": len(layout),
            "layout": layout,
            "code": 0,
            "loss": written < 10,
            "digest": digest,
            "counts": {"/odometry": {"published": 10, "received": written, "written": written, "lost": 0}},
        }

    m = soak_summary([flight("a", 10, "x"), flight("a", 9, "x"), flight("b", 10, "y")])
    lines = soak_section(m)
    assert lines[0] == SOAK_HEADING
    assert "| a | 2 | 1 | 20 | 19 (95.0000%) | 0 | all identical |" in lines
    assert "| b | 1 | 0 | 10 | 10 (100.0000%) | 0 | 1 different |" in lines
    assert lines[-1] == "The bags' series: 2 different ones."
    report = "# Performance\n\n## g. x\n\ng\n\n## What was tried, and why\n\nnotes\n"
    once = with_section(report, SOAK_HEADING, lines, "## What was tried")
    assert once.index(SOAK_HEADING) < once.index("## What was tried") and once.count(SOAK_HEADING) == 1
    assert with_section(once, SOAK_HEADING, lines, "## What was tried") == once  # replaced in place, not added again
    assert section_of(once, SOAK_HEADING)[: len(lines)] == lines
