"""Helpers shared by the tests that run `allmin simulate`."""
import subprocess


def run(cli, *args, timeout=600):
    return subprocess.run([cli, *args], capture_output=True, text=True, timeout=timeout)


def simulate_bad(cli, scenario, text, out):
    """Writes `text` to `scenario`, runs it, and returns the one line of its error (exit 1)."""
    scenario.write_text(text)
    result = run(cli, "simulate", str(scenario), "-o", str(out))
    assert result.returncode == 1, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    return lines[0]


def expect_located_error(cli, tmp_path, text, line, message):
    """`allmin simulate` of `text` fails with an error at `line` of the file that says
    `message`, and writes no results folder."""
    scenario = tmp_path / "bad.yaml"
    error = simulate_bad(cli, scenario, text, tmp_path / "out")
    assert error.startswith(f"{scenario}:{line}:"), error
    assert message in error, error
    assert not (tmp_path / "out").exists()
