"""Every file appears whole or not at all (crane.params.files): concurrent writers, a kill -9 at
random moments, a full or read-only folder; through the writer itself, `simulate --csv`, the
`figures` command and the export bar."""
import errno
import os
from pathlib import Path
import random
import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

from crane.cli import main as cli
from crane.params import files
from crane.params.errors import CraneInputError

ROOT = Path(__file__).resolve().parents[2]
ENV = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "MPLBACKEND": "Agg", "PYTHONPATH": str(ROOT)}


def leftovers(folder):
    """Hidden temporary files a writer left behind."""
    return sorted(p.name for p in Path(folder).iterdir() if p.name.endswith(".part"))


def text_writer(text):
    return lambda handle: handle.write(text)


# -- the writer ----------------------------------------------------------------------------

def test_a_new_file_is_whole_with_the_usual_mode_and_no_temporary_left(tmp_path):
    path = files.write_new(tmp_path / "a.csv", text_writer("t,q1\n0,1\n"))
    assert path.read_text() == "t,q1\n0,1\n" and leftovers(tmp_path) == []
    umask = os.umask(0o022)
    os.umask(umask)
    assert path.stat().st_mode & 0o777 == 0o666 & ~umask  # as open() makes it, not mkstemp's 0600


def test_an_existing_file_is_kept_or_replaced_whole(tmp_path):
    path = tmp_path / "a.csv"
    path.write_text("mine\n")
    with pytest.raises(CraneInputError, match="exists; refusing to overwrite it"):
        files.write_new(path, text_writer("new\n"))
    assert path.read_text() == "mine\n"
    files.write_new(path, text_writer("new\n"), overwrite=True)
    assert path.read_text() == "new\n" and leftovers(tmp_path) == []


def test_a_file_that_appears_while_writing_is_kept(tmp_path):
    path = tmp_path / "a.csv"

    def write(handle):
        handle.write("mine? no: the run's\n")
        path.write_text("a student's file\n")  # appears between the check and the move

    with pytest.raises(CraneInputError, match="was created while this ran; keeping it"):
        files.write_new(path, write)
    assert path.read_text() == "a student's file\n" and leftovers(tmp_path) == []


def test_a_failure_while_writing_leaves_nothing(tmp_path):
    def write(handle):
        handle.write("half a file")
        raise KeyboardInterrupt  # Ctrl-C in the middle

    with pytest.raises(KeyboardInterrupt):
        files.write_new(tmp_path / "a.csv", write)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("number, words", [
    (errno.ENOSPC, "no space left on the device; free some space or choose another folder"),
    (errno.EDQUOT, "disk quota exceeded; free some space or choose another folder"),
])
@pytest.mark.parametrize("where", ["write", "fsync"])
def test_a_full_disk_is_one_line_and_leaves_nothing(tmp_path, monkeypatch, number, words, where):
    def full(*_args):
        raise OSError(number, os.strerror(number))

    if where == "fsync":
        monkeypatch.setattr(files.os, "fsync", full)
        write = text_writer("x" * 100_000)
    else:
        def write(handle):
            handle.write("x" * 1000)
            full()
    with pytest.raises(CraneInputError) as error:
        files.write_new(tmp_path / "a.csv", write, option="--csv")
    assert str(error.value) == f"--csv: cannot write {tmp_path / 'a.csv'}: {words}"
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("number, words", [
    (errno.EROFS, "read-only file system; choose another folder"),
    (errno.EACCES, "no permission to write in this folder"),
])
def test_a_read_only_folder_is_one_line(tmp_path, monkeypatch, number, words):
    def refused(*_args, **_kwargs):
        raise OSError(number, os.strerror(number))

    monkeypatch.setattr(files.tempfile, "mkstemp", refused)
    with pytest.raises(CraneInputError, match=words):
        files.write_new(tmp_path / "a.csv", text_writer("x"), option="--csv")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0, reason="root may write in a read-only folder")
def test_a_folder_without_write_permission_is_one_line(tmp_path):
    folder = tmp_path / "ro"
    folder.mkdir()
    folder.chmod(0o555)
    try:
        with pytest.raises(CraneInputError, match="no permission to write in this folder"):
            files.write_new(folder / "a.csv", text_writer("x"), option="--csv")
    finally:
        folder.chmod(0o755)


def test_not_a_regular_file_is_refused(tmp_path):
    with pytest.raises(CraneInputError, match="is a folder"):
        files.write_new(tmp_path, text_writer("x"))
    with pytest.raises(CraneInputError, match="exists and is not a regular file"):
        files.write_new("/dev/null", text_writer("x"), overwrite=True)
    with pytest.raises(CraneInputError, match="does not exist"):
        files.write_new(tmp_path / "nowhere" / "a.csv", text_writer("x"))


def test_concurrent_writers_each_leave_a_whole_file(tmp_path):
    """Eight threads write 2 MB each to one name: with overwrite the name holds one of them whole;
    without it exactly one wins and the others are refused; a unique name gives each its own file."""
    contents = [f"{k}\n".encode() * 1_000_000 for k in range(8)]
    path = tmp_path / "one.csv"
    outcomes = []

    def writer(k, overwrite):
        try:
            files.write_new(path, lambda h: h.write(contents[k]), overwrite=overwrite, binary=True)
            outcomes.append(k)
        except CraneInputError as error:
            outcomes.append(str(error))

    for overwrite in (True, False):
        path.unlink(missing_ok=True)
        outcomes.clear()
        threads = [threading.Thread(target=writer, args=(k, overwrite)) for k in range(8)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        assert path.read_bytes() in contents
        wins = [o for o in outcomes if isinstance(o, int)]
        if overwrite:
            assert sorted(wins) == list(range(8))
        else:
            assert len(wins) == 1 and path.read_bytes() == contents[wins[0]]
            assert all("keeping it" in o or "exists" in o for o in outcomes if isinstance(o, str))
        assert leftovers(tmp_path) == []
    names = []
    threads = [threading.Thread(target=lambda k=k: names.append(
        files.write_unique(tmp_path, "export", ".png", lambda h, k=k: h.write(contents[k]), binary=True)))
        for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(set(names)) == 8 and sorted(p.read_bytes() for p in names) == sorted(contents)


CHILD = textwrap.dedent("""
    import sys, time
    from crane.params.files import write_new
    def write(handle):
        print("writing", flush=True)
        for k in range(200):
            handle.write(b"%06d" % k * 5000 + b"\\n")
            time.sleep(0.002)
    write_new(sys.argv[1], write, overwrite=sys.argv[2] == "1", binary=True)
    print("done", flush=True)
""")
WHOLE = b"".join(b"%06d" % k * 5000 + b"\n" for k in range(200))


@pytest.mark.parametrize("overwrite", [False, True])
def test_a_kill_at_random_moments_leaves_a_whole_file_or_nothing(tmp_path, overwrite):
    """kill -9 of a writer at 12 random moments from the start of its writing (0.4 s or more) to
    0.6 s later; the name then holds nothing (or the old file, with overwrite), or the whole new
    file, never a part."""
    rng = random.Random(20)
    path = tmp_path / "big.csv"
    old = b"the file before\n"
    mid_write = 0
    for _ in range(12):
        if overwrite:
            path.write_bytes(old)
        else:
            path.unlink(missing_ok=True)
        child = subprocess.Popen([sys.executable, "-c", CHILD, str(path), "1" if overwrite else "0"],
                                 env=ENV, stdout=subprocess.PIPE)
        assert child.stdout.readline() == b"writing\n"  # a state, not a guess of the start-up time
        time.sleep(rng.uniform(0.0, 0.6))  # the writing takes 0.4 s or more
        child.send_signal(signal.SIGKILL)
        child.wait()
        content = path.read_bytes() if path.exists() else None
        assert content in ((old, WHOLE) if overwrite else (None, WHOLE))
        parts = leftovers(tmp_path)  # a writer killed mid-write leaves its hidden part, never the name
        mid_write += bool(parts)
        for name in parts:
            (tmp_path / name).unlink()
    assert mid_write >= 3  # the kills did fall while the file was being written


# -- through the command line --------------------------------------------------------------

def crane(*argv, **kwargs):
    return subprocess.Popen([sys.executable, "-m", "crane", *argv], env=ENV, cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, **kwargs)


def test_two_forced_csv_runs_at_once_leave_one_whole_run(tmp_path):
    """The case of the report: two `--force` runs writing one --csv at once once interleaved."""
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    for path, load in ((a, "250"), (b, "400")):
        assert crane("simulate", "lifting", "--load", load, "--t-end", "30", "--csv", str(path)).wait() == 0
    target = tmp_path / "run.csv"
    runs = [crane("simulate", "lifting", "--load", load, "--t-end", "30", "--csv", str(target), "--force")
            for load in ("250", "400")]
    assert [r.wait() for r in runs] == [0, 0]
    assert target.read_bytes() in (a.read_bytes(), b.read_bytes())
    assert leftovers(tmp_path) == []


def test_a_kill_during_a_long_csv_leaves_nothing_under_its_name(tmp_path):
    """kill -9 during a long --csv (31 MB, 5 s here) at random moments, while it solves and while
    it writes: nothing under the name, and the next run is not refused because of a part file."""
    rng = random.Random(7)
    target = tmp_path / "long.csv"
    args = ("simulate", "lifting", "--t-end", "300", "--dt", "2e-3", "--csv", str(target))
    for _ in range(3):
        run = crane(*args)
        time.sleep(rng.uniform(1.0, 4.0))
        run.send_signal(signal.SIGKILL)
        run.wait()
        assert not target.exists() or target.read_text().splitlines()[-1].startswith("300.0,")
        target.unlink(missing_ok=True)
        for name in leftovers(tmp_path):
            (tmp_path / name).unlink()
    assert crane(*args).wait() == 0
    lines = target.read_text().splitlines()
    assert len(lines) == 150_002 and lines[-1].startswith("300.0,")
    assert leftovers(tmp_path) == []


def test_cli_full_disk_is_one_line(capsys, tmp_path, monkeypatch):
    def full(*_args):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(files.os, "fsync", full)
    target = tmp_path / "run.csv"
    code = cli.main(["simulate", "lifting", "--csv", str(target)])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1
    assert "--csv: cannot write" in err and "no space left on the device" in err
    assert list(tmp_path.iterdir()) == []
    code = cli.main(["figures", "--out", str(tmp_path / "figs"), "--format", "png"])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "--out: cannot write" in err
    assert list((tmp_path / "figs").iterdir()) == []


# -- the export bar --------------------------------------------------------------------------

def test_an_export_that_fails_while_saving_leaves_no_file(tmp_path):
    from matplotlib.figure import Figure

    from crane.figures.exports import export_figure

    fig = Figure()
    fig.add_subplot().plot([0, 1], [0, 1])

    real = fig.savefig

    def savefig_then_fail(handle, **kwargs):
        real(handle, **kwargs)
        raise OSError(errno.ENOSPC, "No space left on device")

    fig.savefig = savefig_then_fail
    with pytest.raises(CraneInputError, match="no space left"):
        export_figure(fig, tmp_path, "lifting", {"m2": 250.0})
    assert list(tmp_path.iterdir()) == []


EXPORT_CHILD = textwrap.dedent("""
    import sys
    from matplotlib.figure import Figure
    from crane.figures.exports import export_figure
    fig = Figure(figsize=(12, 9))
    ax = fig.add_subplot()
    for k in range(40):
        ax.plot(range(2000), [((i * (k + 3)) % 97) for i in range(2000)])
    print("ready", flush=True)
    export_figure(fig, sys.argv[1], "lifting_T1.5s", {"m2": 250.0}, formats=("png", "pdf", "svg"))
""")


def test_a_kill_during_an_export_click_leaves_no_empty_png(tmp_path):
    """The case of the report: a kill during an export left a 0-byte PNG under its final name."""
    rng = random.Random(3)
    for k in range(4):
        folder = tmp_path / f"run{k}"
        child = subprocess.Popen([sys.executable, "-c", EXPORT_CHILD, str(folder)], env=ENV,
                                 stdout=subprocess.PIPE)
        assert child.stdout.readline() == b"ready\n"
        time.sleep(rng.uniform(0.0, 1.5))
        child.send_signal(signal.SIGKILL)
        child.wait()
        for path in folder.iterdir() if folder.exists() else ():
            if path.name.endswith(".part"):
                continue
            data = path.read_bytes()
            assert len(data) > 1000, path
            end = {".png": b"IEND\xaeB`\x82", ".pdf": b"%%EOF\n", ".svg": b"</svg>\n"}[path.suffix]
            assert data.endswith(end), path
