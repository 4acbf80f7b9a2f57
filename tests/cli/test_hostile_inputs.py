"""Numbers or a clear error, never both wrong: bad and edge inputs through the command line,
the Python API and the Table 1 loader.

Each row of the table below was once a wrong number with exit status 0, a bare NaN in --json, or a
Python traceback. Now each is one line on stderr with exit status 2 that names the input.
"""
import json
import math

import numpy as np
import pytest

from crane.cli import main as cli
from crane.numerics.rk4_stability import stiffest_mode
from crane.numerics.solvers import SAMPLES_PER_PERIOD, solve
from crane.params.errors import CraneInputError, DataFileError
from crane.params.parameters import RANGES
from crane.params.table1 import TABLE1_CSV, load_table1
from crane.physics.model import CraneModel


def run(capsys, *argv):
    code = cli.main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def strict_json(text):
    def refuse(constant):
        raise ValueError(f"not JSON: {constant}")
    return json.loads(text, parse_constant=refuse)


# (command line, a piece of the one-line message)
REFUSED = [
    (["simulate", "lifting", "--load", "1e-300", "--json"], "m2 (load mass) must be between 1 and 1e+06 kg"),
    (["simulate", "lifting", "--rope-length", "1e-300"], "l (initial rope length) must be between 0.01 and 200 m"),
    (["simulate", "lifting", "--T", "1e-160"], "T (acceleration time) must be between 0.01 and 60 s"),
    (["simulate", "lifting", "--t-k", "1e-300"], "t_k (braking time) must be between"),
    (["simulate", "lifting", "--speed", "1e300"], "v_diz (hoisting speed) must be between 0.001 and 5 m/s"),
    (["simulate", "lifting", "--method", "rk4", "--dt", "0.017"], "dt = 17 ms is too coarse"),
    (["simulate", "braking", "--method", "rk4", "--dt", "0.05"], "dt = 50 ms is too coarse"),
    (["simulate", "lifting", "--set", "c1=1e12", "--json"], "c1 (girder stiffness) must be between 1000 and 1e+10 N/m"),
    (["simulate", "lifting", "--set", "m3=1e-9"], "m3_lifting (mechanism mass reduced to the rope, lifting) must be"),
    (["simulate", "lifting", "--rope-length", "1e-6"], "l (initial rope length) must be between"),
    (["simulate", "lifting", "--t-end", "3", "--dt", "2.9", "--json"], "dt = 2900 ms is too coarse"),
    (["simulate", "lifting", "--T", "1e-300"], "T (acceleration time) must be between"),
    (["simulate", "lifting", "--T", "1e300", "--t-end", "3"], "T (acceleration time) must be between"),
    (["simulate", "lifting", "--load", "1e300"], "m2 (load mass) must be between"),
    (["simulate", "braking", "--speed", "1e-300"], "v_diz (hoisting speed) must be between"),
    (["simulate", "lifting", "--set", "c1=1e10"], "use dt <= 0.06"),
    (["simulate", "lifting", "--set", "c1=1e7", "--set", "c1=2e7"], "--set c1 is given twice"),
    (["simulate", "lifting", "--csv", ""], "--csv needs a file name"),
    (["simulate", "lifting", "--csv", "/proc/x.csv"], "/proc/x.csv"),
    (["figures", "--out", "/proc/figs"], "/proc/figs"),
    (["figures", "--out", ""], "--out needs a folder name"),
    (["simulate", "lifting", "--t-end", "1e9"], "t_end (end of the run) must be a finite number between"),
    (["simulate", "lifting", "--dt", "1e-9"], "dt (output step) must give at most"),
]


@pytest.mark.parametrize("argv, message", REFUSED, ids=[" ".join(a) for a, _ in REFUSED])
def test_a_refused_input_is_one_line_with_status_2(capsys, argv, message):
    code, out, err = run(capsys, *argv)
    assert code == 2
    assert out == ""
    assert err.count("\n") == 1 and "Traceback" not in err
    assert message in err


def test_standards_speed_out_of_range(capsys):
    with pytest.raises(SystemExit) as stop:
        cli.main(["standards", "--speed", "1e300"])
    assert stop.value.code == 2
    assert "between 0 and 5 m/s" in capsys.readouterr().err


def test_a_folder_as_csv_is_refused_even_with_force(capsys, tmp_path):
    code, _, err = run(capsys, "simulate", "lifting", "--csv", str(tmp_path), "--force")
    assert code == 2 and "is a folder" in err


def test_a_file_that_appears_while_solving_is_kept(capsys, tmp_path, monkeypatch):
    target = tmp_path / "run.csv"
    real_solve = cli.solve

    def solve_while_someone_writes(*args, **kwargs):
        target.write_text("a student's own file\n")
        return real_solve(*args, **kwargs)

    monkeypatch.setattr(cli, "solve", solve_while_someone_writes)
    code, _, err = run(capsys, "simulate", "lifting", "--csv", str(target))
    assert code == 2 and "was created while this ran; keeping it" in err
    assert target.read_text() == "a student's own file\n"


def test_figures_keep_a_file_that_appears_while_drawing(capsys, tmp_path, monkeypatch):
    from crane.figures import report

    out = tmp_path / "figs"
    real_runs = report._runs

    def runs_while_someone_writes(params):
        out.mkdir(exist_ok=True)
        (out / "fig5_lifting_q1.png").write_bytes(b"mine")
        return real_runs(params)

    monkeypatch.setattr(report, "_runs", runs_while_someone_writes)
    code, _, err = run(capsys, "figures", "--out", str(out), "--format", "png")
    assert code == 2 and "keeping it" in err
    assert (out / "fig5_lifting_q1.png").read_bytes() == b"mine"


def test_an_unexpected_failure_is_one_line_with_status_1(capsys, monkeypatch):
    def broken(*args, **kwargs):
        raise ZeroDivisionError("float division by zero")

    monkeypatch.setattr(cli, "solve", broken)
    code, out, err = run(capsys, "simulate", "lifting")
    assert code == 1 and out == ""
    assert err.count("\n") == 1 and "internal error: ZeroDivisionError" in err and "report" in err


def test_json_output_is_strict(capsys):
    for argv in (["simulate", "lifting", "--json"], ["simulate", "braking", "--json"],
                 ["simulate", "liftoff", "--json"], ["params", "--json"],
                 ["standards", "--speed", "0.14", "--json"]):
        code, out, _ = run(capsys, *argv)
        assert code == 0
        strict_json(out)


# -- the API -----------------------------------------------------------------------------
@pytest.mark.parametrize("options, message", [
    (dict(atol=float("nan")), "atol (absolute tolerance) must be a finite number"),
    (dict(rtol="abc"), "rtol (relative tolerance) must be a finite number"),
    (dict(rtol=10.0), "rtol (relative tolerance) must be a finite number between 1e-13 and 0.01"),
    (dict(ivp_method="x"), "unknown ivp_method 'x'"),
    (dict(first_step=1e-3), "unknown option 'first_step'"),
])
def test_scipy_options_are_checked(table1, options, message):
    with pytest.raises(CraneInputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        solve(table1, method="scipy", **options)


def test_rk4_knows_its_stability_limit(table1):
    """A girder damped far beyond critical has a fast real mode: RK4 must step below 2.785/|λ|."""
    p = table1.with_values(b1=1e6)
    limit = stiffest_mode(CraneModel(p, "lifting"))["h_limit"]
    assert 1e-4 < limit < 1e-3
    with pytest.raises(CraneInputError, match=r"beyond RK4's stability limit .* h <= 0\.\d+ ms"):
        solve(p, method="rk4", dt=1e-3)
    assert math.isfinite(solve(p, method="rk4", dt=0.9 * limit, t_end=0.5).summary.psi_girder)
    # the notebook's demonstration: allowed on request, and it blows up
    with np.errstate(over="ignore", invalid="ignore"):
        shown = solve(p, method="rk4", dt=1.5 * limit, t_end=0.5, allow_coarse=True)
    assert not np.all(np.abs(shown.x[0]) < 1.0)


def test_the_step_rule_follows_the_fastest_oscillation(table1):
    lams = np.linalg.eigvals(CraneModel(table1, "lifting").phases()[0].A)
    period = 2 * math.pi / np.abs(lams.imag).max()
    solve(table1, dt=0.99 * period / SAMPLES_PER_PERIOD)
    with pytest.raises(CraneInputError, match="too coarse"):
        solve(table1, dt=1.01 * period / SAMPLES_PER_PERIOD)


def test_the_run_ends_at_t_end(table1):
    r = solve(table1, t_end=3.0, dt=0.0007)
    assert r.t[-1] == 3.0 and np.all(np.diff(r.t) > 0)
    exact_end = solve(table1, t_end=3.0, dt=1e-3)
    assert r.x[0, -1] == pytest.approx(exact_end.x[0, -1], rel=1e-12)


@pytest.mark.parametrize("c1", [1.89e6, 1e8, 1e10])
def test_peaks_are_the_solutions_own(table1, c1):
    """q1,max is on the solution: at least the largest sample, within the curvature bound of it,
    and below the undamped step limit (Q + 2 F_din)/c1 of the girder identity."""
    p = table1.with_values(c1=c1)
    omega = math.sqrt(c1 / p.m1)
    dt = min(1e-3, 2 * math.pi / omega / 16)
    r = solve(p, "lifting", dt=dt, t_end=2.0)
    s = r.summary
    top = r.x[0].max()
    assert top <= s.q1_max_m <= top + 0.5 * (omega * dt) ** 2 * (s.q1_max_m - p.q1_static) + 1e-18
    assert s.psi_girder <= 1 + 2 * p.F_din / p.Q
    k = int(np.searchsorted(r.t, s.t_q1_max_s))
    assert abs(s.t_q1_max_s - r.t[min(k, len(r.t) - 1)]) <= dt


# -- the Table 1 loader --------------------------------------------------------------------
def _variant(tmp_path, data):
    path = tmp_path / "table1.csv"
    path.write_bytes(data)
    return path


def test_a_stiffness_in_kg_is_refused(tmp_path):
    text = TABLE1_CSV.read_text(encoding="utf-8").replace("c1,18.90,kN/cm", "c1,18.90,kg")
    with pytest.raises(DataFileError, match=r"line \d+: c1 is in N/m, not in kg"):
        load_table1(_variant(tmp_path, text.encode()))


def test_a_byte_order_mark_is_read(tmp_path):
    data = b"\xef\xbb\xbf" + TABLE1_CSV.read_bytes()
    assert load_table1(_variant(tmp_path, data)) == load_table1()


def test_latin_1_is_a_data_file_error(tmp_path):
    data = TABLE1_CSV.read_bytes().replace(b"trolley", b"trolley \xe9")
    with pytest.raises(DataFileError, match=r"line 2: not UTF-8 text \(byte 0xe9\)"):
        load_table1(_variant(tmp_path, data))


def test_every_range_holds_table1_and_the_sliders(table1):
    from crane.params.parameters import SLIDERS

    from crane.params.parameters import FIELDS

    for name in FIELDS:
        low, high = RANGES[name]
        assert low <= getattr(table1, name) <= high, name
    for slider in SLIDERS.values():
        low, high = RANGES[slider.field]
        assert low <= slider.min and slider.max <= high, slider.field


def test_the_exact_peak_is_found_between_the_samples(table1):
    """At 1 ms the largest sample misses the peak; the summary's peak is the one a 64 times finer
    grid samples (to its own sampling error), not the coarse sample, and not above the solution."""
    coarse = solve(table1, "lifting", dt=1e-3, t_end=0.1)
    fine = solve(table1, "lifting", dt=1e-3 / 64, t_end=0.1)
    peak, top = coarse.summary.q1_max_m, coarse.x[0].max()
    assert peak - top > 1e-5 * (peak - table1.q1_static)     # the sample really misses it
    assert fine.x[0].max() <= peak * (1 + 1e-12)
    assert peak - fine.x[0].max() < 1e-7 * (peak - table1.q1_static)
    assert abs(coarse.summary.t_q1_max_s - fine.t[np.argmax(fine.x[0])]) <= 1e-3 / 64
    # the rope force likewise
    assert coarse.summary.rope_force_max_N >= fine.rope_force.max() * (1 - 1e-12)


def test_the_validators_name_the_parameter_and_what_is_allowed():
    """The params layer's choice and array checks: the value back when good, one message when not."""
    from crane.params.errors import check_array_in_range, check_choice

    assert check_choice("case", "braking", ("lifting", "braking")) == "braking"
    with pytest.raises(CraneInputError, match=r"^unknown case 'lowering'; valid: lifting, braking$"):
        check_choice("case", "lowering", ("lifting", "braking"))
    np.testing.assert_array_equal(check_array_in_range("speed", [0.0, 5.0], "m/s", 0.0, 5.0), [0.0, 5.0])
    with pytest.raises(CraneInputError, match=r"^speed must be a finite number between 0 and 5 m/s, got 5.5 m/s$"):
        check_array_in_range("speed", [1.0, 5.5], "m/s", 0.0, 5.0)
    with pytest.raises(CraneInputError, match=r"^deflection must be a finite number >= 0 m, got nan m$"):
        check_array_in_range("deflection", float("nan"), "m", 0.0, math.inf)
    with pytest.raises(CraneInputError, match=r"^speed must be a finite number between 0 and 5 m/s, got 'fast'$"):
        check_array_in_range("speed", "fast", "m/s", 0.0, 5.0)
