"""The `bgc` command line: a thin typer layer over `bgc.api`.

The command modules import the compiler (sympy) and the simulator (scipy) inside
their functions: `bgc --version` and `bgc --help` load neither, `bgc check` no scipy.
"""
from __future__ import annotations

import sys
import traceback

import typer

from .. import __version__
from ..errors import BgcError, ModelError, UsageError
from . import check as _check
from . import info as _info

app = typer.Typer(name="bgc", help="bgc: a bond-graph compiler for vehicle mechatronic systems.",
                  no_args_is_help=True, pretty_exceptions_enable=False, add_completion=True)
_state = {"debug": False}


def _version(value: bool):
    if value:
        print(f"bgc {__version__}")
        raise typer.Exit(0)


@app.callback()
def _main(
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="print the version"),
    debug: bool = typer.Option(False, "--debug", help="show tracebacks of internal errors"),
) -> None:
    _state["debug"] = debug


app.command("check")(_check.check)
app.command("elements")(_info.elements)
app.command("schema")(_info.schema)

from . import simulate as _simulate  # noqa: E402

app.command("simulate")(_simulate.simulate)
app.add_typer(_simulate.export_app, name="export")

from . import analysis as _analysis  # noqa: E402
from . import plot as _plot  # noqa: E402

app.command("linearize")(_analysis.linearize)
app.command("freqresp")(_analysis.freqresp)

app.command("plot")(_plot.plot)

from . import tyre as _tyre  # noqa: E402

app.command("tyre-curves")(_tyre.tyre_curves)

from . import draw as _draw  # noqa: E402

app.command("draw")(_draw.draw)

from . import sweep as _sweep  # noqa: E402

app.command("sweep")(_sweep.sweep)
app.command("sweep-map")(_sweep.sweep_map)


def tune_gc() -> None:
    """Collect reference cycles less often: the compiler builds millions of small sympy objects
    that live for the whole run and make no garbage cycles, and the default thresholds
    (700, 10, 10) rescan them again and again: about 30 % of compiling a 2 000-cell chain
    (bench/compile_scaling.py). One short-lived process per command, so a larger young
    generation costs little memory."""
    import gc
    gc.set_threshold(50_000, 50, 100)


# Commands whose -o names a file that cannot go to standard output, and why (docs/cli.md).
# export equations/python write text to stdout with `-o -`; simulate, export c and export
# fmu refuse it themselves.
_NO_STDOUT = {
    "freqresp": "results are HDF5, which needs a seekable file, not a pipe",
    "sweep": "results are netCDF-4 (HDF5), which needs a seekable file, not a pipe",
    "plot": "a picture's format follows the file's suffix",
    "draw": "a picture's format follows the file's suffix",
    "sweep-map": "a picture's format follows the file's suffix",
    "tyre-curves": "a picture's format follows the file's suffix",
    "schema": "the schemas are several files in a folder",
}


def _dash_output_problem(args: list[str]) -> str | None:
    """The reason `-o -` cannot work for this command line, if it is given and cannot."""
    command = next((a for a in args if not a.startswith("-")), None)
    if command not in _NO_STDOUT:
        return None
    flags = {"-o", "--output", "--out"}
    dash = any(a in flags and b == "-" for a, b in zip(args, args[1:])) or any(
        a in ("--output=-", "--out=-") for a in args)
    return f"-o -: {_NO_STDOUT[command]}; give a file name" if dash else None


def main(argv=None) -> int:
    """Console entry point: maps exceptions to exit codes (1 model, 2 usage, 3 internal)."""
    tune_gc()
    args = list(argv if argv is not None else sys.argv[1:])
    debug = "--debug" in args
    try:
        problem = _dash_output_problem(args)
        if problem:
            raise UsageError(problem)
        rc = app(args=args, standalone_mode=False)
        # click returns (does not raise) the code of typer.Exit without standalone mode
        return rc if isinstance(rc, int) else 0
    except SystemExit as exc:  # typer.Exit
        return int(exc.code or 0)
    except ModelError as exc:
        from .render import print_diagnostics
        text = getattr(exc.doc, "text", None)
        if exc.doc is not None and getattr(exc.doc, "sources", None):
            print_diagnostics(exc.diagnostics, text, sys.stderr, doc=exc.doc)
            return 1
        same = [d for d in exc.diagnostics if not exc.doc or not d.span or d.span.file == exc.doc.file]
        other = [d for d in exc.diagnostics if d not in same]
        print_diagnostics(same, text, sys.stderr)
        print_diagnostics(other, None, sys.stderr)
        return 1
    except UsageError as exc:
        print(f"bgc: usage error: {exc}", file=sys.stderr)
        return 2
    except BgcError as exc:
        print(f"bgc: error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("bgc: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # noqa: BLE001 - the last line of defence
        # typer may ship its own copy of click: recognise click's exceptions by their interface
        names = {c.__name__ for c in type(exc).__mro__}
        if "Exit" in names and hasattr(exc, "exit_code"):
            return exc.exit_code
        if "ClickException" in names and hasattr(exc, "show"):
            exc.show()
            return 2
        if "Abort" in names:
            return 130
        print(f"bgc: internal error (this is a bug in bgc, please report it): {type(exc).__name__}: {exc}",
              file=sys.stderr)
        if debug:
            traceback.print_exc()
        else:
            print("run again with --debug to see the traceback", file=sys.stderr)
        return 3
    return 0


def run() -> None:
    sys.exit(main())
