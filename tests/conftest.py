"""Shared pytest configuration for the bgc test suite."""
from __future__ import annotations

import os

# One BLAS thread: the suite's matrices are small (4x4 to a few hundred), where OpenBLAS's
# thread pool costs more than it gains, and on a loaded 2-core machine its spinning threads
# made a 4x4 expm 40x slower. Set before numpy is first imported (subprocesses inherit it).
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import pytest  # noqa: E402


# ----------------------------------------------------------------- options
# `python -m pytest tests/golden --update-golden` rewrites the golden files under
# tests/golden instead of comparing against them. `--slow` also runs the tests marked
# `slow` (long validations), which the default run skips so that it stays quick; CI
# (.ci/run) runs everything. Further command-line options go into this same hook
# (pytest keeps only one `pytest_addoption` per conftest).
def pytest_addoption(parser):
    parser.addoption("--update-golden", action="store_true", default=False,
                     help="rewrite the golden files under tests/golden instead of comparing")
    parser.addoption("--slow", action="store_true", default=False,
                     help="also run the tests marked slow (skipped by default; CI runs them)")


def runs_slow_tests(config) -> bool:
    """--slow, or a -m expression that asks for slow tests by name (e.g. `-m slow`)."""
    markexpr = config.getoption("-m", default="") or ""
    return bool(config.getoption("--slow")) or ("slow" in markexpr and "not slow" not in markexpr)


def pytest_configure(config):
    # the per-model test families (tests/model_subset.py) run every model with --slow; set
    # before the test modules are imported, as they parametrise at import
    if runs_slow_tests(config):
        os.environ["BGC_TESTS_ALL_MODELS"] = "1"


def pytest_collection_modifyitems(config, items):
    if runs_slow_tests(config):
        return
    skip = pytest.mark.skip(reason="slow: run with --slow (CI does)")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)


@pytest.fixture
def update_golden(request) -> bool:
    """True when the run was started with --update-golden."""
    return bool(request.config.getoption("--update-golden"))
# ------------------------------------------------------------- end options
