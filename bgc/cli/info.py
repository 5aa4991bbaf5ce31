"""`bgc elements` and `bgc schema`: documentation generated from the registry and schemas."""
from __future__ import annotations

import json
from pathlib import Path

import typer



def elements(
    fmt: str = typer.Option("text", "--format", metavar="text|json", help="text or json (a list of element kinds)"),
    as_json: bool = typer.Option(False, "--json", help="the same as --format json"),
) -> None:
    """List every element kind: ports, laws, admissible causality."""
    from .. import api  # here, not at import: `bgc --help` does not pay for sympy
    from ..errors import UsageError
    if fmt not in ("text", "json"):
        raise UsageError(f"--format must be text or json, got '{fmt}'")
    rows = api.elements_table()
    if as_json or fmt == "json":
        print(json.dumps(rows, indent=2, ensure_ascii=False))
        return
    for r in rows:
        ports = r["ports"] if isinstance(r["ports"], str) else ", ".join(
            f"{p['name']} ({p['direction']})" for p in r["ports"])
        print(f"{r['type']:<4} [{r['family']}] {r['description']}")
        print(f"     ports: {ports}")
        print(f"     causality: {r['causality']}")
        if r["state"]:
            print(f"     state: {r['state']}")
        for law in r["laws"]:
            own = f"  (variables: {', '.join(law['variables'])})" if law["variables"] else ""
            print(f"     {law['key']}: {law['meaning']}{own}")
        print()


def schema(
    out_dir: Path = typer.Option(Path("schemas"), "--out", "-o", metavar="FOLDER", help="folder to write into"),
    check_only: bool = typer.Option(False, "--check", help="exit 1 if the files differ, write nothing"),
) -> None:
    """Write the JSON Schemas of model (and scenario) files."""
    from ..scenario import SCENARIO_SCHEMA_FILE, scenario_json_schema
    from ..sweep import SWEEP_SCHEMA_FILE, sweep_json_schema
    from ..schema import MODEL_SCHEMA_FILE, model_json_schema, schema_text
    files = {MODEL_SCHEMA_FILE: schema_text(model_json_schema()),
             SCENARIO_SCHEMA_FILE: schema_text(scenario_json_schema()),
             SWEEP_SCHEMA_FILE: schema_text(sweep_json_schema())}
    stale = []
    for name, text in files.items():
        path = out_dir / name
        if path.exists() and path.read_text(encoding="utf-8") == text:
            continue
        stale.append(path)
        if not check_only:
            out_dir.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")
    for p in stale:
        print(f"{'stale' if check_only else 'wrote'} {p}")
    if check_only and stale:
        raise typer.Exit(1)
