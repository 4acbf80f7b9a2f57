"""What counts as a number of the model's kind in the notebooks' text: the scanner that
``tests/notebooks/test_notebook_claims.py`` (every such number is a claim or an input) and
``tests/try_this.py`` (no answer shown above its question) read the markdown with."""
import re

# -- what counts as a number of the model's kind --------------------------------------------
#: A number: digits, optionally grouped by thousands (thin space, LaTeX \, or a space), optionally
#: with decimals. Not part of a word or a name (HC4, EN 13001-2's "2" is whole and has no unit),
#: not an exponent (10^{-15}) and not followed by more digits (file names, versions).
NUMBER = re.compile(r"(?<![\w.^/{])(?<!\^\{-)(?<!\^\{−)"
                    r"(\d{1,3}(?:(?:\\,|[\u2009\u202f ])\d{3})+(?!\d)|\d+)(\.\d+)?(?![\w.]*\d)(?!\.\d)")
UNITS = (r"(?:mm|cm⁴|cm\^4|cm|kNs/cm|kN\s?s/cm|kN/cm|kN|N\s?s/m|N\s?s|N/m|N|Hz|rad/s|ms|m/s²|m/s|"
         r"MPa/mm|MPa|GPa|kg|s/m|min/m|s|m|%|μm)")
#: What may stand between a number and its unit in Markdown/LaTeX: spaces, $, \ , \,, \mathrm{, \text{, }.
GAP = r"(?:\$|\\[ ,;]|\\mathrm\{|\\text\{|\}|\s|~)*"
UNIT_AFTER = re.compile(GAP + "(" + UNITS + r")(?![A-Za-z])")


def number_tokens(text):
    """(start, end, number, unit) of each number of the model's kind in ``text``."""
    for m in NUMBER.finditer(text):
        unit = UNIT_AFTER.match(text, m.end())
        if m.group(2) or unit:
            yield m.start(), m.end(), m.group(0), (re.sub(r"\s", "", unit.group(1)) if unit else "")
