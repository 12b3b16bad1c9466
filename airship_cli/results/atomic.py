"""Write a file under a temporary name and rename it into place only when it is complete."""

from __future__ import annotations

import contextlib
import glob
import os
import re
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

from airship_cli.errors import InputError, OutputExistsError

_TMP_RESERVE = 48    # bytes of a temporary's name beyond the target's: ".<name>.<pid>@<host>.<random>.tmp"


def _host_name() -> str:
    """``socket.gethostname()``: the node name of ``uname`` where there is one (no socket import)."""
    if hasattr(os, "uname"):
        return os.uname().nodename
    import socket

    return socket.gethostname()


_HOST = re.sub(r"[^A-Za-z0-9-]", "", _host_name())[:16] or "host"
_LEGACY_AGE_S = 24 * 3600.0   # a temporary without the owner's pid (older versions) is stale after a day


def _check_name_length(path: Path) -> None:
    parent = path.parent if str(path.parent) else Path(".")
    try:
        name_max = os.pathconf(parent, "PC_NAME_MAX")
        path_max = os.pathconf(parent, "PC_PATH_MAX")
    except (OSError, ValueError):
        name_max, path_max = 255, 4096
    length = len(os.fsencode(path.name))
    if length + _TMP_RESERVE > name_max:
        raise InputError(f"the output file name is {length} bytes long; at most {name_max - _TMP_RESERVE} "
                         "are possible here", source=str(path)[:80] + ("…" if len(str(path)) > 80 else ""))
    if len(os.fsencode(str(path.absolute()))) + _TMP_RESERVE > path_max:
        raise InputError(f"the output path is longer than {path_max - _TMP_RESERVE} bytes",
                         source=str(path)[:80] + "…")


def check_output(path: str | Path, overwrite: bool) -> Path:
    """Raise a clear error before a run when ``path`` exists and overwriting was not asked for."""
    path = Path(path)
    _check_name_length(path)
    if path.is_dir():
        raise InputError("the output path is a folder", source=str(path))
    if path.exists() and not path.is_file():
        raise InputError("the output path exists and is not a regular file (a device or a pipe?)",
                         source=str(path))
    if path.exists() and not overwrite:
        raise OutputExistsError("the output file exists; pass --overwrite to replace it", source=str(path))
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.exists():
        raise InputError("the output folder does not exist", source=str(parent))
    if not parent.is_dir():
        raise InputError("the output folder is not a folder", source=str(parent))
    if not os.access(parent, os.W_OK | os.X_OK):
        raise InputError("the output folder is not writable", source=str(parent))
    return path


_DEFAULT_MODE = 0o666


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:         # e.g. EPERM: a process of another user has that pid
        return True
    return True


def _stale(tmp: Path, name: str) -> bool:
    """True for a temporary of ``name`` whose writer is gone: its pid (on this host) is not running,
    or, for a temporary without a pid (older versions), it is more than a day old."""
    middle = tmp.name[len(name) + 2: -len(".tmp")]
    owner = re.fullmatch(r"(\d+)@([A-Za-z0-9-]*)\.[^.]+", middle)
    if owner is not None:
        return owner.group(2) == _HOST and not _alive(int(owner.group(1)))
    if "@" in middle:
        return False
    try:
        return time.time() - tmp.stat().st_mtime > _LEGACY_AGE_S
    except OSError:
        return False


def remove_stale_temporaries(path: Path) -> list[Path]:
    """Remove the temporaries ``.<name>.*.tmp`` beside ``path`` left by writers that died (kill -9);
    return those removed. A temporary of a running writer is never touched."""
    parent = path.parent if str(path.parent) else Path(".")
    removed = []
    try:
        candidates = list(parent.glob(f".{glob.escape(path.name)}.*.tmp"))
    except OSError:
        return removed
    for tmp in candidates:
        if tmp.is_file() and not tmp.is_symlink() and _stale(tmp, path.name):
            with contextlib.suppress(OSError):
                tmp.unlink()
                removed.append(tmp)
    return removed


@contextlib.contextmanager
def atomic_path(path: str | Path, overwrite: bool) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; rename it to ``path`` only on success.

    The temporary, ``.<name>.<pid>@<host>.<random>.tmp``, names its writer, so that the next write to
    the same target removes the temporaries of writers that died before they could."""
    path = check_output(path, overwrite)
    remove_stale_temporaries(path)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.{os.getpid()}@{_HOST}.", suffix=".tmp",
                                   dir=path.parent or ".")
    except OSError as exc:      # e.g. a folder that became read-only, or a full disk
        raise InputError(f"cannot write into the output folder: {exc.strerror or exc}",
                         source=str(path.parent)) from None
    os.close(fd)
    tmp_path = Path(tmp)
    os.chmod(tmp_path, _DEFAULT_MODE & ~_umask())  # mkstemp makes 0600; results are ordinary files
    try:
        yield tmp_path
        os.replace(tmp_path, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            tmp_path.unlink()
        raise
