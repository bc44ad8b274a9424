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
