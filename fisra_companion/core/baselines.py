"""Baseline resolution logics, to judge the FIS against (issue 9). Pure, per
ownship-intruder pair like the FIS's candidates, and run through the same
sensing, detection, threat selection and dynamics.

- ``vertical``: a TCAS-like vertical-only RA: climb or descend, whichever sense
  gives the larger predicted vertical separation at the CPA;
- ``perpendicular``: like ArduPilot AP_Avoidance's horizontal action, turn to
  fly perpendicular to the line of sight, on the side that gives the larger
  predicted miss;
- ``geometric``: brute force over candidate headings (about the desired track,
  so that re-planning every cycle cannot spiral) and height changes, with
  straight-line CPA prediction against every perceived intruder (climbs level
  off at the candidate height): the best a reactive one-step planner with
  this model can pick, though not a proven optimum (it ignores turn dynamics).
"""

from __future__ import annotations

import numpy as np

from fisra_companion.core.angles import wrap_pi
from fisra_companion.core.dynamics import COMMAND_FIELDS, Command
from fisra_companion.core.resolution import command_miss

LOGICS = ("fis", "vertical", "perpendicular", "geometric")
VERTICAL_STEP_M = 150.0  # height change a vertical RA asks for


def vertical(
    own_pos, own_psi, own_h, own_v, int_pos, int_vel, climb_max, desired: Command, k_h, dmod, zthr,
    floor_m=-np.inf, offset_mps=0.0,
) -> Command:  # fmt: skip
    """Per pair (P,): climb or descend by VERTICAL_STEP_M (not below ``floor_m`` [m]),
    on the desired heading and speed."""
    sense = vertical_sense(own_pos, own_h, int_pos, int_vel, climb_max, desired, k_h, dmod, zthr,
                           floor_m=floor_m, offset_mps=offset_mps)  # fmt: skip
    return vertical_command(desired, own_h, sense, floor_m)


def vertical_command(desired: Command, own_h, sense, floor_m=-np.inf,
                     step_m: float = VERTICAL_STEP_M) -> Command:  # fmt: skip
    """The vertical RA of ``sense`` (+1 climb, -1 descend) on the desired heading and
    speed: ``step_m`` from ``own_h`` [m]; a descent stops at ``floor_m`` [m] (the
    ownship's ``min_alt_m``)."""
    return Command(desired.psi_c, np.maximum(own_h + sense * step_m, floor_m), desired.va_c)


# Normalised predicted misses closer than this: no clear winner, coordinate. 0.02 is
# 3.5 m of ZTHR, 12 m of DMOD. 0.1 (17 m) took as a tie a climb through the height of
# a dark intruder 8 m above the UAV against a descent away from it (recorded
# enc-00240: the tie-break chose the climb, an NMAC). On the 300 recorded encounters
# 0.1 -> 0.02 saved 6 NMACs of the shipped logic and lost 1 (86 -> 81), with none
# more on the 5,000 set (docs/evaluation.md, release 16).
TIE_MISS = 0.02


def vertical_sense(
    own_pos, own_h, int_pos, int_vel, climb_max, desired: Command, k_h, dmod, zthr,
    tie_m=(0.0, 0.0), floor_m=-np.inf, offset_mps=0.0,
) -> np.ndarray:  # fmt: skip
    """Per pair (P,): +1 to climb, -1 to descend, whichever predicts the larger miss,
    each levelling off at its commanded height: a descent stops at ``floor_m``. An
    endless descent would be credited with separation below the floor, which the
    ownship never reaches (release 6's one ADS-B NMAC: a UAV descending with a
    descending intruder above it, held at its floor while the intruder came down).

    Where neither sense predicts a clearly larger miss (a symmetric encounter), the
    senses are coordinated as TCAS does, without a data link here
    (``coordinated_sense``, with ``tie_m``)."""
    both = np.reshape([1.0, -1.0], (2, *[1] * np.ndim(own_h)))  # both senses in one pass
    misses = command_miss(own_pos, own_h, vertical_command(desired, own_h, both, floor_m), int_pos,
                          int_vel, k_h, climb_max, dmod, zthr, offset_mps)  # fmt: skip
    tie = np.abs(misses[0] - misses[1]) < TIE_MISS
    coordinated = coordinated_sense(own_pos, int_pos, tie_m)
    return np.where(tie, coordinated, np.where(misses[0] >= misses[1], 1.0, -1.0))


def coordinated_sense(own_pos, int_pos, tie_m=(0.0, 0.0)) -> np.ndarray:
    """Per pair (P,): the sense the pair's tie-break gives the ownship, +1 climb or -1
    descend: the higher aircraft climbs; at equal heights the one further north,
    then the one further east. The intruder, seeing the mirror image, gets the other.

    Heights, then north positions, that differ by no more than ``tie_m`` = (dz, dn)
    [m] count as equal. The exact rule (0, 0) suits perfect sensing; with measured
    tracks, differences within the sensor's error must count as equal, or noise can
    give both aircraft the same sense."""
    d = int_pos - own_pos  # NED: d_z > 0 is an intruder below
    dz_m, dn_m = tie_m
    higher = np.where(
        np.abs(d[..., 2]) > dz_m,
        d[..., 2] > 0,
        np.where(np.abs(d[..., 0]) > dn_m, d[..., 0] < 0, d[..., 1] < 0),
    )
    return np.where(higher, 1.0, -1.0)


def perpendicular(
    own_pos, own_psi, own_h, own_v, int_pos, int_vel, climb_max, desired: Command, k_h, dmod, zthr,
    floor_m=-np.inf, offset_mps=0.0,
) -> Command:  # fmt: skip
    """Per pair (P,): the line of sight's bearing +-90 deg, at the current height and
    speed (level, so ``floor_m`` does not bind)."""
    los = np.arctan2(int_pos[..., 1] - own_pos[..., 1], int_pos[..., 0] - own_pos[..., 0])
    best = None
    for side in (1.0, -1.0):
        cmd = Command(wrap_pi(los + side * np.pi / 2), own_h + 0.0 * los, own_v + 0.0 * los)
        miss = command_miss(own_pos, own_h, cmd, int_pos, int_vel, k_h, climb_max, dmod, zthr,
                            offset_mps)  # fmt: skip
        best = (miss, cmd) if best is None else _better(best, (miss, cmd))
    return best[1]


def _better(a, b):
    """Elementwise: the candidate with the larger predicted miss (a on ties)."""
    take_b = b[0] > a[0]
    cmd = Command(*(np.where(take_b, getattr(b[1], f), getattr(a[1], f)) for f in COMMAND_FIELDS))
    return np.maximum(a[0], b[0]), cmd


HEADINGS_DEG = np.arange(-120, 121, 15)
HEIGHTS_M = np.array([-100.0, -50.0, 0.0, 50.0, 100.0])


def geometric(
    own_pos, desired_psi, own_h, own_v, int_pos, int_vel, seen, climb_max, k_h, dmod, zthr,
    floor_m=-np.inf, offset_mps=0.0,
) -> Command:  # fmt: skip
    """Per ownship (M,): the heading (about the desired track) and height change, from
    a grid, that maximises the worst normalised miss against all its (M, K) perceived
    intruders; ties go to the smallest change. Descents stop at ``floor_m`` [m]."""
    dpsi = np.radians(HEADINGS_DEG)
    dpsi, dh = np.meshgrid(dpsi, HEIGHTS_M, indexing="ij")
    dpsi, dh = dpsi.ravel(), dh.ravel()  # (C,)
    psi = wrap_pi(desired_psi[:, None] + dpsi)  # (M, C)
    h = np.maximum(own_h[:, None] + dh, floor_m)
    v = np.broadcast_to(own_v[:, None], psi.shape)
    # Predicted for the perceived pairs only, (P, C): most of the (M, K) slots of a
    # batch are padding or unseen, and the prediction is this logic's whole cost.
    m, k = np.nonzero(seen)
    climb = np.broadcast_to(climb_max, own_h.shape)[m, None]
    offset = np.broadcast_to(offset_mps, own_h.shape)[m, None]
    miss = command_miss(own_pos[m, None], own_h[m, None], Command(psi[m], h[m], v[m]),
                        int_pos[m, k, None], int_vel[m, k, None], k_h, climb, dmod, zthr,
                        offset)  # fmt: skip
    worst = np.full(psi.shape, np.inf)  # (M, C)
    np.minimum.at(worst, m, miss)
    score = np.minimum(worst, 1.5) - 1e-3 * (
        np.abs(dpsi) / np.pi + np.abs(dh) / 100.0
    )  # beyond 1.5x is "clear"
    best = np.argmax(score, axis=-1)
    rows = np.arange(psi.shape[0])
    return Command(psi[rows, best], h[rows, best], v[rows, best])
