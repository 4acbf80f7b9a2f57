import os
from pathlib import Path
import sys

# the helpers shared by the folders' tests (browser_support, notebook_claims, try_this, text_numbers,
# explorer_classes) live here, in tests/: importable by name from every folder, in any import mode
_HELPERS = str(Path(__file__).resolve().parent)
if _HELPERS not in sys.path:
    sys.path.insert(0, _HELPERS)

# figures in tests render off screen; set before matplotlib is first imported
os.environ.setdefault("MPLBACKEND", "Agg")

import pytest  # noqa: E402

from crane.params.parameters import CraneParameters  # noqa: E402


@pytest.fixture(scope="session")
def table1():
    """Table 1 in SI."""
    return CraneParameters.from_table1()


@pytest.fixture(autouse=True)
def _close_figures():
    """Each test starts without the figures of the one before."""
    yield
    import sys

    if "matplotlib.pyplot" in sys.modules:
        sys.modules["matplotlib.pyplot"].close("all")


@pytest.fixture(scope="session")
def chromium():
    """The browser for the browser tests; without one they skip with one line,
    unless ``CRANE_REQUIRE_BROWSER=1`` (CI), where they fail."""
    import browser_support

    path = browser_support.find_chromium()
    if path is None:
        message = ("no Chromium for the browser tests: install Debian's chromium, or run "
                   "`.venv/bin/python -m playwright install chromium`, or set CRANE_CHROMIUM")
        if os.environ.get("CRANE_REQUIRE_BROWSER") == "1":
            pytest.fail(message)
        pytest.skip(message)
    return path


@pytest.fixture(scope="module")
def out_dir():
    """test-output/browser: the browser tests' screenshots and logs."""
    import browser_support

    browser_support.OUT.mkdir(parents=True, exist_ok=True)
    return browser_support.OUT


@pytest.fixture(scope="module")
def workbook(tmp_path_factory):
    """A copy of notebooks/ and data/ in a temporary folder; returns the notebooks copy."""
    import browser_support

    return browser_support.copy_workbook(tmp_path_factory.mktemp("workbook"))



def _book_asked_for(config):
    """The book's tests run when asked for: ``-m`` naming ``book`` (``.ci/run``'s second step,
    ``bash scripts/test.sh -m book``), ``tests/notebooks/test_book.py`` named, or ``CRANE_BOOK_TESTS=1``."""
    if os.environ.get("CRANE_BOOK_TESTS") == "1" or "book" in (config.option.markexpr or ""):
        return True
    return any("test_book" in str(arg) for arg in config.args)


def pytest_collection_modifyitems(config, items):
    """The whole suite leaves out the book's tests (building the book takes minutes: the notebooks
    run again, the PDF is printed); ``.ci/run`` runs them after the suite, as a step of its own.

    With two workers (``bash scripts/test.sh`` runs ``-n 2 --dist loadgroup``): the browser tests
    run one after another on one worker, first (they are half of the suite's time, and one
    Chromium at a time is what they were measured with); every other file runs whole on one
    worker (its module fixtures are built once)."""
    if not _book_asked_for(config):
        book = [item for item in items if item.get_closest_marker("book")]
        if book:
            items[:] = [item for item in items if not item.get_closest_marker("book")]
            config.hook.pytest_deselected(items=book)
            config._crane_book_deselected = len(book)
    for item in items:
        browser = item.get_closest_marker("browser") or item.get_closest_marker("book")
        item.add_marker(pytest.mark.xdist_group("browser" if browser else item.nodeid.split("::")[0]))
    items.sort(key=lambda item: not item.get_closest_marker("browser"))  # stable: the order within stays


def pytest_terminal_summary(terminalreporter, config):
    count = getattr(config, "_crane_book_deselected", 0)
    # with workers (-n 2) the workers collect, so this process does not know the count
    workers = not hasattr(config, "workerinput") and getattr(config.option, "numprocesses", None)
    if count or (workers and not _book_asked_for(config)):
        what = f"the book's {count} tests were" if count else "the book's tests were"
        terminalreporter.write_line(f"{what} left out: they run with "
                                    f"`bash scripts/test.sh -m book` (.ci/run's second step)")
