"""Running the CLI: every command registered on the application, and the exit code of a run.

The application object and what the commands share live in :mod:`airship_cli.cli.common`; this module is
the one above the command modules (:mod:`airship_cli.cli.commands`), which it imports on first run.
"""

from __future__ import annotations

import importlib
import os
import sys

import typer

from airship_cli.cli.common import EXIT_INVALID_INPUT, EXIT_OK, app, err_console

__all__ = ["app", "run_app"]

# the module of each command (airship_cli.cli.commands imports them all)
COMMAND_MODULES = {"batch": "batch_cmd", "calibrate": "calibrate_cmd", "continue": "continue_cmd",
                   "info": "info_cmd", "plot": "plot_cmd", "simulate": "simulate_cmd", "validate": "validate_cmd"}


def _register_commands() -> None:
    """Import the command modules so that they register themselves on ``app``."""
    from airship_cli.cli import commands  # noqa: F401


def _named_command(argv: list[str]) -> str | None:
    """The command ``argv`` runs when it starts with a command's name (the root takes no option that a
    run needs before it), else None: the root's help, version, a misspelt name, shell completion."""
    completing = any(key.startswith("_") and key.endswith("_COMPLETE") for key in os.environ)
    return None if completing or not argv or argv[0] not in COMMAND_MODULES else argv[0]


def _register_for(argv: list[str]) -> None:
    """Register the one command ``argv`` runs, or all of them when it names none (typer then builds one
    command's parameters, not seven: ~20 ms of a start); what a run parses and prints is the same."""
    name = _named_command(argv)
    if name is None:
        _register_commands()
    else:
        importlib.import_module(f"airship_cli.cli.{COMMAND_MODULES[name]}")


def run_app(argv: list[str] | None = None) -> int:
    """Run the CLI and return its exit code (never raises for user errors)."""
    _register_for(sys.argv[1:] if argv is None else argv)
    try:
        code = app(args=argv, standalone_mode=False)  # returns the exit code of typer.Exit
    except typer.Exit as exc:
        return int(exc.exit_code or 0)
    except SystemExit as exc:  # click raises SystemExit on some paths
        return int(exc.code or 0)
    except typer.Abort:
        err_console.print("aborted", markup=False)
        return 130
    except Exception as exc:  # usage errors of the command-line parser (typer's click)
        if hasattr(exc, "show") and hasattr(exc, "exit_code"):
            exc.show()
            return EXIT_INVALID_INPUT
        raise
    return int(code) if isinstance(code, int) else EXIT_OK
