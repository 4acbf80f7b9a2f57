"""The command line: outputs, the JSON keys, every validation path."""
import json
import subprocess
import sys

import pandas as pd
import pytest

from crane.cli.main import main
from crane.numerics.solvers import solve

KEYS = {"case", "method", "variant", "q1_static_m", "q1_max_m", "t_q1_max_s", "psi_girder",
        "rope_force_max_N", "psi_rope", "drum_stop_s", "parameters"}


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_simulate_lifting_json_through_python_m():
    out = subprocess.run([sys.executable, "-m", "crane", "simulate", "lifting", "--json"],
                         capture_output=True, text=True, check=True)
    data = json.loads(out.stdout)
    assert set(data) == KEYS
    assert data["psi_girder"] == pytest.approx(1.4729, abs=1e-4)
    assert data["drum_stop_s"] is None


def test_simulate_braking_json_matches_the_package(capsys, table1):
    code, out, _ = run(capsys, "simulate", "braking", "--json", "--t-k", "2", "--speed", "0.2")
    assert code == 0
    data = json.loads(out)
    ref = solve(table1.varied(t_k=2, speed=0.2), "braking").summary
    assert data["drum_stop_s"] == pytest.approx(ref.drum_stop_s)
    assert data["psi_girder"] == pytest.approx(ref.psi_girder)
    assert data["parameters"]["t_k"] == 2.0


def test_set_overrides_after_slider_rules(capsys, table1):
    code, out, _ = run(capsys, "simulate", "lifting", "--json", "--T", "0.75", "--set", "F_din=500", "--set", "m3=5000")
    data = json.loads(out)
    assert data["parameters"]["F_din"] == 500.0 and data["parameters"]["m3_lifting"] == 5000.0
    assert data["parameters"]["T"] == 0.75


def test_readable_table(capsys):
    code, out, _ = run(capsys, "simulate", "braking")
    assert code == 0 and "drum stops at" in out and "mm" in out and "kN" in out


def test_params(capsys):
    code, out, _ = run(capsys, "params", "--json")
    data = json.loads(out)
    assert data["parameters"]["c1"] == 1.89e6 and data["derived"]["Q"] == pytest.approx(2452.5)
    code, out, _ = run(capsys, "params")
    assert "f_st" in out and "N/m" in out


@pytest.mark.parametrize("argv, expected", [
    (["simulate", "lifting", "--T", "-1"], "--T must be a finite number > 0 s, got -1.0 s"),
    (["simulate", "lifting", "--T", "nan"], "--T must be a finite number > 0 s"),
    (["simulate", "lifting", "--load", "0"], "--load must be a finite number > 0 kg, got 0.0 kg"),
    (["simulate", "lifting", "--rope-length", "abc"], "--rope-length must be a finite number > 0 m, got 'abc'"),
    (["simulate", "lifting", "--rope-length", "3"], "must be <= H = 2.0 m"),
    (["simulate", "lifting", "--speed", "inf"], "--speed must be a finite number > 0 m/s"),
    (["simulate", "lifting", "--dt", "0"], "--dt must be a finite number > 0 s"),
    (["simulate", "lifting", "--method", "euler"], "invalid choice: 'euler'"),
    (["simulate", "hoisting"], "invalid choice: 'hoisting'"),
    (["simulate", "lifting", "--set", "m9=1"], "unknown parameter 'm9'; valid: m3, m1"),
    (["simulate", "lifting", "--set", "m1"], "--set expects NAME=VALUE"),
    (["simulate", "lifting", "--set", "c1=stiff"], "--set c1 must be a finite number in SI (N/m), got 'stiff'"),
    (["simulate", "liftoff", "--variant", "paper"], "--variant paper does not apply to liftoff"),
    (["simulate", "braking", "--drive", "force"], "--drive applies only to liftoff, not to braking"),
    (["simulate", "lifting", "--set", "m2=-3"], "m2 (load mass) must be a finite number > 0 kg, got -3.0 kg"),
    (["simulate", "lifting", "--wat"], "unrecognized arguments: --wat"),
])
def test_bad_values_exit_2_with_one_line(capsys, argv, expected):
    with pytest.raises(SystemExit) as exc:
        code = main(argv)
        raise SystemExit(code)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert expected in err and err.count("\n") == 1


def test_csv_is_written_and_never_overwritten(capsys, tmp_path):
    path = tmp_path / "run.csv"
    assert main(["simulate", "lifting", "--csv", str(path), "--t-end", "0.5"]) == 0
    frame = pd.read_csv(path, index_col="t_s")
    assert len(frame) == 501 and "rope_force_N" in frame
    path.write_text("my notes")
    capsys.readouterr()
    assert main(["simulate", "lifting", "--csv", str(path)]) == 2
    assert "exists; refusing to overwrite" in capsys.readouterr().err
    assert path.read_text() == "my notes"
    assert main(["simulate", "lifting", "--csv", str(path), "--force", "--t-end", "0.5"]) == 0
    assert path.read_text() != "my notes"


def test_simulate_liftoff_has_the_same_keys_plus_liftoff_time(capsys):
    from crane.params.parameters import CraneParameters

    for drive in ("speed", "force"):
        code, out, _ = run(capsys, "simulate", "liftoff", "--json", "--drive", drive)
        data = json.loads(out)
        assert code == 0 and set(data) == KEYS | {"t_liftoff_s"}
        ref = solve(CraneParameters.from_table1(), "liftoff", liftoff={"drive": drive}).summary
        assert data["t_liftoff_s"] == pytest.approx(ref.t_liftoff_s)
        assert data["variant"] == "rope-loaded"


def test_standards_command(capsys):
    code, out, _ = run(capsys, "standards", "--speed", "0.14", "--json")
    data = json.loads(out)
    fem = [f for f in data["factors"] if f["code"] == "FEM 1.001" and f["class"] == "bridge"][0]
    assert code == 0 and fem["factor"] == pytest.approx(1.15)
    with pytest.raises(SystemExit) as exc:
        main(["standards", "--speed", "-1"])
    assert exc.value.code == 2
    assert "--speed must be a finite number between 0 and 5 m/s, got -1.0 m/s" in capsys.readouterr().err


def test_the_benchmark_finds_the_notebooks(tmp_path):
    """The notebook timing runs the repository's notebooks (00 to 09 at least), and says None, not 0 s, without them."""
    from crane.cli.bench import NOTEBOOKS, notebooks

    found = {p.name[:2] for p in NOTEBOOKS.glob("[0-9][0-9]_*.ipynb")}
    assert {f"{k:02d}" for k in range(11)} <= found
    assert notebooks(tmp_path) is None


# -- the girder as a beam ---------------------------------------------------------------------------
BEAM_KEYS = KEYS | {"girder", "modes", "trolley_a_over_L", "span_m", "q_mid_static_m", "q_mid_max_m", "psi_mid",
                    "moment_static_N_m", "moment_max_N_m", "psi_moment", "frequencies_hz", "beam"}


@pytest.mark.parametrize("case", ["lifting", "braking", "liftoff"])
def test_simulate_beam_json_has_the_three_mass_keys_and_the_beams(capsys, table1, case):
    from crane.physics.beam import BeamGirder

    code, out, err = run(capsys, "simulate", case, "--girder", "beam", "--modes", "3", "--trolley", "0.3", "--json")
    assert code == 0, err
    data = json.loads(out)
    assert set(data) == BEAM_KEYS | ({"t_liftoff_s"} if case == "liftoff" else set())
    assert data["modes"] == 3 and data["trolley_a_over_L"] == 0.3 and data["girder"] == "beam"
    g = BeamGirder.from_params(table1, modes=3, a_over_L=0.3)
    kwargs = {"liftoff": {"drive": "speed"}} if case == "liftoff" else {}
    ref = solve(table1, case, variant="rope-loaded" if case == "liftoff" else "paper", girder=g, dt=None, **kwargs)
    assert data["psi_moment"] == pytest.approx(ref.summary.psi_moment, rel=1e-12)
    assert data["beam"]["dt"] == pytest.approx(ref.t[1])
    assert len(data["frequencies_hz"]) >= 3 and all(f > 0 for f in data["frequencies_hz"])


def test_simulate_beam_set_and_steel_damping(capsys):
    code, out, err = run(capsys, "simulate", "lifting", "--girder", "beam", "--modes", "2", "--span", "10",
                         "--set", "EI=4e7", "--set", "mu=60", "--set", "trolley_mass=40", "--damping", "steel", "--json")
    assert code == 0, err
    beam = json.loads(out)["beam"]
    assert (beam["span"], beam["EI"], beam["mu"], beam["trolley_mass"]) == (10.0, 4e7, 60.0, 40.0)
    assert beam["zeta"] == pytest.approx(0.05 / (2 * 3.141592653589793))


@pytest.mark.parametrize("argv,message", [
    (["--girder", "beam", "--modes", "0"], "modes (number of beam modes N) must be between 1 and 64, got 0"),
    (["--girder", "beam", "--modes", "500"], "must be between 1 and 64, got 500"),
    (["--girder", "beam", "--trolley", "1.0"], "a_over_L (trolley position a/L) must be between 0.01 and 0.99"),
    (["--girder", "beam", "--trolley", "-0.2"], "a_over_L (trolley position a/L)"),
    (["--girder", "beam", "--span", "500"], "span (span of the girder L) must be between 1 and 100 m, got 500 m"),
    (["--girder", "beam", "--set", "EI=1e20"], "EI (bending stiffness of the girder EI) must be between"),
    (["--girder", "beam", "--set", "EI=5e6", "--set", "EI=6e6"], "--set EI is given twice"),
    (["--girder", "beam", "--damping", "steel", "--set", "zeta=0.1"], "give --damping or --set zeta"),
    (["--modes", "4"], "--modes applies only to --girder beam"),
    (["--set", "EI=5e6"], "--set EI applies only to --girder beam"),
])
def test_bad_beam_options_exit_2_with_one_line(capsys, argv, message):
    code, out, err = run(capsys, "simulate", "lifting", *argv)
    assert code == 2 and out == ""
    assert message in err and len(err.strip().splitlines()) == 1, err
