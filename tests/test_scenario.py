"""Scenario files (fisra-scenario/1): loading, strict validation and CLI errors."""

from pathlib import Path

import pytest
from conftest import DATA, SCENARIOS, run_cli

from fisra_companion.formats.scenario import FileFormatError, load_scenario

BAD = sorted((DATA / "bad").glob("*.yaml"))


def expected_message(path: Path) -> str:
    first = path.read_text().splitlines()[0]
    assert first.startswith("# expect: "), f"{path} lacks its '# expect:' line"
    return first.removeprefix("# expect: ")


def test_paper_head_on_loads():
    sc = load_scenario(SCENARIOS / "paper-head-on.yaml")
    assert sc.name == "paper-head-on" and sc.duration_s == 150 and sc.n_aircraft == 2
    assert sc.aircraft[0].start_ned == (0.0, 0.0, -300.0)
    assert sc.aircraft[1].target_ned == (0.0, 0.0, -300.0)


def test_every_shipped_scenario_loads():
    files = sorted(SCENARIOS.rglob("*.yaml"))
    assert files
    for f in files:
        load_scenario(f)


@pytest.mark.parametrize("path", BAD, ids=[p.stem for p in BAD])
def test_bad_file_error_in_api(path):
    with pytest.raises(FileFormatError) as info:
        load_scenario(path)
    assert str(info.value).endswith(expected_message(path)) or expected_message(path) in str(
        info.value
    )


@pytest.mark.parametrize("path", BAD, ids=[p.stem for p in BAD])
def test_bad_file_error_from_cli(path):
    res = run_cli("fisra", "eval", path, "--no-avoidance")
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1, res.stderr
    assert expected_message(path) in lines[0]
    assert "Traceback" not in res.stderr


def test_missing_file_is_one_line():
    res = run_cli("fisra", "eval", "/nonexistent/x.yaml", "--no-avoidance")
    assert res.returncode == 2
    assert (
        res.stderr.strip()
        == "fisra: error: /nonexistent/x.yaml: cannot read: No such file or directory"
    )
