"""Batch tasks and what runs them on a worker; one :class:`Kind` per kind of scenario.

A task travels to a worker as plain data (the scenario's YAML text and the folder that resolves
its relative paths), never as live objects; the worker validates and runs it and sends back an
:class:`Outcome`: the result file's bytes (encoded by the kind's own writer into a scratch folder
of the worker, so that the client only copies bytes into place) and its digest, or the error
message. Adding a kind of task means adding one :class:`Kind` to :func:`kinds`.
"""

from __future__ import annotations

import functools
import socket
import tempfile
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from airship_cli.batch.fingerprint import continuation_inputs
from airship_cli.batch.kind import Kind, deferred
from airship_cli.batch.simulation_kind import simulation_kind
from airship_cli.errors import AirshipError, InputError, exception_where
from airship_cli.scenario import scenario_from_text

OK, FAILED, CACHED, NOT_RUN = "ok", "failed", "cached", "not run"
_write_result = deferred("airship_cli.results", "write_result")


@dataclass(frozen=True)
class Task:
    """One scenario run of a batch."""

    name: str                                   # unique in the batch; the result file is <name>.h5
    kind: str                                   # a key of kinds()
    text: str                                   # the scenario's YAML text
    source: str                                 # where the text came from (for messages)
    base_dir: str                               # resolves relative paths inside the text
    values: tuple[tuple[str, Any], ...] = ()    # sweep key -> value as written (empty for plain files)
    inputs: str = ""                            # fingerprint of everything the run reads ("" = unknown)


@dataclass(frozen=True)
class Outcome:
    """What became of a task: its status, its result file and digest (on the way back) or its error."""

    name: str
    status: str                  # OK, FAILED, CACHED or NOT_RUN
    error: str = ""
    error_type: str = ""
    elapsed_s: float = 0.0       # run time on the worker
    worker: str = ""
    payload: bytes | None = None  # the result file's bytes, until the client has written them
    digest: Any = None            # what the summary keeps of the result, until the client has taken it

    def stored(self) -> Outcome:
        """The outcome as the report keeps it (without the bytes and the digest)."""
        return replace(self, payload=None, digest=None)


def _continuation_kind() -> Kind:
    return Kind(
        name="continuation",
        detect=lambda data: "continuation" in data,
        validate=lambda text, source, base: scenario_from_text(text, source, base),
        run=deferred("airship_cli.maneuver.run", "run_continuation"),
        write=lambda result, path: _write_result(result, path, overwrite=True),
        read=deferred("airship_cli.results", "read_result"),
        digest=deferred("airship_cli.batch.digest", "digest"),
        inputs=continuation_inputs,
    )


@functools.cache
def kinds() -> dict[str, Kind]:
    """Every kind of task this installation can run, by name (the first whose ``detect`` says yes wins)."""
    return {k.name: k for k in (simulation_kind(), _continuation_kind())}


def kind_of(data: dict) -> Kind | None:
    """The kind a parsed scenario mapping belongs to (None when none claims it)."""
    return next((k for k in kinds().values() if k.detect(data)), None)


def _message(exc: BaseException) -> str:
    if isinstance(exc, InputError):
        return exc.describe()
    if isinstance(exc, AirshipError):
        return str(exc)
    return exception_where(exc)


def _worker_name() -> str:
    try:
        from distributed import get_worker

        return str(get_worker().address)
    except (ImportError, ValueError):  # not on a Dask worker (e.g. called directly)
        return socket.gethostname()


def file_image(kind: Kind, result: Any) -> bytes:
    """The bytes of the result file, written by the kind's writer in a scratch folder and removed."""
    with tempfile.TemporaryDirectory(prefix="airship-batch-") as scratch:
        path = Path(scratch) / "result.h5"
        kind.write(result, path)
        return path.read_bytes()


def run_task(task: Task) -> Outcome:
    """Validate and run one task; every exception becomes a FAILED outcome (runs on a worker)."""
    started = time.perf_counter()
    worker = _worker_name()
    try:
        kind = kinds()[task.kind]
        result = kind.run(kind.validate(task.text, task.source, Path(task.base_dir)))
        payload, digest = file_image(kind, result), kind.digest(result)
    except Exception as exc:  # a task's failure must never stop the batch
        return Outcome(task.name, FAILED, error=_message(exc), error_type=type(exc).__name__,
                       elapsed_s=time.perf_counter() - started, worker=worker)
    return Outcome(task.name, OK, elapsed_s=time.perf_counter() - started, worker=worker, payload=payload,
                   digest=digest)
