"""``fisra paper``: the paper's three result sets (§3) on its head-on encounter:
no collision avoidance, the manual FIS and the optimised (trained) FIS.

Writes, in the output folder: ``fig5-7-8-trajectories-<set>.png`` (3-D paths
with collision markers, like Fig. 5, 7 and 8), ``fig6-9-uav2-states-<set>.png``
(UAV 2's states over time, like Fig. 6 and 9), ``results.md`` (the table) and
``results.json``.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from fisra_companion.core.detection import detector
from fisra_companion.decision.config import AvoidanceConfig
from fisra_companion.fasttime import metrics
from fisra_companion.fasttime.evaluate import fis_controller, run_scenarios
from fisra_companion.fis import load_fis
from fisra_companion.fis.plot import _pyplot
from fisra_companion.formats.resources import config_path, shipped_fis
from fisra_companion.formats.scenario import load_scenario


def _sets(manual: Path, trained: Path | None):
    yield "none", "no collision avoidance", None
    yield "manual", f"manual FIS ({manual.name})", manual
    if trained is not None:
        yield "trained", f"optimised FIS ({trained.name})", trained


def reproduce(out_dir: Path, scenario: Path | None = None, fis: Path | None = None) -> list[Path]:
    plt = _pyplot()
    out_dir.mkdir(parents=True, exist_ok=True)
    sc = load_scenario(scenario or config_path("scenarios/paper-head-on.yaml"))
    manual = config_path("fis/manual.yaml")
    trained = Path(fis) if fis else shipped_fis("trained")
    trained = None if trained.resolve() == manual.resolve() else trained
    ra = detector("paper").ra
    coll = metrics.Volume(0.3 * ra.dmod_m, 0.3 * ra.zthr_m)
    baseline = None
    rows, written, report = [], [], {}
    for key, label, path in _sets(manual, trained):
        # The paper's method: the FIS alone, without the vertical escape, eq. 32-33 as printed.
        cfg = AvoidanceConfig(escape="none", fis_reference="state")
        factory = fis_controller(load_fis(path), cfg) if path else None
        results, runs = run_scenarios([sc], factory)
        if baseline is None:
            baseline = results
        metrics.add_extra_path(results, baseline)
        r, run = results[0], runs[0]
        report[key] = r
        rows.append((label, r))
        written += _plot_set(plt, run, coll, key, label, out_dir)
    table = _table(rows)
    (out_dir / "results.md").write_text(table)
    (out_dir / "results.json").write_text(json.dumps(report, indent=2, sort_keys=True) + "\n")
    return [*written, out_dir / "results.md", out_dir / "results.json"]


def _plot_set(plt, run, coll, key: str, label: str, out_dir: Path) -> list[Path]:
    s, sc = run.states, run.batch.scenarios[0]
    ids = [a.id for a in sc.aircraft]
    fig = plt.figure(figsize=(7, 5), dpi=110)
    ax = fig.add_subplot(projection="3d")
    for a, ident in enumerate(ids):
        ax.plot(s.p_e[:, 0, a], s.p_n[:, 0, a], -s.p_d[:, 0, a], label=ident)
        avoid = run.avoiding[:, 0, a]
        ax.scatter(s.p_e[avoid, 0, a], s.p_n[avoid, 0, a], -s.p_d[avoid, 0, a], s=2, alpha=0.3)
    h, v, _ = metrics.pair_separations(run)
    hit = ((h[:, 0] < coll.horizontal_m) & (v[:, 0] < coll.vertical_m)).any(-1)
    if hit.any():
        ax.scatter(
            s.p_e[hit, 0, 0],
            s.p_n[hit, 0, 0],
            -s.p_d[hit, 0, 0],
            marker="*",
            s=60,
            c="k",
            label="collision",
        )
    ax.set(xlabel="east [m]", ylabel="north [m]", zlabel="height [m]", title=f"{sc.name}: {label}")
    ax.legend(loc="upper left", fontsize=8)
    p1 = out_dir / f"fig5-7-8-trajectories-{key}.png"
    fig.tight_layout()
    fig.savefig(p1)
    plt.close(fig)

    a = min(1, len(ids) - 1)  # UAV 2
    fig, axes = plt.subplots(5, 1, figsize=(7, 8), dpi=110, sharex=True)
    series = [
        ("heading [deg]", np.degrees(np.mod(s.psi[:, 0, a], 2 * np.pi))),
        ("height [m]", -s.p_d[:, 0, a]),
        ("airspeed [m/s]", s.v_a[:, 0, a]),
        ("gamma [deg]", np.degrees(s.gamma[:, 0, a])),
        ("roll [deg]", np.degrees(s.phi[:, 0, a])),
    ]
    for ax, (name, y) in zip(axes, series, strict=True):
        ax.plot(run.t_s, y)
        ax.fill_between(
            run.t_s, y.min(), y.max(), where=run.avoiding[:, 0, a], alpha=0.15, label="avoiding"
        )
        ax.set_ylabel(name, fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].set_title(f"{ids[a]} states: {label}")
    axes[-1].set_xlabel("time [s]")
    p2 = out_dir / f"fig6-9-uav2-states-{key}.png"
    fig.tight_layout()
    fig.savefig(p2)
    plt.close(fig)
    return [p1, p2]


def _table(rows) -> str:
    lines = [
        "| result set | min horizontal [m] | min vertical [m] | min slant [m] | collision | NMAC | extra path [%] (per UAV) |",
        "|---|---|---|---|---|---|---|",
    ]
    for label, r in rows:
        extra = ", ".join(f"{k} {v:.2f}" for k, v in r["extra_path_pct"].items())
        lines.append(
            f"| {label} | {r['min_horizontal_m']:.1f} | {r['min_vertical_m']:.1f} | {r['min_slant_m']:.1f} "
            f"| {'yes' if r['collision'] else 'no'} | {'yes' if r['nmac'] else 'no'} | {extra} |"
        )
    return "\n".join(lines) + "\n"
