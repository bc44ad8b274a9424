"""Atomic, checked outputs (issue 21, item 4): every file allmin writes appears only complete
(a temporary name, renamed), every write is checked (a full disk, a file-size limit) with an
error naming the path and exit status 1, and a killed run leaves no summary.json."""
import json
import os
import pathlib
import resource
import signal
import stat
import subprocess
import time

import pytest

from scenario_helpers import run

REPO = pathlib.Path(__file__).parents[2]
ARM = REPO / "scenarios" / "arm-flexion.yaml"
RESULTS = ("results.csv", "states.sto", "summary.json", "scene.json")


def full_device_intact():
    return stat.S_ISCHR(os.stat("/dev/full").st_mode)


@pytest.fixture
def mtu_input(tmp_path):
    path = tmp_path / "states.csv"
    path.write_text("l_CE,l_MTU,dl_MTU,a\n0.1,0.3,0,0.5\n")
    return path


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")
def test_mtu_out_dev_full_is_an_error_naming_it(cli, mtu_input):
    result = run(cli, "mtu", "--muscle", "EF_r", "--in", str(mtu_input), "--out", "/dev/full")
    assert result.returncode == 1
    assert "/dev/full: error: cannot write: No space left on device" in result.stderr
    # Written in place: a device is never replaced by a renamed temporary file.
    assert full_device_intact()


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")
@pytest.mark.parametrize("args", [
    ("export", "mjcf", "-o", "/dev/full"),
    ("export", "osim", "-o", "/dev/full"),
])
def test_export_to_a_full_disk_fails(cli, args):
    result = run(cli, *args)
    assert result.returncode == 1
    assert "cannot write '/dev/full' (-o): No space left on device" in result.stderr
    assert full_device_intact()


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")
@pytest.mark.parametrize("args", [
    ("validate", "--json"),
    ("info", "--json"),
    ("export", "mjcf", "-o", "-"),
])
def test_standard_output_to_a_full_disk_fails(cli, args):
    with open("/dev/full", "w") as full:
        result = subprocess.run([cli, *args], stdout=full, stderr=subprocess.PIPE, text=True,
                                timeout=600)
    assert result.returncode == 1
    assert "cannot write standard output: No space left on device" in result.stderr


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")
def test_view_page_to_a_full_disk_fails(cli, tmp_path):
    out = tmp_path / "arm"
    assert run(cli, "simulate", str(ARM), "-o", str(out)).returncode == 0
    result = run(cli, "view", str(out), "-o", "/dev/full")
    assert result.returncode == 1
    assert "/dev/full: error: cannot write: No space left on device" in result.stderr
    assert full_device_intact()


def test_outputs_replace_files_whole_and_leave_no_temporary(cli, tmp_path, mtu_input):
    target = tmp_path / "forces.csv"
    target.write_text("old\n")
    result = run(cli, "mtu", "--muscle", "EF_r", "--in", str(mtu_input), "--out", str(target))
    assert result.returncode == 0, result.stderr
    assert target.read_text().startswith("l_CE,l_MTU")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["forces.csv", "states.csv"]


def limit_file_size():
    # Writes past 64 kB fail with EFBIG (SIGXFSZ ignored, as the exec'd program inherits it).
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (64 * 1024, 64 * 1024))


def test_a_write_error_mid_run_stops_with_the_path_and_no_summary(cli, tmp_path):
    out = tmp_path / "arm"
    result = subprocess.run([cli, "simulate", str(ARM), "-o", str(out)], capture_output=True,
                            text=True, timeout=600, preexec_fn=limit_file_size)
    assert result.returncode == 1, result.stderr
    assert f"{out / 'results.csv'}: error: cannot write: File too large" in result.stderr
    # Nothing half-written: the temporary files are removed and no summary claims a run.
    assert list(out.iterdir()) == []


def test_results_folder_files_appear_only_complete(cli, tmp_path):
    out = tmp_path / "arm"
    assert run(cli, "simulate", str(ARM), "-o", str(out)).returncode == 0
    assert sorted(p.name for p in out.iterdir()) == sorted(RESULTS)
    assert json.loads((out / "summary.json").read_text())["complete"] is True


def test_a_killed_run_leaves_no_summary(cli, tmp_path):
    # An earlier run's complete folder, then a long run into it killed mid-run (SIGKILL: no
    # handler runs): its summary.json must not survive next to the new run's partial files.
    out = tmp_path / "arm"
    assert run(cli, "simulate", str(ARM), "-o", str(out)).returncode == 0
    process = subprocess.Popen([cli, "simulate", str(ARM), "-o", str(out), "--set",
                                "duration=30"], stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    # Until the run is under way: its temporary results file exists.
    while not any(p.name.startswith(".results.csv.tmp-") for p in out.iterdir()):
        assert time.monotonic() < deadline and process.poll() is None
        time.sleep(0.02)
    time.sleep(0.3)
    process.kill()
    process.wait()
    names = {p.name for p in out.iterdir()}
    assert "summary.json" not in names
    # The earlier run's files went too: no mix of two runs. Only hidden temporary files stay.
    assert all(name.startswith(".") for name in names), names
