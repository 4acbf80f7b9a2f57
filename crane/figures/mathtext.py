"""Matplotlib's mathtext as runs of plain text with flags, for a browser to draw.

The live figures send their text to the browser (:mod:`crane.figures.scene`,
``crane/notebook/figure_view.js``), which has no TeX: :func:`text_runs` turns a
Matplotlib string, with mathtext between dollars (``"$q_1$ [mm]"``,
``r"$\\dot q_3$"``, ``r"$\\mathdefault{10^{-2}}$"``), into lines of runs
``[text, flags]``: Greek letters and symbols as their Unicode characters,
letters in italic, subscripts and superscripts as flags, accents as spacing
characters drawn over the glyph before them. The subset the workbook's labels
use, not all of mathtext: an unknown command is shown by its name, upright.

flags (bits, read by ``figure_view.js``): :data:`ITALIC` 1, :data:`SUB` 2,
:data:`SUP` 4, :data:`BOLD` 8, :data:`ACCENT` 16.
"""
import re

_GREEK = {name: chr(code) for name, code in (
    ("alpha", 0x3B1), ("beta", 0x3B2), ("gamma", 0x3B3), ("delta", 0x3B4), ("epsilon", 0x3B5),
    ("varepsilon", 0x3B5), ("zeta", 0x3B6), ("eta", 0x3B7), ("theta", 0x3B8), ("vartheta", 0x3D1),
    ("iota", 0x3B9), ("kappa", 0x3BA), ("lambda", 0x3BB), ("mu", 0x3BC), ("nu", 0x3BD), ("xi", 0x3BE),
    ("pi", 0x3C0), ("rho", 0x3C1), ("sigma", 0x3C3), ("tau", 0x3C4), ("upsilon", 0x3C5), ("phi", 0x3C6),
    ("varphi", 0x3C6), ("chi", 0x3C7), ("psi", 0x3C8), ("omega", 0x3C9), ("Gamma", 0x393),
    ("Delta", 0x394), ("Theta", 0x398), ("Lambda", 0x39B), ("Xi", 0x39E), ("Pi", 0x3A0),
    ("Sigma", 0x3A3), ("Phi", 0x3A6), ("Psi", 0x3A8), ("Omega", 0x3A9))}
_SYMBOLS = {
    "cdot": "\u00b7", "times": "\u00d7", "approx": "\u2248", "leq": "\u2264", "le": "\u2264",
    "geq": "\u2265", "ge": "\u2265", "neq": "\u2260", "ne": "\u2260", "pm": "\u00b1", "infty": "\u221e",
    "propto": "\u221d", "partial": "\u2202", "rightarrow": "\u2192", "to": "\u2192", "leftarrow": "\u2190",
    "sim": "~", "ell": "\u2113", "circ": "\u00b0", "degree": "\u00b0", "%": "%", "$": "$", "_": "_",
    "#": "#", "&": "&", "{": "{", "}": "}", "minus": "\u2212", "ldots": "\u2026", "dots": "\u2026",
    "sqrt": "\u221a", "Vert": "\u2016", "|": "\u2016", "vert": "|", "langle": "\u27e8", "rangle": "\u27e9",
    "sum": "\u2211", "int": "\u222b", "nabla": "\u2207", "prime": "\u2032", "star": "*", "ast": "*",
    "equiv": "\u2261", "ll": "\u226a", "gg": "\u226b", "uparrow": "\u2191", "downarrow": "\u2193",
    ",": "\u2009", ":": "\u2005", ";": "\u2005", "!": "", " ": " ", "quad": "\u2003", "qquad": "\u2003\u2003",
    "left": "", "right": "", "displaystyle": "", "limits": "",
}
# accents as spacing characters, drawn by the browser centred over the glyph before them
_RELATIONS = {"approx", "leq", "le", "geq", "ge", "neq", "ne", "equiv", "propto", "sim", "times", "cdot", "pm",
              "rightarrow", "to", "leftarrow", "ll", "gg"}
_ACCENTS = {"dot": "\u02d9", "ddot": "\u00a8", "bar": "\u00af", "overline": "\u00af", "hat": "\u02c6",
            "tilde": "\u02dc", "vec": "\u2192", "widehat": "\u02c6", "widetilde": "\u02dc"}
_UPRIGHT = {"mathrm", "mathdefault", "rm", "text", "textrm", "mathregular", "operatorname", "mathbf",
            "textbf", "mathsf"}
_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|[{}_^]|[^\\{}_^]")
ITALIC, SUB, SUP, BOLD, ACCENT = 1, 2, 4, 8, 16


def _math_runs(src):
    """Mathtext (without the dollars) as runs of (text, flags)."""
    tokens = _TOKEN.findall(src)
    pos = 0

    def atom(flags, first=False):
        nonlocal pos
        while pos < len(tokens) and tokens[pos] == " ":
            pos += 1  # mathtext ignores spaces
        if pos >= len(tokens):
            return []
        tok = tokens[pos]
        pos += 1
        if tok == "{":
            return group(flags)
        if tok == "}":
            return []
        if tok.startswith("\\"):
            name = tok[1:]
            if name in _GREEK:
                return [(_GREEK[name], flags)]
            if name in _RELATIONS:
                return [(f"\u2005{_SYMBOLS[name]}\u2005", flags & ~ITALIC)]
            if name in _SYMBOLS:
                return [(_SYMBOLS[name], flags & ~ITALIC)] if _SYMBOLS[name] else []
            if name in _ACCENTS:
                inner = atom(flags)
                if inner:
                    inner.append((_ACCENTS[name], (inner[-1][1] & ~ITALIC) | ACCENT))
                return inner
            if name in _UPRIGHT:
                extra = BOLD if name in ("mathbf", "textbf") else 0
                return atom((flags & ~ITALIC) | extra)
            if name == "frac":
                top, bottom = atom(flags), atom(flags)
                return [*top, ("/", flags & ~ITALIC), *bottom]
            return [(name, flags & ~ITALIC)]
        if tok in "=<>" or (tok in "+-" and not first and not flags & (SUB | SUP)):
            # relations and binary operators stand apart, as mathtext spaces them
            return [(f"\u2005{tok.replace('-', chr(0x2212))}\u2005", flags & ~ITALIC)]
        if tok == "-":
            return [("\u2212", flags & ~ITALIC)]
        italic = ITALIC if tok.isalpha() and flags & ITALIC else 0
        return [(tok, (flags & ~ITALIC) | italic)]

    def group(flags):
        nonlocal pos
        out = []
        while pos < len(tokens) and tokens[pos] != "}":
            out.extend(script(flags, first=not out))
        pos += 1  # the closing brace
        return out

    def script(flags, first=False):
        nonlocal pos
        tok = tokens[pos]
        if tok in ("_", "^"):
            pos += 1
            level = (SUB if tok == "_" else SUP)
            return [(text, (f & ~(SUB | SUP)) | level) for text, f in atom(flags | level, first=True)]
        return atom(flags, first=first)

    runs = []
    while pos < len(tokens):
        if tokens[pos] == "}":
            pos += 1
            continue
        runs.extend(script(ITALIC, first=not runs))
    return runs


def text_runs(s):
    """Lines of runs ``[[text, flags], ...]`` of a matplotlib string (mathtext between dollars).

    flags: 1 italic, 2 subscript, 4 superscript, 8 bold, 16 an accent over the glyph before it. Examples: ``"$q_1$ [mm]"`` gives
    ``[[["q", 1], ["1", 2], [" [mm]", 0]]]``; ``"$\\mathdefault{10^{-2}}$"`` gives 10, −2 raised.
    """
    lines = []
    for line in str(s).split("\n"):
        runs, math = [], False
        for k, part in enumerate(re.split(r"(?<!\\)\$", line)):
            if k % 2:
                runs.extend(_math_runs(part))
            elif part:
                runs.append((part.replace(r"\$", "$"), 0))
        merged = []
        for text, flags in runs:
            if merged and merged[-1][1] == flags:
                merged[-1][0] += text
            else:
                merged.append([text, flags])
        lines.append(merged)
    return lines
