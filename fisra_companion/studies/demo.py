"""``fisra demo``: the main job end to end, on this machine.

Flies the paper's head-on encounter twice in the bundled SITL (real
processes, real UDP): once with nobody avoiding, once with one
``fisra-companion`` per aircraft. Prints the minimum separation of each
run and writes the encounter figure of each (``figure.draw``).
"""

from __future__ import annotations

import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from fisra_companion.fasttime import metrics
from fisra_companion.formats import trajectory
from fisra_companion.formats.resources import config_path


def _exe(name: str) -> str:
    here = Path(sys.executable).parent / name
    return str(here) if here.exists() else (shutil.which(name) or name)


def free_port_block(base: int, count: int) -> int:
    """``base`` if base..base+count-1 are free UDP ports, else another free block."""
    for candidate in [base, *range(24550, 60000, 97)]:
        socks = []
        try:
            for k in range(count):
                s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
                s.bind(("0.0.0.0", candidate + k))
                socks.append(s)
            return candidate
        except OSError:
            continue
        finally:
            for s in socks:
                s.close()
    raise RuntimeError("no free UDP ports")


def separation(truth: Path) -> tuple[float, float, bool]:
    """(min horizontal, vertical at that moment, NMAC) over the run, for the first two aircraft."""
    t = trajectory.read(truth)
    a, b = list(t.values())[:2]
    h, v = metrics.track_separation(a, b)
    k = int(np.argmin(np.hypot(h, v)))
    nmac = bool(metrics.NMAC.contains(h, v).any())
    return float(h[k]), float(v[k]), nmac


def run(out_dir: Path, speedup: float, port: int, fis: str | None, scenario: Path | None) -> int:
    out_dir.mkdir(parents=True, exist_ok=True)
    scenario = scenario or config_path("scenarios/paper-head-on.yaml")
    from fisra_companion.formats.scenario import load_scenario

    sc = load_scenario(scenario)
    equipped = [k for k, a in enumerate(sc.aircraft) if a.avoidance]
    base = free_port_block(port, sc.n_aircraft)
    sitl = [_exe("fisra-sitl"), str(scenario), "--port", str(base), "--speedup", str(speedup)]
    print(
        f"demo: {sc.name}, {sc.n_aircraft} aircraft, SITL at {speedup:g}x, UDP {base}..{base + sc.n_aircraft - 1}"
    )

    without = out_dir / "truth-without-avoidance.csv"
    subprocess.run([*sitl, "--truth", str(without)], check=True, stderr=subprocess.DEVNULL)

    with_ca = out_dir / "truth-with-companions.csv"
    companions = []
    for k in equipped:
        cmd = [
            _exe("fisra-companion"),
            "--udp",
            str(base + k),
            "--quiet",
            "--log",
            str(out_dir / f"companion-{k + 1}.jsonl"),
        ]
        if fis:
            cmd += ["--fis", fis]
        err = open(out_dir / f"companion-{k + 1}.log", "w")  # noqa: SIM115 (closed with the process)
        companions.append(subprocess.Popen(cmd, stderr=err))
    try:
        time.sleep(1.5)  # let every companion bind its port
        subprocess.run([*sitl, "--truth", str(with_ca)], check=True, stderr=subprocess.DEVNULL)
    finally:
        for p in companions:
            p.send_signal(signal.SIGTERM)
        for p in companions:
            try:
                p.wait(5)
            except subprocess.TimeoutExpired:
                p.kill()

    rows = []
    for label, path in (("without avoidance", without), ("with fisra-companion", with_ca)):
        h, v, nmac = separation(path)
        rows.append((label, h, v, nmac))
        print(f"  {label:22s} minimum separation {np.hypot(h, v):7.1f} m (horizontal {h:6.1f} m, vertical {v:5.1f} m)"
              f"{'  NMAC' if nmac else ''}")  # fmt: skip
    avoids = {sc.aircraft[k].id for k in equipped}
    logic = f"fisra-companion ({Path(fis).name if fis else 'trained.yaml'})"
    for label, truth, name, shown in (
        ("without avoidance", without, "encounter-without-avoidance.png", "no avoidance"),
        ("with fisra-companion", with_ca, "encounter-with-companions.png", logic),
    ):
        png = _figure(truth, out_dir / name, sc.name, shown, avoids)
        if png:
            print(f"  figure {label}: {png}")
    return 0


def _figure(truth: Path, path: Path, name: str, logic: str, avoids: set[str]) -> Path | None:
    try:
        from fisra_companion.fasttime import figure

        return figure.draw(trajectory.read(truth), path, name, logic, avoids)
    except ImportError:
        print("  (no figure: pip install 'fisra-companion[plots]')")
        return None
