# SPDX-License-Identifier: MIT
"""demcp.load_config / default_config / Config: the command line's configuration, through Python."""
import pytest

import demcp


def write(tmp_path, text, name="c.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_default_config_has_the_table_defaults_and_prints_as_resolved_yaml():
    c = demcp.default_config()
    assert c["name"] == "default"
    assert c["seed"] == 1
    assert c["packing.lattice_cells"] == [4.0, 4.0, 4.0]
    assert c.where("seed") == "default"
    text = str(c)
    assert "loading:" in text and "velocity:" in text
    # The printed YAML is the resolved config: loading it back gives the same values.
    assert "name" in c and "no.such.key" not in c


def test_printed_yaml_loads_back_to_the_same_config(tmp_path):
    c = demcp.default_config({"loading.velocity": 0.125, "bonds.reform": False, "specimen.size": [3e-3, 3e-3, 6e-3]})
    again = demcp.load_config(write(tmp_path, str(c)))
    assert again == c and again.hash() == c.hash()
    assert again["loading.velocity"] == 0.125 and again["bonds.reform"] is False


def test_overrides_apply_on_top_of_the_file_and_say_where_they_came_from(tmp_path):
    path = write(tmp_path, "loading:\n  velocity: 2.5\nseed: 7\n")
    c = demcp.load_config(path, {"seed": 9})
    assert c["loading.velocity"] == 2.5 and c["seed"] == 9
    assert c.where("loading.velocity") == f"{path}:2:3"
    assert c.where("seed") == "--set seed=9"
    assert c.with_overrides({"seed": 3})["seed"] == 3 and c["seed"] == 9  # a copy; c is unchanged


def test_a_bad_value_in_a_file_raises_config_error_with_its_location(tmp_path):
    path = write(tmp_path, "bonds:\n  modulus: -3\n")
    with pytest.raises(demcp.ConfigError) as info:
        demcp.load_config(path)
    e = info.value
    assert isinstance(e, ValueError)
    assert (e.key, e.file, e.line, e.column) == ("bonds.modulus", path, 2, 3)
    assert f"{path}:2:3" in str(e) and "'bonds.modulus'" in str(e)


def test_a_bad_override_names_itself_as_the_command_line_does():
    with pytest.raises(demcp.ConfigError) as info:
        demcp.default_config({"loading.velocity": "fast"})
    assert info.value.key == "loading.velocity"
    assert info.value.file == "--set loading.velocity=fast"
    assert info.value.line is None
    with pytest.raises(demcp.ConfigError) as info:
        demcp.default_config({"loading.velocty": 1.0})
    assert "loading.velocity" in str(info.value)  # the near key is suggested


def test_unknown_key_lookup_and_broken_files_raise_config_error(tmp_path):
    with pytest.raises(demcp.ConfigError) as info:
        demcp.default_config()["loading.velocty"]
    assert info.value.key == "loading.velocty"
    with pytest.raises(demcp.ConfigError) as info:
        demcp.load_config(write(tmp_path, "bonds: [1,\n"))
    assert info.value.line is not None and info.value.key is None
    with pytest.raises(demcp.ConfigError):
        demcp.load_config(str(tmp_path / "missing.yaml"))
    with pytest.raises(demcp.ConfigError):
        demcp.load_config(write(tmp_path, "a: 1\n---\nb: 2\n"))
