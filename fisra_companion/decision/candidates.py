"""One candidate command per threat: the paper's FIS (eq. 20-24), or one of the
baselines of ``core.baselines`` flown through the same decision."""

from __future__ import annotations

import numpy as np

from fisra_companion.core import baselines
from fisra_companion.core.detection import Volume
from fisra_companion.core.dynamics import Command
from fisra_companion.core.resolution import ca_command, fis_inputs
from fisra_companion.decision.threats import Situation
from fisra_companion.fis import FIS


def fis_candidates(sit: Situation, rows, cols, fis: FIS, reference: str) -> Command:
    """The FIS's command per RA pair (rows, cols), its heading and height changes
    added to ``reference``'s (``AvoidanceConfig.fis_reference``): the desired command,
    or the ownship's heading and height (the paper's eq. 32-33). ``fis`` may carry
    per-lane parameters, selected by ``sit.fis_lane`` (the GA's population)."""
    own, rel = sit.own, sit.rel
    pair_rel = type(rel)(**{f: getattr(rel, f)[rows, cols] for f in rel.__dataclass_fields__})
    int_vel = sit.int_vel[rows, cols]
    inputs = fis_inputs(
        pair_rel, own.psi[rows], int_vel, sit.desired.psi_c[rows], sit.dh_target_m[rows]
    )
    fis = fis if sit.fis_lane is None else fis.take_lanes(sit.fis_lane[rows])
    psi, h = (sit.desired.psi_c, sit.desired.h_c) if reference == "desired" else (own.psi, own.h)
    return ca_command(pair_rel, psi[rows], h[rows], int_vel, fis.evaluate(inputs))


def baseline_candidates(sit: Situation, rows, cols, logic: str, ra: Volume, k_h: float,
                        floor_m: float) -> Command:  # fmt: skip
    """A per-pair baseline's command (``vertical`` or ``perpendicular``) per RA pair."""
    own, d = sit.own, sit.desired
    baseline = getattr(baselines, logic)
    wanted = Command(d.psi_c[rows], d.h_c[rows], d.va_c[rows])
    return baseline(sit.own_pos[rows], own.psi[rows], own.h[rows], own.v_a[rows], sit.int_pos[rows, cols],
                    sit.int_vel[rows, cols], sit.climb_max[rows], wanted, k_h, ra.dmod_m,
                    ra.zthr_m, floor_m=floor_m, offset_mps=sit.offset[rows])  # fmt: skip


def geometric(sit: Situation, ra: Volume, k_h: float, floor_m: float) -> tuple[Command, np.ndarray]:
    """The ``geometric`` baseline, which answers all threats of an ownship at once:
    the command per ownship (N,), and the first threat's index (-1 none)."""
    own, pairs = sit.own, sit.ra
    threatened = pairs.any(-1)
    rows = np.nonzero(threatened)[0]
    cmd = baselines.geometric(sit.own_pos[rows], sit.desired.psi_c[rows], own.h[rows], own.v_a[rows], sit.int_pos[rows],
                              sit.int_vel[rows], sit.seen[rows], sit.climb_max[rows], k_h,
                              ra.dmod_m, ra.zthr_m, floor_m, sit.offset[rows])  # fmt: skip
    d = sit.desired
    out = Command(d.psi_c.copy(), d.h_c.copy(), d.va_c.copy())
    out.psi_c[rows], out.h_c[rows], out.va_c[rows] = cmd.psi_c, cmd.h_c, cmd.va_c
    return out, np.where(threatened, np.argmax(pairs, axis=-1), -1)
