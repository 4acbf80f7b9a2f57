"""Files, whole or not at all: the one writer and the checks of the readers.

Every file the workbook writes for a user (``simulate --csv``, the ``figures`` command, the
notebooks' export bar, any summary) goes through :func:`write_new` or :func:`write_unique`:

1. the content is written to a hidden temporary file in the same folder
   (``.NAME.XXXXXXXX.part``), flushed and ``fsync``-ed;
2. it is then given its final name in one step: without ``overwrite`` by ``os.link`` (which
   fails when a file of that name appeared meanwhile; that file is kept), with ``overwrite`` by
   ``os.replace`` (atomic: a reader sees the old file or the new one, never a mix);
3. the temporary name is removed, and the folder ``fsync``-ed.

So the final name holds a complete file or nothing, whatever happens: two runs writing one name
at once (one wins whole, or with ``overwrite`` the last one whole), a ``kill -9`` or a power cut
in the middle (at most a hidden ``.part`` file stays behind; it can be deleted), a full disk or a
read-only folder (one clear line, :class:`~crane.params.errors.CraneInputError`, nothing left).

The readers (Table 1, the standards table, the header of an exported CSV) read through
:func:`read_text`, which refuses what is not a regular file of sane size in UTF-8 text, naming
the file, the line and what to change. This module is in the bottom layer because the Table 1
reader is; it imports nothing of crane but the errors.
"""
import errno
import os
from pathlib import Path
import stat
import tempfile

from crane.params.errors import CraneInputError, DataFileError

#: Largest data table a reader accepts [bytes]: the shipped tables are 1-4 kB.
MAX_TABLE_BYTES = 1_000_000

def _umask():
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


#: The process's umask, read once (os.umask can only be read by setting it).
_UMASK = _umask()

#: Why a write failed, by errno, and what to do about it.
_WRITE_ADVICE = {
    errno.ENOSPC: "no space left on the device; free some space or choose another folder",
    errno.EDQUOT: "disk quota exceeded; free some space or choose another folder",
    errno.EROFS: "the folder is on a read-only file system; choose another folder",
    errno.EACCES: "no permission to write in this folder; choose another folder or change its permissions",
    errno.EPERM: "no permission to write in this folder; choose another folder or change its permissions",
    errno.ENAMETOOLONG: "the file name is too long; choose a shorter one",
    errno.EFBIG: "the file is too large for this file system; choose a longer step or another folder",
}


def write_error(option, path, exc):
    """The one line for an OSError of a write: the option, the file, what happened, what to do."""
    advice = _WRITE_ADVICE.get(getattr(exc, "errno", None))
    if advice is None:
        advice = (exc.strerror or str(exc)) + "; choose another folder or file name"
    return CraneInputError(f"{option}: cannot write {path}: {advice}")


def target_path(path, *, overwrite=False, option="path"):
    """``Path(path)`` if a file may be written there, else CraneInputError (nothing is created).

    An empty name, a folder, a missing parent folder, or a name that is not a regular file (a
    device, a pipe) is refused; an existing file too unless ``overwrite``.
    """
    if path is None or not str(path).strip():
        raise CraneInputError(f"{option} needs a file name, got {str(path)!r}")
    path = Path(path)
    if path.is_dir():
        raise CraneInputError(f"{option}: {path} is a folder; give a file name")
    if path.exists() or path.is_symlink():
        if not path.is_file():
            raise CraneInputError(f"{option}: {path} exists and is not a regular file; give another file name")
        if not overwrite:
            raise CraneInputError(f"{option}: {path} exists; refusing to overwrite it (use --force)")
    if not path.parent.is_dir():
        raise CraneInputError(f"{option}: folder {path.parent} does not exist")
    return path


def _fsync_folder(folder):
    """fsync a folder so that a new name in it survives a power cut (best effort: not on Windows)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _write_temporary(folder, name, write, binary):
    """Write ``write(handle)``'s content to a new hidden file in ``folder``, flushed and fsync-ed;
    returns its path. Removed again if anything goes wrong (an exception, Ctrl-C)."""
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{name}.", suffix=".part")
    try:
        if hasattr(os, "fchmod"):  # mkstemp makes it 0600; give it the mode open() would
            os.fchmod(fd, 0o666 & ~_UMASK)
        mode = "wb" if binary else "w"
        kwargs = {} if binary else {"encoding": "utf-8", "newline": ""}
        with os.fdopen(fd, mode, **kwargs) as handle:
            fd = None  # the handle owns it now
            write(handle)
            handle.flush()
            os.fsync(handle.fileno())
    except BaseException:
        if fd is not None:
            os.close(fd)
        _remove(tmp)
        raise
    return tmp


def _remove(path):
    try:
        os.unlink(path)
    except OSError:
        pass


def _place(tmp, path, overwrite):
    """Give ``tmp`` the name ``path``: replace (overwrite) or link without replacing.
    Raises FileExistsError when ``path`` exists and ``overwrite`` is false."""
    if overwrite:
        os.replace(tmp, path)
        return
    try:
        os.link(tmp, path)
    except FileExistsError:
        raise
    except OSError as exc:  # a file system without hard links (FAT, some network shares)
        if exc.errno not in (errno.EPERM, errno.ENOTSUP, errno.EOPNOTSUPP, errno.EXDEV, errno.EMLINK):
            raise
        if os.path.lexists(path):
            raise FileExistsError(errno.EEXIST, "File exists", str(path)) from None
        os.rename(tmp, path)  # not atomic against a file appearing in this instant; whole all the same
        return
    _remove(tmp)


def write_new(path, write, *, overwrite=False, binary=False, option="path", checked=False):
    """Write a file whole or not at all; returns its Path.

    Parameters
    ----------
    path : str or Path
        The file; checked by :func:`target_path`.
    write : callable
        ``write(handle)`` writes the content to an open file (text: UTF-8, ``newline=""``;
        ``binary``: bytes).
    overwrite : bool
        Replace an existing file (atomically). Without it a file of that name, even one that
        appeared while ``write`` ran, is kept and CraneInputError raised.
    option : str
        The option or thing named in an error (``--csv``).
    checked : bool
        The caller checked the name with :func:`target_path` before a long computation: a
        file of that name now "was created while this ran".

    Raises
    ------
    CraneInputError
        The name is refused (:func:`target_path`), a file of that name appeared meanwhile
        (without ``overwrite``), or the folder cannot take the file (full, read-only, no
        permission: one line saying so). Nothing is left under the final name.
    """
    path = target_path(path, overwrite=overwrite or checked, option=option)
    if not overwrite and os.path.lexists(path):
        raise CraneInputError(f"{option}: {path} was created while this ran; keeping it "
                              "(run again with --force to replace it)")
    try:
        tmp = _write_temporary(path.parent, path.name, write, binary)
    except OSError as exc:
        raise write_error(option, path, exc) from None
    try:
        _place(tmp, path, overwrite)
    except FileExistsError:
        _remove(tmp)
        raise CraneInputError(f"{option}: {path} was created while this ran; keeping it "
                              "(run again with --force to replace it)") from None
    except OSError as exc:
        _remove(tmp)
        raise write_error(option, path, exc) from None
    except BaseException:
        _remove(tmp)
        raise
    _fsync_folder(path.parent)
    return path


def write_unique(folder, stem, suffix, write, *, binary=False, option="export"):
    """Write a file whole or not at all as ``folder/stem.suffix``, or ``stem-2``, ``stem-3`` ...
    when taken; returns its Path. Written once, then linked under the first free name, so two
    writers never share a name and none replaces a file that exists."""
    folder = Path(folder)
    first = folder / f"{stem}{suffix}"
    try:
        tmp = _write_temporary(folder, first.name, write, binary)
    except OSError as exc:
        raise write_error(option, first, exc) from None
    try:
        n = 1
        while True:
            path = folder / (f"{stem}{suffix}" if n == 1 else f"{stem}-{n}{suffix}")
            try:
                _place(tmp, path, overwrite=False)
                break
            except FileExistsError:
                n += 1
    except OSError as exc:
        _remove(tmp)
        raise write_error(option, path, exc) from None
    except BaseException:
        _remove(tmp)
        raise
    _fsync_folder(folder)
    return path


# -- reading --------------------------------------------------------------------------------

def check_regular_file(path, *, max_bytes=MAX_TABLE_BYTES, what="data file"):
    """``Path(path)`` if it is a regular file of at most ``max_bytes``, else DataFileError.

    Checked before the file is opened: a folder, a pipe (which would block the reader), a
    device, or a file larger than any table is refused with what to give instead.
    """
    path = Path(path)
    try:
        info = path.stat()
    except FileNotFoundError:
        raise DataFileError(f"{path}: cannot read the {what}: no such file; check the name and folder") from None
    except OSError as exc:
        raise DataFileError(f"{path}: cannot read the {what} ({exc.strerror or exc})") from None
    if stat.S_ISDIR(info.st_mode):
        raise DataFileError(f"{path}: is a folder, not a {what}; give the CSV file's name")
    if not stat.S_ISREG(info.st_mode):
        raise DataFileError(f"{path}: not a regular file (a pipe or a device); give a CSV file")
    if max_bytes is not None and info.st_size > max_bytes:
        raise DataFileError(f"{path}: {info.st_size} bytes, larger than any {what} "
                            f"(at most {max_bytes}); is it the right file?")
    return path


def decode_text(raw, path, first_line=1):
    """UTF-8 text of ``raw`` (a byte-order mark is fine), else DataFileError with the line
    (``raw`` starts on line ``first_line`` of ``path``).

    A NUL byte means a binary file (an image, a spreadsheet saved as .xlsx): refused.
    """
    nul = raw.find(b"\0")
    if nul >= 0:
        line = raw[:nul].count(b"\n") + first_line
        raise DataFileError(f"{path}, line {line}: a NUL byte: a binary file, not CSV text; "
                            "export the table as CSV (UTF-8)")
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + first_line
        raise DataFileError(f"{path}, line {line}: not UTF-8 text (byte {raw[exc.start]:#04x}); "
                            "save the file as UTF-8") from None


def read_text(path, *, max_bytes=MAX_TABLE_BYTES, what="data file"):
    """The text of a small data file, checked: a regular file (:func:`check_regular_file`),
    UTF-8 (:func:`decode_text`), not empty; returns ``(Path, text)``."""
    path = check_regular_file(path, max_bytes=max_bytes, what=what)
    try:
        with open(path, "rb") as handle:
            raw = handle.read(max_bytes + 1 if max_bytes is not None else -1)
    except OSError as exc:
        raise DataFileError(f"{path}: cannot read the {what} ({exc.strerror or exc})") from None
    if max_bytes is not None and len(raw) > max_bytes:
        raise DataFileError(f"{path}: larger than any {what} (at most {max_bytes} bytes); is it the right file?")
    text = decode_text(raw, path)
    if not text.strip():
        raise DataFileError(f"{path}: the {what} is empty")
    return path, text


def csv_rows(path, text, required, header_hint="check the quotes", row_hint=""):
    """The header and the rows of a CSV table, checked: (header, iterator of (line, fields)).

    Refuses, with the file and line: a header that is not CSV (``header_hint`` says what to
    write), a column of ``required`` missing, a column given twice or unknown, a row that is not
    CSV or has another number of fields than the header (``row_hint`` is added to that message).
    Blank lines are skipped.
    """
    import csv

    reader = csv.reader(text.splitlines(), strict=True)
    try:
        header = [name.strip() for name in next(reader, [])]
    except csv.Error as exc:
        raise DataFileError(f"{path}, line 1: not CSV ({exc}); {header_hint}") from None
    missing = [c for c in required if c not in header]
    if missing:
        raise DataFileError(f"{path}, line 1: missing column(s) {', '.join(missing)}; required: {', '.join(required)}")
    repeated = sorted({c for c in header if header.count(c) > 1})
    if repeated:
        raise DataFileError(f"{path}, line 1: column(s) {', '.join(repeated)} given twice; keep one of each")
    extra = [c for c in header if c not in required]
    if extra:
        raise DataFileError(f"{path}, line 1: unknown column(s) {', '.join(map(repr, extra))}; "
                            f"the columns are {', '.join(required)}")

    def rows():
        while True:
            try:
                fields = next(reader)
            except StopIteration:
                return
            except csv.Error as exc:
                raise DataFileError(f"{path}, line {reader.line_num}: not CSV ({exc}); check the quotes") from None
            if not any(field.strip() for field in fields):
                continue  # a blank line
            if len(fields) != len(header):
                raise DataFileError(f"{path}, line {reader.line_num}: expected {len(header)} fields, got "
                                    f"{len(fields)}{row_hint}")
            yield reader.line_num, fields

    return header, rows()
