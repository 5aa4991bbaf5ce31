"""`bgc tyre-curves`: friction coefficient against slip for the published surface sets
(Fig. 6.4 / Fig. 6.60 of the chapter), as a table, CSV or a figure."""
from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import List, Optional

import typer


class Law(str, Enum):
    burckhardt = "burckhardt"
    magic_formula = "magic-formula"


def tyre_curves(
    law: Law = typer.Option(Law.burckhardt, "--law", help="burckhardt (Eq. 6.4) or magic-formula (Eq. 6.3)"),
    surface: Optional[List[str]] = typer.Option(None, "--surface", "-s", metavar="SURFACE", help="surfaces (default: all)"),
    speed: float = typer.Option(0.0, "--speed", metavar="M/S", help="vehicle speed for Burckhardt's C4 term [m/s]"),
    c4: float = typer.Option(0.0, "--c4", metavar="S/M", help="Burckhardt's C4 [s/m] (0: the static curve)"),
    points: int = typer.Option(101, "--points", metavar="N", min=2, max=100001),
    csv: Optional[Path] = typer.Option(None, "--csv", metavar="FILE.csv", help="write slip and mu columns to this CSV file"),
    output: Optional[Path] = typer.Option(None, "-o", "--output", metavar="FILE", help="draw the curves into this image"),
) -> None:
    """μ against slip for the tyre-road laws and their surface sets; peaks printed."""
    from .. import tyre
    key = "burckhardt" if law is Law.burckhardt else "pacejka"
    table = tyre.BURCKHARDT_SURFACES if key == "burckhardt" else tyre.PACEJKA_SURFACES
    chosen = list(surface) if surface else list(table)
    unknown = [s for s in chosen if s not in table]
    if unknown:
        typer.echo(f"bgc: usage error: unknown surface {', '.join(unknown)} for {law.value} "
                   f"(known: {', '.join(table)})", err=True)
        raise typer.Exit(2)
    s, mu = tyre.curves(key, chosen, points=points, speed=speed, C4=c4)
    source = tyre.BURCKHARDT_SOURCE if key == "burckhardt" else tyre.PACEJKA_SOURCE
    typer.echo(f"{law.value}: {source}")
    for name in chosen:
        ps, pm = tyre.peak(key, name) if not (key == "burckhardt" and c4 and speed) else (
            float(s[mu[name].argmax()]), float(mu[name].max()))
        coeffs = ", ".join(f"{c:g}" for c in table[name])
        typer.echo(f"  {name:16} ({coeffs}): peak mu {pm:.4f} at slip {ps:.4f}; locked (slip 1) mu "
                   f"{mu[name][-1]:.4f}")
    if csv is not None:
        import numpy as np
        data = np.column_stack([s] + [mu[n] for n in chosen])
        np.savetxt(csv, data, delimiter=",", header="slip," + ",".join(chosen), comments="", fmt="%.10g")
        typer.echo(f"wrote {csv}")
    if output is not None:
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            typer.echo("bgc: error: drawing needs matplotlib: pip install 'bgc[plot]'", err=True)
            raise typer.Exit(1) from None
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for name in chosen:
            ax.plot(s, mu[name], label=name.replace("_", " "))
        ax.set_xlabel("longitudinal slip σ")
        ax.set_ylabel("friction coefficient μ")
        ax.set_title(f"{'Burckhardt (Eq. 6.4)' if key == 'burckhardt' else 'Magic formula (Eq. 6.3)'}"
                     + (f", v = {speed:g} m/s, C4 = {c4:g} s/m" if c4 and speed else ""))
        ax.grid(True, alpha=0.3)
        ax.legend()
        fig.tight_layout()
        output.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(output, dpi=120)
        plt.close(fig)
        typer.echo(f"wrote {output}")
