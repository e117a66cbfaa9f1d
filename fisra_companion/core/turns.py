"""Intruders that turn: the turn rate a track shows, and the hypotheses the
decision checks besides the straight line (docs/avoidance.md, "Turning traffic").

Detection and resolution predict every intruder on a straight line. A glider
circling, or a survey aircraft in its U-turn, is not on one: the line can say
it will miss while the turn brings it onto the UAV. So each intruder turning
at least ``MIN_RATE_RAD_S`` is also checked as if it kept turning for t
seconds, for each t of ``TIMES_S``, and then flew straight on: the tangent to
its arc at t. That hypothesis is one more straight-line intruder, the *ghost*,
placed on the tangent so that it is where the turning intruder would be at t,
with its velocity then. Every step of the decision (alerting, when a threat
is resolved, the FIS, the escape, the multi-threat choice) then sees the ghosts
as it sees the intruders, and the worst of the hypotheses counts.

A ghost's line before t is fictitious, so a ghost counts only while its
closest approach is still at least t ahead; then its range only shrinks until
t, and a ghost inside a volume now means the hypothesis is inside it at t.

A track that has gone without an update (a radar target the ownship's field of
view has left) is coasted on its arc as well (``coast``), so that its prediction
stays where a circling intruder is.

Pure functions, NED arrays (..., 3) [m, m/s]; turn rates [rad/s], positive to
the right (clockwise seen from above).
"""

from __future__ import annotations

import math

import numpy as np

from fisra_companion.core.angles import wrap_pi
from fisra_companion.core.geometry import tcpa

MIN_RATE_RAD_S = math.radians(1.5)  # slower turns are flown as straight lines
MIN_SPEED_MPS = 5.0  # below this a velocity has no direction to measure
RATE_TAU_S = 2.0  # time constant of the turn-rate filter [s]
TIMES_S = (5.0, 10.0, 15.0, 20.0)  # how long each hypothesis turns before it flies straight
MAX_TURN_RAD = math.pi  # no hypothesis turns further than this


def turn_rate(prev_vel, vel, dt_s, prev_rate):
    """The filtered turn rate [rad/s] after a new velocity ``vel`` measured
    ``dt_s`` after ``prev_vel`` (..., 3). 0 where either is too slow to have a
    direction, or no time passed."""
    dt = np.asarray(dt_s, float)
    speed0 = np.hypot(prev_vel[..., 0], prev_vel[..., 1])
    speed1 = np.hypot(vel[..., 0], vel[..., 1])
    ok = (speed0 > MIN_SPEED_MPS) & (speed1 > MIN_SPEED_MPS) & (dt > 0) & np.isfinite(dt)
    dt_safe = np.where(ok, dt, 1.0)
    turned = wrap_pi(
        np.arctan2(vel[..., 1], vel[..., 0]) - np.arctan2(prev_vel[..., 1], prev_vel[..., 0])
    )
    gain = 1.0 - np.exp(-dt_safe / RATE_TAU_S)
    return np.where(ok, prev_rate + gain * (turned / dt_safe - prev_rate), 0.0)


def arc(pos, vel, rate, t_s):
    """Where an intruder turning at ``rate`` (its speed and climb held) is after
    ``t_s``, and its velocity then. (..., 3) and (...,); ``t_s`` broadcasts against
    ``rate`` and may add leading axes (several times at once)."""
    psi0 = np.arctan2(vel[..., 1], vel[..., 0])
    speed = np.hypot(vel[..., 0], vel[..., 1])
    psi = psi0 + rate * t_s
    turning = np.abs(rate) > 1e-9
    r = np.where(turning, speed / np.where(turning, rate, 1.0), 0.0)
    dn = np.where(turning, r * (np.sin(psi) - np.sin(psi0)), speed * np.cos(psi0) * t_s)
    de = np.where(turning, r * (np.cos(psi0) - np.cos(psi)), speed * np.sin(psi0) * t_s)
    climb = np.broadcast_to(vel[..., 2], psi.shape)  # ``t_s`` may add leading axes
    moved = np.stack([dn, de, climb * t_s], -1)
    new_vel = np.stack([speed * np.cos(psi), speed * np.sin(psi), climb], -1)
    return pos + moved, new_vel


def coast(pos, vel, rate, age_s):
    """Where a track last updated ``age_s`` ago is now, and its velocity: on its arc
    where it turns at least ``MIN_RATE_RAD_S`` (a circling glider stays on its
    circle), else on its straight line, exactly ``pos + vel * age``. (..., 3), (...,)."""
    age = np.asarray(age_s, float)
    line = pos + vel * age[..., None]
    turning = np.abs(rate) >= MIN_RATE_RAD_S
    if not np.any(turning):
        return line, vel
    p, v = arc(pos, vel, rate, age)
    return np.where(turning[..., None], p, line), np.where(turning[..., None], v, vel)


def with_hypotheses(own_pos, own_vel, int_pos, int_vel, rate, seen):
    """The intruders (N, K, ...) and their ghosts, (N, K (1 + H), ...): column
    h K + k is hypothesis h of intruder k, h = 0 the straight line itself.
    ``own_pos``, ``own_vel`` (N, 3). Returns (pos, vel, seen)."""
    # Every hypothesis at once, (H, P), and only for the P intruders that turn: the
    # other ghosts are never seen, and stay at the origin.
    n, k = np.nonzero(seen & (np.abs(rate) >= MIN_RATE_RAD_S))
    t = np.asarray(TIMES_S)[:, None]
    p, v = arc(int_pos[n, k], int_vel[n, k], rate[n, k], t)
    ghost = np.zeros((t.size, *int_pos.shape))
    vel = np.zeros_like(ghost)
    ok = np.zeros((t.size, *seen.shape), bool)
    ghost[:, n, k] = p - v * t[..., None]  # on the tangent at t, where the hypothesis is at t
    vel[:, n, k] = v
    t_cpa = tcpa(own_pos[n], own_vel[n], ghost[:, n, k], v)
    ok[:, n, k] = (np.abs(rate[n, k]) * t <= MAX_TURN_RAD) & (t_cpa >= t)
    return _columns(int_pos, ghost), _columns(int_vel, vel), _columns(seen, ok)


def column_times(k: int, hypotheses: bool) -> np.ndarray:
    """(K (1 + H),) or (K,): how long each column's intruder turns before it flies
    the straight line the decision sees [s]: 0 for the intruders themselves, t of
    ``TIMES_S`` for their ghosts. Before that time a ghost's line is fictitious."""
    times = np.r_[0.0, TIMES_S] if hypotheses else np.zeros(1)
    return np.repeat(times, k)


def _columns(now: np.ndarray, hyp: np.ndarray) -> np.ndarray:
    """(N, K, ...) and (H, N, K, ...) -> (N, (1 + H) K, ...), column h K + k."""
    return np.concatenate([now[None], hyp]).swapaxes(0, 1).reshape(now.shape[0], -1, *now.shape[2:])


def fold(per_column: np.ndarray, k: int) -> np.ndarray:
    """(N, K (1 + H)) values of intruders and ghosts -> (N, K): the worst (largest)."""
    n = per_column.shape[0]
    return per_column.reshape(n, -1, k).max(1)
