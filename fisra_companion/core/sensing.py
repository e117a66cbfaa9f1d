"""What each aircraft perceives of the others: radar in body axes (paper §2.4)
and ADS-B reports. Pure functions of arrays; the simulator and the service
are the shells that hold report histories.

Frames: NED for positions; FRD (forward-right-down) body axes from the
3-2-1 Euler angles (psi, theta, phi). With no wind and no angle of attack in
the point-mass model, pitch equals the flight-path angle gamma.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from fisra_companion.core.units import DEG, NMI


@dataclass(frozen=True)
class RadarConfig:
    """SPEC §5 defaults: 0.4 nmi range, +-60 deg azimuth, +-30 deg elevation."""

    range_m: float = 0.4 * NMI
    azimuth_max_rad: float = 60 * DEG
    elevation_max_rad: float = 30 * DEG
    noise_m: float = 0.0  # 1-sigma position noise per axis [m]
    # The alpha-beta tracker that estimates a track's velocity from its positions
    # (``alpha_beta``): the paper's "based on the change of its position".
    alpha: float = 0.5
    beta: float = 0.2
    # A track predicted outside the field of view (the ownship turned away from it) is
    # coasted this long since its last update (``radar_track_kept``) [s].
    coast_out_of_view_s: float = 60.0
    # The radar's measurement (``radar_measure``). The defaults: a detection every
    # decision cycle, exact positions.
    update_period_s: float = 0.0  # time between scans [s]; 0: every decision cycle
    p_detect: float = 1.0  # probability that a target in view is reported on a scan
    range_noise_m: float = 0.0  # 1-sigma error of the measured range [m]
    angle_noise_rad: float = 0.0  # 1-sigma error of the measured azimuth and elevation [rad]


# The radar's range and view: what ``fisra sweep`` sets per cell, and may give per encounter.
GEOMETRY_FIELDS = ("range_m", "azimuth_max_rad", "elevation_max_rad")


@dataclass(frozen=True)
class AdsbConfig:
    period_s: float = 1.0  # one report per second per target (as ArduPlane forwards them)
    latency_s: float = 0.0  # report age when it arrives [s]
    noise_m: float = 0.0  # 1-sigma horizontal position noise [m]
    dropout: float = 0.0  # probability that a report is lost


def ned_to_frd(vec_ned: np.ndarray, psi, theta, phi) -> np.ndarray:
    """Rotate NED vectors (..., 3) into FRD body axes (3-2-1 Euler angles, radians)."""
    cps, sps = np.cos(psi), np.sin(psi)
    cth, sth = np.cos(theta), np.sin(theta)
    cph, sph = np.cos(phi), np.sin(phi)
    n, e, d = vec_ned[..., 0], vec_ned[..., 1], vec_ned[..., 2]
    x = cth * cps * n + cth * sps * e - sth * d
    y = (sph * sth * cps - cph * sps) * n + (sph * sth * sps + cph * cps) * e + sph * cth * d
    z = (cph * sth * cps + sph * sps) * n + (cph * sth * sps - sph * cps) * e + cph * cth * d
    return np.stack([x, y, z], -1)


def frd_to_ned(vec_frd: np.ndarray, psi, theta, phi) -> np.ndarray:
    """The inverse of ``ned_to_frd`` (the transpose of the rotation)."""
    cps, sps = np.cos(psi), np.sin(psi)
    cth, sth = np.cos(theta), np.sin(theta)
    cph, sph = np.cos(phi), np.sin(phi)
    x, y, z = vec_frd[..., 0], vec_frd[..., 1], vec_frd[..., 2]
    n = cth * cps * x + (sph * sth * cps - cph * sps) * y + (cph * sth * cps + sph * sps) * z
    e = cth * sps * x + (sph * sth * sps + cph * cps) * y + (cph * sth * sps - sph * cps) * z
    d = -sth * x + sph * cth * y + cph * cth * z
    return np.stack([n, e, d], -1)


def radar_polar(rel_ned: np.ndarray, psi, theta, phi) -> tuple[np.ndarray, ...]:
    """Range [m], azimuth and elevation about the nose [rad] of targets at
    ``rel_ned`` (ownship -> target, (..., 3))."""
    b = ned_to_frd(rel_ned, psi, theta, phi)
    rng = np.sqrt((b * b).sum(-1))
    az = np.arctan2(b[..., 1], b[..., 0])
    el = np.arctan2(-b[..., 2], np.hypot(b[..., 0], b[..., 1]))
    return rng, az, el


def in_view(rng, az, el, cfg: RadarConfig) -> np.ndarray:
    """True where range [m], azimuth and elevation [rad] are inside the radar's
    range and field of view."""
    return (
        (rng <= cfg.range_m)
        & (np.abs(az) <= cfg.azimuth_max_rad)
        & (np.abs(el) <= cfg.elevation_max_rad)
    )


def radar_sees(rel_ned: np.ndarray, psi, theta, phi, cfg: RadarConfig) -> np.ndarray:
    """True where a target at ``rel_ned`` (ownship -> target, (..., 3)) is inside
    the radar's range and field of view about the nose."""
    return in_view(*radar_polar(rel_ned, psi, theta, phi), cfg)


def radar_measure(rel_ned: np.ndarray, psi, theta, phi, cfg: RadarConfig,
                  rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """One scan of targets at ``rel_ned`` (ownship -> target, NED, (..., 3)): where the
    radar reports them (NED, (..., 3)) and which it reports ((...) bool). A target in
    the view is reported with probability ``p_detect``, its range and angles about
    the nose off by the configured 1-sigma errors; without them, exactly where it is.
    ``rng`` is drawn from only for what is configured."""
    seen = radar_sees(rel_ned, psi, theta, phi, cfg)
    if cfg.p_detect < 1.0:
        seen = seen & (rng.random(seen.shape) < cfg.p_detect)
    if cfg.range_noise_m > 0 or cfg.angle_noise_rad > 0:
        b = ned_to_frd(rel_ned, psi, theta, phi)
        r = np.sqrt((b * b).sum(-1)) + rng.normal(0.0, cfg.range_noise_m, seen.shape)
        az = np.arctan2(b[..., 1], b[..., 0]) + rng.normal(0.0, cfg.angle_noise_rad, seen.shape)
        el = np.arctan2(-b[..., 2], np.hypot(b[..., 0], b[..., 1]))
        el = el + rng.normal(0.0, cfg.angle_noise_rad, seen.shape)
        frd = np.stack(
            [r * np.cos(el) * np.cos(az), r * np.cos(el) * np.sin(az), -r * np.sin(el)], -1
        )
        rel_ned = frd_to_ned(frd, psi, theta, phi)
    return rel_ned, seen


def radar_track_kept(age_s, rel_ned, psi, theta, phi, cfg: RadarConfig,
                     timeout_s: float) -> np.ndarray:  # fmt: skip
    """True where a radar track last updated ``age_s`` ago is still believed.

    A track is coasted (extrapolated at its velocity) for ``timeout_s``, like
    any other. Beyond that it is kept while its prediction ``rel_ned`` (ownship ->
    target, NED, (..., 3)) lies outside the radar's view, for up to
    ``cfg.coast_out_of_view_s``: the radar cannot be expected to see it there.
    Without this, an ownship that turns away from a threat loses it from its
    field of view, forgets it and turns back into it. A single sighting is kept
    so too, standing where it was seen: a target seen once at the edge of the
    view, before the resolution's own turn or climb took the radar off it, was
    forgotten, and the ownship returned into it (release 22: two NMACs of the
    5,000 set, ``test-04420`` and ``test-02968``). A track predicted inside the
    view and still not updated is gone. A radar that scans slowly
    (``update_period_s``) keeps a track at least three scans."""
    age = np.asarray(age_s)
    fresh = age <= max(timeout_s, 3.0 * cfg.update_period_s) + 1e-9
    decides = view_decides(age, cfg, timeout_s)
    geometry = [getattr(cfg, f) for f in GEOMETRY_FIELDS]
    shape = np.broadcast_shapes(*map(np.shape, (fresh, decides, psi, theta, phi, *geometry)),
                                np.shape(rel_ned)[:-1])  # fmt: skip
    kept = np.array(np.broadcast_to(fresh, shape))
    at = np.nonzero(np.broadcast_to(decides, shape))
    if at[0].size:  # the view only where it decides: most tracks are fresh or never seen
        pick = lambda x: np.broadcast_to(x, shape)[at]  # noqa: E731
        view = replace(cfg, **dict(zip(GEOMETRY_FIELDS, map(pick, geometry), strict=True)))
        rel = np.broadcast_to(rel_ned, (*shape, 3))[at]
        kept[at] |= ~radar_sees(rel, pick(psi), pick(theta), pick(phi), view)
    return kept


def view_decides(age_s, cfg: RadarConfig, timeout_s: float) -> np.ndarray:
    """Where ``radar_track_kept`` turns on whether the track's prediction is in view:
    a track past its timeout, not yet coasted out of view for too long."""
    age = np.asarray(age_s)
    stale = age > max(timeout_s, 3.0 * cfg.update_period_s) + 1e-9
    return stale & (age <= cfg.coast_out_of_view_s + 1e-9)


def alpha_beta(pos, vel, z, dt_s, second, alpha: float, beta: float):
    """One update of an alpha-beta tracker: the track's position [m] and velocity
    [m/s] (NED, (..., 3)) at the previous measurement, and the measurement ``z``
    taken ``dt_s`` later. Where ``second`` (broadcasting) is true the track had
    one point only, so its velocity is the plain difference. Returns (pos, vel)."""
    pred = pos + vel * dt_s
    r = z - pred
    return (
        np.where(second, z, pred + alpha * r),
        np.where(second, (z - pos) / dt_s, vel + (beta / dt_s) * r),
    )
