"""Notebooks 06-09 on a chosen crane: the first cell's ``CRANE`` and the one call that re-runs them.

Each of notebooks 06-09 starts with ``CRANE = "table1"``, a preset's one-word name or the path of
a crane file, and ``design = use_crane(CRANE)``: the crane's :class:`~crane.analysis.crane_design.Design`,
with one line naming the crane (:func:`crane_line`). The explorers take ``design.params``, and
their sliders follow it (:func:`crane.notebook.widgets.slider_specs`). The notebooks' text quotes
Table 1's numbers; on another crane the line says that the text's numbers, the answers of "Try
this" and the comparisons with the paper are Table 1's, and the outputs this crane's.

:func:`run_notebooks` is the one call: it executes copies of 06-09 with ``CRANE`` set to the
chosen crane, a note naming the crane on top of each, and writes them, each whole or not at all
and never over a file (:func:`crane.params.files.write_unique`), into a folder of their own
(``crane-runs/<crane>/`` by default, ignored by git). The course's notebooks are only read.
"""
import os
from pathlib import Path
import re

from crane.analysis.crane_design import load_design
from crane.params.crane_file import TABLE1_PRESET, preset_names
from crane.params.errors import CraneInputError
from crane.params.files import write_unique

#: The notebooks that take ``CRANE`` (file name stems, in the course's ``notebooks/`` folder).
CRANE_NOTEBOOKS = ("06_lifting_start", "07_braking_lowering", "08_dynamic_factor", "09_is_three_masses_enough")
#: Where the course's notebooks are when the workbook runs from its repository.
SOURCE = Path(__file__).resolve().parents[2] / "notebooks"
#: Default output folder of :func:`run_notebooks`, relative to the working directory (git ignores it).
OUTPUT = "crane-runs"
#: The line of the first code cell that :func:`run_notebooks` sets.
CRANE_LINE = re.compile(r"^CRANE = .*$", re.MULTILINE)
#: Longest time one notebook may take [s].
TIMEOUT_S = 600


def crane_line(design, crane=TABLE1_PRESET):
    """The one line naming the crane a notebook runs on (and, for another than Table 1, what is whose)."""
    if design.params == load_design(TABLE1_PRESET).params:
        return f"Crane: {design.name}, the crane of the text and of its numbers."
    return (f"Crane: {design.name} ({crane}; {design.description}). The numbers quoted in the text, the "
            "answers of 'Try this' and the comparisons with the paper are Table 1's; the outputs and "
            "explorers below are this crane's.")


def use_crane(crane=TABLE1_PRESET):
    """The Design of ``crane`` (a preset's name or a crane file), after printing :func:`crane_line`."""
    design = load_design(crane)
    print(crane_line(design, crane))
    return design


def _label(crane):
    """A folder name for a crane: the preset's name or the crane file's stem."""
    name = str(crane)
    return name if name in preset_names() else Path(name).stem


def prepared(path, crane):
    """The notebook at ``path`` (nbformat) with ``CRANE`` set and a note naming the crane on top."""
    import nbformat

    nb = nbformat.read(str(path), as_version=4)
    cells = [c for c in nb.cells if c.cell_type == "code" and CRANE_LINE.search(c.source)]
    if not cells:
        raise CraneInputError(f"{path}: no line 'CRANE = ...' in a code cell; it cannot be run on another crane")
    cells[0].source = CRANE_LINE.sub(lambda _: f"CRANE = {str(crane)!r}", cells[0].source, count=1)
    design = load_design(crane)
    note = (f"**This copy runs on: {design.name}** (`CRANE = {str(crane)!r}`), written by "
            "`crane.notebook.chosen_crane.run_notebooks`. The text below was written for Table 1's crane: "
            "its numbers and the answers of *Try this* are Table 1's; the outputs are this crane's. "
            "The course's notebook itself is unchanged.")
    nb.cells.insert(0, nbformat.v4.new_markdown_cell(note))
    return nb


def run_notebooks(crane, folder=None, notebooks=CRANE_NOTEBOOKS, source=None, timeout=TIMEOUT_S):
    """Execute notebooks 06-09 on a chosen crane into copies; returns the paths written.

    Parameters
    ----------
    crane : str or Path
        A preset's one-word name (``python -m crane assess --list``) or a crane file (TOML).
    folder : str or Path, optional
        Where the copies go; default ``crane-runs/<crane>/`` in the working directory (made if
        missing). A copy whose name is taken gets a ``-2`` suffix: nothing is overwritten.
    notebooks : sequence of str
        Stems of the notebooks (default :data:`CRANE_NOTEBOOKS`).
    source : str or Path, optional
        The course's notebook folder (default :data:`SOURCE`); its notebooks are only read.
    timeout : float
        Longest time of one cell [s].

    Returns
    -------
    list of Path

    Raises
    ------
    CraneInputError
        An unknown crane, a notebook that is not there or not one of 06-09, a cell that fails (its
        error in one line), a folder that cannot be written. All notebooks are executed before
        the first is written, so a failure writes none.
    """
    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError


    load_design(crane)   # an unknown crane is refused before a kernel starts
    # a crane file by its absolute path: the kernels run in the course's notebook folder
    crane = str(crane) if str(crane) in preset_names() else str(Path(crane).resolve())
    source = Path(source or SOURCE)
    folder = Path(folder or Path(OUTPUT) / _label(crane))
    unknown = [n for n in notebooks if n not in CRANE_NOTEBOOKS]
    if unknown:
        raise CraneInputError(f"notebook {unknown[0]!r} does not take CRANE; valid: {', '.join(CRANE_NOTEBOOKS)}")
    executed = []
    for stem in notebooks:
        path = source / f"{stem}.ipynb"
        if not path.is_file():
            raise CraneInputError(f"{path}: the course's notebook is not there (run from the workbook's repository)")
        nb = prepared(path, crane)
        env = {**os.environ, "MPLBACKEND": "module://ipympl.backend_nbagg"}
        client = NotebookClient(nb, timeout=timeout, kernel_name="python3",
                                resources={"metadata": {"path": str(source)}})
        try:
            client.execute(env=env)
        except CellExecutionError as error:
            last = [line for line in str(error).strip().splitlines() if line.strip()][-1:]
            raise CraneInputError(f"{stem} on {crane}: a cell failed: {last[0] if last else 'no message'}") from None
        executed.append((stem, nb))
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise CraneInputError(f"cannot make the folder {folder}: {exc.strerror}") from None
    return [write_unique(folder, stem, ".ipynb", lambda handle, nb=nb: nbformat.write(nb, handle),
                         option="run_notebooks") for stem, nb in executed]


class RunOnCrane:
    """Notebook 10's button: run notebooks 06-09 on the crane chosen in a :class:`CraneExplorer`.

    A click calls :func:`run_notebooks` with the explorer's preset (a crane edited in the form:
    save it as a crane file and call ``run_notebooks`` with its path) and shows the copies
    written, or the one line of what went wrong, in the status line.
    """

    def __init__(self, explorer, folder=None):
        import ipywidgets as W

        self.explorer, self.folder = explorer, folder
        self.button = W.Button(description="Run notebooks 06-09 on this crane", icon="play",
                               layout=W.Layout(width="24em"))
        self.status = W.HTML()
        self.button.on_click(self._on_click)
        self.widget = W.HBox([self.button, self.status])
        self.written = []

    def run(self):
        """Run them on the explorer's preset; returns the paths written (and lists them in the status)."""
        import html

        crane = self.explorer.preset.value
        self.status.value = f"running 06-09 on {html.escape(crane)} (about a minute) ..."
        self.written = run_notebooks(crane, self.folder)
        folder = self.written[0].resolve().parent
        self.status.value = (f"written to <code>{html.escape(str(folder))}</code>: "
                             + ", ".join(html.escape(p.name) for p in self.written))
        return self.written

    def _on_click(self, _button):
        import html

        try:
            self.run()
        except (OSError, ValueError) as error:   # CraneInputError is a ValueError
            self.status.value = f"<span style='color:#c00'>failed: {html.escape(str(error))}</span>"
