"""The fast-time simulator's collision-avoidance controller: simulated sensing,
then the shared ``Avoidance`` decision at its own rate, for every aircraft of
every encounter of a batch."""

from __future__ import annotations

import numpy as np

from fisra_companion.core import follower
from fisra_companion.core.dynamics import Command, Gains, Limits, State
from fisra_companion.decision.avoidance import Avoidance
from fisra_companion.decision.config import AvoidanceConfig
from fisra_companion.fasttime.perception import SimulatedSensors
from fisra_companion.fasttime.simulate import Batch
from fisra_companion.fis import FIS


def _flat(x: np.ndarray) -> np.ndarray:
    return x.reshape(-1, *x.shape[2:])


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
        self.avoidance = Avoidance(fis, batch.active.size, cfg, Gains(k_h=k_h))
        self.equipped = _flat(batch.avoidance & batch.active)
        self.limits = Limits(**{k: _flat(np.asarray(v)) for k, v in vars(batch.limits).items()})
        self.fis_lane = None if fis_lane is None else _flat(np.asarray(fis_lane))
        self.next_decision_s = 0.0
        self.held = None
        self.avoiding = np.zeros(batch.shape, bool)

    def __call__(self, t_s: float, state: State, desired: Command) -> tuple[Command, np.ndarray]:
        if t_s >= self.next_decision_s - 1e-9:
            self.next_decision_s += self.cfg.decision_period_s
            int_pos, int_vel, seen, rate = self.sensors.perceive(t_s, state)
            flat = State(**{k: _flat(v) for k, v in vars(state).items()})
            dh_t = follower.height_to_target(flat, _flat(self.batch.targets_ned))
            d = self.avoidance.decide(
                flat, Command(*(_flat(getattr(desired, f)) for f in ("psi_c", "h_c", "va_c"))), dh_t,
                self.limits, self.equipped, _flat(int_pos), _flat(int_vel), _flat(seen), self.fis_lane,
                _flat(rate),
            )  # fmt: skip
            shape = self.batch.shape
            self.held = Command(
                *(getattr(d.command, f).reshape(shape) for f in ("psi_c", "h_c", "va_c"))
            )
            self.avoiding = d.avoiding.reshape(shape)
        # Between decisions the avoiding aircraft hold their command; the others follow.
        a = self.avoiding
        cmd = Command(
            psi_c=np.where(a, self.held.psi_c, desired.psi_c),
            h_c=np.where(a, self.held.h_c, desired.h_c),
            va_c=np.where(a, self.held.va_c, desired.va_c),
        )
        return cmd, a
