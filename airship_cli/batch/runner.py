"""Run a batch on Dask (dask.distributed): a local cluster sized to the cores, or a given scheduler.

Workers receive plain tasks and return outcomes (a result file's bytes and digest, or an error);
only this client writes into the output folder, each file atomically (temporary name, then rename),
so an interrupt never leaves a half-written file. A task whose result file exists, reads back and
carries the task's input fingerprint (:mod:`.fingerprint`: tool version, scenario text, vehicle and
referenced files) is not run again.
"""

from __future__ import annotations

import contextlib
import logging
import os
import threading
import time
import uuid
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

from airship_cli.batch.fingerprint import store_fingerprint, stored_fingerprint
from airship_cli.batch.plan import BatchPlan
from airship_cli.batch.summary import write_summary
from airship_cli.batch.tasks import CACHED, FAILED, NOT_RUN, OK, Outcome, Task, kinds, run_task
from airship_cli.errors import AirshipError, InputError, RunError
from airship_cli.results.atomic import atomic_path

SUMMARY_NAME = "summary.h5"
QUIET_SCHEDULER = {"dashboard_address": "127.0.0.1:0"}  # no dashboard; its bare HTTP server on a free port
Notify = Callable[[Outcome, int, int], None]   # (outcome, tasks finished, tasks in the batch)


@dataclass
class BatchReport:
    """Every task's outcome (in the plan's order) and the digest of every result."""

    plan: BatchPlan
    out_dir: Path
    outcomes: list[Outcome]
    digests: dict[str, Any] = field(default_factory=dict)
    elapsed_s: float = 0.0
    cluster: str = ""
    interrupted: bool = False
    summary_path: Path | None = None

    def count(self, status: str) -> int:
        return sum(o.status == status for o in self.outcomes)

    @property
    def failed(self) -> list[Outcome]:
        return [o for o in self.outcomes if o.status == FAILED]


def result_path(out_dir: Path, task: Task) -> Path:
    return out_dir / f"{task.name}.h5"


def available_cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not on Linux
        return os.cpu_count() or 1


def _prepare(out_dir: str | Path) -> Path:
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError("the output path exists and is not a folder", source=str(out))
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"cannot create the output folder: {exc}", source=str(out)) from None
    return out


def _cached(task: Task, path: Path) -> tuple[Outcome, Any] | None:
    """A complete result of this very task (same inputs fingerprint and scenario text), or None."""
    if not path.is_file() or not task.inputs or stored_fingerprint(path) != task.inputs:
        return None
    kind = kinds()[task.kind]
    try:
        result = kind.read(path)
    except (AirshipError, OSError, KeyError, ValueError):  # incomplete or foreign: run it again
        return None
    if getattr(result, "scenario_text", task.text) != task.text:
        return None  # made from another scenario text: stale
    if not getattr(result, "complete", True):
        return None  # written by an interrupted run: run it again
    outcome = Outcome(task.name, CACHED, elapsed_s=float(getattr(result, "elapsed_s", 0.0)))
    return outcome, kind.digest(result)


def _collect(future, task: Task) -> Outcome:
    try:
        return future.result()
    except Exception as exc:  # worker lost, result not deserializable …: the task failed, not the batch
        return Outcome(task.name, FAILED, error=f"{type(exc).__name__}: {exc}", error_type=type(exc).__name__)


def _store(task: Task, outcome: Outcome, out_dir: Path) -> tuple[Outcome, Any]:
    """Write a successful outcome's result file (its bytes, atomically) and keep its digest."""
    try:
        with atomic_path(result_path(out_dir, task), overwrite=True) as tmp:
            tmp.write_bytes(outcome.payload)
            if task.inputs:
                store_fingerprint(tmp, task.inputs)
    except (AirshipError, OSError, RuntimeError, ValueError) as exc:   # h5py raises OSError mostly
        return replace(outcome.stored(), status=FAILED, error=f"cannot write the result: {exc}",
                       error_type=type(exc).__name__), None
    return outcome.stored(), outcome.digest


SCHEDULER_SCHEMES = ("tcp", "tls")
CONNECT_TIMEOUT_S = 10.0
CLUSTER_START_ATTEMPTS = 3     # a local cluster whose nanny fails to start (a worker killed early) is retried
TASK_RETRIES = 2               # Dask retries of a task that raised on its worker


def check_scheduler_address(address: str) -> str:
    """``tcp://host:port`` or ``tls://host:port``, else InputError naming --scheduler.

    A scheduler receives the batch's tasks pickled and its workers run them: name only schedulers
    you trust."""
    expected = "expected tcp://host:port or tls://host:port (the address of a Dask scheduler)"
    try:
        parts = urlsplit(address)
        port = parts.port
    except ValueError:
        raise InputError(f"{address!r}: {expected}", key="--scheduler") from None
    if parts.scheme not in SCHEDULER_SCHEMES or not parts.hostname or port is None or port == 0 \
            or parts.path not in ("", "/") or parts.query or parts.fragment or parts.username or parts.password:
        raise InputError(f"{address!r}: {expected}", key="--scheduler")
    return address


@dataclass(frozen=True)
class TlsFiles:
    """The PEM files of a TLS connection to a scheduler: the CA that signed the scheduler's
    certificate, and the client's certificate and key (the key may be inside the certificate file)."""

    ca_file: Path
    cert: Path | None = None
    key: Path | None = None

    def check(self) -> TlsFiles:
        """Every named file readable, else InputError naming its option."""
        for option, path in (("--tls-ca-file", self.ca_file), ("--tls-cert", self.cert), ("--tls-key", self.key)):
            if path is not None and not Path(path).is_file():
                raise InputError("not a readable file (expected a PEM file)", source=str(path), key=option)
        if self.key is not None and self.cert is None:
            raise InputError("--tls-key needs --tls-cert (the client certificate it belongs to)", key="--tls-key")
        return self


def _security(address: str, tls: TlsFiles | None = None):
    """TLS settings for a tls:// address: the files of ``tls`` when given, else Dask's own
    (``distributed.comm.tls.*`` of the Dask config, e.g. DASK_DISTRIBUTED__COMM__TLS__CA_FILE,
    ...__CLIENT__CERT, ...__CLIENT__KEY); None for tcp://."""
    if not address.startswith("tls://"):
        return None
    from distributed.security import Security

    if tls is not None:
        files = tls.check()
        return Security(tls_ca_file=str(files.ca_file), require_encryption=True,
                        tls_client_cert=None if files.cert is None else str(files.cert),
                        tls_client_key=None if files.key is None else str(files.key))
    security = Security()
    if not security.tls_ca_file:
        raise InputError("a tls:// scheduler needs TLS settings: give --tls-ca-file (and --tls-cert, --tls-key), "
                         "or set distributed.comm.tls.ca-file (and client.cert, client.key) in the Dask config or "
                         "the DASK_DISTRIBUTED__COMM__TLS__* environment variables", key="--scheduler")
    return security


def _connect(address: str, tls: TlsFiles | None = None):
    """A client of the scheduler at ``address``, connected within CONNECT_TIMEOUT_S (plus a margin) of
    wall time whatever answers there: Dask's own timeout does not bound a server that accepts the
    connection and then says nothing a Dask client understands."""
    from distributed import Client

    security = _security(address, tls)
    outcome: dict[str, Any] = {}

    def connect() -> None:
        try:
            outcome["client"] = Client(address, timeout=f"{CONNECT_TIMEOUT_S:g}s", set_as_default=False,
                                       security=security)
        except BaseException as exc:  # noqa: BLE001 - handed to the caller's thread
            outcome["error"] = exc

    thread = threading.Thread(target=connect, name="airship-dask-connect", daemon=True)
    thread.start()
    thread.join(CONNECT_TIMEOUT_S + 5.0)
    if thread.is_alive():
        raise RunError(f"no Dask scheduler answered at {address} within {CONNECT_TIMEOUT_S:g} s (is it a Dask "
                       "scheduler?)")
    if "client" in outcome:
        return outcome["client"]
    try:
        raise outcome["error"]
    except (OSError, TimeoutError) as exc:
        raise RunError(f"cannot reach a Dask scheduler at {address} within {CONNECT_TIMEOUT_S:g} s: "
                       f"{exc or type(exc).__name__}") from None
    except Exception as exc:  # noqa: BLE001 - e.g. not a Dask server there (garbage decoded as a huge frame)
        raise RunError(f"the server at {address} does not answer as a Dask scheduler "
                       f"({type(exc).__name__}: {str(exc)[:200]})") from None


def _local_cluster(n: int, processes: bool):
    from distributed import LocalCluster

    extra = {"preload": ["airship_cli.batch.worker_setup"]} if processes else {}
    for attempt in range(1, CLUSTER_START_ATTEMPTS + 1):
        try:
            return LocalCluster(n_workers=n, threads_per_worker=1, processes=processes, dashboard_address=None,
                                scheduler_kwargs=QUIET_SCHEDULER, silence_logs=logging.ERROR, **extra)
        except (RuntimeError, OSError, TimeoutError) as exc:   # "Nanny failed to start", a port taken ...
            if attempt == CLUSTER_START_ATTEMPTS:
                raise RunError(f"the local Dask cluster did not start ({CLUSTER_START_ATTEMPTS} attempts): "
                               f"{exc}") from None
            time.sleep(0.5 * attempt)
    raise AssertionError("unreachable")  # pragma: no cover


@contextlib.contextmanager
def dask_client(workers: int | None, scheduler: str | None, n_tasks: int,
                processes: bool = True, tls: TlsFiles | None = None) -> Iterator[Any]:
    """A Dask client: on the scheduler at ``scheduler`` (over TLS with ``tls``'s files or Dask's TLS
    settings for tls://), or on a new local cluster of 1-thread workers."""
    from distributed import Client

    if scheduler:
        with _connect(check_scheduler_address(scheduler), tls) as client:
            yield client
        return
    n = max(1, min(workers or available_cores(), n_tasks))
    with _local_cluster(n, processes) as cluster, Client(cluster, set_as_default=False) as client:
        yield client


def _run_pending(client, pending: list[Task], record: Callable[[Outcome, Any], None], out_dir: Path) -> None:
    from distributed import as_completed

    run_id = uuid.uuid4().hex[:8]
    futures = {client.submit(run_task, task, key=f"airship-batch-{run_id}-{task.name}", pure=False,
                             retries=TASK_RETRIES): task
               for task in pending}
    try:
        for future in as_completed(list(futures), loop=client.loop):
            task = futures[future]
            outcome = _collect(future, task)
            if outcome.status == OK:
                record(*_store(task, outcome, out_dir))
            else:
                record(outcome, None)
            future.release()
    finally:
        client.cancel([f for f in futures if not f.done()])


def _check_options(workers: int | None, scheduler: str | None, tls: TlsFiles | None = None) -> None:
    if workers is not None and scheduler:
        raise InputError("give --workers (a local cluster) or --scheduler (an existing one), not both")
    if workers is not None and workers < 1:
        raise InputError("--workers must be at least 1")
    if scheduler:
        check_scheduler_address(scheduler)
    if tls is not None:
        if not (scheduler or "").startswith("tls://"):
            raise InputError("--tls-ca-file, --tls-cert and --tls-key are for a --scheduler tls://host:port",
                             key="--tls-ca-file")
        tls.check()


def _pending(plan: BatchPlan, out: Path, rerun: bool, record: Callable[[Outcome, Any], None]) -> list[Task]:
    """The tasks to run; complete ones are recorded as CACHED (unless ``rerun``)."""
    pending = []
    for task in plan.tasks:
        cached = None if rerun else _cached(task, result_path(out, task))
        if cached is None:
            pending.append(task)
        else:
            record(*cached)
    return pending


def _cluster_label(workers: int | None, scheduler: str | None, n_tasks: int) -> str:
    if scheduler:
        return f"scheduler {scheduler}"
    n = max(1, min(workers or available_cores(), n_tasks))
    return f"local cluster of {n} worker{'s' if n != 1 else ''}"


def run_batch(plan: BatchPlan, out_dir: str | Path, *, workers: int | None = None, scheduler: str | None = None,
              rerun: bool = False, notify: Notify | None = None, processes: bool = True,
              tls: TlsFiles | None = None) -> BatchReport:
    """Run every task not already complete in ``out_dir``; write each result and ``summary.h5``.

    A failed task is recorded with its error and does not stop the others. On an interrupt
    (KeyboardInterrupt) the tasks not finished are recorded as NOT_RUN, the summary is written
    and the report returned with ``interrupted`` set. ``tls``: the PEM files of a tls:// scheduler.
    """
    _check_options(workers, scheduler, tls)
    started = time.perf_counter()
    out = _prepare(out_dir)
    done: dict[str, Outcome] = {}
    report = BatchReport(plan=plan, out_dir=out, outcomes=[])

    def record(outcome: Outcome, summary: Any) -> None:
        done[outcome.name] = outcome
        if summary is not None:
            report.digests[outcome.name] = summary
        if notify is not None:
            notify(outcome, len(done), len(plan.tasks))

    try:
        pending = _pending(plan, out, rerun, record)
        if pending:
            report.cluster = _cluster_label(workers, scheduler, len(pending))
            with dask_client(workers, scheduler, len(pending), processes, tls) as client:
                _run_pending(client, pending, record, out)
    except KeyboardInterrupt:
        report.interrupted = True
    except RunError:   # no cluster (it did not start, or no scheduler answered): the summary still tells
        _finish(report, plan, done, started, out)
        raise
    return _finish(report, plan, done, started, out)


def _finish(report: BatchReport, plan: BatchPlan, done: dict[str, Outcome], started: float,
            out: Path) -> BatchReport:
    """Every task's outcome (NOT_RUN when it did not finish) and summary.h5 written."""
    report.outcomes = [done.get(t.name, Outcome(t.name, NOT_RUN)) for t in plan.tasks]
    report.elapsed_s = time.perf_counter() - started
    report.summary_path = write_summary(report, out / SUMMARY_NAME)
    return report
