"""Golden causality of every model under models/.

For each model file, `bgc.api.check_model(path).to_json()` is reduced to the facts
that should only change when the model or the causality procedure changes on
purpose (states, the causal stroke of every bond, derivative causality,
algebraic loops) and compared with tests/golden/causality/<model file stem>.json.

After an intended change, refresh the golden files with

    python -m pytest tests/golden --update-golden

and review the diff before committing it.
"""
from __future__ import annotations

import difflib
import json
from pathlib import Path

import pytest
from model_subset import per_model

from bgc.api import check_model, model_files

ROOT = Path(__file__).resolve().parents[2]
MODELS = ROOT / "models"
GOLDEN = Path(__file__).resolve().parent / "causality"
REFRESH = "python -m pytest tests/golden --update-golden"

ALL_MODEL_FILES = model_files([MODELS], submodels=False) if MODELS.is_dir() else []
MODEL_FILES = per_model(ALL_MODEL_FILES)   # every model with --slow (tests/model_subset.py)


def reduce_report(doc: dict) -> dict:
    """The stable part of a `bgc check --format json` document."""
    bonds = []
    for b in doc["bonds"]:
        c = b["causality"]
        bonds.append({"name": b["name"], "from": b["from"], "to": b["to"],
                      "causality": None if c is None else {"stroke": c["stroke"], "effort_by": c["effort_by"]}})
    return {
        "model": doc["model"],
        "valid": doc["valid"],
        "states": list(doc["states"]),
        "bonds": bonds,
        "derivative_causality": [d["element"] for d in doc["derivative_causality"]],
        "algebraic_loops": [{"elements": list(loop["elements"]), "linear": loop["linear"]}
                            for loop in doc["algebraic_loops"]],
    }


def dump(data: dict) -> str:
    return json.dumps(data, indent=2, ensure_ascii=False) + "\n"


def golden_path(model: Path) -> Path:
    return GOLDEN / f"{model.stem}.json"


def _rel(p: Path) -> str:
    return p.relative_to(ROOT).as_posix()


def test_model_file_stems_are_unique():
    stems: dict[str, Path] = {}
    for f in MODEL_FILES:
        assert f.stem not in stems, (
            f"{_rel(f)} and {_rel(stems[f.stem])} would share the golden file "
            f"{_rel(golden_path(f))}; rename one of them")
        stems[f.stem] = f


@pytest.mark.parametrize("model", MODEL_FILES, ids=[f.relative_to(MODELS).as_posix() for f in MODEL_FILES])
def test_causality_matches_golden(model: Path, update_golden: bool):
    actual = dump(reduce_report(check_model(model).to_json()))
    golden = golden_path(model)
    if update_golden:
        golden.parent.mkdir(parents=True, exist_ok=True)
        if not golden.exists() or golden.read_text(encoding="utf-8") != actual:
            golden.write_text(actual, encoding="utf-8")
        return
    if not golden.exists():
        pytest.fail(f"{_rel(model)} has no golden causality file {_rel(golden)}.\n"
                    f"Create it with:  {REFRESH}\n"
                    "then review the new file before committing it.", pytrace=False)
    expected = golden.read_text(encoding="utf-8")
    if expected != actual:
        diff = "".join(difflib.unified_diff(expected.splitlines(keepends=True), actual.splitlines(keepends=True),
                                            fromfile=f"{_rel(golden)} (golden)",
                                            tofile=f"{_rel(model)} (bgc check)"))
        pytest.fail(f"causality of {_rel(model)} differs from {_rel(golden)}:\n{diff}\n"
                    f"If the change is intended, refresh the golden files with:  {REFRESH}", pytrace=False)


def test_no_stale_golden_files(update_golden: bool):
    """Every golden file belongs to a model under models/."""
    stems = {f.stem for f in ALL_MODEL_FILES}
    stale = sorted(p for p in GOLDEN.glob("*.json") if p.stem not in stems)
    if update_golden:
        for p in stale:
            p.unlink()
        return
    assert not stale, (f"golden files without a model under models/: {', '.join(_rel(p) for p in stale)}; "
                       f"delete them, or run:  {REFRESH}")
