"""Which shipped models the per-model test families run over.

Every model in models/ is exported, drawn, documented, compared with its golden files and
simulated by several parametrised tests. With about a hundred models those families take
most of the suite's time, so the quick default run takes a representative subset: one or
two models of each feature (linear and nonlinear laws, implicit loops, derivative
causality, controllers and events, tyre laws, fields, pseudo bond graphs, hierarchy,
multibonds, RS elements). `--slow` (CI) and BGC_TESTS_ALL_MODELS=1 run every model;
BGC_TESTS_MODELS=stem,stem runs the named ones (to look into one model's failure).
"""
from __future__ import annotations

import os
from pathlib import Path

REPRESENTATIVE = frozenset({
    "quarter_car", "algebraic_loop", "nonlinear_loop", "rigid_tf",     # linear, loops, TF
    "abs_quarter_car", "bicycle_abs",                                 # controllers, tyre laws
    "planetary_gear", "slider_crank", "gearbox_rig",                  # derivative causality, MTF, backlash
    "gas_chamber", "single_cylinder",                                 # pseudo C-field, hierarchy, events
    "reaction", "gas_compression", "pemfc",                           # chemistry, gas C-field, RS
    "free_rigid_body", "ackermann_rig",                               # multibonds, steering
    "active_skyhook", "anti_roll_bar",                                # signals, half car
})


def all_models() -> bool:
    return os.environ.get("BGC_TESTS_ALL_MODELS") == "1"


def _scenario_model_stem(path: Path) -> str:
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("model:"):
            return Path(line.split(":", 1)[1].strip().strip("'\"")).stem
    return path.stem


def per_model(files, scenarios: bool = False) -> list:
    """files, or the representative ones among them in the quick run (a scenario by its model)."""
    files = list(files)
    named = {s.strip() for s in os.environ.get("BGC_TESTS_MODELS", "").split(",") if s.strip()}
    if all_models() and not named:
        return files
    key = _scenario_model_stem if scenarios else (lambda f: Path(f).stem)
    return [f for f in files if key(Path(f)) in (named or REPRESENTATIVE)]
