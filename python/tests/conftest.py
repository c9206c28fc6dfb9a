import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)


@pytest.fixture(scope="session")
def data_dir():
    import flexarm

    return flexarm.data_dir()


@pytest.fixture(scope="session")
def paper_arm(data_dir):
    return os.path.join(data_dir, "scenarios", "paper_arm.yaml")


@pytest.fixture(scope="session")
def free_fall_scenario(data_dir):
    return os.path.join(data_dir, "scenarios", "free_fall_validation.yaml")


@pytest.fixture(scope="session")
def fake_output(tmp_path_factory):
    from fake_output import make_fake_output

    return make_fake_output(str(tmp_path_factory.mktemp("reproduce")))
