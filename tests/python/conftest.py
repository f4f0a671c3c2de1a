# SPDX-License-Identifier: MIT
"""What the Python module's tests share: the command line of the same build, and a small specimen."""
import os

import pytest

import demcp

SOURCE = os.environ["DEMCP_SOURCE_DIR"]
CLI = os.environ["DEMCP_TEST_BINARY"]


@pytest.fixture
def small_config_file(tmp_path):
    """The paper's small cylinder at half its size (about 300 elements), pulled fast: a run of a few
    hundred steps takes well under a second."""
    path = tmp_path / "small.yaml"
    path.write_text(f"base: {SOURCE}/examples/paper/hardening_exponential_cylinder.yaml\n"
                    "name: small\nspecimen:\n  gauge_diameter: 2.2e-3\n  gauge_length: 4.4e-3\n"
                    "loading:\n  velocity: 20\noutput:\n  plot: false\n  vtk_every: 100\n  record_every: 10\n")
    return str(path)


@pytest.fixture
def small_config(small_config_file):
    return demcp.load_config(small_config_file)
