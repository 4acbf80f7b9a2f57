import os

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

