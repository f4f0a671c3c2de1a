# SPDX-License-Identifier: MIT
"""demcp.elastic / fit / bench: the same figures as the command line, as Python objects."""
import json
import os
import subprocess

import numpy as np
import pytest

import demcp

CLI = os.environ["DEMCP_TEST_BINARY"]
SMALL_CELL = {"elastic.cell_elements": 300}


def test_elastic_gives_the_command_lines_stiffness_bit_for_bit(tmp_path):
    C, report = demcp.elastic(demcp.default_config(SMALL_CELL), threads=1)
    assert C.shape == (6, 6) and C.dtype == np.float64
    subprocess.run([CLI, "elastic", "--set", "elastic.cell_elements=300", "--out", str(tmp_path)], check=True,
                   capture_output=True)
    cli = json.loads((tmp_path / "stiffness.json").read_text())
    assert report == cli
    # The array is the report's C (sample frame, Voigt order), symmetric as the probe makes it.
    assert np.array_equal(C, np.array(cli["C_voigt_Pa"]))
    assert np.array_equal(C, C.T)
    assert C[0, 0] > 0 and C[3, 3] > 0


def test_fit_gives_the_command_lines_fit_bit_for_bit(tmp_path):
    r = demcp.fit(constants=(100e9, 50e9, 60e9), config=demcp.default_config(SMALL_CELL), threads=1)
    subprocess.run([CLI, "fit", "--C11", "100", "--C12", "50", "--C44", "60", "--set", "elastic.cell_elements=300",
                    "--out", str(tmp_path)], check=True, capture_output=True)
    assert r == json.loads((tmp_path / "fit.json").read_text())
    # Its settings are keys and values a config takes.
    c = demcp.default_config(r["parameters"])
    assert c.hash() != demcp.default_config().hash()


def test_bad_fit_and_bench_arguments_raise_config_error():
    with pytest.raises(demcp.ConfigError):
        demcp.fit()
    with pytest.raises(demcp.ConfigError):
        demcp.fit(material="unobtainium")
    with pytest.raises(demcp.ConfigError):
        demcp.fit(constants=(1e9, 2e9, -1e9))
    with pytest.raises(demcp.ConfigError):
        demcp.bench(elements=0)
    with pytest.raises(demcp.ConfigError):
        demcp.elastic(demcp.default_config(), threads=-1)


def test_bench_times_the_standard_problem():
    r = demcp.bench(elements=2000, steps=20, threads=1)
    assert r["steps"] == 20 and r["threads"] == 1
    assert r["particle_steps_per_s"] > 0
