"""Shared test helpers: paths and running the installed console scripts."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = ROOT / "configs"
SCENARIOS = CONFIGS / "scenarios"
DATA = Path(__file__).resolve().parent / "data"
SHARED = ROOT.parent / "shared"
REFERENCE = SHARED / "reference"


def script(name: str) -> str:
    """Path of an installed console script, next to the running interpreter."""
    exe = Path(sys.executable).parent / name
    found = str(exe) if exe.exists() else shutil.which(name)
    if not found:
        pytest.fail(f"console script {name!r} is not installed; run the README's install")
    return found


def run_cli(name: str, *args, input: str | None = None, timeout: float = 120, cwd=None):
    return subprocess.run(
        [script(name), *map(str, args)],
        capture_output=True,
        text=True,
        input=input,
        timeout=timeout,
        cwd=cwd,
    )


def tree_universes(model):
    """A universe per tree input of a ``FisModel``: the union of those it is read with."""
    out = {}
    for s in model.systems:
        for v in s.inputs:
            if v.name in {i.name for i in model.inputs}:
                lo, hi = out.get(v.name, v.universe)
                out[v.name] = (min(lo, v.universe[0]), max(hi, v.universe[1]))
    return list(out.items())


def heading_mirror_gap(fis, n: int = 500, seed: int = 12) -> tuple[float, float]:
    """(largest |heading change|, largest |dpsi(x) + dpsi(mirror x)|) [deg] over random
    inputs, where the mirror negates the left/right-signed inputs."""
    rng = np.random.default_rng(seed)
    inputs = {name: rng.uniform(lo, hi, n) for name, (lo, hi) in tree_universes(fis.model)}
    signed = ("bearing_deg", "rel_heading_deg", "desired_turn_deg")
    # Stay off the +-180 wrap (which has no mirror image in (-180, 180]).
    mirror = dict(inputs)
    for name in signed:
        inputs[name] = rng.uniform(-179, 179, n)
        mirror[name] = -inputs[name]
    a, b = fis.evaluate(inputs)["dpsi_ca_deg"], fis.evaluate(mirror)["dpsi_ca_deg"]
    return float(np.abs(a).max()), float(np.abs(a + b).max())
