"""The fast-time simulator's collision-avoidance controller: simulated sensing,
then the shared ``Avoidance`` decision at its own rate, for every aircraft that
avoids in every encounter of a batch.

Only those aircraft are decided for: an aircraft that does not avoid follows its
desired command whatever the decision says, and the decision is row by row, so
leaving the others out changes no result and halves the work in mixed traffic."""

from __future__ import annotations

import numpy as np

from fisra_companion.core import follower
from fisra_companion.core.dynamics import Command, Gains, Limits, State
from fisra_companion.decision.avoidance import Avoidance
from fisra_companion.decision.config import AvoidanceConfig
from fisra_companion.fasttime.perception import SimulatedSensors
from fisra_companion.fasttime.simulate import Batch
from fisra_companion.fis import FIS

_FIELDS = ("psi_c", "h_c", "va_c")


def _flat(x: np.ndarray) -> np.ndarray:
    return x.reshape(-1, *x.shape[2:])


def _rows(x, shape: tuple[int, int], rows: np.ndarray) -> np.ndarray:
    """Of ``x`` broadcasting against (E, A, ...), the aircraft ``rows`` of the flat (E A)."""
    x = np.asarray(x)
    return _flat(np.broadcast_to(x, (*shape, *x.shape[2:])))[rows]


class EncounterController:
    """A ``simulate.Controller``. ``fis_lane`` (E, A) selects each aircraft's
    parameter lane when ``fis`` carries per-lane parameters (the trainer)."""

    def __init__(
        self,
        batch: Batch,
        fis: FIS,
        cfg: AvoidanceConfig = AvoidanceConfig(),
        seed: int = 0,
        fis_lane=None,
    ):
        self.batch = batch
        self.cfg = cfg
        self.sensors = SimulatedSensors(
            batch.has_radar,
            batch.has_adsb,
            batch.adsb_out,
            batch.active,
            cfg.radar,
            cfg.adsb,
            seed,
            cfg.track_timeout_s,
        )
        # The decision predicts the ownship's climb with one altitude gain: the aircraft's
        # where they share one (one profile), else their mean.
        k_h, equipped = batch.gains.k_h, batch.avoidance & batch.active
        if not np.isscalar(k_h):
            k_h = float(np.mean(k_h[equipped])) if equipped.any() else Gains.k_h
        shape = batch.shape
        self.rows = np.flatnonzero(equipped)  # the aircraft decided for, in the flat (E A)
        self.avoidance = Avoidance(fis, self.rows.size, cfg, Gains(k_h=k_h))
        self.limits = Limits(
            **{k: _rows(v, shape, self.rows) for k, v in vars(batch.limits).items()}
        )
        self.targets = _rows(batch.targets_ned, shape, self.rows)
        self.fis_lane = None if fis_lane is None else _rows(fis_lane, shape, self.rows)
        self.next_decision_s = 0.0
        self.held = None
        self.avoiding = np.zeros(shape, bool)

    def __call__(self, t_s: float, state: State, desired: Command) -> tuple[Command, np.ndarray]:
        if t_s >= self.next_decision_s - 1e-9 and self.rows.size:
            self.next_decision_s += self.cfg.decision_period_s
            int_pos, int_vel, seen, rate = self.sensors.perceive(t_s, state)
            rows, shape = self.rows, self.batch.shape
            pick = lambda x: _flat(x)[rows]  # noqa: E731
            own = State(**{k: pick(v) for k, v in vars(state).items()})
            want = Command(*(pick(getattr(desired, f)) for f in _FIELDS))
            dh_t = follower.height_to_target(own, self.targets)
            d = self.avoidance.decide(own, want, dh_t, self.limits, np.ones(rows.size, bool),
                                      pick(int_pos), pick(int_vel), pick(seen), self.fis_lane,
                                      pick(rate))  # fmt: skip
            held = [_flat(getattr(desired, f)).copy() for f in _FIELDS]
            for h, f in zip(held, _FIELDS, strict=True):
                h[rows] = getattr(d.command, f)
            self.held = Command(*(h.reshape(shape) for h in held))
            avoiding = np.zeros(shape[0] * shape[1], bool)
            avoiding[rows] = d.avoiding
            self.avoiding = avoiding.reshape(shape)
        # Between decisions the avoiding aircraft hold their command; the others follow.
        a = self.avoiding
        cmd = Command(
            psi_c=np.where(a, self.held.psi_c, desired.psi_c),
            h_c=np.where(a, self.held.h_c, desired.h_c),
            va_c=np.where(a, self.held.va_c, desired.va_c),
        )
        return cmd, a
