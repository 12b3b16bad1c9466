"""Write a file under a temporary name and rename it into place only when it is complete."""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

from airship_cli.errors import InputError, OutputExistsError


def check_output(path: str | Path, overwrite: bool) -> Path:
    """Raise a clear error before a run when ``path`` exists and overwriting was not asked for."""
    path = Path(path)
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


@contextlib.contextmanager
def atomic_path(path: str | Path, overwrite: bool) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; rename it to ``path`` only on success."""
    path = check_output(path, overwrite)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent or ".")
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
