"""The `allmin` command line: `info` output and the error contract for bad model files."""
import json
import pathlib
import re
import subprocess

import pytest

import allmin


def run(cli, *args):
    return subprocess.run([cli, *args], capture_output=True, text=True, timeout=60)


def bad_files(data_dir):
    return sorted((data_dir / "bad").glob("*.yaml"))


def test_every_bad_file_gives_one_error_line_and_exit_1(data, cli):
    files = bad_files(data)
    assert len(files) >= 40
    for path in files:
        result = run(cli, "info", str(path))
        header = path.read_text()
        expect = re.search(r"# expect: (.*)\n", header).group(1)
        assert result.returncode == 1, (path.name, result.returncode, result.stderr)
        assert result.stdout == "", path.name
        lines = result.stderr.splitlines()
        assert len(lines) == 1, (path.name, result.stderr)
        assert lines[0].startswith(str(path) + ":"), lines[0]
        assert expect in lines[0], (path.name, lines[0])


def test_info_text_on_bundled_model(cli):
    result = run(cli, "info")
    assert result.returncode == 0, result.stderr
    assert "15 bodies, 14 joints, 20 DoFs, 36 MTUs" in result.stdout
    mass = float(re.search(r"total mass ([\d.]+) kg", result.stdout).group(1))
    assert 75 <= mass <= 80


def test_info_json_agrees_with_python(cli):
    result = run(cli, "info", "--json")
    assert result.returncode == 0, result.stderr
    info = json.loads(result.stdout)
    m = allmin.Model.load()
    assert info["counts"] == {"bodies": 15, "joints": 14, "dofs": 20, "muscles": 36}
    assert [b["name"] for b in info["bodies"]] == m.body_names
    assert [d["name"] for d in info["dofs"]] == m.dof_names
    assert [x["name"] for x in info["muscles"]] == m.muscle_names
    assert info["total_mass"] == pytest.approx(m.total_mass, rel=1e-12)
    for d, lo, hi in zip(info["dofs"], m.dof_range_lower, m.dof_range_upper):
        assert d["range_deg"][0] == pytest.approx(lo * 180 / 3.141592653589793)
        assert d["range_deg"][1] == pytest.approx(hi * 180 / 3.141592653589793)


def test_usage_errors(cli):
    assert run(cli).returncode != 0
    assert run(cli, "info", "a.yaml", "b.yaml").returncode != 0
    result = run(cli, "frobnicate")
    assert result.returncode != 0
    assert result.stderr.strip() != ""


def test_no_subcommand_prints_the_usage_and_exits_1(cli):
    # CLI11's RequiredError exited with status 106 and one line; every usage error is 1 now.
    result = run(cli)
    assert result.returncode == 1
    assert result.stderr.startswith("allmin - simulator")
    assert "Subcommands:" in result.stderr and "simulate" in result.stderr
    assert result.stderr.rstrip().endswith("error: give a subcommand")
    assert run(cli, "frobnicate").returncode == 1
    assert run(cli, "info", "--no-such-option").returncode == 1
    assert run(cli, "--help").returncode == 0
    assert run(cli, "--version").returncode == 0


def test_muscle_suggestions_prefer_the_same_family(cli):
    result = run(cli, "mtu", "--muscle", "LSF_r", "--in", "-", "--out", "-")
    assert result.returncode == 1
    assert "no MTU named 'LSF_r'" in result.stderr
    assert "(did you mean 'LSF'?)" in result.stderr  # not SF_r, one edit nearer


def test_error_lines_escape_control_characters_and_cut_long_values(cli, tmp_path):
    model = (pathlib.Path(allmin.bundled_model_path())).read_text()
    bad = model.replace("format: allmin-model/1", 'format: "allmin\\e]0;pwned\\a' + "x" * 5000 + '"', 1)
    path = tmp_path / "bad.yaml"
    path.write_text(bad)
    result = run(cli, "info", str(path))
    assert result.returncode == 1
    line = result.stderr.rstrip("\n")
    assert "\n" not in line and "\x1b" not in line and "\x07" not in line
    assert "unsupported format 'allmin\\x1b]0;pwned\\x07xxx" in line
    assert "...' (5016 bytes)" in line and len(line) < len(str(path)) + 200


def test_directory_instead_of_file(cli, data):
    result = run(cli, "info", str(data))
    assert result.returncode == 1
    assert result.stderr.strip() == f"{data}: error: is a directory, not a model file"


def test_info_on_a_free_root_model(cli, tmp_path):
    # A free root's six DoFs belong to no joint (this used to crash `info`).
    bundled = json.loads(run(cli, "info", "--json").stdout)["file"]
    text = open(bundled).read().replace("mode: fixed", "mode: free")
    path = tmp_path / "free.yaml"
    path.write_text(text)
    result = run(cli, "info", str(path))
    assert result.returncode == 0, result.stderr
    assert "pelvis_tx              (root)           free" in result.stdout
    info = json.loads(run(cli, "info", "--json", str(path)).stdout)
    assert info["dofs"][0]["name"] == "pelvis_tx" and info["dofs"][0]["joint"] is None
    assert info["counts"]["dofs"] == 26
