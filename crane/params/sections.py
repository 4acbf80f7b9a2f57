r"""Girder cross-sections: rolled I-sections (IPE, HEA, HEB) and welded box girders.

The rolled sections are computed from their standard dimensions (``data/sections.csv``:
depth h, flange width b, web thickness t_w, flange thickness t_f, root radius r, in mm,
as in Euronorm 19-57 for IPE and Euronorm 53-62 for HEA/HEB), not copied from a
handbook; ``tests/analysis/test_crane_file.py`` checks the results against the handbook values
(A, I_y, W_y, mass per metre) of a few sizes. A welded box is computed from its plates.

Every value is SI inside (m, m², m⁴, m³, kg/m); :class:`Section` keeps the source
dimensions for display.
"""
import csv
from dataclasses import dataclass
import math
import re

from crane.params.errors import CraneInputError, DataFileError
from crane.params.table1 import DATA_DIR

#: The table of rolled sections shipped with the workbook.
SECTIONS_CSV = DATA_DIR / "sections.csv"
#: Density of structural steel [kg/m³] (the handbooks' mass per metre uses it).
STEEL_DENSITY = 7850.0
#: The rolled section families in the table.
FAMILIES = ("IPE", "HEA", "HEB")


@dataclass(frozen=True)
class Section:
    """A girder cross-section, bending about its strong axis y (vertical load).

    Attributes
    ----------
    name : str
        E.g. ``"HEB 500"`` or ``"box 900 x 320 x 6 x 14"``.
    kind : {"rolled", "box"}
    dimensions_mm : dict
        The dimensions it was computed from [mm].
    A : float
        Cross-sectional area [m²].
    I_y : float
        Second moment of area about the strong axis [m⁴].
    W_y : float
        Elastic section modulus I_y/(h/2) [m³].
    h : float
        Depth [m].
    """

    name: str
    kind: str
    dimensions_mm: dict
    A: float
    I_y: float
    W_y: float
    h: float

    def mass_per_length(self, density=STEEL_DENSITY):
        """Mass per metre ρA [kg/m] (ρ [kg/m³], default structural steel)."""
        return density * self.A


def rolled_properties(h, b, tw, tf, r):
    r"""Area and second moment of area of a rolled I-section with root fillets.

    Parameters
    ----------
    h, b, tw, tf, r : float
        Depth, flange width, web thickness, flange thickness and root radius [m].

    Returns
    -------
    (A, I_y) : tuple of float
        [m²], [m⁴].

    Notes
    -----
    Two flanges, the web between them and four root fillets (a square r × r less a
    quarter circle of radius r, each in a corner between web and flange):

    .. math::

        A = 2 b t_f + (h - 2t_f) t_w + (4 - \pi) r^2

        I_y = \frac{b h^3 - (b - t_w)(h - 2 t_f)^3}{12}
              + 4\left[I_f + A_f \left(\tfrac{h}{2} - t_f - \bar y\right)^2\right]

    with the fillet's area :math:`A_f = (1 - \pi/4) r^2`, its centroid
    :math:`\bar y = r (5/6 - \pi/4)/(1 - \pi/4) = 0.2234\,r` from the corner and its own
    second moment :math:`I_f = (1 - 5\pi/16) r^4 - A_f \bar y^2` (a square's
    :math:`r^4/3` less the quarter circle's, about the corner's axis). This is the
    geometry behind the handbook tables (e.g. the ArcelorMittal sales programme), which
    round the results.

    Examples
    --------
    >>> A, I = rolled_properties(0.300, 0.150, 0.0071, 0.0107, 0.015)   # IPE 300
    >>> round(A * 1e4, 2), round(I * 1e8)
    (53.81, 8356)
    """
    A_f = (1.0 - math.pi / 4.0) * r * r
    y_bar = r * (5.0 / 6.0 - math.pi / 4.0) / (1.0 - math.pi / 4.0)
    I_f = (1.0 - 5.0 * math.pi / 16.0) * r**4 - A_f * y_bar**2
    A = 2.0 * b * tf + (h - 2.0 * tf) * tw + 4.0 * A_f
    I_y = (b * h**3 - (b - tw) * (h - 2.0 * tf) ** 3) / 12.0 + 4.0 * (I_f + A_f * (h / 2.0 - tf - y_bar) ** 2)
    return A, I_y


def box_properties(height, width, web, flange):
    r"""Area and second moment of area of a welded box girder: two flanges, two webs.

    Parameters
    ----------
    height : float
        Overall depth h [m] (flange outside to flange outside).
    width : float
        Flange width b [m]; the webs stand under the flanges' edges.
    web, flange : float
        Web thickness t_w and flange thickness t_f [m].

    Returns
    -------
    (A, I_y) : tuple of float
        [m²], [m⁴].

    Notes
    -----
    .. math::

        A = 2 b t_f + 2 (h - 2 t_f) t_w, \qquad
        I_y = \frac{b h^3 - (b - 2 t_w)(h - 2 t_f)^3}{12}

    (the full rectangle less the hollow inside; welds and stiffeners neglected).

    Examples
    --------
    >>> A, I = box_properties(0.9, 0.32, 0.006, 0.014)
    >>> round(A * 1e4, 1), round(I * 1e8)
    (194.2, 242159)
    """
    inner_b, inner_h = width - 2.0 * web, height - 2.0 * flange
    A = 2.0 * width * flange + 2.0 * inner_h * web
    I_y = (width * height**3 - inner_b * inner_h**3) / 12.0
    return A, I_y


def _read_table(path=SECTIONS_CSV):
    """{(family, size): dimensions in mm} from the table; a malformed row is refused."""
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise DataFileError(f"{path}: cannot read the data file ({exc.strerror})") from None
    table = {}
    reader = csv.DictReader(text.splitlines())
    columns = ("family", "size", "h_mm", "b_mm", "tw_mm", "tf_mm", "r_mm")
    if tuple(reader.fieldnames or ()) != columns:
        raise DataFileError(f"{path}, line 1: columns must be {', '.join(columns)}")
    for line, row in enumerate(reader, start=2):
        try:
            dims = {k[:-3]: float(row[k]) for k in columns[2:]}
        except (TypeError, ValueError):
            raise DataFileError(f"{path}, line {line}: a dimension is not a number") from None
        if not all(math.isfinite(v) and v > 0 for v in dims.values()) or dims["h"] <= 2 * dims["tf"]:
            raise DataFileError(f"{path}, line {line}: dimensions must be > 0 mm with h > 2 tf")
        table[(row["family"].strip(), row["size"].strip())] = dims
    return table


_TABLE = None


def rolled_table():
    """Every rolled section of the table: {"HEB 500": dimensions in mm, ...} (read once)."""
    global _TABLE
    if _TABLE is None:
        _TABLE = {f"{family} {size}": dims for (family, size), dims in _read_table().items()}
    return dict(_TABLE)


def rolled_section(name):
    """The rolled section ``name`` (e.g. ``"HEB 500"``, ``"ipe300"``), computed from its dimensions.

    Raises
    ------
    CraneInputError
        A name that is not in the table; the message lists the families and their sizes.

    Examples
    --------
    >>> s = rolled_section("HEB 500")
    >>> round(s.A * 1e4, 1), round(s.I_y * 1e8, -1), round(s.W_y * 1e6), round(s.mass_per_length(), 1)
    (238.6, 107180.0, 4287, 187.3)
    """
    table = rolled_table()
    match = re.fullmatch(r"\s*([A-Za-z]+)\s*(\d+)\s*", str(name))
    key = f"{match.group(1).upper()} {match.group(2)}" if match else None
    if key not in table:
        sizes = "; ".join(f"{fam} " + ", ".join(k.split()[1] for k in table if k.startswith(fam + " "))
                          for fam in FAMILIES)
        raise CraneInputError(f"girder.profile: unknown rolled section {name!r}; the table has {sizes}")
    d = {k: v * 1e-3 for k, v in table[key].items()}
    A, I_y = rolled_properties(d["h"], d["b"], d["tw"], d["tf"], d["r"])
    return Section(key, "rolled", dict(table[key]), A, I_y, I_y / (d["h"] / 2.0), d["h"])


def box_section(height_mm, width_mm, web_mm, flange_mm):
    """A welded box girder from its plates [mm] (:func:`box_properties`).

    Raises
    ------
    CraneInputError
        Plates that do not make a box: a web or flange thicker than half the width or
        depth allows (no hollow inside).
    """
    h, b, tw, tf = (float(v) * 1e-3 for v in (height_mm, width_mm, web_mm, flange_mm))
    if 2 * tw >= b:
        raise CraneInputError(f"girder.box.web_mm must be below half of width_mm = {width_mm:g} mm "
                              f"(two webs inside the flange width), got {web_mm:g} mm")
    if 2 * tf >= h:
        raise CraneInputError(f"girder.box.flange_mm must be below half of height_mm = {height_mm:g} mm, "
                              f"got {flange_mm:g} mm")
    A, I_y = box_properties(h, b, tw, tf)
    name = f"box {height_mm:g} x {width_mm:g} x {web_mm:g} x {flange_mm:g}"
    dims = {"height": float(height_mm), "width": float(width_mm), "web": float(web_mm), "flange": float(flange_mm)}
    return Section(name, "box", dims, A, I_y, I_y / (h / 2.0), h)


#: Handbook values of a few sizes (ArcelorMittal, "Sales programme: Structural shapes and merchant bars",
#: as commonly printed; rounded there): name -> (A [cm²], I_y [cm⁴], W_el,y [cm³], G [kg/m]).
HANDBOOK = {
    "IPE 200": (28.48, 1943.0, 194.3, 22.4),
    "IPE 300": (53.81, 8356.0, 557.1, 42.2),
    "IPE 500": (115.5, 48200.0, 1928.0, 90.7),
    "HEA 300": (112.5, 18260.0, 1260.0, 88.3),
    "HEA 1000": (346.8, 553800.0, 11190.0, 272.0),
    "HEB 300": (149.1, 25170.0, 1678.0, 117.0),
    "HEB 500": (238.6, 107200.0, 4287.0, 187.3),
}


def handbook_check():
    """The table's computed A, I_y, W_y and mass per metre beside :data:`HANDBOOK`, with the errors.

    Returns
    -------
    list of dict
        One per size: ``section``, and for each of ``A_cm2``, ``Iy_cm4``, ``Wy_cm3``, ``G_kg_m``
        the computed value, the handbook's (``..._handbook``) and the relative error (``..._err``).
    """
    rows = []
    for name, book in HANDBOOK.items():
        s = rolled_section(name)
        ours = (s.A * 1e4, s.I_y * 1e8, s.W_y * 1e6, s.mass_per_length())
        row = {"section": name}
        for key, mine, theirs in zip(("A_cm2", "Iy_cm4", "Wy_cm3", "G_kg_m"), ours, book):
            row[key], row[key + "_handbook"], row[key + "_err"] = mine, theirs, mine / theirs - 1.0
        rows.append(row)
    return rows
