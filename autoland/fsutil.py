"""The file-system helpers every writer of autoland uses: atomic writes, safe names,
writes confined to their folder, the refusal to replace what is not a regular file,
writability checks before anything flies, the lock on a batch folder, and the manifest
of the files autoland wrote in a folder (what it may later delete there).

- ``atomic_write``: a crash, Ctrl-C or SIGTERM leaves the old file or the new one, never
  a truncated one: the file is written beside its target under a hidden temporary name
  and moved into place with ``os.replace``. It refuses to replace a symbolic link or
  anything that is not a regular file (``/dev/null``, a FIFO, a folder), and every
  ``OSError`` (permission, read-only or full file system) is an ``OutputError``: one
  line naming the path.
- ``safe_name``: a file-name slug that can never be empty, ``.``, ``..``, hidden,
  absolute or hold a separator; ``confined`` joins such names below a folder and checks
  that the result stays inside it.
- ``check_writable_dir`` / ``check_writable_file``: probe an output before the work that
  fills it.
- ``FolderLock`` (:mod:`autoland.folderlock`): one batch at a time in a folder.
- ``read_manifest`` / ``write_manifest``: the names of the files autoland wrote in a
  folder, so that it deletes only those.
- ``write_json``: JSON with non-finite numbers as null, written atomically.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import re
import secrets
import stat
import tempfile
from collections.abc import Callable, Iterable
from pathlib import Path

from autoland.errors import OutputError

MAX_NAME_CHARS = 120
_UNSAFE = re.compile(r"[^A-Za-z0-9._-]")
_LEADING_DOTS = re.compile(r"^\.+")
LOCK_NAME = ".autoland.lock"
MANIFEST_NAME = "manifest.json"
PROBE_BYTES = 4096


def describe_os_error(exc: OSError) -> str:
    """An ``OSError`` as a short phrase: ``No space left on device``..."""
    if isinstance(exc, OSError) and exc.strerror:
        return exc.strerror
    return " ".join(str(exc).split()) or type(exc).__name__


# ----------------------------------------------------------------------------- names


def safe_name(text, fallback: str = "run") -> str:
    """``text`` as one safe path component: characters other than letters, digits, ``.``,
    ``_`` and ``-`` replaced by ``_``, leading dots by ``_`` (never ``.``, ``..`` or a
    hidden name), ``fallback`` when nothing is left, at most ``MAX_NAME_CHARS`` characters
    (a longer one keeps its start and a hash of the whole)."""
    name = _UNSAFE.sub("_", str(text))
    name = _LEADING_DOTS.sub(lambda m: "_" * len(m.group()), name)
    if not name:
        name = _UNSAFE.sub("_", fallback) or "run"
    if len(name) > MAX_NAME_CHARS:
        digest = hashlib.sha256(str(text).encode("utf-8", "surrogatepass")).hexdigest()[:10]
        name = f"{name[:MAX_NAME_CHARS - 11]}~{digest}"
    return name


def is_safe_name(name: str) -> bool:
    """Whether ``name`` is one path component that ``safe_name`` could have made."""
    return (isinstance(name, str) and 0 < len(name) <= MAX_NAME_CHARS + 12
            and name not in (".", "..") and not name.startswith(".")
            and "/" not in name and "\\" not in name and "\0" not in name
            and not os.path.isabs(name))


def confined(base: Path, name: str) -> Path:
    """``base / name`` for a safe one-component ``name``, checked to stay inside ``base``:
    ``OutputError`` for ``..``, a separator, an absolute name, or an existing symbolic
    link (the write would leave ``base``)."""
    base = Path(base)
    if not is_safe_name(name):
        raise OutputError(f"{base}: refusing to write to {name!r}: not a plain name inside "
                          "the folder")
    target = base / name
    if target.is_symlink():
        raise OutputError(f"{target}: is a symbolic link; autoland writes only inside "
                          f"{base} (remove the link)")
    return target


# ----------------------------------------------------------------------------- checks


def make_dirs(folder: Path) -> None:
    """``folder`` and its missing parents (a loop: no recursion however deep); ``OSError``
    as ``mkdir`` raises it."""
    folder = Path(folder)
    missing = []
    p = folder
    while not p.exists():
        missing.append(p)
        if p.parent == p:
            break
        p = p.parent
    for d in reversed(missing):
        try:
            os.mkdir(d)
        except FileExistsError:
            if not d.is_dir():
                raise


def check_replaceable(path: Path, what: str = "") -> None:
    """``OutputError`` unless ``path`` is missing or a regular file (not a symbolic link,
    device, FIFO, socket or folder): autoland replaces only files it could have written."""
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        return
    except OSError as exc:
        raise OutputError(f"{label_of(path, what)}: cannot write: {describe_os_error(exc)}") \
            from None
    kind = None
    if stat.S_ISLNK(st.st_mode):
        kind = "a symbolic link"
    elif stat.S_ISDIR(st.st_mode):
        kind = "a folder"
    elif not stat.S_ISREG(st.st_mode):
        kind = "not a regular file (a device, FIFO or socket)"
    if kind:
        raise OutputError(f"{label_of(path, what)}: is {kind}; autoland replaces only regular "
                          "files (remove it or give another path)")


def label_of(path, what: str) -> str:
    """``what`` (an option name) and ``path`` as a message names an output."""
    return f"{what} {path}" if what else str(path)


def check_writable_dir(folder: Path, what: str = "") -> Path:
    """Make ``folder`` (and its parents) and write and remove a small probe file in it;
    ``OutputError`` naming ``what`` (the option) when that fails: exists and is not a
    folder, permission denied, read-only or full file system."""
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise OutputError(f"{label_of(folder, what)}: exists and is not a folder")
    try:
        make_dirs(folder)
        fd, probe = tempfile.mkstemp(prefix=".autoland-probe-", dir=folder)
        try:
            os.write(fd, b"\0" * PROBE_BYTES)
        finally:
            os.close(fd)
            os.unlink(probe)
    except OSError as exc:
        raise OutputError(f"{label_of(folder, what)}: cannot write there: "
                          f"{describe_os_error(exc)}") from None
    return folder


def check_writable_file(path: Path, what: str = "") -> Path:
    """Check that ``path`` can be written atomically: not a folder, a symbolic link or a
    special file, and its folder writable (made if missing)."""
    path = Path(path)
    if path.is_dir() and not path.is_symlink():
        raise OutputError(f"{label_of(path, what)}: is a folder; give a file name")
    check_replaceable(path, what)
    try:
        check_writable_dir(path.parent)
    except OutputError as exc:
        reason = str(exc).split(": cannot write there: ")[-1].split(": exists and ")[-1]
        raise OutputError(f"{label_of(path, what)}: cannot write in {path.parent}: "
                          f"{reason}") from None
    return path


# ----------------------------------------------------------------------------- reads


class NotReadable(Exception):
    """A file that autoland will not read: not a regular file, or too large."""


def read_regular(path: Path, max_bytes: int, prefix: bool = False) -> bytes:
    """The bytes of the regular file ``path``, at most ``max_bytes``: ``NotReadable`` for a
    folder, a device (``/dev/zero``), a FIFO or a socket (refused before reading, without
    blocking) and for a larger file (with ``prefix``: its first ``max_bytes`` instead);
    ``OSError`` as ``open`` raises it."""
    st = os.stat(path)
    if stat.S_ISDIR(st.st_mode):
        raise NotReadable("is a folder, not a file")
    if not stat.S_ISREG(st.st_mode):
        raise NotReadable("is not a regular file (a device, FIFO or socket); give a file")
    if st.st_size > max_bytes and not prefix:
        raise NotReadable(f"is {st.st_size:,} bytes; a scenario file may be at most "
                          f"{max_bytes:,}")
    fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):      # swapped since the stat
            raise NotReadable("is not a regular file (a device, FIFO or socket); give a file")
        chunks, size = [], 0
        while size <= max_bytes:
            chunk = os.read(fd, min(1 << 20, max_bytes + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
    finally:
        os.close(fd)
    if prefix:
        return b"".join(chunks)[:max_bytes]
    if size > max_bytes:
        raise NotReadable(f"is more than {max_bytes:,} bytes; a scenario file may be at most "
                          f"{max_bytes:,}")
    return b"".join(chunks)


# ----------------------------------------------------------------------------- writes


def finite(value):
    """``value`` (plain data) with every non-finite float replaced by None."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {str(k): finite(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [finite(v) for v in value]
    return value


def json_text(data, indent: int | None = 2) -> str:
    """``data`` as JSON text (indented by ``indent``; None: compact), non-finite numbers
    as null, ending in a newline."""
    try:
        text = json.dumps(data, indent=indent, allow_nan=False)
    except ValueError:            # a NaN or an infinity somewhere: null it
        text = json.dumps(finite(data), indent=indent, allow_nan=False)
    return text + "\n"


def write_json(path: Path, data) -> Path:
    """Write ``data`` as indented JSON (non-finite numbers as null), atomically."""
    text = json_text(data)
    return atomic_write(Path(path), lambda p: p.write_text(text, encoding="utf-8"))


def _hidden_name_beside(path: Path) -> Path:
    """A hidden name beside ``path`` for its temporary file (a random part, its suffix)."""
    return path.parent / f".{path.name[:48]}.{secrets.token_hex(4)}{path.suffix[:16]}"


def atomic_write(path: Path, write: Callable[[Path], None]) -> Path:
    """Call ``write(tmp_path)`` and move the result to ``path`` in one step.

    ``OutputError`` (one line, the file untouched) when ``path`` is a symbolic link or not
    a regular file, or when the folder cannot be made or the file cannot be written."""
    path = Path(path)
    check_replaceable(path)
    tmp = None
    try:
        make_dirs(path.parent)
        for _ in range(100):
            # the name is held before the file exists: a Ctrl-C between the two still
            # leaves it to the cleanup below (tempfile.mkstemp names it only after)
            tmp = _hidden_name_beside(path)
            try:
                os.close(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))
                break
            except FileExistsError:
                tmp = None
        else:
            raise FileExistsError(f"no free temporary name beside {path.name}")
        write(Path(tmp))
        os.chmod(tmp, 0o644)
        check_replaceable(path)
        os.replace(tmp, path)
        tmp = None
    except OSError as exc:
        raise OutputError(f"{path}: cannot write: {describe_os_error(exc)}") from None
    finally:
        if tmp is not None:
            try:
                os.unlink(tmp)
            except OSError:
                pass
    return path


def write_bytes(path: Path, data: bytes) -> Path:
    """Write ``data`` at ``path`` atomically."""
    return atomic_write(path, lambda p: p.write_bytes(data))


# ----------------------------------------------------------------------------- manifest


def read_manifest(folder: Path) -> set[str] | None:
    """The names of the files autoland recorded as its own in ``folder``, or ``None``
    when there is no readable manifest."""
    try:
        data = json.loads((Path(folder) / MANIFEST_NAME).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    files = data.get("files") if isinstance(data, dict) else None
    if not isinstance(files, list):
        return None
    return {f for f in files if isinstance(f, str) and is_safe_name(f)}


def write_manifest(folder: Path, names: Iterable[str]) -> Path:
    """Record ``names`` (and the manifest itself) as the files autoland wrote in
    ``folder``."""
    files = sorted({*names, MANIFEST_NAME})
    data = json.dumps({"written_by": "autoland", "files": files}, indent=1) + "\n"
    return atomic_write(Path(folder) / MANIFEST_NAME,
                        lambda p: p.write_text(data, encoding="utf-8"))


def remove_own_file(folder: Path, name: str) -> None:
    """Delete ``folder/name`` if it is a regular file (never a link or a folder)."""
    p = Path(folder) / name
    try:
        if stat.S_ISREG(os.lstat(p).st_mode):
            p.unlink()
    except FileNotFoundError:
        pass
    except OSError as exc:
        raise OutputError(f"{p}: cannot remove: {describe_os_error(exc)}") from None


# ----------------------------------------------------------------------------- lock


__all__ = ["LOCK_NAME", "MANIFEST_NAME", "NotReadable", "atomic_write", "check_replaceable",
           "check_writable_dir", "check_writable_file", "confined", "describe_os_error",
           "finite", "is_safe_name", "json_text", "label_of", "make_dirs", "read_manifest",
           "read_regular", "remove_own_file", "safe_name", "write_bytes", "write_json",
           "write_manifest"]
