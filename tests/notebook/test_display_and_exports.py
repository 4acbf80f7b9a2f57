"""What a student meets around a run: the summary as a table, the export bar, the CSV header."""
import math
import os
from pathlib import Path
import re

import matplotlib.pyplot as plt
import pytest

from crane.figures.exports import HEADER_DIGITS, export_figure, header_line, header_value, read_header
from crane.params.parameters import FIELDS
from crane.numerics.results import BEAM_FIELDS, SUMMARY_DISPLAY, Summary
from crane.numerics.solvers import solve
from crane.notebook.widgets import ExportBar


# -- Summary: a table in a notebook, aligned text elsewhere -----------------------------

def test_summary_html_table_has_every_field_with_engineering_units(table1):
    s = solve(table1, "braking").summary
    html = s._repr_html_()
    rows = re.findall(r"<tr><td[^>]*>(.*?)</td><td[^>]*>(.*?)</td><td[^>]*><code>(.*?)</code></td></tr>", html)
    assert [r[2] for r in rows] == list(s.as_dict()), rows  # every field once, in order
    shown = {field: value for _, value, field in rows}
    assert shown["q1_max_m"] == f"{s.q1_max_m * 1e3:.4f} mm" == "1.3452 mm"
    assert shown["rope_force_max_N"] == f"{s.rope_force_max_N * 1e-3:.4f} kN"
    assert shown["drum_stop_s"] == "5.835 s"
    assert shown["psi_girder"] == "1.0367"  # dimensionless: no unit
    assert shown["t_liftoff_s"] == "–"     # not a lift-off run
    assert shown["load_height_min_m"] == f"{s.load_height_min_m * 1e3:.1f} mm"
    assert shown["case"] == "braking"
    assert {r[0] for r in rows} == {v[0].replace("&", "&amp;") for k, v in SUMMARY_DISPLAY.items()
                                    if k not in BEAM_FIELDS}
    assert html.startswith("<table") and html.endswith("</table>")


def test_summary_text_is_aligned_and_as_dict_unchanged(table1):
    s = solve(table1, "lifting").summary
    lines = str(s).splitlines()
    assert lines[0] == "Summary" and lines[1].split() == ["quantity", "value", "field"]
    assert len(lines) == 2 + len(s.as_dict())
    assert len({line.rfind("  ") for line in lines[1:]}) == 1  # the field column is aligned
    assert any(line.endswith("  q1_max_m") and "1.9113 mm" in line for line in lines)
    printed = []

    class Printer:
        def text(self, t):
            printed.append(t)

    s._repr_pretty_(Printer(), False)
    assert printed == [str(s)]
    d = s.as_dict()
    assert isinstance(d, dict) and d["q1_max_m"] == s.q1_max_m
    assert set(d) == set(Summary.__dataclass_fields__) - set(BEAM_FIELDS)   # a beam's fields only on a beam
    assert repr(s).startswith("Summary(case='lifting'")  # repr stays the dataclass's


def test_summary_marks_a_load_below_the_ground(table1):
    s = solve(table1.varied(t_k=2.0), "braking").summary
    assert s.load_height_min_m < 0
    assert "mm (below the ground)" in s._repr_html_()


# -- CSV header: units, and numbers without float noise -------------------------------

def test_header_values_are_short_and_round_trip():
    assert header_value(300.00000000000006) == "300.0"
    assert header_value(0.1 + 0.2) == "0.3"
    assert header_value(2530) == "2530" and header_value("paper") == "'paper'" and header_value(None) == "None"
    assert header_value(True) == "True"
    for v in (1004.6666666666666, 1.0000000000004999, 9.999999999999e-7, 2.1e11, -3.5e-12, 1 / 3):
        assert abs(float(header_value(v)) - v) <= 5e-13 * abs(v), v
    assert header_value(math.inf) == "inf" and header_value(float("nan")) == "nan"
    assert HEADER_DIGITS == 13
    assert header_line("m2", 300.00000000000006) == "# m2 = 300.0 kg"
    assert header_line("variant", "paper") == "# variant = 'paper'"
    assert header_line("x0", 0.001297619047619) == "# x0 = 0.001297619047619 m"  # an explorer's extra
    with pytest.raises(ValueError, match="rule = 0.7 has no unit"):
        header_line("rule", 0.7)  # a number without a known unit is never written bare
    assert header_line("zeta", 0.7) == "# zeta = 0.7 -" and header_line("EI", 5e6) == "# EI = 5000000.0 N m^2"  # a beam's


def test_csv_header_of_a_table1_export_with_a_300_kg_load(table1, tmp_path):
    p = table1.varied(load=300)
    run = solve(p, "lifting")
    fig = plt.figure()
    # as the explorers do: the SI set, a little float noise on m2, and the variant
    params = {**p.as_dict(), "m2": 300.00000000000006, "variant": "paper"}
    (path,) = export_figure(fig, tmp_path, "lifting_load300kg", params, formats=(), frame=run.frame)
    text = path.read_text(encoding="utf-8")
    assert "# m2 = 300.0 kg\n" in text and "300.00000000000006" not in text
    assert "# c_ue = 625000.0 N/m\n" in text and "# b1 = 12000.0 N s/m\n" in text and "# g = 9.81 m/s^2\n" in text
    head = read_header(path)
    assert list(head) == list(params)
    for name, value in p.as_dict().items():
        back, unit = head[name]
        assert unit == FIELDS[name][1], name
        assert abs(back - value) <= 1e-12 * abs(value), (name, back, value)
    assert head["variant"] == ("paper", "")
    import pandas as pd

    frame = pd.read_csv(path, comment="#", index_col="t_s")
    assert len(frame) == len(run.t) and frame["q1_m"].iloc[-1] == pytest.approx(run.x[0, -1], rel=1e-15)


# -- export bar: the real folder in the status line, the button unchanged ----------------

def _bar(table1, folder):
    run = solve(table1, "lifting")
    fig = plt.figure()
    return ExportBar(fig, lambda: ("lifting", {"T": (1.5, "s")}, table1.as_dict(), run.frame), folder=folder)


def test_export_bar_status_names_the_absolute_folder(table1, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "notebooks").mkdir()
    monkeypatch.chdir(tmp_path / "notebooks")  # as a notebook runs: relative "exports" lands here
    bar = _bar(table1, "exports")
    label, icon = bar.button.description, bar.button.icon
    bar.button.click()  # as a student clicks
    written = bar.last_written
    assert sorted(p.suffix for p in written) == [".csv", ".pdf", ".png", ".svg"]
    real = (tmp_path / "notebooks" / "exports").resolve()
    assert all(p.resolve().parent == real for p in written)
    assert f"<code>{real}{os.sep}</code>" in bar.status.value
    assert all(p.name in bar.status.value for p in written)
    assert (bar.button.description, bar.button.icon) == (label, icon) == ("Export PNG, PDF, SVG, CSV", "download")
    bar.button.click()  # a second export: new names, label still the same
    assert all(p.stem.endswith("-2") for p in bar.last_written)
    assert bar.button.description == label and bar.button.icon == icon


def test_export_bar_shows_a_failed_export(table1, tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    bar = _bar(table1, blocker / "exports")  # cannot be made under a file
    bar.button.click()
    assert "export failed" in bar.status.value and bar.last_written == []
    assert bar.button.description == "Export PNG, PDF, SVG, CSV"
    assert ExportBar.status_text([]) == "nothing written"
    assert Path(tmp_path / "a_file").read_text() == "not a folder"
