"""Every term of the glossary is defined before the notebooks use it, and every notebook links to it.

The glossary is ``docs/glossary.md``: one table row per term, with the notebook that defines it.
``TERMS`` below says, for each row, how the term is written in the notebooks (a regular expression)
and which sentence defines it (a snippet that occurs exactly once in that notebook's markdown).
Reading the notebooks 00 to 10 in order, cell by cell, a use of a term in a cell before the
defining cell is an error, unless

* the line of the use links to the defining notebook, to a later notebook or to the glossary (a plain
  forward link: the notebook map, "[notebook 05](05_drive_and_brake_forces.ipynb) derives it"), or
* it is in the learning objectives at the top of the defining notebook itself (they announce what
  the notebook will define).

The defining cell itself may use the term anywhere (a heading above the definition, say).
No notebook is executed: the markdown is read from the files.
"""
import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
GLOSSARY = ROOT / "docs" / "glossary.md"
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))

#: glossary term -> (how it is written in the notebooks, the defining snippet)
TERMS = {
    "acceleration time": (r"acceleration time|(?<![\\A-Za-z_{^])T(?![A-Za-z_^(])", "for the acceleration time $T$"),
    "load weight": (r"(?<![\\A-Za-z_{])Q(?![A-Za-z_])", "load's weight $Q$"),
    "drive force": (r"F_p\b|drive force", "$F_p = Q + F_{din}\\,(1 - t^2/T^2)$, eq. (5)"),
    "dynamic part of the drive force": (r"F_\{din\}", "$F_p = Q + F_{din}\\,(1 - t^2/T^2)$, eq. (5)"),
    "brake force": (r"F_k\b|brake force", "the brake holds with a constant force $F_k$"),
    "paper's stresses": (r"\\sigma_[uk]\b|σ<sub>[uk]</sub>|σ_[uk]", "$\\sigma_u = 80.64$ MPa at the start of lifting"),
    "dynamic coefficient": (r"\\vartheta|ϑ|dynamic coefficient", "**dynamic coefficient $\\vartheta = 1.15$**"),
    "girder deflection": (r"q_1(?![,s])|q_\{1,max\}|q1", "($q_1$ is the girder's deflection at midspan, §3)"),
    "static deflection": (r"q_\{1st\}", "the peak deflection\nover the static deflection under the load"),
    "dynamic factor (girder)": (r"\\psi(?!_)|ψ(?!_)|dynamic factor", "natural measure is the girder's **dynamic factor**"),
    "masses of the model": (r"(?<![A-Za-z])m_[123](?![0-9])|(?<![A-Za-z_])m[123]\b", "| $m_1$ | girder (and cabin) reduced"),
    "rope elongation, drum travel": (r"q_[23](?![0-9])|q[23]\b", "| $q_2$: rope elongation beyond its static stretch"),
    "static rope stretch": (r"f_\{st\}|f_st", "rope elongation beyond its static stretch $f_{st}$"),
    "stiffnesses": (r"c_1(?![0-9])|c_\{ue\}|c_ue|(?<![A-Za-z_])c1\b", "The girder is a spring $c_1$ with damper $b_1$"),
    "damping coefficients": (r"b_[12](?![0-9])|(?<![A-Za-z_])b[12]\b", "The girder is a spring $c_1$ with damper $b_1$"),
    "rope-loaded extension": (r"rope-loaded", "shows the other as the **rope-loaded extension**"),
    "lifting height": (r"lifting height|(?<![\\A-Za-z{_^])H(?![A-Za-z_^])", "With the lifting height $H$ (floor to girder)"),
    "rope length": (r"rope length|rope's length|(?<![\\A-Za-z{_^])l(?![A-Za-z_^'])", "the\ninitial rope length $l$"),
    "girder and trolley masses": (r"m_\{nk\}|m_\{kol\}", "with $m_{nk}$ the mass of the main girder"),
    "mass reduction factor": (r"reduction factor|\\kappa(?![ \\,]*\\?\\?pi d)", "A single mass $\\kappa\\,m_{nk}$ moving with the midspan"),
    "bending stiffness": (r"\bEI\b", "(bending stiffness $EI$: Young's modulus"),
    "girder identity": (r"girder identity", "leaves the **girder identity**"),
    "damping ratio": (r"damping ratio|\\zeta|ζ", "the **damping ratio** $\\zeta = b_1/(2\\sqrt{c_1 m_1})$"),
    "logarithmic decrement": (r"logarithmic decrement|\\delta(?![_a-z])|δ", "the logarithm of the ratio of two successive maxima"),
    "rope modulus × fill factor": (r"E_u\\?,?\\kappa|fill factor", "its metallic area is a fill factor $\\kappa$"),
    "mass matrix": (r"mass matrix", "$M\\ddot q + K q = 0$ with the mass matrix"),
    "rigid-body mode, rope mode, girder mode": (r"rigid-body mode|rope mode|girder mode", "- **the drum's rigid-body mode"),
    "mode shape": (r"mode shape", "A motion $q = \\varphi\\cos\\omega t$ needs"),
    "natural and damped angular frequency": (r"\\omega_[nd]", "$$\\omega_n = \\sqrt{c_1/m_1}, \\qquad"),
    "light-damping approximation": (r"light-damping", "the **light-damping\napproximation**"),
    "critical damping": (r"critical damping|of critical\b", "(critical, $\\zeta = 1$, is the least damping"),
    "typical steel range": (r"typical steel range|typical range", "This is **a typical range, given without a source**"),
    "reduced mass of the rope mode": (r"m_r(?![a-z])", "their **reduced mass** $m_r = m_2 m_3/(m_2 + m_3)$"),
    "rope damping ratio": (r"\\zeta_2|ζ2|ζ_2", "$$\\zeta_2 = \\frac{b_2}{2\\sqrt{c_{ue}\\,m_r}}"),
    "braking time, hoisting speed": (r"(?<![A-Za-z])t_k(?![a-z])|v_\{diz\}|hoisting speed|braking time",
                                     "size them for a hoisting speed $v$, an acceleration time $T$ and a braking time $t_k$"),
    "equivalent masses of the drive and the brake": (r"J_[dk]\b", "with the equivalent masses $J_d$ and $J_k$ of the rotating parts"),
    "slider rules": (r"slider rules?", "## 3. The slider rules"),
    "drum stop": (r"t_\{stop\}|drum stop(?!s)", "the drum stops when $(m_2+m_3)v = (F_k - m_2 g)\\,t_{stop}$"),
    "rope force, rope factor": (r"rope factor|\\psi_\{rope\}|ψ_rope", "**Rope force and factors.**"),
    "stress calibration": (r"calibrat", "workbook calibrates that proportion once"),
    "RK4": (r"RK4", "fourth-order Runge–Kutta method (RK4)"),
    "held phase": (r'"held"|held phase', 'The phases are called `"braking"` and `"held"`'),
    "lift-off, speed drive, force drive": (r"[Ll]ift-off|speed drive|force drive", "**Lift-off from the ground** (an extension"),
    "hoisting class": (r"HC[1-4]|hoisting class", "**hoisting class** HC1–HC4 is chosen by"),
    "hoist drive class, characteristic hoisting speed": (r"HD[1-5]|drive class|v_h\b", "**characteristic hoisting speed** $v_h$"),
    "hoist load factor": (r"\bHLF\b", "hoist load factor $HLF$"),
    "EN 13001-2's dynamic factor": (r"\\varphi_\{?2(?![0-9])|φ2|φ_2|\\beta_2|β2|β_2",
                                    "$\\varphi_2 = \\varphi_{2,min} + \\beta_2 v_h$, drive class HD1"),
    "readings A, B, C": (r"reading [ABC]\b", "The three readings below"),
    "mass per length": (r"\\mu(?![_a-z])|μ(?!m)|mass per length", "mass per length\n$\\mu$ (the girder with what rides along it)"),
    "modes of the beam, modal model": (r"modal model|\$N\$|\$N\s*=", "as a sum of the bare beam's\nown modes"),
    "modal mass, modal stiffness": (r"modal mass|modal stiffness|(?<![\\A-Za-z])[mk]_n(?![a-z])",
                                    "with the **modal mass** and **modal stiffness**"),
    "modal coordinates, mode values at the trolley": (r"\\eta_n|\\varphi_n", "\\varphi_n = \\sin\\frac{n\\pi a}{L}"),
    "trolley position": (r"(?<![A-Za-z])a/L", "The trolley stands at $x = a$ and carries the rope there"),
    "modal damping": (r"modal damping|(?<![A-Za-z])b_n(?![a-z])", "(modal damping)"),
    "deflection, midspan and moment factors": (r"\\psi_\{q1\}|\\psi_\{mid\}|\\psi_M|ψ_M|ψ_q1|psi_moment|moment factor",
                                               "$\\psi_{q1} = q_{1,max}/q_{1st}$, the deflection under the trolley"),
    "long span": (r"long span", "The second crane is a **long span**"),
    "quasi-static stiffness, mass factor at the trolley": (r"c\(a\)|\\kappa\(a\)|quasi-static stiffness",
                                                          "quasi-static stiffness under the load"),
    "crane file, preset": (r"crane file|preset", "A crane file is a small TOML file"),
}

LINK = re.compile(r"\]\(([^)]+)\)")


def glossary_rows():
    """(term, defining notebook key) of each row of the glossary's table."""
    rows = []
    for line in GLOSSARY.read_text(encoding="utf-8").splitlines():
        cols = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cols) == 5 and cols[0] not in ("term", "---"):
            target = LINK.search(cols[4])
            assert target, f"glossary row {cols[0]!r}: 'defined in' is not a link to a notebook"
            rows.append((cols[0], Path(target.group(1)).name[:2]))
    return rows


def markdown_cells():
    """(notebook key, cell index, text) of every markdown cell, in the notebooks' order."""
    out = []
    for path in NOTEBOOKS:
        nb = json.loads(path.read_text(encoding="utf-8"))
        for i, cell in enumerate(nb["cells"]):
            if cell["cell_type"] == "markdown":
                out.append((path.name[:2], i, "".join(cell["source"])))
    return out


def objectives_span(text):
    """(start, end) of the learning objectives in a notebook's first cell, or None."""
    m = re.search(r"\*\*Learning objectives\.\*\*.*?(?=\n\n(?!\d\.|\s)|\Z)", text, re.S)
    return (m.start(), m.end()) if m else None


def notebook_file(key):
    return next(p.name for p in NOTEBOOKS if p.name.startswith(key))


def early_uses(cells, pattern, snippet, key):
    """Uses of a term before the cell that defines it (``snippet`` in notebook ``key``), not excused.

    Returns (definition position, list of "notebook cell: line" of each early use)."""
    places = [(k, i) for k, i, text in cells if k == key and snippet in text]
    assert len(places) == 1, f"definition {snippet!r} found {len(places)} times in notebook {key}"
    defined = places[0]
    found = []
    for k, i, text in cells:
        later = [p.name for p in NOTEBOOKS if p.name[:2] > k]
        forward = [notebook_file(key), "glossary.md"] + later
        if (k, i) >= defined:
            break
        first = min(j for kk, j, _ in cells if kk == k)
        span = objectives_span(text) if (k == key and i == first) else None
        for m in re.finditer(pattern, text):
            if span and span[0] <= m.start() < span[1]:
                continue
            line = text[text.rfind("\n", 0, m.start()) + 1:]
            line = line.split("\n", 1)[0]
            if any(f in link for link in LINK.findall(line) for f in forward):
                continue
            found.append(f"{k} cell {i}: {line.strip()[:140]}")
    return defined, found


def test_the_glossary_and_the_terms_checked_agree():
    rows = glossary_rows()
    assert len(rows) >= 40, f"only {len(rows)} glossary rows"
    assert [t for t, _ in rows] == list(TERMS), "docs/glossary.md and TERMS list other terms or another order"


@pytest.mark.parametrize("term", list(TERMS))
def test_term_is_defined_before_use(term):
    key = dict(glossary_rows())[term]
    pattern, snippet = TERMS[term]
    _, early = early_uses(markdown_cells(), pattern, snippet, key)
    assert not early, f"{term!r} (defined in notebook {key}) is used before its definition:\n" + "\n".join(early)


def test_glossary_is_in_the_notebooks_order():
    """The rows follow the defining places, so the glossary reads like the workbook."""
    cells = markdown_cells()
    places = [early_uses(cells, TERMS[t][0], TERMS[t][1], k)[0] for t, k in glossary_rows()]
    assert places == sorted(places)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_every_notebook_links_to_the_glossary(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    first = "".join(nb["cells"][0]["source"])
    assert "](../docs/glossary.md)" in first, f"{path.name}: the first cell does not link to the glossary"


def test_a_use_before_the_definition_is_found():
    """The check is not vacuous: a term in a cell before its definition fails, a forward link does not."""
    cells = [("00", 0, "# 00\n\nSome text."), ("00", 1, "The ringing decrement here."),
             ("01", 0, "# 01\n\nThe **ringing decrement** is defined here.")]
    _, early = early_uses(cells, r"ringing decrement", "The **ringing decrement** is", "01")
    assert early == ["00 cell 1: The ringing decrement here."]
    linked = cells[:1] + [("00", 1, "The ringing decrement ([notebook 01](01_mass_reduction.ipynb)).")] + cells[2:]
    assert early_uses(linked, r"ringing decrement", "The **ringing decrement** is", "01")[1] == []
