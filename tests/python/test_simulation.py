# SPDX-License-Identifier: MIT
"""demcp.Simulation: the command line's tensile run, stepped from Python."""
import os
import signal
import subprocess
import threading

import numpy as np
import pytest

import demcp
from conftest import CLI


def files_of(folder):
    return {os.path.relpath(os.path.join(d, f), folder): open(os.path.join(d, f), "rb").read()
            for d, _, names in os.walk(folder) for f in names if f != "summary.json"}


def test_run_gives_the_command_lines_bits(tmp_path, small_config, small_config_file):
    subprocess.run([CLI, "run", small_config_file, "--max-steps", "300", "--quiet", "--out", str(tmp_path / "cli")],
                   check=True)
    summary = demcp.Simulation(small_config, out=str(tmp_path / "py")).run(max_steps=300)
    cli, py = files_of(tmp_path / "cli"), files_of(tmp_path / "py")
    assert "stress_strain.csv" in py and any(k.startswith("checkpoint") for k in py)
    assert cli.keys() == py.keys()
    for name in cli:
        assert cli[name] == py[name], name  # CSV, VTU frames, checkpoints, config.yaml
    assert summary["steps"] == 300 and summary["stop_reason"] == "step_limit"


def test_stepping_in_chunks_with_a_callback_is_the_run_in_one_go(small_config):
    one = demcp.Simulation(small_config, threads=1)
    one.run(max_steps=400)
    seen = []
    two = demcp.Simulation(small_config, threads=2)
    two.run(max_steps=400, every=50, callback=lambda sim: seen.append((sim.step_number, sim.record()["stress_Pa"])))
    assert [s for s, _ in seen] == list(range(50, 400, 50))
    a, b = one.curve(), two.curve()
    assert a.keys() == b.keys() and "lateral_strain" in a
    for k in a:
        assert np.array_equal(a[k], b[k]), k
    # The callback saw the record as it stood at its step.
    for step, stress in seen:
        row = np.nonzero(a["step"] == step)[0][0]
        assert stress == a["stress_Pa"][row]


def test_a_callback_stops_the_run_where_it_says(small_config):
    sim = demcp.Simulation(small_config)
    summary = sim.run(every=100, callback=lambda s: s.step_number >= 200)
    assert summary["steps"] == 200 and sim.done
    with pytest.raises(demcp.ConfigError):
        sim.step(1)  # finished


def test_without_out_nothing_is_written(tmp_path, small_config, monkeypatch):
    (tmp_path / "cwd").mkdir()
    monkeypatch.chdir(tmp_path / "cwd")
    sim = demcp.Simulation(small_config)
    assert sim.step(120) == 120
    assert sim.record()["step"] == 120
    assert len(sim.curve()["step"]) == 13  # steps 0, 10, ..., 120
    with pytest.raises(demcp.ConfigError, match="output folder"):
        sim.checkpoint()
    assert sim.finish()["steps"] == 120
    assert os.listdir(tmp_path / "cwd") == [] and sorted(os.listdir(tmp_path)) == ["cwd", "small.yaml"]


def test_arrays_are_read_only_views_of_the_engine(small_config):
    sim = demcp.Simulation(small_config)
    x = sim.positions
    n = len(sim.radii)
    assert x.shape == (n, 3) and x.dtype == np.float64 and sim.grain.shape == (n,)
    assert x.base is not None and not x.flags.writeable and not x.flags.owndata
    with pytest.raises(ValueError):
        x[0, 0] = 1.0
    with pytest.raises(ValueError):
        sim.bond_state[0] = 1
    # No copy: the view taken before the steps shows the positions after them.
    before = x.copy()
    sim.step(50)
    assert not np.array_equal(x, before)
    assert np.array_equal(x, sim.positions)
    assert x.__array_interface__["data"][0] == sim.positions.__array_interface__["data"][0]
    # Bonds join distinct elements in order, their counts agree with the record.
    i, j, state = sim.bond_i, sim.bond_j, sim.bond_state
    assert len(i) == len(j) == len(state) == len(sim.bond_times_reformed) == len(sim.bond_forces)
    assert np.all(i < j) and j.max() < n
    assert np.count_nonzero(state == 0) == sim.record()["bonds_intact"]  # step 50 is a record step


def test_resume_continues_bit_for_bit(tmp_path, small_config, small_config_file):
    subprocess.run([CLI, "run", small_config_file, "--max-steps", "300", "--quiet", "--out", str(tmp_path / "cli")],
                   check=True)
    first = demcp.Simulation(small_config, out=str(tmp_path / "py"))
    first.step(150)
    first.checkpoint()
    del first  # as if the process had stopped here
    demcp.Simulation.resume(str(tmp_path / "py")).run(max_steps=300)
    assert open(tmp_path / "cli" / "stress_strain.csv", "rb").read() == \
        open(tmp_path / "py" / "stress_strain.csv", "rb").read()


def test_ctrl_c_interrupts_between_steps_with_the_state_intact(small_config):
    # Slow grips: the test lasts far longer than the 0.3 s before the interrupt.
    sim = demcp.Simulation(small_config.with_overrides({"loading.velocity": 0.001}), threads=1)
    sim.step(10)
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            sim.step(10**9)
    finally:
        timer.cancel()
        timer.join()
    at = sim.step_number
    assert 10 < at < 10**9
    assert np.all(np.isfinite(sim.positions))
    assert sim.step(5) == 5 and sim.step_number == at + 5


def test_bad_input_raises_config_error_and_never_crashes(tmp_path, small_config):
    with pytest.raises(demcp.ConfigError) as info:
        demcp.Simulation(small_config.with_overrides({"specimen.shape": "periodic"}))
    assert info.value.key == "specimen.shape"
    with pytest.raises(demcp.ConfigError):
        demcp.Simulation.resume(str(tmp_path / "nothing_here"))
    with pytest.raises(demcp.ConfigError):
        demcp.Simulation(small_config, threads=-2)
    os.makedirs(tmp_path / "busy")
    (tmp_path / "busy" / "x").write_text("taken")
    with pytest.raises(demcp.ConfigError):
        demcp.Simulation(small_config, out=str(tmp_path / "busy"))
    with pytest.raises(demcp.ConfigError):
        demcp.Simulation(small_config).run(every=0)


def test_turned_grips_hold_and_push_back_and_the_turn_is_checkpointed(tmp_path, small_config):
    sim = demcp.Simulation(small_config.with_overrides({"loading.velocity": 2.0}), out=str(tmp_path / "run"))
    sim.step(200)
    with pytest.raises(demcp.ConfigError):
        sim.turn_grips(1.5)
    sim.turn_grips(0.0)
    # Once the turn is over the grips stand still: the grip strain no longer changes.
    sim.step(600)
    held = sim.record()["grip_strain"]
    sim.step(100)
    assert sim.record()["grip_strain"] == held
    sim.checkpoint()
    sim.turn_grips(-1.0)
    sim.step(400)
    assert sim.record()["grip_strain"] < held
    # The held state travels in the checkpoint: a resume from it holds too.
    again = demcp.Simulation.resume(str(tmp_path / "run"))
    again.step(50)
    assert again.record()["grip_strain"] == held
