"""Shared fixtures: the project's data folder (``../shared/data``, or ``$MRCTL_DATA``).

The real records and damper tests of ``../shared/data`` are read in place, never copied
into the package. A clean clone without that folder skips the tests that need it (one
skip reason per missing file), rather than failing in a fixture.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def data_root() -> Path:
    """``$MRCTL_DATA`` if set, else ``../shared/data`` beside the repository."""
    env = os.environ.get("MRCTL_DATA")
    return Path(env).expanduser() if env else ROOT.parent / "shared" / "data"


@pytest.fixture(scope="session")
def shared_data() -> Path:
    """The data folder; skips the test when it is absent."""
    root = data_root()
    if not root.is_dir():
        pytest.skip(f"the project's data folder {root} is not present (set MRCTL_DATA)")
    return root


@pytest.fixture(scope="session")
def shared_file(shared_data: Path) -> Callable[..., Path]:
    """``shared_file("ground_motions", "reference", NAME)``: that path under the data
    folder; skips the test when it does not exist."""

    def get(*parts: str) -> Path:
        p = shared_data.joinpath(*parts)
        if not p.exists():
            pytest.skip(f"{p} is not present in the data folder")
        return p

    return get
