"""Give the student their own copies of the course's notebooks, so that ``git pull`` never conflicts.

    python scripts/my_notebooks.py [COURSE_DIR [WORK_DIR]]   (defaults: notebooks my-notebooks)

``scripts/workbook.sh`` runs this before it opens JupyterLab, and opens the copies. The course's
notebooks in ``notebooks/`` are tracked by git and never opened for work; the copies in
``my-notebooks/`` (beside ``notebooks/``, so that the links ``../docs/...`` still resolve; ignored
by git) are the student's: running, saving, editing them changes no tracked file, so the next
``git pull`` of the course cannot conflict.

Each start, for each course notebook:

- no copy yet (or the student deleted theirs): the course's version is copied;
- the course's version changed since the copy was made (a ``git pull``):
  - the copy is still exactly as it was made (never saved): it is replaced by the new version;
  - the copy was saved (it is the student's work): it is kept, and the new version is written
    beside it as ``NAME.update.ipynb`` (``NAME.update-2.ipynb`` if that name is taken), once
    per course version, with one line saying so.

Nothing the student made is overwritten. What each copy was made from is kept in
``my-notebooks/.course-copies.json`` (SHA-256 of the course's file and of the copy as made).
Every file is written whole or not at all (``crane.params.files``).
"""
import hashlib
import json
import os
from pathlib import Path
import sys

from crane.params.errors import CraneInputError
from crane.params.files import write_new, write_unique

MANIFEST = ".course-copies.json"


def _sha(data):
    return hashlib.sha256(data).hexdigest()


def _writer(data):
    return lambda handle: handle.write(data)


def sync(course, work, say=print):
    """Copy or update the notebooks of ``course`` into ``work``; returns {name: what was done}.

    What was done is one of ``"copied"``, ``"updated"`` (an unsaved copy replaced by the course's
    new version), ``"update beside"`` (a saved copy kept, the new version written beside it),
    ``"kept"`` (nothing to do).
    """
    course, work = Path(course), Path(work)
    work.mkdir(parents=True, exist_ok=True)
    manifest_path = work / MANIFEST
    try:
        manifest = json.loads(manifest_path.read_text(encoding="utf-8"))
        if not isinstance(manifest, dict):
            manifest = {}
    except (OSError, ValueError):
        manifest = {}
    done = {}
    for source in sorted(course.glob("*.ipynb")):
        name = source.name
        data = source.read_bytes()
        new_sha = _sha(data)
        entry = manifest.get(name) if isinstance(manifest.get(name), dict) else {}
        copy = work / name
        if not copy.exists():
            write_new(copy, _writer(data), binary=True, option="my-notebooks")
            manifest[name] = {"from": new_sha, "copy": new_sha}
            done[name] = "copied"
            continue
        copy_sha = _sha(copy.read_bytes())
        if copy_sha == new_sha:
            manifest[name] = {"from": new_sha, "copy": new_sha}
            done[name] = "kept"
            continue
        if entry.get("from") == new_sha or entry.get("offered") == new_sha:
            done[name] = "kept"  # the student's work on the current version, or the update offered
            continue
        if entry.get("copy") == copy_sha:
            # never saved since it was made: nothing of the student's in it
            write_new(copy, _writer(data), binary=True, overwrite=True, option="my-notebooks")
            manifest[name] = {"from": new_sha, "copy": new_sha}
            done[name] = "updated"
            say(f"workbook: {copy} updated to the course's new version")
            continue
        stem = name[: -len(".ipynb")]
        beside = write_unique(work, f"{stem}.update", ".ipynb", _writer(data), binary=True,
                              option="my-notebooks")
        manifest[name] = dict(entry, offered=new_sha)
        done[name] = "update beside"
        say(f"workbook: the course updated {source}; your {copy} is kept, the new version is "
            f"{beside} (delete your copy to get a fresh one at the next start)")
    text = json.dumps(manifest, indent=1, sort_keys=True) + "\n"
    write_new(manifest_path, _writer(text.encode()), binary=True, overwrite=True,
              option="my-notebooks")
    return done


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    course = Path(argv[0]) if argv else Path("notebooks")
    work = Path(argv[1]) if len(argv) > 1 else Path("my-notebooks")
    try:
        done = sync(course, work)
    except (CraneInputError, OSError) as exc:
        print(f"workbook: cannot make your copies in {work}: {exc}", file=sys.stderr)
        return 2
    copied = sum(1 for v in done.values() if v == "copied")
    if copied:
        print(f"workbook: {copied} notebook(s) copied into {work}{os.sep} (your copies; "
              "git ignores them)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
