"""Shared helpers: the CLI binary (built by `cargo build --release` at the repository root)."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli():
    """Run the `launcher` command line; returns a function of the arguments."""
    binary = ROOT / "target" / "release" / "launcher"
    if not binary.exists():
        subprocess.run(["cargo", "build", "--release", "--quiet"], cwd=ROOT, check=True)

    def run(*args, check=True):
        return subprocess.run([str(binary), *map(str, args)], capture_output=True, text=True,
                              check=check, env={**os.environ, "NO_COLOR": "1"})

    return run
