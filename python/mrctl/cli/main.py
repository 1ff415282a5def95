"""The ``mrctl`` command group: subcommands, ``--version``, and one-line errors.

Every user error prints one line ``mrctl: error: ...`` to stderr, with no traceback,
and exits with 2 (bad command line or input) or 1 (the work failed); see `_common`.
"""

from __future__ import annotations

import sys
from typing import Any, Sequence

import click

from .. import __version__
from ._common import EXIT_RUNTIME, EXIT_USAGE, one_line
from .batch import batch
from .records import records
from .reproduce import reproduce
from .simulate import simulate
from .identify import identify
from .qft import qft
from .ida import ida

__all__ = ["cli", "main"]


_NO_ARGS_IS_HELP = getattr(click.exceptions, "NoArgsIsHelpError", ())


def _fail(message: str, code: int) -> None:
    click.echo(f"mrctl: error: {one_line(message)}", err=True)
    sys.exit(code)


class MrctlGroup(click.Group):
    """A click group whose errors are one line on stderr (also under click's CliRunner)."""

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


cli.add_command(simulate)
cli.add_command(records)
cli.add_command(identify)
cli.add_command(batch)
cli.add_command(reproduce)
cli.add_command(qft)
cli.add_command(ida)


def main(argv: Sequence[str] | None = None) -> None:
    """Entry point of the ``mrctl`` console script; exits with the status above."""
    cli.main(args=list(argv) if argv is not None else None, prog_name="mrctl")


if __name__ == "__main__":
    main()
