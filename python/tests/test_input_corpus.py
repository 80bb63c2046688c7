"""The command line's bad-input corpus (validation/tests/data/input_corpus.json),
replayed through the Python functions: every case raises InputError with the
CLI's message, parameters spelled as Python keywords."""

import json
import re

import pytest

import tabor
from conftest import ROOT

CORPUS = json.loads((ROOT / "validation/tests/data/input_corpus.json").read_text())["cases"]
JOBS = {"pulloff": tabor.pull_off, "macro": tabor.macro}


def value(v):
    """A corpus value as Python passes it (nan and inf as floats)."""
    return float(v) if v in ("nan", "inf") else v


@pytest.mark.parametrize("case", CORPUS, ids=[c["message"][:40] for c in CORPUS])
def test_case_raises_input_error(case):
    kwargs = {k: value(v) for k, v in case["input"].items()}
    with pytest.raises(tabor.InputError) as info:
        JOBS[case["job"]](**kwargs)
    expected = re.sub(r"\{(\w+)\}", r"\1", case["message"])
    assert expected in str(info.value)
    if "parameter" in case:
        assert info.value.parameter == case["parameter"]
    assert isinstance(info.value, ValueError)


def test_corpus_is_not_empty():
    assert len(CORPUS) >= 30
