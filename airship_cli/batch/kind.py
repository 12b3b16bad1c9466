"""What a kind of batch task is: how its scenarios are recognised, validated, run, written and read.

Below both :mod:`airship_cli.batch.tasks` (the registry of kinds and what runs a task) and each kind's
own module (:mod:`airship_cli.batch.simulation_kind`), so that neither imports the other.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class Kind:
    """How one kind of scenario is validated, run, written and read back."""

    name: str
    detect: Callable[[dict], bool]                 # does a parsed scenario mapping belong to this kind?
    validate: Callable[[str, str, Path], Any]      # (text, source, base_dir) -> validated scenario
    run: Callable[[Any], Any]                      # validated scenario -> result object (on the worker)
    write: Callable[[Any, Path], Any]              # result -> file (the kind's own writer)
    read: Callable[[Path], Any]                    # file -> result (raises when incomplete or foreign)
    digest: Callable[[Any], Any]                   # result -> what the batch summary keeps of it
    inputs: Callable[[Any], list[bytes]] = lambda scenario: []   # the files a run reads besides its text


def deferred(module: str, name: str) -> Callable[..., Any]:
    """``module.name``, imported at its first call.

    A kind's ``run``, ``write`` and ``read`` load the solver, the flight integrator and HDF5; planning
    and validating a batch (``airship validate`` of a sweep) need only ``detect`` and ``validate``, so
    those three are bound here and imported on the worker that runs a task.
    """
    def call(*args, **kwargs):
        return getattr(importlib.import_module(module), name)(*args, **kwargs)

    call.__qualname__ = call.__name__ = f"{module}.{name}"
    return call
