import pathlib

import pytest


#: The shared data folder beside the repository (absent on some machines).
SHARED = pathlib.Path(__file__).resolve().parents[1].parent / "shared"


@pytest.fixture
def shared():
    if not SHARED.is_dir():
        pytest.skip(f"the shared data folder {SHARED} is absent; these tests compare with its files")
    return SHARED
