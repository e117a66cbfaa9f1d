"""Shared test helpers: paths and running the installed console scripts."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = ROOT / "configs"
SCENARIOS = CONFIGS / "scenarios"
DATA = Path(__file__).resolve().parent / "data"
REFERENCE = DATA / "reference"  # copies of shared/reference/, with provenance


def script(name: str) -> str:
    """Path of an installed console script, next to the running interpreter."""
    exe = Path(sys.executable).parent / name
    found = str(exe) if exe.exists() else shutil.which(name)
    if not found:
        pytest.fail(f"console script {name!r} is not installed; run the README's install")
    return found


# A guard against a hung process, not a measure of speed: no verdict may hang on a
# wall-clock limit that a busy machine can reach. The slowest command a test runs
# takes about 2 min on an idle 2-core machine; on the low-priority worker of a loaded
# one it has taken over 120 s (issue 38). Benchmarks measure time (benchmarks/).
HANG_GUARD_S = 900.0


def run_cli(name: str, *args, input: str | None = None, timeout: float = HANG_GUARD_S, cwd=None):
    return subprocess.run(
        [script(name), *map(str, args)],
        capture_output=True,
        text=True,
        input=input,
        timeout=timeout,
        cwd=cwd,
    )


# Tests that fly real processes (the SITL, companions, MAVSDK) keep their pace only
# with the CPU they need. Under ``pytest -n 2 --dist loadgroup`` (the default,
# pyproject) they run one at a time on one worker, and the in-process tests on
# another, whose priority is lowered so that it takes only what the live ones leave
# (measured: at equal priority the companions lost pace at 10x and at 5x).
_LIVE = {"test_cli", "test_fit", "test_hardening", "test_pipeline", "test_px4", "test_receivers",
         "test_replay", "test_service", "test_sitl", "test_tracks"}  # fmt: skip


def _live(item) -> bool:
    return item.module.__name__ in _LIVE


def pytest_collection_modifyitems(config, items):
    for item in items:
        item.add_marker(pytest.mark.xdist_group("live" if _live(item) else "in-process"))


NICED = []  # non-empty once this worker runs at low priority


@pytest.fixture(autouse=True)
def _in_process_tests_yield_the_cpu(request):
    if "PYTEST_XDIST_WORKER" in os.environ and not _live(request.node) and not NICED:
        os.nice(19)  # for good: this worker runs only the in-process group
        NICED.append(True)
    yield
