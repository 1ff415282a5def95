"""The ``mrctl`` command group: subcommands, ``--version``, and one-line errors.

Every error prints one line ``mrctl: error: ...`` to stderr, with no traceback, and
exits with 2 (bad command line or input: any `mrctl.exceptions` input error, a file that
is missing or not a regular file, a size limit) or 1 (the work failed: a diverging
simulation, an output that cannot be written, out of memory); see `_common`. An
exception mrctl did not expect is a bug: exit 1 with a one-line message and the hint to
rerun with ``mrctl --traceback ...`` (or ``MRCTL_DEBUG=1``), which shows the traceback.

The subcommands are imported when invoked (`COMMANDS`), so that ``mrctl --help`` and
each command start without importing the others' dependencies; the group's help lists
their one-line summaries from `COMMANDS` (tests/test_startup.py checks they match).
"""

from __future__ import annotations

import contextvars
import importlib
import os
import sys
from collections.abc import Sequence
from typing import Any

import click

from .. import __version__
from .._files import ALLOW_PATHS
from ..exceptions import MrctlError, SimulationError
from ._common import EXIT_INTERRUPTED, EXIT_RUNTIME, EXIT_USAGE, one_line

__all__ = ["cli", "main", "COMMANDS"]

#: Subcommand name -> (module of ``mrctl.cli``, its one-line summary: the
#: ``get_short_help_str`` of the command, tests/test_startup.py checks it).
COMMANDS: dict[str, tuple[str, str]] = {
    "batch": ("batch", "Run the Monte Carlo study of CASE (a .toml case file or a shipped "
                       "case name)."),
    "ida": ("ida", "Incremental dynamic analysis of CASE (a .toml case file or a shipped "
                   "case name): the case's structure, dampers and integration settings "
                   "under a record set scaled to each level, for each controller; then "
                   "lognormal fragilities of the drift limit states and, with "
                   "--design-level, the median drift and the probability of exceeding "
                   "each limit there, per controller, with bootstrap bands."),
    "identify": ("identify", "Fit a damper model to a test by bounded least squares on "
                             "force (Rust simulations)."),
    "qft": ("qft", "Quantitative feedback theory (seed chapter 6): the seed's designs "
                   "against bounds."),
    "records": ("records", "Ground-motion records: the bundled ones, and any file mrctl "
                           "reads."),
    "reproduce": ("reproduce", "Reproduce the seed's tables and figures on the bundled "
                               "data."),
    "simulate": ("simulate", "Simulate a preset building with MR dampers under a ground "
                             "motion (RK4, Rust)."),
}


_NO_ARGS_IS_HELP = getattr(click.exceptions, "NoArgsIsHelpError", ())

#: Whether this invocation asked for tracebacks (``--traceback``).
_TRACEBACK: contextvars.ContextVar[bool] = contextvars.ContextVar("mrctl_traceback",
                                                                  default=False)


def _fail(message: str, code: int) -> None:
    click.echo(f"mrctl: error: {one_line(message)}", err=True)
    sys.exit(code)


def _debug() -> bool:
    return _TRACEBACK.get() or os.environ.get("MRCTL_DEBUG", "").strip() not in ("", "0")


_BUG_HINT = ("this is a bug in mrctl: please report it with the command; rerun with "
             "'mrctl --traceback ...' (or MRCTL_DEBUG=1) for the traceback")


class MrctlGroup(click.Group):
    """A click group whose errors are one line on stderr (also under click's CliRunner),
    whose subcommands (`COMMANDS`) are imported when first used."""

    def list_commands(self, ctx: click.Context) -> list[str]:
        return sorted(set(super().list_commands(ctx)) | set(COMMANDS))

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        if cmd_name not in self.commands and cmd_name in COMMANDS:
            module = importlib.import_module(f".{COMMANDS[cmd_name][0]}", __package__)
            self.add_command(getattr(module, cmd_name), cmd_name)
        return super().get_command(ctx, cmd_name)

    def format_commands(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        """The command list of ``--help`` as click writes it, from `COMMANDS` for the
        commands not imported yet."""
        names = self.list_commands(ctx)
        if not names:
            return
        limit = formatter.width - 6 - max(len(n) for n in names)
        rows = [(n, self.commands[n].get_short_help_str(limit) if n in self.commands
                 else click.utils.make_default_short_help(COMMANDS[n][1], limit))
                for n in names]
        if rows:
            with formatter.section("Commands"):
                formatter.write_dl(rows)

    def main(self, args: Sequence[str] | None = None, prog_name: str | None = None,
             complete_var: str | None = None, standalone_mode: bool = True,
             **extra: Any) -> Any:
        allow = ALLOW_PATHS.set(())
        trace = _TRACEBACK.set(False)
        try:
            rv = super().main(args, prog_name or "mrctl", complete_var,
                              standalone_mode=False, **extra)
        except _NO_ARGS_IS_HELP as exc:  # click >= 8.2: `mrctl` alone prints the help
            click.echo(exc.ctx.get_help() if exc.ctx else exc.format_message())
            sys.exit(0)
        except click.UsageError as exc:
            hint = ""
            if exc.ctx is not None and exc.cmd is not None:
                hint = f" (see '{exc.ctx.command_path} --help')"
            _fail(exc.format_message() + hint, EXIT_USAGE)
        except click.ClickException as exc:
            _fail(exc.format_message(), exc.exit_code)
        except click.Abort:  # click's form of KeyboardInterrupt (Ctrl-C)
            _fail("interrupted", EXIT_INTERRUPTED)
        except BrokenPipeError:
            sys.exit(EXIT_RUNTIME)
        except SimulationError as exc:  # a failure no subcommand mapped: the work failed
            _fail(str(exc), EXIT_RUNTIME)
        except MrctlError as exc:  # an input error no subcommand mapped
            _fail(str(exc), EXIT_USAGE)
        except MemoryError:
            if _debug():
                raise
            _fail("out of memory: the request is too large for this machine (use a coarser "
                  "step, a shorter record or fewer runs)", EXIT_RUNTIME)
        except RecursionError:
            if _debug():
                raise
            _fail("input nested too deeply to process (maximum recursion depth); "
                  + _BUG_HINT, EXIT_RUNTIME)
        except Exception as exc:  # noqa: BLE001 - the last resort: one line, exit 1
            if _debug():
                raise
            _fail(f"internal error: {type(exc).__name__}: {exc}; {_BUG_HINT}", EXIT_RUNTIME)
        finally:
            ALLOW_PATHS.reset(allow)
            _TRACEBACK.reset(trace)
        sys.exit(rv if isinstance(rv, int) else 0)


@click.group(cls=MrctlGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, "--version", prog_name="mrctl",
                      message="%(prog)s %(version)s")
@click.option("--allow-path", "allow_paths", multiple=True, metavar="DIR",
              type=click.Path(exists=True, file_okay=False, resolve_path=True),
              help="Let case files read record files in DIR (repeatable). Without it a "
                   "case's excitation.file must lie in the case file's folder or the "
                   "bundled records (also MRCTL_ALLOW_PATH=DIR1:DIR2). Give it before "
                   "the subcommand: mrctl --allow-path ../records batch study.toml")
@click.option("--traceback", "traceback_", is_flag=True,
              help="Show the Python traceback of an unexpected error (also MRCTL_DEBUG=1).")
def cli(allow_paths: tuple[str, ...], traceback_: bool) -> None:
    """Semiactive control of structures with MR dampers (Zapateiro 2009).

    \b
    Exit status: 0 success; 1 the work failed (e.g. a diverging simulation, an
    output file that cannot be written); 2 a bad command line or input (unknown
    name, bad number, missing units, record file not found or not a regular file,
    a size limit of mrctl.limits); 130 interrupted (Ctrl-C). Errors are one line on
    stderr: "mrctl: error: ...".
    """
    ALLOW_PATHS.set(tuple(allow_paths))
    _TRACEBACK.set(traceback_)




def main(argv: Sequence[str] | None = None) -> None:
    """Entry point of the ``mrctl`` console script; exits with the status above."""
    cli.main(args=list(argv) if argv is not None else None, prog_name="mrctl")


if __name__ == "__main__":
    main()
