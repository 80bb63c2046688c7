"""Shared helpers: the repository root and the command line's JSON."""

import json
import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def cli_json(*args: str) -> dict:
    """The JSON printed by `tabor ARGS --json` (the CLI built by cargo), or skip."""
    if shutil.which("cargo") is None:
        pytest.skip("cargo not on PATH")
    command = ["cargo", "run", "--release", "-q", "-p", "tabor-validation", "--bin", "tabor", "--", *args, "--json"]
    out = subprocess.run(command, cwd=ROOT, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])
