"""The typer application, the options and consoles its commands share, and the mapping of library errors
to exit codes.

Every command module (``*_cmd.py``) imports this module and registers itself on :data:`app`;
:mod:`airship_cli.cli.app` imports the command modules and runs the application, so nothing here imports a
command (no import cycle).
"""

from __future__ import annotations

import functools
import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.console import Console
from rich.markup import escape
from rich.text import Text

import airship_cli
from airship_cli.errors import MAX_MESSAGE_CHARS, AirshipError, InputError, exception_where, excerpt

EXIT_OK = 0
EXIT_RUN_FAILED = 1
EXIT_INVALID_INPUT = 2
EXIT_INTERRUPTED = 130
EXIT_CLOSED_PIPE = 141   # 128 + SIGPIPE: what the shell reports for a writer whose reader left (`| head`)

app = typer.Typer(
    name="airship",
    help="Maneuver design for airships by constrained continuation and bifurcation analysis.",
    no_args_is_help=True,
    add_completion=True,            # --install-completion / --show-completion for the user's shell
    pretty_exceptions_enable=False,
    rich_markup_mode=None,          # plain click help: no "<bool>" beside flags
    context_settings={"help_option_names": ["-h", "--help"]},   # inherited by every command
)

# emoji codes (``:smile:``) and markup (``[bold]``) in paths and user text are printed as written: both are
# off on every console; the few styled words are rich Text objects or explicit markup=True with escape()
err_console = Console(stderr=True, highlight=False, soft_wrap=True, emoji=False, markup=False)

# options shared by the commands that write one result file
OutputOption = Annotated[Path | None, typer.Option(
    "-o", "--output", help="Result file (default: <scenario name>.h5).")]
OverwriteOption = Annotated[bool, typer.Option("--overwrite", help="Replace an existing result file.")]
QuietOption = Annotated[bool, typer.Option("-q", "--quiet", help="Print only the file written.")]
VerboseOption = Annotated[bool, typer.Option("-v", "--verbose", help="Print more detail (run statistics).")]
# tables written to files and pipes are never cut: rich wraps or cuts at the console width, so a pipe
# gets one wider than any table (a table takes only the width it needs; lines are not padded)
PIPE_WIDTH = 100_000


def out_console() -> Console:
    """Console for a command's results: the terminal's width, or PIPE_WIDTH in pipes and files."""
    console = Console(highlight=False, emoji=False, markup=False)
    return console if console.is_terminal else Console(highlight=False, emoji=False, markup=False,
                                                       width=PIPE_WIDTH)


def styled(style: str, text: str, rest: str = "") -> Text:
    """``text`` in ``style`` followed by plain ``rest``: user text is never read as markup."""
    return Text.assemble((text, style), rest)


def _version_callback(value: bool) -> None:
    if value:
        typer.echo(f"airship {airship_cli.__version__}")
        raise typer.Exit(EXIT_OK)


@app.callback()
def root(
    version: bool = typer.Option(False, "-V", "--version", callback=_version_callback, is_eager=True,
                                 help="Print the version and exit."),
) -> None:
    """Maneuver design for airships by constrained continuation and bifurcation analysis."""


def check_verbosity(verbose: bool, quiet: bool) -> None:
    """-v and -q together are a usage error (exit 2)."""
    if verbose and quiet:
        raise InputError("-v/--verbose and -q/--quiet contradict each other; give one", key="--verbose")


def _silence_stdout() -> None:
    """Point stdout at /dev/null so that the interpreter's final flush into the closed pipe stays quiet."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):  # stdout already replaced (tests capture it): nothing to flush
        pass
    finally:
        os.close(devnull)


def report_errors(command: Callable[..., Any]) -> Callable[..., Any]:
    """Decorator for command functions: turn library errors into a message and an exit code."""

    @functools.wraps(command)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return command(*args, **kwargs)
        except InputError as exc:
            err_console.print(f"[bold red]error:[/] {escape(exc.describe())}", markup=True)
            raise typer.Exit(EXIT_INVALID_INPUT) from None
        except AirshipError as exc:
            err_console.print(f"[bold red]run failed:[/] {escape(excerpt(str(exc), MAX_MESSAGE_CHARS))}", markup=True)
            raise typer.Exit(exc.exit_code) from None
        except KeyboardInterrupt:
            err_console.print("[bold red]interrupted[/]; no result file was written", markup=True)
            raise typer.Exit(EXIT_INTERRUPTED) from None
        except BrokenPipeError:  # the reader closed the pipe (`airship info -v | head -3`): not a bug
            _silence_stdout()
            raise typer.Exit(EXIT_CLOSED_PIPE) from None
        except (typer.Exit, typer.Abort, SystemExit):
            raise
        except Exception as exc:  # a bug: say what and where, without a traceback (AIRSHIP_DEBUG=1 shows it)
            if os.environ.get("AIRSHIP_DEBUG"):
                raise
            what = escape(excerpt(exception_where(exc), MAX_MESSAGE_CHARS))
            err_console.print(f"[bold red]internal error:[/] {what} "
                              "(please report it; AIRSHIP_DEBUG=1 prints the traceback)", markup=True)
            raise typer.Exit(EXIT_RUN_FAILED) from None

    return wrapper
