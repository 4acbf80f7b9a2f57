"""The "Try this" questions: no answer visible above its question, and every learning objective checked.

* A number of a hidden answer that its question does not give must not be shown in the markdown
  above the question (``tests/try_this.py`` explains the rule; the printed outputs are checked in
  ``tests/notebooks/test_notebooks.py`` after each notebook has run).
* Each learning objective at the top of a notebook names the questions that check it,
  "(Try this 2, 3)", and those questions exist.

No notebook is executed here: the markdown is read from the files.
"""
import json
import re

import pytest

import try_this as tt

KEYS = sorted(tt.NOTEBOOKS)


@pytest.mark.parametrize("key", KEYS)
def test_no_answer_is_shown_above_its_question(key):
    found = tt.visible_in_markdown(key)
    assert not found, (f"notebook {key}: answers shown above their questions (question: values) {found}; "
                       "move them into the answer, change the question, or list them in try_this.REPEATS with the reason")


@pytest.mark.parametrize("key", KEYS)
def test_every_excused_repeat_is_in_its_answer(key):
    """REPEATS names only values that the answer does give (no stale excuses)."""
    answers = {k: tt.answer_values(key, q, a) for _, k, q, a, _ in tt.questions(key)}
    stale = [(k, v) for k, values in tt.REPEATS.get(key, {}).items() for v in values if v not in answers.get(k, set())]
    assert not stale, f"notebook {key}: REPEATS entries not in their answers: {stale}"


def objectives(key):
    first = "".join(tt.cells(key)[0]["source"])
    block = first.split("**Learning objectives.**", 1)[1]
    end = re.search(r"\n\n(?![\d ])", block.lstrip("\n"))
    block = block.lstrip("\n")[:end.start()] if end else block
    return re.findall(r"^\d+\.\s(.*?)(?=^\d+\.\s|\Z)", block, re.S | re.M)


@pytest.mark.parametrize("key", KEYS)
def test_every_learning_objective_has_a_question(key):
    asked = {k for _, k, _, _, _ in tt.questions(key)}
    items = objectives(key)
    assert len(items) >= 3, f"notebook {key}: {len(items)} learning objectives found"
    for item in items:
        m = re.search(r"\(Try this ([\d, ]+)\)[;.]?\s*$", item.strip())
        assert m, f"notebook {key}: the objective {item.strip()[:80]!r}… names no question (Try this N)"
        named = {int(n) for n in re.findall(r"\d+", m.group(1))}
        assert named <= asked, f"notebook {key}: objective names questions {sorted(named - asked)} that do not exist"


def test_an_answer_shown_above_is_found(monkeypatch):
    """The check is not vacuous: a question whose answer's number stands in the cell above fails."""
    nb = [{"cell_type": "markdown", "source": ["The peak is 1.911 mm."]},
          {"cell_type": "markdown", "source": ["## Try this\n\n1. How large is the peak?\n<details><summary>Answer</summary>\n\n"
                                                "It is 1.911 mm, at 0.023 s.\n</details>\n"]}]
    monkeypatch.setattr(tt, "cells", lambda key: nb)
    monkeypatch.setattr(tt, "REPEATS", {})
    assert tt.visible_in_markdown("06") == {1: ["1.911mm"]}
    nb[0]["source"] = ["The peak comes later."]
    assert tt.visible_in_markdown("06") == {}


def test_a_printed_answer_is_found():
    """The output check matches an answer's number to a printed one rounded as the answer prints it."""
    assert tt.printed_matches("1.345mm", ["1.3452"]) and tt.printed_matches("2.62", ["2.6200"])
    assert not tt.printed_matches("1.345mm", ["1.3"]) and not tt.printed_matches("0.5", ["0.5000"])
    cells = [{"cell_type": "code", "outputs": [{"output_type": "stream", "text": "q1max = 1.3452 mm\n"}]},
             {"cell_type": "markdown", "source": ["## Try this\n\n1. Read the peak.\n<details><summary>Answer</summary>\n\n"
                                                   "1.345 mm.\n</details>\n"]}]
    assert tt.visible_in_outputs("06", cells) == {1: ["1.345mm"]}
