"""The README's command line works as written after the two set-up commands.

Every line of the bash block under "## Command line" is run with bash, as written, in a folder
that holds the repository's files as a fresh clone does (links to them) and the set-up ``.venv``;
each must exit 0 and print something (or write the file it names). ``scripts/lecture.sh`` must
print the address Voila really serves, also when port 8866 is taken.
"""
import os
from pathlib import Path
import re
import signal
import socket
import subprocess
import time
import urllib.request

import pytest

ROOT = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.skipif(not (ROOT / ".venv" / "bin" / "python").exists(),
                                reason="needs the set-up .venv")


def readme_block(heading):
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split(f"\n{heading}\n", 1)[1]
    block = re.search(r"```bash\n(.*?)```", section, re.S).group(1)
    return [line for line in block.splitlines() if line.strip()]


def without_comment(line):
    return re.split(r"\s+#\s", line, maxsplit=1)[0].strip()


@pytest.fixture(scope="module")
def clone(tmp_path_factory):
    folder = tmp_path_factory.mktemp("clone")
    for entry in ROOT.iterdir():
        if entry.name in {".git", "exports", "test-output", "my-notebooks"}:
            continue
        (folder / entry.name).symlink_to(entry)
    return folder


COMMANDS = readme_block("## Command line")


def test_the_block_is_the_workbooks_python():
    """No example names the shell's python (it has no pandas after the two commands)."""
    assert len(COMMANDS) >= 10
    for line in COMMANDS:
        command = without_comment(line)
        assert not re.match(r"python3?\s", command), f"uses the shell's Python: {line}"
        assert "[" not in command, f"not runnable as written (an optional part in brackets): {line}"


@pytest.mark.parametrize("line", COMMANDS, ids=[without_comment(c)[:60] for c in COMMANDS])
def test_readme_command_runs_as_written(clone, line):
    env = {k: v for k, v in os.environ.items() if k != "VIRTUAL_ENV"}
    env["OPENBLAS_NUM_THREADS"] = "1"
    run = subprocess.run(["bash", "-c", line], cwd=clone, env=env, capture_output=True,
                         text=True, timeout=300)
    assert run.returncode == 0, f"{line}\nexit {run.returncode}\n{run.stderr[-2000:]}"
    assert "Traceback" not in run.stderr
    command = without_comment(line)
    if "--csv run.csv" in command:
        assert (clone / "run.csv").stat().st_size > 0
        (clone / "run.csv").unlink()  # the next run of this test writes it again
    elif "figures --out" in command:
        assert list((clone / "exports" / "figures").glob("*.png"))
    elif not command.startswith("cp "):
        assert run.stdout.strip(), f"{line} printed nothing"
    if "--json" in command.split():
        import json
        json.loads(run.stdout)


def _free(port):
    with socket.socket() as s:
        try:
            s.bind(("localhost", port))
        except OSError:
            return False
    return True


def test_lecture_prints_the_address_voila_serves():
    """With 8866 taken, lecture.sh names another port, and Voila answers there."""
    blocker = socket.socket()
    if _free(8866):
        blocker.bind(("localhost", 8866))
        blocker.listen()
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    proc = subprocess.Popen(["bash", "scripts/lecture.sh", "--no-browser"], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True)
    try:
        address = None
        deadline = time.monotonic() + 120
        while address is None and time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line:
                break
            m = re.match(r"lecture: serving \S+ at (http://localhost:(\d+)/)", line)
            if m:
                address, port = m.group(1), int(m.group(2))
        assert address, "lecture.sh printed no address"
        assert port != 8866, "8866 is taken, yet lecture.sh named it"
        while time.monotonic() < deadline:
            try:
                with urllib.request.urlopen(address, timeout=60) as page:
                    assert page.status == 200
                    assert b"voila" in page.read(200_000).lower()
                break
            except (ConnectionError, urllib.error.URLError):
                assert proc.poll() is None, "Voila exited"
                time.sleep(0.5)
        else:
            pytest.fail(f"nothing answers at {address}")
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
        blocker.close()
