"""`bgc export c` (C99 source and header) and `bgc export fmu` (FMI 2.0 archive)."""
from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Optional

import typer

from .simulate import export_app


def _generate(model: Path):
    from .. import api
    from ..codegen.c_module import generate_c
    from ..codegen.cache import sha256_file
    se = api.compile_model(model)
    return se, generate_c(se, model_sha256=sha256_file(model), source_file=model.name)


@export_app.command("c")
def export_c(
    model: Path = typer.Argument(..., metavar="MODEL", help="model file"),
    output: Path = typer.Option(..., "-o", "--output", metavar="PATH", help="folder to write NAME.c and NAME.h into"),
) -> None:
    """Write the self-contained C99 source and header (libm only) generated for MODEL."""
    from ..codegen.c_module import write_c
    if str(output) == "-":
        from ..errors import UsageError
        raise UsageError("-o -: bgc export c writes two files (NAME.c and NAME.h); give a folder")
    _, gc = _generate(model)
    for path in write_c(gc, output):
        print(f"wrote {path}")


class FmuKind(str, Enum):
    me = "me"
    cs = "cs"


@export_app.command("fmu")
def export_fmu(
    model: Path = typer.Argument(..., metavar="MODEL", help="model file"),
    output: Optional[Path] = typer.Option(None, "-o", "--output", metavar="PATH", help="FMU file (default: MODEL_NAME.fmu)"),
    kind: FmuKind = typer.Option(FmuKind.me, "--kind", help="me: Model Exchange, cs: Co-Simulation"),
) -> None:
    """Build an FMI 2.0 FMU (sources and a binary for this platform) for MODEL."""
    from ..fmu.package import build_fmu
    if output is not None and str(output) == "-":
        from ..errors import UsageError
        raise UsageError("-o -: an FMU is a zip archive that importers open by name; give a .fmu file name")
    se, gc = _generate(model)
    path = build_fmu(se, gc, output or Path(f"{gc.name}.fmu"), kind.value)
    print(f"wrote {path}")
