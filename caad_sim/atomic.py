"""Every file caad-sim writes goes through here: written beside its target under a fresh name and
renamed onto it, so a killed writer leaves the old file or none, never half of one, and a symlink
planted at the target is replaced, never followed. New files get the mode the umask allows, as
`open()` would give them (mkstemp alone makes them 0600, unreadable to a team)."""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextmanager
def replacing(path: str | Path):
    """A temporary file beside `path` to write (its name is yielded), moved onto `path` once the
    block ends without an exception. `path` itself is never opened, so a link there is not followed."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.fchmod(fd, 0o666 & ~_umask())
        os.close(fd)
        yield tmp
        if path.is_dir() and not path.is_symlink():
            raise IsADirectoryError(21, "Is a directory (expected a file there)", str(path))
        os.replace(tmp, path)
    finally:
        if os.path.lexists(tmp):
            os.unlink(tmp)


def write_bytes_atomic(path: str | Path, data: bytes) -> None:
    with replacing(path) as tmp, open(tmp, "wb") as f:
        f.write(data)


def write_text_atomic(path: str | Path, text: str) -> None:
    write_bytes_atomic(path, text.encode("utf-8"))


def write_json_atomic(path: str | Path, obj, indent: int | None = 2) -> None:
    write_text_atomic(path, json.dumps(obj, indent=indent) + "\n")


MANIFEST = "manifest.json"  # a data folder's (collect, pdms): its files with their sha256


def file_hash(path: str | Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def write_manifest(folder: str | Path, manifest: dict) -> None:
    write_text_atomic(Path(folder) / MANIFEST, json.dumps(manifest, indent=2, sort_keys=True) + "\n")


def unlink_link(path: str | Path) -> None:
    """Remove whatever stands at `path` before a library opens it by name (Rerun's `save`): a
    planted symlink goes, its target is left alone."""
    p = Path(path)
    if p.is_symlink() or (p.exists() and not p.is_dir()):
        p.unlink()


def open_nofollow(path: str | Path, flags: int, mode: int = 0o644) -> int:
    """os.open that refuses a symlink at `path` (O_NOFOLLOW) instead of writing through it."""
    return os.open(path, flags | getattr(os, "O_NOFOLLOW", 0), mode)


class FolderLock:
    """One writer per folder: an exclusive flock on `path` (the OS drops it when its holder dies, so
    a SIGKILLed writer leaves no stale lock), with the holder's pid inside for the refusal."""

    def __init__(self, path: str | Path, what: str):
        self.path, self.what = Path(path), what
        self.fd: int | None = None

    def acquire(self) -> FolderLock:
        import fcntl

        from caad_sim.core.errors import SpecError

        try:
            fd = open_nofollow(self.path, os.O_RDWR | os.O_CREAT)
        except OSError as e:
            raise SpecError(self.path, "<file>", f"a lock file caad-sim can take, not a link or a folder "
                            f"({e.strerror})") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            holder = os.pread(fd, 64, 0).decode(errors="replace").strip() or "?"
            os.close(fd)
            raise SpecError(self.path.parent, "--out", f"a {self.what} no other run is writing ({holder} holds "
                            "it; wait for it to end or choose another --out)") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"pid {os.getpid()}\n".encode(), 0)
        self.fd = fd
        return self

    def release(self) -> None:
        if self.fd is not None:
            os.close(self.fd)  # releases the flock
            self.fd = None

    def __enter__(self) -> FolderLock:
        return self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()


@contextmanager
def staged_folder(path: str | Path, last: str):
    """A fresh folder beside `path` to fill (yielded); when the block ends without an exception its
    files are renamed into `path` one by one, `last` (the file that makes the folder usable, such as
    a checkpoint's config.json) after all the others. A writer killed at any moment leaves either
    no `last` or every file it goes with; files already in `path` that the stage does not hold stay."""
    import shutil

    path = Path(path)
    path.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp"))
    os.chmod(tmp, 0o777 & ~_umask())
    try:
        yield tmp
        names = sorted(p.name for p in tmp.iterdir() if p.name != last)
        for name in names + ([last] if (tmp / last).exists() else []):
            os.replace(tmp / name, path / name)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
