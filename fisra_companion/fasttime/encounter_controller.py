"""The fast-time simulator's collision-avoidance controller: simulated sensing,
then the shared ``Avoidance`` decision at its own rate, for every aircraft that
avoids in every encounter of a batch.

Only those aircraft perceive and are decided for: an aircraft that does not avoid
follows its desired command whatever the decision says, and the decision is row by
row, so leaving the others out changes no result and halves the work in mixed
traffic."""

from __future__ import annotations

import numpy as np

from fisra_companion.core import follower
from fisra_companion.core.dynamics import COMMAND_FIELDS, Command, Gains, Limits, State
from fisra_companion.core.wind import ground_velocity
from fisra_companion.decision.avoidance import Avoidance
from fisra_companion.decision.config import AvoidanceConfig
from fisra_companion.fasttime.perception import SimulatedSensors
from fisra_companion.fasttime.simulate import Batch
from fisra_companion.fis import FIS


class EncounterController:
    """A ``simulate.Controller``. ``fis_lane`` (E, A) selects each aircraft's
    parameter lane when ``fis`` carries per-lane parameters (the trainer);
    ``share_rows``: see ``Avoidance``."""

    def __init__(
        self,
        batch: Batch,
        fis: FIS,
        cfg: AvoidanceConfig = AvoidanceConfig(),
        seed: int = 0,
        fis_lane=None,
        share_rows: bool = False,
    ):
        self.batch = batch
        self.cfg = cfg
        equipped = batch.avoidance & batch.active
        self.sensors = SimulatedSensors(
            batch.has_radar,
            batch.has_adsb,
            batch.adsb_out,
            batch.active,
            cfg.radar,
            cfg.adsb,
            seed,
            cfg.track_timeout_s,
            observers=equipped,
            wind=batch.wind,
        )
        # The decision predicts the ownship's climb with one altitude gain: the aircraft's
        # where they share one (one profile), else their mean.
        k_h = batch.gains.k_h
        if not np.isscalar(k_h):
            k_h = float(np.mean(k_h[equipped])) if equipped.any() else Gains.k_h
        # (encounter, aircraft) of those decided for, in the order the sensors see for them
        self.rows = np.nonzero(equipped)
        n = self.rows[0].size
        self.avoidance = Avoidance(fis, n, cfg, Gains(k_h=k_h), share_rows)
        self.limits = Limits(**{k: np.asarray(v)[self.rows] for k, v in vars(batch.limits).items()})
        self.targets = batch.targets_ned[self.rows]
        self.fis_lane = None if fis_lane is None else np.asarray(fis_lane)[self.rows]
        self.all_equipped = np.ones(n, bool)
        self.next_decision_s = 0.0
        self.held = None
        self.deciding = np.zeros(batch.shape, np.int8)  # Decision.decider, 0 not avoiding

    def __call__(self, t_s: float, state: State, desired: Command) -> tuple[Command, np.ndarray]:
        rows = self.rows
        if t_s >= self.next_decision_s - 1e-9 and self.all_equipped.size:
            self.next_decision_s += self.cfg.decision_period_s
            int_pos, int_vel, seen, rate = self.sensors.perceive(t_s, state)
            own = state.take(rows)
            want = Command(*(getattr(desired, f)[rows] for f in COMMAND_FIELDS))
            dh_t = follower.height_to_target(own, self.targets)
            wind = self.batch.wind
            ground = None if wind is None else ground_velocity(own, wind[rows])
            d = self.avoidance.decide(own, want, dh_t, self.limits, self.all_equipped,
                                      int_pos, int_vel, seen, self.fis_lane, rate, ground)  # fmt: skip
            held = [getattr(desired, f).copy() for f in COMMAND_FIELDS]
            for h, f in zip(held, COMMAND_FIELDS, strict=True):
                h[rows] = getattr(d.command, f)
            self.held = Command(*held)
            self.deciding = np.zeros(self.batch.shape, np.int8)
            self.deciding[rows] = d.decider
        # Between decisions the avoiding aircraft hold their command; the others follow.
        a = self.deciding > 0
        cmd = Command(
            psi_c=np.where(a, self.held.psi_c, desired.psi_c),
            h_c=np.where(a, self.held.h_c, desired.h_c),
            va_c=np.where(a, self.held.va_c, desired.va_c),
        )
        return cmd, self.deciding
