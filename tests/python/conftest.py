import os
import pathlib

import pytest

DATA = pathlib.Path(os.environ.get("ALLMIN_TEST_DATA", pathlib.Path(__file__).parents[1] / "data"))
CLI = os.environ.get("ALLMIN_CLI", str(pathlib.Path(__file__).parents[2] / "build" / "allmin"))


@pytest.fixture
def data():
    return DATA


@pytest.fixture(scope="session")
def cli():
    return CLI
