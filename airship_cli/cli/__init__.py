"""Command-line interface: `airship COMMAND ...`.

One module per command; each is a thin wrapper that parses options, calls one library function and
prints. Library errors become clear messages and exit codes here (0 ok, 1 run failed, 2 invalid input).
"""

from __future__ import annotations

import os
import sys

# One BLAS thread for the command line, set before numpy loads OpenBLAS (a user's setting wins). Its
# matrices are small (8×8 to a few hundred): the first LAPACK call of a run would start OpenBLAS's pool
# of threads, which then spin for nothing (0.2-0.5 s CPU per command, far more on a loaded machine);
# continuation and flights run under one BLAS thread anyway (continuation/threads.py), with the same bits.
_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
for _variable in _THREAD_VARIABLES:
    os.environ.setdefault(_variable, "1")
# pinned for good only if no BLAS was loaded before these were read (numpy not yet imported)
_PINNED = "numpy" not in sys.modules and all(os.environ[v] == "1" for v in _THREAD_VARIABLES)
# pydantic looks for plugins in the entry points of every installed distribution when it builds its
# first model (reading all their metadata); the CLI uses none (a user's setting wins).
os.environ.setdefault("PYDANTIC_DISABLE_PLUGINS", "__all__")

from airship_cli.cli.app import app, run_app  # noqa: E402  (after the BLAS threads are set)
from airship_cli.continuation import threads  # noqa: E402

if _PINNED:
    threads.declare_pinned_by_environment()

__all__ = ["app", "main"]


def main(argv: list[str] | None = None) -> None:
    """Entry point of the ``airship`` console script."""
    sys.exit(run_app(argv))
