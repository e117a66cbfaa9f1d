"""Simulated sensing for the fast-time simulator: what each aircraft perceives
of the others, from the truth, through the radar and ADS-B models.

Radar (aircraft with ``radar`` in ``sensors``): every decision cycle, the true
relative position of targets inside range and field of view, plus optional
noise, tracked as the service tracks it: the velocity is estimated from the
successive positions by the same alpha-beta filter (``sensing.alpha_beta``).
ADS-B (``adsb`` receivers, ``adsb_out`` targets): one report per ``period_s`` of
the ground velocity (the radar's tracker sees it too: it differences positions),
``latency_s`` late, with position noise and dropout, extrapolated with its
reported velocity. Radar wins where both see. Each track's turn rate is
filtered from its successive velocities (``turns.turn_rate``), as the service's
traffic table does.

As in the service's traffic table, a track is extrapolated from its last
update (on its arc if it turns: ``turns.coast``) until ``track_timeout_s`` has
passed without one, and an ADS-B target that stops reporting is then dropped.
A radar target predicted outside the field of view (because the ownship turned
away from it) is coasted for up to ``RadarConfig.coast_out_of_view_s``
(``sensing.radar_track_kept``).
"""

from __future__ import annotations

from collections import deque
from dataclasses import replace

import numpy as np

from fisra_companion.core.dynamics import State
from fisra_companion.core.sensing import (
    GEOMETRY_FIELDS,
    AdsbConfig,
    RadarConfig,
    alpha_beta,
    radar_measure,
    radar_polar,
    radar_track_kept,
    view_decides,
)
from fisra_companion.core.turns import coast, turn_rate
from fisra_companion.core.wind import ground_velocity


class SimulatedSensors:
    """What the ``observers`` (E, A) perceive; by default every aircraft does. A
    radar geometry field (range, half-angles) may be an array per encounter, (E,)
    (``fisra sweep``: each encounter its own radar)."""

    def __init__(self, has_radar, has_adsb, adsb_out, active, radar: RadarConfig, adsb: AdsbConfig,
                 seed, track_timeout_s: float = 5.0, observers=None, wind=None):  # fmt: skip
        self.rng = np.random.default_rng(seed)
        self.wind = wind  # (E, A, 2) or None: ADS-B reports the ground velocity
        self.timeout_s = track_timeout_s
        shape = active.shape  # (E, A)
        self.all_observe = observers is None
        self.e, self.i = np.nonzero(np.ones(shape, bool) if observers is None else observers)
        e, i = self.e, self.i  # each observer's encounter and aircraft: what it sees is (N, A)
        per_encounter = {f: np.asarray(getattr(radar, f))[e][:, None] for f in GEOMETRY_FIELDS
                         if np.ndim(getattr(radar, f)) == 1}  # fmt: skip
        self.radar, self.adsb = replace(radar, **per_encounter), adsb
        self.has_radar = (has_radar & active)[e, i]
        self.has_adsb = (has_adsb & active)[e, i]
        self.adsb_out = adsb_out & active
        self.not_self = np.arange(shape[1]) != i[:, None]
        self.queue: deque = deque()
        self.next_report_s = 0.0
        self.next_scan_s = 0.0
        # ADS-B is per target, (E, A): each reports what it broadcast last.
        self.last_pos = np.zeros((*shape, 3))
        self.last_vel = np.zeros((*shape, 3))
        self.last_t = np.full(shape, -np.inf)
        self.last_rate = np.zeros(shape)  # turn rate shown by the ADS-B reports [rad/s]
        pairs = (e.size, shape[1])  # [n, j]: what observer n's radar last measured of j
        self.radar_pos = np.zeros((*pairs, 3))
        self.radar_vel = np.zeros((*pairs, 3))
        self.radar_t = np.full(pairs, -np.inf)
        self.radar_updates = np.zeros(pairs, int)
        self.radar_rate = np.zeros(pairs)
        # When a list (``fisra sweep``): at every decision, where the radar's view decided
        # whether a stale track was kept, (encounter, range, azimuth, elevation)
        # of its prediction: what another radar must see alike for the same flight.
        self.stale_views: list[tuple[np.ndarray, ...]] | None = None

    def perceive(self, t_s: float, s: State) -> tuple[np.ndarray, ...]:
        """Perceived intruder positions and velocities (N, A, 3), ``seen`` and turn
        rates [rad/s] (N, A): entry [n, j] is what observer n perceives of aircraft j
        of its encounter; (E, A, A, ...) when every aircraft observes."""
        pos = np.stack([s.p_n, s.p_e, s.p_d], -1)
        vel = ground_velocity(s, self.wind)
        a = self.adsb
        while t_s >= self.next_report_s - 1e-9:  # ADS-B broadcasts due by now
            noise = np.zeros_like(pos)
            if a.noise_m > 0:
                noise[..., :2] = self.rng.normal(0.0, a.noise_m, (*pos.shape[:-1], 2))
            valid = self.adsb_out & (self.rng.random(self.adsb_out.shape) >= a.dropout)
            self.queue.append((self.next_report_s, pos + noise, vel, valid))
            self.next_report_s += a.period_s
        while self.queue and self.queue[0][0] + a.latency_s <= t_s + 1e-9:  # ... and arrived
            t_rep, p, v, valid = self.queue.popleft()
            rate = turn_rate(self.last_vel, v, t_rep - self.last_t, self.last_rate)
            self.last_rate = np.where(valid, rate, self.last_rate)
            self.last_pos = np.where(valid[..., None], p, self.last_pos)
            self.last_vel = np.where(valid[..., None], v, self.last_vel)
            self.last_t = np.where(valid, t_rep, self.last_t)
        age = np.where(np.isfinite(self.last_t), t_s - self.last_t, 0.0)
        adsb_pos, adsb_vel = coast(self.last_pos, self.last_vel, self.last_rate, age)
        adsb_fresh = np.isfinite(self.last_t) & (age <= self.timeout_s + 1e-9)
        e, i = self.e, self.i
        adsb_seen = self.has_adsb[:, None] & adsb_fresh[e]

        own_pos = pos[e, i][:, None]  # (N, 1, 3)
        rel = pos[e] - own_pos  # [n, j] = j relative to observer n
        own = lambda x: x[e, i][:, None]  # noqa: E731
        scan = self.radar.update_period_s <= 0 or t_s >= self.next_scan_s - 1e-9
        if self.radar.update_period_s > 0 and scan:
            self.next_scan_s += self.radar.update_period_s
        measured, in_view = radar_measure(
            rel, own(s.psi), own(s.gamma), own(s.phi), self.radar, self.rng
        )
        radar_seen = self.has_radar[:, None] & in_view & scan
        # What observer n's radar measures of j; exactly where j is unless it has errors.
        z = pos[e] if measured is rel else own_pos + measured
        if self.radar.noise_m > 0:
            z = z + self.rng.normal(0.0, self.radar.noise_m, rel.shape)
        # The service's tracker: a track starts at rest, its second point gives the
        # difference, then the alpha-beta filter; one stale for the timeout restarts.
        radar_age = t_s - self.radar_t  # inf where never seen
        restart = radar_seen & ~(radar_age <= self.timeout_s + 1e-9)
        update = (radar_seen & ~restart)[..., None]
        r = self.radar
        new_pos, new_vel = alpha_beta(self.radar_pos, self.radar_vel, z, np.where(update, radar_age[..., None], 1.0),
                                      (self.radar_updates == 1)[..., None], r.alpha, r.beta)  # fmt: skip
        # The turn from the filter's previous velocity, from the third point on (the second's
        # velocity is a first guess); a restarted track has none.
        rate = turn_rate(self.radar_vel, new_vel, radar_age, self.radar_rate)
        tracked = update[..., 0] & (self.radar_updates > 1)
        self.radar_rate = np.where(restart, 0.0, np.where(tracked, rate, self.radar_rate))
        self.radar_pos = np.where(restart[..., None], z, np.where(update, new_pos, self.radar_pos))
        self.radar_vel = np.where(
            restart[..., None], 0.0, np.where(update, new_vel, self.radar_vel)
        )
        self.radar_updates = np.where(restart, 1, self.radar_updates + update[..., 0])
        self.radar_t = np.where(radar_seen, t_s, self.radar_t)
        radar_age = t_s - self.radar_t
        since = np.where(np.isfinite(radar_age), radar_age, 0.0)
        coasted, coasted_vel = coast(self.radar_pos, self.radar_vel, self.radar_rate, since)
        att = own(s.psi), own(s.gamma), own(s.phi)
        kept = radar_track_kept(radar_age, coasted - own_pos, *att, r, self.timeout_s)
        if self.stale_views is not None:
            asked = view_decides(radar_age, r, self.timeout_s) & self.not_self
            if asked.any():
                n, j = np.nonzero(asked)
                polar = radar_polar((coasted - own_pos)[n, j], *(x[n, 0] for x in att))
                self.stale_views.append((e[n], *polar))
        seen = (kept | adsb_seen) & self.not_self
        # A radar track updated now, else ADS-B (at most a report period old), else the
        # coasted radar track.
        by_adsb = (adsb_seen & ~radar_seen)[..., None]
        int_pos = np.where(by_adsb, adsb_pos[e], coasted)
        int_vel = np.where(by_adsb, adsb_vel[e], coasted_vel)
        int_rate = np.where(by_adsb[..., 0], self.last_rate[e], self.radar_rate)
        out = int_pos, int_vel, seen, int_rate
        if self.all_observe:
            return tuple(x.reshape(*pos.shape[:2], *x.shape[1:]) for x in out)
        return out
