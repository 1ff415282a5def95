"""The ``mrctl`` command group: subcommands, ``--version``, and one-line errors.

Every user error prints one line ``mrctl: error: ...`` to stderr, with no traceback,
and exits with 2 (bad command line or input) or 1 (the work failed); see `_common`.

The subcommands are imported when invoked (`COMMANDS`), so that ``mrctl --help`` and
each command start without importing the others' dependencies; the group's help lists
their one-line summaries from `COMMANDS` (tests/test_startup.py checks they match).
"""

from __future__ import annotations

import importlib
import sys
from typing import Any, Sequence

import click

from .. import __version__
from ._common import EXIT_RUNTIME, EXIT_USAGE, one_line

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
    "qft": ("qft", "Quantitative feedback theory (seed ch."),
    "records": ("records", "Ground-motion records: the bundled ones, and any file mrctl "
                           "reads."),
    "reproduce": ("reproduce", "Reproduce the seed's tables and figures on the bundled data "
                               "(under a minute)."),
    "simulate": ("simulate", "Simulate a preset building with MR dampers under a ground "
                             "motion (RK4, Rust)."),
}


_NO_ARGS_IS_HELP = getattr(click.exceptions, "NoArgsIsHelpError", ())


def _fail(message: str, code: int) -> None:
    click.echo(f"mrctl: error: {one_line(message)}", err=True)
    sys.exit(code)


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
        except click.Abort:
            _fail("aborted", EXIT_RUNTIME)
        except BrokenPipeError:
            sys.exit(EXIT_RUNTIME)
        sys.exit(rv if isinstance(rv, int) else 0)


@click.group(cls=MrctlGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, "--version", prog_name="mrctl",
                      message="%(prog)s %(version)s")
def cli() -> None:
    """Semiactive control of structures with MR dampers (Zapateiro 2009).

    \b
    Exit status: 0 success; 1 the work failed (e.g. a diverging simulation, an
    output file that cannot be written); 2 a bad command line or input (unknown
    name, bad number, missing units, record file not found). Errors are one line
    on stderr: "mrctl: error: ...".
    """




def main(argv: Sequence[str] | None = None) -> None:
    """Entry point of the ``mrctl`` console script; exits with the status above."""
    cli.main(args=list(argv) if argv is not None else None, prog_name="mrctl")


if __name__ == "__main__":
    main()
