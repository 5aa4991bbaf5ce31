"""The examples of docs/api.md run as written (doctest, from the repository root)."""
import doctest
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def test_api_doc_examples(monkeypatch):
    pytest.importorskip("control")
    pytest.importorskip("pandas")
    pytest.importorskip("xarray")
    monkeypatch.chdir(ROOT)
    res = doctest.testfile(str(ROOT / "docs" / "api.md"), module_relative=False,
                           optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert res.attempted > 20
    assert res.failed == 0
