"""The "Try this" questions of the notebooks, their hidden answers, and what a student sees above them.

Used by ``tests/notebooks/test_try_this.py`` (the markdown) and ``tests/notebooks/test_notebooks.py``
(the printed outputs of an executed notebook). A question is a numbered item of the markdown cell with the heading
"## Try this", followed by its answer in ``<details>`` … ``</details>``.

An answer must not be visible before its question: no number of the answer (of the model's kind,
see ``tests/notebooks/test_notebook_claims.py``) that the question does not itself give may appear in the
markdown above the question (hidden answers left out) or in the printed outputs of the code cells
above it, unless ``REPEATS`` lists it for that question with the reason (the value the question
starts from, a reference the answer compares with). Table 1's and the paper's values and the
inputs the registry lists as plain values may always be repeated.
"""
import json
import re
from pathlib import Path

import notebook_claims as registry
from text_numbers import number_tokens

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = {p.name[:2]: p for p in sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))}
DETAILS = re.compile(r"<details>.*?</details>", re.S)
ITEM = re.compile(r"^ {0,3}(\d+)\.\s", re.M)

#: notebook -> question -> {number as printed (with its unit, no spaces): why it may be repeated}
REPEATS = {
    "00": {2: {"47.5N": "§4's arithmetic, which the question asks the student to weigh"}},
    "01": {1: {"0.50": "Table 1's ζ, the starting point"}, 2: {"0.50": "Table 1's ζ, kept by the rule"},
           3: {"152.13kg": "the explorer's default split, the starting point"}},
    "02": {1: {"8.19Hz": "Table 1's rope mode, printed in §4: the answer says it does not move"},
           4: {"2343.75cm⁴": "the inferred I printed in §1, which the answer recalls"},
           2: {"0Hz": "the rigid-body mode, which no slider moves", "25.27Hz": "Table 1's girder mode, the reference"},
           },
    "03": {1: {"16%": "§1's error at Table 1's ζ, the comparison", "0.5": "Table 1's ζ"},
           3: {"3.67": "§1's decrement of Table 1's girder, the input of the second half",
               "0.126": "§2's example prints this girder's δ; the question asks for the periods"},
           },
    "04": {3: {"1.473": "Table 1's ψ, the starting point"}},
    "05": {2: {"5.83": "Table 1's stop time printed by §4's table; the question asks how it scales"},
           3: {"5.83": "Table 1's ratio t_stop/t_k, recalled"},
           6: {"553.6kg": "§3's mass eq. (9) stops: the answer shows it is the braking mass needed"}},
    "06": {1: {"0.023s": "the peak time of §1, which the answer shows does not move", "1.16": "§1's overshoot factor"},
           3: {"1.473": "Table 1's ψ, the comparison",
               "1.04": "the paper's rope factor printed by the summary (1.038) rounds alike; the girder's 1.04 is new"},
           6: {"2.785": "the real-axis bound of the section, which the question tests", "1.911mm": "Table 1's peak"}},
    "07": {1: {"5.83": "the ratio t_stop/t_k of §1, which the answer confirms"},
           2: {"0.49m": "§2's room under the load, the starting point"},
           3: {"1.911mm": "the lifting peak, the comparison"},
           4: {"0.49m": "§2's room under the load", "5.83s": "Table 1's drum stop"},
           5: {"1.6m": "§2's first rope length below the floor, which the answer recalls",
               "5.835s": "Table 1's drum stop printed above: the answer says it does not move",
               "1.004": "the paper's rope factor printed by the summary (1.0040) rounds alike; the rope-loaded ψ is new"},
           7: {"1.333": "the paper's ratio", "1.421": "the model's ratio", "12.6MPa": "the σ₀ the question asks about",
               "35.6MPa": "the k the question asks about"}},
    "08": {2: {"5.22mm": "Table 1's deflection, an input of the formula", "4.42s/m": "the slope table the question asks to use",
               "3.6s/m": "the slope table", "0.53s/m": "the slope table", "0.15m": "HC4's limit of §2"},
           3: {"0.4196m/s": "§2's slack-rope limit, which the answer recalls; the question asks why",
               "0.42m/s": "§2's slack-rope limit, recalled", "0.654m/s": "§2's jerk limit, recalled"},
           4: {"1.150": "the target 1.15 itself, which §5's table prints"},
           5: {"1.037": "braking at Table 1", "1.473": "lifting at Table 1, the comparison"},
           6: {"0.654m/s": "§2's jerk limit at Table 1's rope, the comparison"},
           7: {"1.115": "§4's implied factor; the question asks for the synthesis, which only the answer gives",
               "1.271": "§1's force-drive factor", "1.295": "§5's HC4 value", "1.473": "Table 1's ψ",
               "1.506": "§1's speed-drive factor"},
           8: {"1.10": "EN's coefficients of §2, inputs of the question", "0.34": "EN's coefficients of §2",
               "0.3": "EN's class limits of §2", "0.8m": "EN's class limits of §2", "1.148": "§5's table",
               "5.22mm": "Table 1's deflection of §5"}},
    "09": {1: {"1.194": "one mode's ψ_M, stated above: the answer says a second mode keeps it",
               "1.321": "printed by the convergence table above; the question asks why the second mode changes nothing"},
           2: {"1.473": "ψ_q1 at midspan, stated above: the answer says it stays"},
           4: {"25.27Hz": "Table 1's girder frequency, the starting point",
               "1.469": "the long-span study above: the question asks to predict from it",
               "1.470": "the long-span study above: the question asks to predict from it"}},
    "10": {1: {"1.262": "§2's process crane's rope factor at 0.2 m/s, another crane: the workshop crane's girder "
                        "factor at HD1 happens to round alike"},
           2: {"32.6mm": "the workshop crane's deflection stated in §1, the starting point of the question"}},
}


def free_values(key):
    """Printed values that may appear anywhere: Table 1, the paper, and the registry's plain inputs."""
    plain = {v for v in registry.INPUTS[key] if isinstance(v, str)}
    values = {re.sub(r"\s", "", v) for v in registry.TABLE1_AND_PAPER | plain}
    values |= {re.sub(r"\s", "", n) for v in registry.TABLE1_AND_PAPER for _, _, n, _ in number_tokens(v)}
    return values | {"2452.5"}   # Q = m2 g, Table 1's Q as the workbook uses it


def cells(key):
    return json.loads(NOTEBOOKS[key].read_text(encoding="utf-8"))["cells"]


def questions(key, nb_cells=None):
    """(cell index, question number, question text, answer text, markdown visible above the question)."""
    nb_cells = cells(key) if nb_cells is None else nb_cells
    out, above = [], []
    for i, cell in enumerate(nb_cells):
        if cell["cell_type"] != "markdown":
            continue
        text = "".join(cell["source"])
        if "## Try this" not in text:
            above.append(DETAILS.sub("", text))
            continue
        head, block = text.split("## Try this", 1)
        block = re.split(r"\n## ", block, maxsplit=1)[0]
        above.append(DETAILS.sub("", head))
        starts = [m for m in ITEM.finditer(block)]
        for n, m in enumerate(starts):
            end = starts[n + 1].start() if n + 1 < len(starts) else len(block)
            item = block[m.start():end]
            question, _, rest = item.partition("<details>")
            answer = rest.split("</details>")[0]
            shown = "\n".join(above) + "\n" + DETAILS.sub("", block[:m.start()])
            out.append((i, int(m.group(1)), question, answer, shown))
        break
    return out


def answer_values(key, question, answer):
    """The answer's numbers (as printed, with unit, no spaces) that the question does not give."""
    given = {n for _, _, n, _ in number_tokens(question)}
    found = {re.sub(r"\s", "", n + u) for _, _, n, u in number_tokens(answer) if n not in given}
    return found - free_values(key)


def visible_in_markdown(key):
    """question -> sorted answer values that the markdown above shows and REPEATS does not excuse."""
    out = {}
    for _, k, question, answer, shown in questions(key):
        shown_values = {re.sub(r"\s", "", n + u) for _, _, n, u in number_tokens(shown)}
        hit = answer_values(key, question, answer) & shown_values
        hit -= set(REPEATS.get(key, {}).get(k, {}))
        if hit:
            out[k] = sorted(hit)
    return out


OUTPUT_NUMBER = re.compile(r"(?<![\w.])-?\d+\.\d+")


def output_text(cell):
    """The text a code cell printed or displayed (streams, text/plain, HTML without its tags)."""
    parts = []
    for out in cell.get("outputs", []):
        if out.get("output_type") == "stream":
            parts.append("".join(out.get("text", "")))
        data = out.get("data", {})
        if "text/html" in data:
            parts.append(re.sub(r"<[^>]+>", " ", "".join(data["text/html"])))
        elif "text/plain" in data:
            parts.append("".join(data["text/plain"]))
    return "\n".join(parts)


def printed_matches(value, printed_numbers):
    """Does an answer's value (e.g. "1.345mm") appear, rounded as the answer prints it, among printed numbers?"""
    number = re.match(r"-?\d+(?:\.\d+)?", value.replace("\\,", ""))
    if not number or "." not in number.group(0):
        return False
    digits = number.group(0)
    d = len(digits.split(".")[1])
    if len(digits.replace(".", "").lstrip("0-")) < 3:   # too short to tell a copy from a coincidence
        return False
    target = float(digits)
    return any(len(p.split(".")[1]) >= d and abs(round(float(p), d) - target) < 0.5 * 10 ** -d * 1e-6 + 1e-12
               for p in printed_numbers)


def visible_in_outputs(key, executed_cells):
    """question -> answer values that the outputs of the code cells above it print, not excused by REPEATS."""
    out = {}
    for i, k, question, answer, _ in questions(key, executed_cells):
        printed = [p for c in executed_cells[:i] if c["cell_type"] == "code"
                   for p in OUTPUT_NUMBER.findall(output_text(c))]
        hit = {v for v in answer_values(key, question, answer) if printed_matches(v, printed)}
        hit -= set(REPEATS.get(key, {}).get(k, {}))
        if hit:
            out[k] = sorted(hit)
    return out
