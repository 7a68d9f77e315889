"""The file helpers every writer uses (``autoland.fsutil``): safe names, writes confined to
their folder, refusing to replace links and special files, one-line output errors, the
writability probes, the batch-folder lock, bounded reads, the manifest."""

import errno
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from autoland.errors import InputError, OutputError
from autoland.folderlock import FolderInUse, FolderLock
from autoland.fsutil import (
    LOCK_NAME,
    NotReadable,
    atomic_write,
    check_writable_dir,
    check_writable_file,
    confined,
    is_safe_name,
    read_manifest,
    read_regular,
    safe_name,
    write_manifest,
)


@pytest.mark.parametrize("text, expected", [
    ("..", "__"), (".", "_"), ("...", "___"), ("", "run"), (".hidden", "_hidden"),
    ("/etc/passwd", "_etc_passwd"), ("a/../b", "a_.._b"), ("C:\\x", "C__x"),
    ("sub.flare_mc", "sub.flare_mc"), ("name with spaces", "name_with_spaces"),
    ("\x00\x1b[2J", "___2J"), ("é", "_"),
])
def test_a_safe_name_is_never_dot_dotdot_empty_hidden_absolute_or_a_path(text, expected):
    name = safe_name(text)
    assert name == expected
    assert is_safe_name(name) and name not in (".", "..", "") and not os.path.isabs(name)
    assert os.sep not in name and not name.startswith(".")
    assert Path("/base", name).parent == Path("/base")


def test_a_long_name_keeps_its_start_and_a_hash_of_the_whole():
    a, b = safe_name("x" * 300 + "a"), safe_name("x" * 300 + "b")
    assert a != b and len(a) <= 120 and a.startswith("x" * 50) and is_safe_name(a)


def test_confined_refuses_names_that_leave_the_folder_and_links(tmp_path):
    assert confined(tmp_path, "run.m0001") == tmp_path / "run.m0001"
    for bad in ("..", ".", "", "a/b", "/abs", ".hidden"):
        with pytest.raises(OutputError, match="not a plain name"):
            confined(tmp_path, bad)
    (tmp_path / "elsewhere").mkdir()
    (tmp_path / "link").symlink_to(tmp_path / "elsewhere")
    with pytest.raises(OutputError, match="is a symbolic link"):
        confined(tmp_path, "link")


def test_atomic_write_refuses_to_replace_a_symlink_or_a_special_file(tmp_path):
    target = tmp_path / "precious.txt"
    target.write_text("keep me")
    link = tmp_path / "junit.xml"
    link.symlink_to(target)
    with pytest.raises(OutputError, match="is a symbolic link; autoland replaces only regular"):
        atomic_write(link, lambda p: p.write_text("new"))
    assert link.is_symlink() and target.read_text() == "keep me"
    fifo = tmp_path / "fifo.xml"
    os.mkfifo(fifo)
    with pytest.raises(OutputError, match="not a regular file"):
        atomic_write(fifo, lambda p: p.write_text("new"))
    assert fifo.exists() and not fifo.is_file()
    (tmp_path / "folder.xml").mkdir()
    with pytest.raises(OutputError, match="is a folder"):
        atomic_write(tmp_path / "folder.xml", lambda p: p.write_text("new"))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fifo.xml", "folder.xml",
                                                          "junit.xml", "precious.txt"]


@pytest.mark.parametrize("code", [errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EACCES,
                                  errno.EPERM, errno.EFBIG, errno.EIO])
def test_a_write_that_fails_is_one_output_error_and_leaves_the_old_file(tmp_path, code):
    target = tmp_path / "summary.csv"
    target.write_text("old")

    def failing(p: Path) -> None:
        p.write_text("half")
        raise OSError(code, os.strerror(code))

    with pytest.raises(OutputError) as err:
        atomic_write(target, failing)
    assert str(err.value) == f"{target}: cannot write: {os.strerror(code)}"
    assert isinstance(err.value, InputError) and "\n" not in str(err.value)
    assert target.read_text() == "old" and os.listdir(tmp_path) == ["summary.csv"]
    (tmp_path / "file").write_text("")
    with pytest.raises(OutputError, match="cannot write: Not a directory"):
        atomic_write(tmp_path / "file" / "x.csv", lambda p: p.write_text("x"))


def test_a_ctrl_c_just_after_the_temporary_file_is_made_leaves_no_file(tmp_path, monkeypatch):
    # the interrupt lands when the file exists and Python has not yet returned from the
    # call that made it (a batch stopped with Ctrl-C once left .scenario.json.*.json so)
    target = tmp_path / "scenario.json"
    target.write_text("old")
    real_open = os.open

    def interrupted_open(path, flags, *args, **kwargs):
        fd = real_open(path, flags, *args, **kwargs)
        os.close(fd)
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "open", interrupted_open)
    with pytest.raises(KeyboardInterrupt):
        atomic_write(target, lambda p: p.write_text("new"))
    monkeypatch.undo()
    assert os.listdir(tmp_path) == ["scenario.json"] and target.read_text() == "old"


def test_the_writability_probes_name_the_option_and_the_reason(tmp_path):
    assert check_writable_dir(tmp_path / "new" / "out", "--out").is_dir()
    assert os.listdir(tmp_path / "new" / "out") == []          # the probe is gone
    (tmp_path / "file").write_text("")
    with pytest.raises(OutputError, match=r"^--out .*file: exists and is not a folder$"):
        check_writable_dir(tmp_path / "file", "--out")
    with pytest.raises(OutputError, match=r"^--out .*cannot write there: Not a directory$"):
        check_writable_dir(tmp_path / "file" / "sub", "--out")
    with pytest.raises(OutputError, match=r"^--out /proc/autoland-out: cannot write there: "):
        check_writable_dir(Path("/proc/autoland-out"), "--out")      # even as root
    with pytest.raises(OutputError, match=r"^--out /sys/autoland-out: cannot write there: "
                                          r"(Operation not permitted|Permission denied)$"):
        check_writable_dir(Path("/sys/autoland-out"), "--out")       # even as root
    with pytest.raises(OutputError, match=r"^--junit .*: cannot write"):
        check_writable_file(tmp_path / "file" / "junit.xml", "--junit")
    (tmp_path / "link.xml").symlink_to("/dev/null")
    with pytest.raises(OutputError, match="is a symbolic link"):
        check_writable_file(tmp_path / "link.xml", "--junit")
    with pytest.raises(OutputError, match="is a folder"):
        check_writable_file(tmp_path, "--junit")


def test_the_folder_lock_admits_one_holder_and_names_it(tmp_path):
    with FolderLock(tmp_path, "--out"):
        assert (tmp_path / LOCK_NAME).read_text().strip() == str(os.getpid())
        with pytest.raises(FolderInUse, match=rf"--out {tmp_path}: in use by another "
                                              rf"autoland batch \(pid {os.getpid()}\)"):
            FolderLock(tmp_path, "--out").acquire()
    assert not (tmp_path / LOCK_NAME).exists()
    with FolderLock(tmp_path):                    # free again
        pass


def test_the_folder_lock_holds_across_processes_and_dies_with_its_holder(tmp_path):
    code = ("import sys, time; from autoland.folderlock import FolderLock; "
            f"FolderLock({str(tmp_path)!r}).acquire(); print('held', flush=True); "
            "time.sleep(60)")
    holder = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        with pytest.raises(FolderInUse, match=f"pid {holder.pid}"):
            FolderLock(tmp_path).acquire()
    finally:
        holder.kill()
        holder.wait()
    with FolderLock(tmp_path):                    # the kernel dropped the dead holder's lock
        pass


def test_read_regular_refuses_special_files_before_reading_and_bounds_the_size(tmp_path):
    fifo = tmp_path / "fifo.yaml"
    os.mkfifo(fifo)
    box = {}
    t = threading.Thread(target=lambda: box.setdefault("r", _refusal(fifo)), daemon=True)
    t.start()
    t.join(5)
    assert box.get("r") == "is not a regular file (a device, FIFO or socket); give a file"
    assert _refusal(Path("/dev/zero")).startswith("is not a regular file")
    assert _refusal(tmp_path) == "is a folder, not a file"
    big = tmp_path / "big.yaml"
    big.write_bytes(b"x" * 2001)
    assert _refusal(big, 2000) == "is 2,001 bytes; a scenario file may be at most 2,000"
    assert read_regular(big, 2001) == b"x" * 2001
    assert read_regular(big, 10, prefix=True) == b"x" * 10
    t0 = time.perf_counter()
    sparse = tmp_path / "sparse.yaml"
    with open(sparse, "wb") as f:
        f.truncate(50_000_000)
    assert _refusal(sparse, 1_000_000).startswith("is 50,000,000 bytes")
    assert time.perf_counter() - t0 < 1.0


def _refusal(path: Path, limit: int = 1_000_000) -> str:
    try:
        read_regular(path, limit)
    except NotReadable as exc:
        return str(exc)
    return "read"


def test_the_manifest_lists_what_autoland_wrote(tmp_path):
    assert read_manifest(tmp_path) is None
    write_manifest(tmp_path, ["summary.json", "index.html"])
    assert read_manifest(tmp_path) == {"summary.json", "index.html", "manifest.json"}
    (tmp_path / "manifest.json").write_text('{"files": ["../../etc/passwd", ".x", "ok.png"]}')
    assert read_manifest(tmp_path) == {"ok.png"}          # never a path out of the folder
