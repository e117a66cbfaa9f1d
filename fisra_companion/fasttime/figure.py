"""The encounter figure: what happened in one encounter, at a glance.

One figure for every source that records a flight: a trajectory CSV
(``fisra eval --trajectories``), the SITL's truth CSV, or a replayed tlog.
Tracks are ``trajectory.read``'s columns, sampled at common times: t_s [s],
north_m, east_m, alt_m [m, up], airspeed_mps, heading_deg [deg], avoiding
(0/1); optionally the commanded ``cmd_heading_deg``, ``cmd_alt_m`` and
``cmd_airspeed_mps`` (NaN where nothing was commanded).

Panels: plan view (equal axes, start and end markers, the closest point of
approach); altitude; horizontal and vertical separation of the closest pair
against the NMAC thresholds and the RA volume; heading and airspeed of each
aircraft that avoids. RA intervals are shaded in each aircraft's colour.
matplotlib is the ``plots`` extra: imported here only.
"""

from __future__ import annotations

from itertools import combinations
from pathlib import Path

import numpy as np

from fisra_companion.core.detection import detector
from fisra_companion.fasttime import metrics

Tracks = dict[str, dict[str, np.ndarray]]


def closest_pair(tracks: Tracks, avoids: set[str] | None = None) -> tuple[str, str, int, bool]:
    """(id a, id b, sample index of their closest approach, any NMAC) over the pairs
    with an aircraft in ``avoids`` (every pair when it is empty or None), as the
    evaluation counts them: two blind aircraft are no logic's business. The closest
    is by slant range."""
    best = (np.inf, "", "", 0)
    nmac = False
    pairs = [(a, b) for a, b in combinations(tracks, 2) if not avoids or {a, b} & avoids]
    for a, b in pairs or combinations(tracks, 2):
        h, v = metrics.track_separation(tracks[a], tracks[b])
        k = int(np.argmin(np.hypot(h, v)))
        nmac |= bool(metrics.NMAC.contains(h, v).any())
        if np.hypot(h[k], v[k]) < best[0]:
            best = (float(np.hypot(h[k], v[k])), a, b, k)
    return best[1], best[2], best[3], nmac


def _intervals(t: np.ndarray, on: np.ndarray) -> list[tuple[float, float]]:
    """(start, end) times of the runs where ``on`` is true."""
    edges = np.diff(np.concatenate([[0], on.astype(int), [0]]))
    starts, ends = np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0] - 1
    return [(float(t[s]), float(t[e])) for s, e in zip(starts, ends, strict=True)]


def _unwrap_deg(deg: np.ndarray) -> np.ndarray:
    """Headings without the 360-to-0 jumps, starting within (-180, 180] so that
    flown and commanded headings share one scale (NaN gaps kept)."""
    ok = np.isfinite(deg)
    out = np.full(deg.shape, np.nan)
    if ok.any():
        u = np.degrees(np.unwrap(np.radians(deg[ok])))
        out[ok] = u - 360.0 * np.round(u[0] / 360.0)
    return out


def draw(
    tracks: Tracks,
    path: str | Path,
    scenario: str,
    logic: str,
    avoids: set[str] | None = None,
    thresholds: str = "paper",
) -> Path:
    """Write the encounter figure of ``tracks`` to ``path`` (PNG) and return it.
    ``avoids``: the aircraft that run the logic (default: those that ever avoided)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if len(tracks) < 2:
        raise ValueError(f"{path}: an encounter figure needs two aircraft, got {len(tracks)}")
    avoids = avoids if avoids is not None else {i for i, c in tracks.items() if c["avoiding"].any()}
    colours = {i: f"C{k % 10}" for k, i in enumerate(tracks)}
    a, b, k, nmac = closest_pair(tracks, avoids)
    h, v = metrics.track_separation(tracks[a], tracks[b])
    t_pair = tracks[a]["t_s"][: h.size]
    ra = detector(thresholds).ra

    fig = plt.figure(figsize=(13, 8.5), dpi=90)
    grid = fig.add_gridspec(4, 2, width_ratios=(1.0, 1.25), hspace=0.35, wspace=0.2)
    plan = fig.add_subplot(grid[:, 0])
    alt = fig.add_subplot(grid[0, 1])
    sep, hdg, spd = (fig.add_subplot(grid[r, 1], sharex=alt) for r in (1, 2, 3))

    for ident, c in tracks.items():
        col = colours[ident]
        plan.plot(c["east_m"], c["north_m"], color=col, lw=1.4, label=ident)
        plan.plot(c["east_m"][0], c["north_m"][0], "o", color=col, ms=6)
        plan.plot(c["east_m"][-1], c["north_m"][-1], ">", color=col, ms=6)
        on = c["avoiding"] > 0
        plan.plot(np.where(on, c["east_m"], np.nan), np.where(on, c["north_m"], np.nan),
                  color=col, lw=4, alpha=0.35)  # fmt: skip
        alt.plot(c["t_s"], c["alt_m"], color=col, label=ident)
        for t0, t1 in _intervals(c["t_s"], on):
            for ax in (alt, sep, hdg, spd):
                ax.axvspan(t0, t1, color=col, alpha=0.12, lw=0)
        if ident in avoids:
            hdg.plot(c["t_s"], _unwrap_deg(c["heading_deg"]), color=col, label=f"{ident} flown")
            spd.plot(c["t_s"], c["airspeed_mps"], color=col, label=f"{ident} flown")
            for ax, name in (
                (hdg, "cmd_heading_deg"),
                (alt, "cmd_alt_m"),
                (spd, "cmd_airspeed_mps"),
            ):
                if name in c and np.isfinite(c[name]).any():
                    y = _unwrap_deg(c[name]) if ax is hdg else c[name]
                    ax.plot(c["t_s"], y, color=col, ls="--", lw=1, label=f"{ident} commanded")
    pa, pb = tracks[a], tracks[b]
    plan.plot([pa["east_m"][k], pb["east_m"][k]], [pa["north_m"][k], pb["north_m"][k]], "k--", lw=1)
    plan.plot([pa["east_m"][k], pb["east_m"][k]], [pa["north_m"][k], pb["north_m"][k]], "k*", ms=10,
              label=f"closest approach ({a}-{b}, t = {t_pair[k]:.1f} s)")  # fmt: skip
    plan.set(xlabel="east [m]", ylabel="north [m]", title="plan view (o start, > end, thick: RA)")
    plan.set_aspect("equal", adjustable="datalim")
    plan.legend(fontsize=8, loc="best")

    sep.plot(t_pair, h, color="k", label="horizontal")
    sep.plot(t_pair, v, color="0.5", label="vertical")
    for y, style, name in ((metrics.NMAC_HORIZONTAL_M, ":", "NMAC 500 ft"),
                           (metrics.NMAC_VERTICAL_M, "-.", "NMAC 100 ft"),
                           (ra.dmod_m, ":", "RA DMOD"), (ra.zthr_m, "-.", "RA ZTHR")):  # fmt: skip
        sep.axhline(
            y, color="tab:red" if "NMAC" in name else "tab:orange", ls=style, lw=1, label=name
        )
    sep.set_yscale("symlog", linthresh=10.0)  # 10 m and 600 m, both readable
    sep.set(ylabel="separation [m]", title=f"closest pair {a}-{b}")
    sep.set_ylim(0, max(float(np.max(h)), ra.dmod_m) * 1.5)
    alt.set(ylabel="altitude [m]", title="altitude (dashed: commanded; shaded: RA)")
    hdg.set(ylabel="heading [deg]", title="aircraft that avoid: heading")
    spd.set(ylabel="airspeed [m/s]", xlabel="time [s]", title="aircraft that avoid: airspeed")
    for ax in (alt, sep, hdg, spd):
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, loc="best", ncol=2)
    for ax in (alt, sep, hdg):
        ax.tick_params(labelbottom=False)
    slant = float(np.hypot(h[k], v[k]))
    fig.suptitle(f"{scenario} — {logic} — minimum separation {slant:.1f} m "
                 f"(horizontal {h[k]:.1f} m, vertical {v[k]:.1f} m) — "
                 f"{'NMAC' if nmac else 'no NMAC'}", fontsize=11)  # fmt: skip
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path
