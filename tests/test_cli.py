"""The three console scripts exist, parse their arguments and fail in one line."""

import pytest
from conftest import run_cli


@pytest.mark.parametrize("prog", ["fisra", "fisra-companion", "fisra-sitl"])
def test_help(prog):
    res = run_cli(prog, "--help")
    assert res.returncode == 0 and "usage:" in res.stdout


@pytest.mark.parametrize(
    ("prog", "args"),
    [("fisra", ["nonsense"]), ("fisra-companion", ["--udp", "notaport"]), ("fisra-sitl", [])],
)
def test_bad_arguments_exit_2_in_one_line(prog, args):
    res = run_cli(prog, *args)
    assert res.returncode == 2
    assert len(res.stderr.strip().splitlines()) == 1, res.stderr
    assert res.stderr.startswith(f"{prog}: error:")


def test_companion_port_range():
    res = run_cli("fisra-companion", "--udp", "70000")
    assert res.returncode == 2 and "expected a port in 1..65535, got 70000" in res.stderr
