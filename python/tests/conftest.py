"""The suite's paths: the raisc binary and the source tree (set by ctest)."""
import os
import pathlib

import pytest

SOURCE = pathlib.Path(os.environ.get("RAISC_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = pathlib.Path(os.environ.get("RAISC_BINARY", SOURCE / "build" / "raisc"))


@pytest.fixture
def source():
    return SOURCE


@pytest.fixture
def raisc_bin():
    return str(BINARY)
