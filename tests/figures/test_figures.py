"""The report figures of ``crane.figures.report`` and ``python -m crane figures``."""
import json
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from PIL import Image

from crane.figures import report as figures
from crane.cli.main import main
from crane.params.errors import CraneInputError
from crane.figures.report import report_figures, write_report_figures

BASE = ("fig5_lifting_q1", "fig6_braking_q1", "rope_force", "lifting_vs_braking")


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """All figures in all three formats, written once for the module."""
    out = tmp_path_factory.mktemp("figures") / "report"
    return out, write_report_figures(out, ["png", "pdf", "svg"], overwrite=False)


def test_files_appear_for_every_figure_and_format(written):
    out, paths = written
    names = [name for name, *_ in report_figures()]
    assert set(BASE) <= set(names)
    expected = {out / f"{name}.{fmt}" for name in names for fmt in ("png", "pdf", "svg")}
    assert set(paths) == expected
    assert set(out.iterdir()) == expected
    assert all(p.stat().st_size > 1000 for p in paths)


def test_schematics_are_included(written):
    _, paths = written
    stems = {p.stem for p in paths}
    assert {"fig1_bridge_crane", "fig2_lifting_model", "fig3_vertical_plan", "fig4_lowering_model"} <= stems



def _png_parameters(path):
    with Image.open(path) as image:
        return json.loads(image.info["Description"])


def test_png_metadata_carries_the_parameters(written, table1):
    out, _ = written
    meta = _png_parameters(out / "fig5_lifting_q1.png")
    assert meta["figure"] == "fig5_lifting_q1" and meta["cases"] == ["lifting"]
    assert meta["variant"] == "paper" and meta["method"] == "exact"
    for name, value in table1.as_dict().items():
        assert meta[name] == pytest.approx(value, rel=1e-15), name


def test_svg_and_pdf_metadata_carry_the_parameters(written, table1):
    out, _ = written
    tree = ET.parse(out / "fig6_braking_q1.svg")
    texts = [el.text for el in tree.iter() if el.tag.endswith("description") and el.text]
    meta = json.loads(texts[0])
    assert meta["figure"] == "fig6_braking_q1"
    assert meta["F_k"] == pytest.approx(table1.F_k) and meta["c_ue"] == pytest.approx(table1.c_ue)
    pdf = (out / "rope_force.pdf").read_bytes()
    assert b'"figure": "rope_force"' in pdf
    assert f'"c_ue": {table1.c_ue!r}'.encode() in pdf


def test_refuses_to_overwrite_before_writing_anything(tmp_path):
    out = tmp_path / "figs"
    out.mkdir()
    mine = out / "rope_force.png"
    mine.write_bytes(b"my own picture")
    with pytest.raises(CraneInputError, match="rope_force.png"):
        write_report_figures(out, ["png"], overwrite=False)
    assert list(out.iterdir()) == [mine]  # not one file written
    assert mine.read_bytes() == b"my own picture"


def test_overwrite_replaces_existing_files(tmp_path):
    out = tmp_path / "figs"
    out.mkdir()
    mine = out / "rope_force.png"
    mine.write_bytes(b"my own picture")
    paths = write_report_figures(out, ["png"], overwrite=True)
    assert mine in paths and mine.read_bytes().startswith(b"\x89PNG")
    assert {p.stem for p in paths} >= set(BASE)


@pytest.mark.parametrize("formats", [["jpg"], ["png", "tiff"], []])
def test_a_bad_format_lists_the_valid_ones(tmp_path, formats):
    out = tmp_path / "figs"
    with pytest.raises(CraneInputError) as info:
        write_report_figures(out, formats, overwrite=False)
    assert "png, pdf, svg" in str(info.value)
    assert not out.exists()


def test_formats_are_normalised():
    assert figures.check_formats(["PNG", ".svg", "png"]) == ["png", "svg"]


def test_out_must_not_be_a_file(tmp_path):
    target = tmp_path / "a_file"
    target.write_text("x")
    with pytest.raises(CraneInputError, match="is a file"):
        write_report_figures(target, ["png"])


def test_cli_exit_status(tmp_path, capsys):
    out = tmp_path / "cli"
    assert main(["figures", "--out", str(out), "--format", "png"]) == 0
    printed = capsys.readouterr().out.split()
    assert str(out / "fig5_lifting_q1.png") in printed
    before = (out / "fig5_lifting_q1.png").read_bytes()

    assert main(["figures", "--out", str(out), "--format", "png"]) == 2
    err = capsys.readouterr().err
    assert "exists" in err and "--force" in err and err.count("\n") == 1

    assert (out / "fig5_lifting_q1.png").read_bytes() == before  # untouched
    (out / "fig5_lifting_q1.png").write_bytes(b"old")
    assert main(["figures", "--out", str(out), "--format", "png", "--force"]) == 0
    assert (out / "fig5_lifting_q1.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"

    assert main(["figures", "--out", str(tmp_path / "other"), "--format", "png,jpg"]) == 2
    err = capsys.readouterr().err
    assert "'jpg'" in err and "png, pdf, svg" in err
    assert not (tmp_path / "other").exists()


def test_the_figures_plot_the_solution_of_their_case(table1):
    """Fig. 5 draws lifting's q1 [mm], Fig. 6 braking's, the rope figure S [kN]."""
    from matplotlib.figure import Figure

    from crane.numerics.solvers import solve

    lifting, braking = solve(table1, "lifting"), solve(table1, "braking")
    for draw, result in ((figures.draw_fig5_lifting_q1, lifting), (figures.draw_fig6_braking_q1, braking)):
        fig = Figure()
        draw(fig)
        line = fig.axes[0].get_lines()[0]
        assert np.allclose(line.get_xdata(), result.t)
        assert np.allclose(line.get_ydata(), result.x[0] * 1e3, rtol=1e-12)
    fig = Figure()
    figures.draw_rope_force(fig)
    for ax, result in zip(fig.axes, (lifting, braking)):
        assert np.allclose(ax.get_lines()[0].get_ydata(), result.rope_force * 1e-3, rtol=1e-12)
