"""Aircraft that fly a recorded track (SPEC §3, ``track: {file: PATH}``).

The aircraft is exactly on the recorded path: its position is interpolated
linearly in time between the track's points, its velocity is the slope of the
segment it is on, and its heading is that velocity's direction. Before the first
point and after the last it holds the end point, at rest.

Frames and units: NED metres relative to the scenario origin, seconds, radians.
Pure functions of arrays.
"""

from __future__ import annotations

import numpy as np

# Below this speed a tracked aircraft is at rest for its heading and flight-path
# angle, and its airspeed is floored here: the dynamics divide by airspeed [m/s].
MIN_SPEED_MPS = 1e-3


def sample(t_s: np.ndarray, track_t: np.ndarray, track_ned: np.ndarray):
    """Position and velocity (NED, (T, 3)) at times ``t_s`` (T,) of a track with
    points at ``track_t`` (K,) strictly rising and ``track_ned`` (K, 3)."""
    t = np.clip(t_s, track_t[0], track_t[-1])
    pos = np.stack([np.interp(t, track_t, track_ned[:, k]) for k in range(3)], -1)
    # The segment each time is on; a time on a point takes the segment after it,
    # the last point the segment before.
    seg = np.clip(np.searchsorted(track_t, t, side="right") - 1, 0, len(track_t) - 2)
    slope = (track_ned[seg + 1] - track_ned[seg]) / (track_t[seg + 1] - track_t[seg])[:, None]
    outside = (t_s < track_t[0]) | (t_s > track_t[-1])
    return pos, np.where(outside[:, None], 0.0, slope)


def attitude(vel_ned: np.ndarray):
    """Airspeed [m/s] (floored at ``MIN_SPEED_MPS``), heading and flight-path angle
    [rad] of velocities (..., 3), with no wind (the model's V_g = V_a)."""
    speed = np.sqrt((vel_ned * vel_ned).sum(-1))
    moving = speed >= MIN_SPEED_MPS
    psi = np.where(moving, np.arctan2(vel_ned[..., 1], vel_ned[..., 0]), 0.0)
    gamma = np.where(
        moving, np.arcsin(np.clip(-vel_ned[..., 2] / np.maximum(speed, MIN_SPEED_MPS), -1, 1)), 0.0
    )
    return np.maximum(speed, MIN_SPEED_MPS), psi, gamma
