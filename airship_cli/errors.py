"""Exception types of airship_cli.

Library code raises these; only the CLI turns them into messages and exit codes:
- :class:`InputError` and its subclasses: the user's input is invalid (exit code 2);
- :class:`RunError` and its subclasses: a valid run failed (exit code 1).
"""

from __future__ import annotations

import traceback
from pathlib import Path

MAX_MESSAGE_CHARS = 1000  # an echoed value is cut to an excerpt: a message never repeats a huge input
MAX_KEY_CHARS = 120


def excerpt(text: str, limit: int) -> str:
    """``text`` cut to at most ``limit`` characters (the cut marked with "…")."""
    text = str(text)
    return text if len(text) <= limit else text[: limit - 1] + "…"


class AirshipError(Exception):
    """Base class of every error this package raises on purpose."""

    exit_code = 1


class InputError(AirshipError):
    """Invalid user input: a scenario, vehicle or option that cannot be used.

    ``source`` names the file, ``key`` the dotted key path inside it and ``line`` the 1-based line
    when known, so that the message can point at the place to fix.
    """

    exit_code = 2

    def __init__(self, message: str, *, source: str | None = None, key: str | None = None,
                 line: int | None = None, column: int | None = None) -> None:
        self.message = excerpt(message, MAX_MESSAGE_CHARS)
        self.source = source
        self.key = excerpt(key, MAX_KEY_CHARS) if key is not None else None
        self.line = line
        self.column = column
        super().__init__(self.describe())

    def describe(self) -> str:
        where = []
        if self.source:
            at = f":{self.line}" + (f":{self.column}" if self.column else "") if self.line else ""
            where.append(str(self.source) + at)
        if self.key:
            where.append(f"key '{self.key}'")
        prefix = ", ".join(where)
        return f"{prefix}: {self.message}" if prefix else self.message


class ScenarioError(InputError):
    """A scenario file is invalid."""


class VehicleError(InputError):
    """A vehicle file is invalid."""


class ResultFileError(InputError):
    """A result file cannot be read (missing, not ours, or of an unknown schema)."""


class RunError(AirshipError):
    """A valid run could not be completed."""

    exit_code = 1


class ConvergenceError(RunError):
    """A Newton solve did not converge; ``residual_norm`` says how far it got."""

    def __init__(self, message: str, *, residual_norm: float | None = None,
                 iterations: int | None = None) -> None:
        self.residual_norm = residual_norm
        self.iterations = iterations
        super().__init__(message)


class OutputExistsError(InputError):
    """The output file exists and overwriting was not asked for."""


def exception_where(exc: BaseException) -> str:
    """``Type: message (at file:line)`` of the innermost frame: an unexpected error, told without a traceback."""
    frames = traceback.extract_tb(exc.__traceback__)
    at = f" (at {Path(frames[-1].filename).name}:{frames[-1].lineno})" if frames else ""
    return f"{type(exc).__name__}: {exc}{at}"
