"""Smoke test of benchmarks/bench_rotations.py: its functions run at tiny N (no timing asserted)."""

import importlib.util
import io
from pathlib import Path

import numpy as np
import pytest

SCRIPT = Path(__file__).resolve().parents[1] / "benchmarks" / "bench_rotations.py"


@pytest.fixture(scope="module")
def bench():
    spec = importlib.util.spec_from_file_location("bench_rotations", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("n", [1, 7])
def test_every_case_agrees_with_scipy_and_times(bench, n):
    data = bench.make_data(n)
    for case in bench.CASES:
        t = bench.time_case(case, data, repeats=1, min_time=0.0)
        assert set(t) == {"slamcourse", "scipy", "floor"}
        assert all(seconds > 0 for seconds in t.values())


def test_disagreeing_implementations_are_caught(bench):
    case = bench.CASES[0]
    wrong = bench.Case(case.name, case.args, lambda R: -case.ours(R), case.theirs)
    with pytest.raises(AssertionError, match="disagree"):
        bench.time_case(wrong, bench.make_data(3), repeats=1, min_time=0.0)


def test_memory_is_measured_relative_to_input_and_output(bench):
    data = bench.make_data(100)
    case = next(c for c in bench.CASES if c.name == "quat -> matrix")
    m = bench.memory_case(case, data)
    assert m["in_out_mb"] == pytest.approx(100 * (4 + 9) * 8 / 2**20)
    assert m["slamcourse"] >= 1.0  # the output alone is allocated during the call
    peak, out = bench.peak_memory(np.ones, ((1000, 3),))
    assert out == 24_000 and peak >= 24_000


def test_run_prints_both_table_formats(bench):
    cases = bench.CASES[:2]
    for markdown in (False, True):
        out = io.StringIO()
        result = bench.run((1, 5), cases, repeats=1, min_time=0.0, markdown=markdown, out=out)
        text = out.getvalue()
        assert "Machine:" in text and "slamcourse / scipy" in text
        assert all(case.name in text for case in cases)
        assert len(result["timings"]) == 4
        assert ("| matrix -> rotvec | 1 |" in text) == markdown


def test_formatting_and_goal_check(bench):
    assert [bench.format_n(n) for n in (1, 1000, 1_000_000, 7)] == ["1", "1e3", "1e6", "7"]
    assert [bench.format_time(s) for s in (2.5, 0.0125, 3e-6)] == ["2.5 s", "12.5 ms", "3 µs"]
    fast, slow, slower = ({"slamcourse": 1.0, "scipy": s} for s in (2.0, 0.8, 0.4))
    case = bench.CASES[0]
    assert bench.goal_misses({(case, 1_000_000): fast, (case, 1): fast}, {}) == []
    misses = bench.goal_misses(
        {(case, 100): slow, (case, 1000): slower}, {case: {"slamcourse": 1.4}}
    )
    assert len(misses) == 3
    assert misses[0].endswith("at N = 1e2: ratio 1.25 > 1.0")
    assert misses[1].endswith("at N = 1e3: ratio 2.50 > 1.0 (beyond the limit 2.0)")
    assert "peak memory 1.40 x (input + output) > 1.33" in misses[2]


def test_machine_line_names_the_simd_level(bench):
    assert "numpy SIMD: " in bench.machine()


def test_command_line_refuses_fewer_than_5_repeats(bench):
    with pytest.raises(SystemExit):
        bench.main(["--quick", "--repeats", "3"])
