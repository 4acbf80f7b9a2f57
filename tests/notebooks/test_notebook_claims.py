"""The notebooks' text says what the package computes: every quoted number is checked.

The registry is ``tests/notebook_claims.py``. For each notebook, every number of the model's kind
in a markdown cell (a decimal number, or a whole number with a unit: mm, kN, Hz, s, MPa, %, ...)
must be either

* a **claim**: a snippet of the cell's text holding the number as printed, and a function that
  recomputes it with the package (or by hand from the inputs); it must agree to the printed digits
  (half a unit of the last digit), or satisfy the stated inequality; or
* an **input**: a value the model is given (Table 1, the paper's own numbers, a slider setting a
  question asks for, a code's coefficient), listed with the reason.

So a sentence whose number the model no longer gives fails here, and so does a new number in the
text that nobody tied to the code. No notebook is executed: the markdown is read from the files.
"""
import json
import math
import re
from pathlib import Path

import pytest

import notebook_claims as registry
from text_numbers import number_tokens

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = {p.name[:2]: p for p in sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))}


def as_float(printed):
    """The printed number as a float ("10\\,714" -> 10714.0, "10^{-15}" -> 1e-15)."""
    power = re.fullmatch(r"10\^\{?([-−]?\d+)\}?", printed)
    if power:
        return 10.0 ** int(power.group(1).replace("−", "-"))
    return float(re.sub(r"\\,|[\u2009\u202f ]", "", printed))


def decimals(printed):
    return len(printed.split(".")[1]) if "." in printed else 0


def markdown_cells(key):
    nb = json.loads(NOTEBOOKS[key].read_text(encoding="utf-8"))
    return {c["id"]: "".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown"}


def locate(cells, cell, snippet):
    """Start of the one occurrence of ``snippet`` in ``cell``; fails if it is not there exactly once."""
    assert cell in cells, f"no markdown cell {cell!r}"
    text = cells[cell]
    assert text.count(snippet) == 1, f"cell {cell}: {snippet!r} occurs {text.count(snippet)} times"
    return text.index(snippet)


def claim_value(claim):
    """The printed number of a claim: ``claim.value``, or the one number in its snippet."""
    if claim.value is not None:
        assert claim.value in claim.text, f"{claim.value!r} not in {claim.text!r}"
        return claim.value
    found = [t[2] for t in number_tokens(claim.text)] or re.findall(r"(?<![\w.^{])\d+(?:\.\d+)?", claim.text)
    assert len(found) == 1, f"{claim.text!r}: say which number is claimed (value=...), found {found}"
    return found[0]


def claim_span(cells, claim):
    start = locate(cells, claim.cell, claim.text)
    value = claim_value(claim)
    offset = claim.text.index(value)
    return start + offset, start + offset + len(value)


def check(claim):
    """(ok, message) for one claim, recomputed."""
    printed = claim_value(claim)
    shown = as_float(printed)
    got = float(claim.compute())
    if claim.op == "=":
        tol = claim.tol if claim.tol is not None else 0.5 * 10.0 ** -decimals(printed)
        ok = abs(got - shown) <= tol * (1 + 1e-9) + 1e-12 * abs(shown)
        want = f"{shown} ± {tol:g}"
    elif claim.op == "<":
        ok, want = got < shown, f"< {shown}"
    elif claim.op == ">":
        ok, want = got > shown, f"> {shown}"
    elif claim.op == "order":   # printed as 10^k: the value lies within a factor of ten of it
        ok, want = (got > 0 and abs(math.log10(got) - math.log10(shown)) <= 1.0), f"of the order {shown:g}"
    else:
        raise AssertionError(f"unknown op {claim.op!r}")
    return ok, f"cell {claim.cell}: {claim.text!r} quotes {printed}, the package gives {got:.6g} (want {want})"


KEYS = sorted(NOTEBOOKS)


def test_every_notebook_has_a_registry():
    assert sorted(registry.CLAIMS) == KEYS and sorted(registry.INPUTS) == KEYS


@pytest.mark.parametrize("key", KEYS)
def test_claims_are_in_the_text(key):
    """Each claim's snippet is in its cell exactly once and holds the number claimed."""
    cells = markdown_cells(key)
    for claim in registry.CLAIMS[key]:
        claim_span(cells, claim)
    for item in registry.INPUTS[key]:
        if isinstance(item, registry.Input):
            locate(cells, item.cell, item.text)


@pytest.mark.parametrize("key", KEYS)
def test_claims_hold(key):
    """Each quoted number is what the package computes, to the digits printed."""
    wrong = [message for ok, message in map(check, registry.CLAIMS[key]) if not ok]
    assert not wrong, "\n".join(wrong)


@pytest.mark.parametrize("key", KEYS)
def test_every_number_is_accounted_for(key):
    """No number of the model's kind in the text is neither a claim nor an input."""
    cells = markdown_cells(key)
    spans = {}
    for claim in registry.CLAIMS[key]:
        spans.setdefault(claim.cell, []).append(claim_span(cells, claim))
    values = set()
    for item in registry.INPUTS[key]:
        if isinstance(item, registry.Input):
            start = locate(cells, item.cell, item.text)
            spans.setdefault(item.cell, []).append((start, start + len(item.text)))
        else:
            values.add(re.sub(r"\s", "", item))
    values |= {re.sub(r"\s", "", v) for v in registry.TABLE1_AND_PAPER}
    loose = []
    for cell, text in cells.items():
        for start, end, number, unit in number_tokens(text):
            if any(a <= start and end <= b for a, b in spans.get(cell, ())):
                continue
            if re.sub(r"\s", "", number + unit) in values:
                continue
            loose.append(f"cell {cell}: {number} {unit}  …{text[max(0, start - 40):end + 15]!r}…")
    assert not loose, "numbers neither claimed nor listed as inputs:\n" + "\n".join(loose)


def test_the_scanner_finds_numbers_of_the_model_kind():
    found = [(n, u) for _, _, n, u in number_tokens(
        r"$\psi = 1.473$, 2 kN, $250\ \mathrm{kg}$, 10\,714 kg, 10^{-15} mm, HC4, EN 13001-2, Fig. 5, 0.5 ms, "
        r"e.g. `x_m_nk152.13kg_f0.493.png`, 3 %")]
    assert found == [("1.473", ""), ("2", "kN"), ("250", "kg"), ("10\\,714", "kg"), ("0.5", "ms"), ("3", "%")]


def test_a_changed_number_fails():
    """The check is not vacuous: a claim whose printed number is changed in its last digit fails."""
    claim = next(c for c in registry.CLAIMS["06"] if c.op == "=" and c.tol is None and "." in claim_value(c))
    printed = claim_value(claim)
    bumped = printed[:-1] + str((int(printed[-1]) + 2) % 10)
    changed = registry.Claim(claim.cell, claim.text.replace(printed, bumped), claim.compute, value=bumped)
    assert check(claim)[0] and not check(changed)[0]


# -- words of size: each is backed by a number ----------------------------------------------------
#: Words that claim a size. Not claims, by rule: "how far", "the very start", a question "how large"
#: or "where is ψ large", "about" meaning "concerning" (says/say/tells/does not, about; a heading
#: "**About") or "around" (oscillate about zero, ring down about the static state), and "typical"
#: as the label of an assumption given without a source (a typical range, value, section-table value).
SIZE_WORDS = re.compile(r"\b(barely|hardly|negligibl[ey]|slightly|tiny|almost|practically|a little|"
                        r"(?<!how )(?<!as )far (?:more|less|ahead|below|above|softer|stiffer|larger|smaller|from)|"
                        r"(?:so )?much (?:more|less|smaller|larger|lower|higher|faster|slower|stiffer|softer)|"
                        r"very (?!start)|well (?:below|above)|strongly|close to|"
                        r"(?<!how )(?<!where is ψ )(?:small(?:er|est)?|large(?:r|st)?)|few(?:er|est)?|none|"
                        r"always|never|typical(?:ly)?(?! (?:steel )?range| value| section-table value)|"
                        r"(?<!\*\*)(?<!say )(?<!says )(?<!tells )(?<!not, )about(?! zero\b| the static state)|"
                        r"less than|more than|most)\b", re.I)

#: Size words that claim no size, each with the reason: (notebook, the exact phrase, once in the
#: notebook's markdown, that holds the word; why it is not a claim of size).
NOT_SIZE = [
    ("01", "accepted by most authors", "the paper's words, quoted"),
    ("01", "the first form of vibration\nmatters most", "what the paper says, reported"),
    ("01", "is never overwritten", "what the export does with files"),
    ("02", "(about 0.5 to 0.6,", "the range of an assumed input (a rope's fill factor, in INPUTS), not a computed size"),
    ("02", "the largest entry is 1", "how the mode shapes are scaled"),
    ("03", "the largest samples are not the maxima", "names which samples: the method, not a size"),
    ("03", "the largest samples scatter", "names which samples (the scatter is the figure's output)"),
    ("03", "How far a larger\npeak would raise", "a conditional: no peak's size is claimed"),
    ("03", "only if none of it is", "a condition of logic, not a size"),
    ("03", "none for its crane", "what the paper does not give"),
    ("06", "the largest error against the step", "names the plotted quantity"),
    ("08", "the figures are large", "the lecture page's layout, not a quantity of the model"),
    ("08", "none adjusted", "the method: no number is fitted"),
    ("09", "the largest $N$ for", "names which N is taken as converged"),
    ("10", "the data sheet gives none", "what a data sheet leaves out"),
    ("10", "means none", "what an empty field of the crane file means"),
    ("10", "The linear model has none of them", "what the model's equations contain, not a size"),
    ("10", "never writes over a file there", "what the command does with files"),
]
#: Where a sentence ends: a full stop, ? or ! before a space or line end, not after an abbreviation.
SENTENCE_END = re.compile(r"(?<!\beq)(?<!\bEq)(?<!\be\.g)(?<!\bi\.e)(?<!\bFig)(?<!\bFigs)(?<!\bcf)[.?!](?=\s)|\n\s*\n")


def sentence_span(text, pos):
    starts = [m.end() for m in SENTENCE_END.finditer(text, 0, pos)]
    end = SENTENCE_END.search(text, pos)
    return (starts[-1] if starts else 0), (end.start() if end else len(text))


def not_size_spans(cells, phrases):
    """{cell: [(start, end)]} of each phrase of ``phrases``; each must occur exactly once in ``cells``."""
    out = {}
    for phrase in phrases:
        where = [(cell, text.index(phrase)) for cell, text in cells.items() for _ in range(text.count(phrase))]
        assert len(where) == 1, f"{phrase!r} occurs {len(where)} times in the notebook's markdown"
        cell, start = where[0]
        out.setdefault(cell, []).append((start, start + len(phrase)))
    return out


def unbacked_size_words(cells, claims, sizes, not_size=()):
    """Size words in ``cells`` (id -> text) whose sentence quotes no claim, that no Size entry covers
    and that no phrase of ``not_size`` (claims of no size) holds."""
    spans = {}
    for claim in claims:
        spans.setdefault(claim.cell, []).append(claim_span(cells, claim))
    covered = {}
    for size in sizes:
        start = locate(cells, size.cell, size.text)
        covered.setdefault(size.cell, []).append((start, start + len(size.text)))
    for cell, found in not_size_spans(cells, not_size).items():
        covered.setdefault(cell, []).extend(found)
    loose = []
    for cell, text in cells.items():
        for m in SIZE_WORDS.finditer(text):
            if any(a <= m.start() < b for a, b in covered.get(cell, ())):
                continue
            a, b = sentence_span(text, m.start())
            if any(a <= s and e <= b for s, e in spans.get(cell, ())):
                continue
            loose.append(f"cell {cell}: {m.group(0)!r} in …{text[max(a, m.start() - 60):m.end() + 40]!r}…")
    return loose


@pytest.mark.parametrize("key", KEYS)
def test_size_words_are_backed(key):
    """Every "much", "hardly", "close to" … stands in a sentence with a claimed number, or has a Size entry."""
    loose = unbacked_size_words(markdown_cells(key), registry.CLAIMS[key], registry.SIZES[key],
                                [phrase for k, phrase, _ in NOT_SIZE if k == key])
    assert not loose, "size words without a number behind them:\n" + "\n".join(loose)


@pytest.mark.parametrize("key", KEYS)
def test_size_claims_hold(key):
    wrong = []
    for size in registry.SIZES[key]:
        got = float(size.compute())
        if not size.holds(got):
            wrong.append(f"cell {size.cell}: {size.text!r}: {size.why}; the package gives {got:.6g}")
    assert not wrong, "\n".join(wrong)


def test_an_unbacked_size_word_is_found():
    """The check is not vacuous: "barely" with no number in its sentence fails; with a claimed number it passes."""
    cells = {"a": "The girder barely swings back. It swings to 16 % of x0."}
    assert len(unbacked_size_words(cells, [], [])) == 1
    claim = registry.Claim("a", "16 % of", lambda: 16.0)
    assert len(unbacked_size_words({"a": "The girder barely swings back, to 16 % of x0."}, [claim], [])) == 0
    assert len(unbacked_size_words(cells, [registry.Claim("a", "16 % of", lambda: 16.0)], [])) == 1


def test_an_unbacked_small_or_none_is_found():
    """A planted "small" and "none" with no number fail; a Size entry backs one, an exemption excuses the other."""
    cells = {"a": "The girder's decrement is small. The paper gives none for its crane."}
    assert len(unbacked_size_words(cells, [], [])) == 2
    size = registry.Size("a", "decrement is small", lambda: 0.03, lambda r: r < 0.1, "against 1")
    assert len(unbacked_size_words(cells, [], [size])) == 1
    assert unbacked_size_words(cells, [], [size], ["gives none for its crane"]) == []
    # an exemption covers its own phrase only: the same word elsewhere still fails
    more = {"a": cells["a"] + " Its mass is none the less large."}
    assert len(unbacked_size_words(more, [], [size], ["gives none for its crane"])) == 2


def test_the_rules_that_exempt_words_are_narrow():
    """Questions, "about" as "concerning"/"around" and the label "typical range" are not claims; the same
    words claiming a size are."""
    not_claims = ["How large is it?", "where is ψ large?", "what Table 1 says about the girder",
                  "**About $Q$.**", "oscillate about zero", "a typical range, given without a source"]
    claims = ["the error is large", "it falls to about $Q$", "about the same", "a typical crane", "it is small",
              "few maxima", "none of the load", "the girder always swings back", "less than the weight", "most of it"]
    assert [t for t in not_claims if SIZE_WORDS.search(t)] == []
    assert [t for t in claims if not SIZE_WORDS.search(t)] == []


def test_every_exemption_and_size_entry_holds_a_size_word():
    """No entry is stale: each Size snippet and NOT_SIZE phrase holds a word the scanner finds."""
    stale = [f"{k}: {p!r}" for k, p, _ in NOT_SIZE if not SIZE_WORDS.search(p)]
    stale += [f"{k}: {s.text!r}" for k, sizes in registry.SIZES.items() for s in sizes if not SIZE_WORDS.search(s.text)]
    assert not stale, "entries without a size word:\n" + "\n".join(stale)
