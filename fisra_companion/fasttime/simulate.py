"""The fast-time batch simulator: many encounters stepped in lock-step.

State arrays are (n_encounters, n_aircraft); encounters with fewer aircraft
are padded with inactive aircraft parked far away and masked out of every
metric. No I/O here: ``fisra eval`` and the trainer are the shells.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Protocol

import numpy as np

from fisra_companion.core import dynamics, follower, tracks
from fisra_companion.core.dynamics import Command, Gains, Limits, State
from fisra_companion.formats.scenario import Scenario

_PARK_M = 1.0e7  # where padded aircraft sit: far beyond every sensor and metric [m]


@dataclass(frozen=True)
class Batch:
    """Scenarios packed into (E, A) arrays."""

    scenarios: tuple[Scenario, ...]
    active: np.ndarray  # (E, A) bool
    state0: State  # (E, A)
    limits: Limits  # fields (E, A)
    gains: Gains  # fields (E, A), or floats where every aircraft has the same
    targets_ned: np.ndarray  # (E, A, 3) [m]
    k_vad: np.ndarray  # (E, A) [1/s]
    avoidance: np.ndarray  # (E, A) bool: equipped with the FIS resolution
    has_radar: np.ndarray  # (E, A) bool
    has_adsb: np.ndarray  # (E, A) bool: an ADS-B receiver
    adsb_out: np.ndarray  # (E, A) bool: seen by others' ADS-B
    dt_s: float
    n_steps: int
    # Aircraft that fly a recorded track: (E, A) bool, and their positions and
    # velocities (NED) at every step, (n_steps + 1, tracked aircraft, 3).
    tracked: np.ndarray
    track_pos: np.ndarray
    track_vel: np.ndarray
    # The air's velocity over the ground (north, east) [m/s] at each aircraft, (E, A, 2);
    # zero for a tracked aircraft (its track is its ground path). None: all calm.
    wind: np.ndarray | None = None

    @property
    def shape(self) -> tuple[int, int]:
        return self.active.shape


def pack(scenarios: list[Scenario] | tuple[Scenario, ...]) -> Batch:
    """Pack scenarios into one lock-step batch. All must share ``dt_s``."""
    scenarios = tuple(scenarios)
    if not scenarios:
        raise ValueError("no scenarios to simulate")
    dts = {s.dt_s for s in scenarios}
    if len(dts) != 1:
        raise ValueError(f"scenarios in one batch must share dt_s, got {sorted(dts)}")
    n_enc, n_ac = len(scenarios), max(s.n_aircraft for s in scenarios)
    active = np.zeros((n_enc, n_ac), bool)
    state_fields = {f.name: np.zeros((n_enc, n_ac)) for f in fields(State)}
    state_fields["v_a"][:] = 20.0
    state_fields["p_n"][:] = _PARK_M * (1 + np.arange(n_ac))  # padded ones apart, too
    limit_fields = {f.name: np.full((n_enc, n_ac), f.default) for f in fields(Limits)}
    gain_fields = {f.name: np.full((n_enc, n_ac), f.default) for f in fields(Gains)}
    targets = np.zeros((n_enc, n_ac, 3))
    targets[..., 0] = state_fields["p_n"]
    k_vad = np.zeros((n_enc, n_ac))
    avoidance = np.zeros((n_enc, n_ac), bool)
    has_radar, has_adsb, adsb_out = (np.zeros((n_enc, n_ac), bool) for _ in range(3))
    for e, sc in enumerate(scenarios):
        k = sc.n_aircraft
        active[e, :k] = True
        s0, lim = sc.initial_state(), sc.limits()
        for name in state_fields:
            state_fields[name][e, :k] = getattr(s0, name)
        for name in limit_fields:
            limit_fields[name][e, :k] = getattr(lim, name)
        gn = sc.gains()
        for name in gain_fields:
            gain_fields[name][e, :k] = getattr(gn, name)
        targets[e, :k] = sc.targets_ned()
        k_vad[e, :k] = sc.speed_gains()
        avoidance[e, :k] = [a.avoidance for a in sc.aircraft]
        has_radar[e, :k] = ["radar" in a.sensors for a in sc.aircraft]
        has_adsb[e, :k] = ["adsb" in a.sensors for a in sc.aircraft]
        adsb_out[e, :k] = [a.adsb_out for a in sc.aircraft]
    duration = max(s.duration_s for s in scenarios)
    n_steps = round(duration / scenarios[0].dt_s)
    tracked = np.zeros((n_enc, n_ac), bool)
    times = np.arange(n_steps + 1) * scenarios[0].dt_s
    samples = []  # once per tracked aircraft at packing, never per step
    for e, sc in enumerate(scenarios):
        for k, a in enumerate(sc.aircraft):
            if a.track is not None:
                tracked[e, k] = True
                samples.append(tracks.sample(times, a.track.t_s, a.track.ned))
    track_pos, track_vel = (
        (np.stack([x[j] for x in samples], 1) for j in (0, 1))
        if samples else (np.zeros((n_steps + 1, 0, 3)),) * 2
    )  # fmt: skip
    wind = np.zeros((n_enc, n_ac, 2))
    for e, sc in enumerate(scenarios):
        wind[e] = sc.wind.ne()
    wind[tracked | ~active] = 0.0
    # A gain all aircraft share stays a float: the step is as fast as without profiles.
    for k, v in gain_fields.items():
        if (v == v.flat[0]).all():
            gain_fields[k] = float(v.flat[0])
    return Batch(
        scenarios=scenarios,
        active=active,
        state0=State(**state_fields),
        limits=Limits(**limit_fields),
        gains=Gains(**gain_fields),
        targets_ned=targets,
        k_vad=k_vad,
        avoidance=avoidance,
        has_radar=has_radar,
        has_adsb=has_adsb,
        adsb_out=adsb_out,
        dt_s=float(scenarios[0].dt_s),
        n_steps=n_steps,
        tracked=tracked,
        track_pos=track_pos,
        track_vel=track_vel,
        wind=wind if wind.any() else None,
    )


def on_tracks(state: State, batch: Batch, step: int) -> State:
    """``state`` with every tracked aircraft where its track has it at ``step``
    (beyond the batch's last step, where it has it then): on the path, the path's
    velocity, wings level."""
    if not batch.tracked.any():
        return state
    e, a = np.nonzero(batch.tracked)
    k = min(step, batch.track_pos.shape[0] - 1)
    pos, vel = batch.track_pos[k], batch.track_vel[k]
    v_a, psi, gamma = tracks.attitude(vel)
    out = {f.name: np.array(getattr(state, f.name)) for f in fields(State)}
    for name, value in (("p_n", pos[:, 0]), ("p_e", pos[:, 1]), ("p_d", pos[:, 2]),
                        ("v_a", v_a), ("psi", psi), ("gamma", gamma), ("phi", 0.0), ("phi_dot", 0.0)):  # fmt: skip
        out[name][e, a] = value
    return State(**out)


class Controller(Protocol):
    """Turns the follower's desired command into the flown one (collision avoidance)."""

    def __call__(self, t_s: float, state: State, desired: Command) -> tuple[Command, np.ndarray]:
        """Return the command to fly and (E, A) what decides it: 0 the follower (not
        avoiding), else ``Decision.decider`` (1 + a ``decision.config.DECIDERS`` index)."""
        ...


def no_avoidance(t_s: float, state: State, desired: Command) -> tuple[Command, np.ndarray]:
    """The baseline: everybody flies the target follower."""
    return desired, np.zeros(np.shape(state.p_n), np.int8)


@dataclass
class Run:
    """The result of a batch run: samples every step, (T, E, A) per field."""

    batch: Batch
    t_s: np.ndarray  # (T,)
    states: State  # fields (T, E, A)
    deciding: np.ndarray  # (T, E, A) int8: what decides the command (Controller), 0 none

    @property
    def avoiding(self) -> np.ndarray:
        """(T, E, A) bool: avoiding, whatever decides."""
        return self.deciding > 0


ALL_FIELDS = tuple(f.name for f in fields(State))
POSITIONS = ("p_n", "p_e", "p_d")  # all that the metrics need


def run(
    batch: Batch,
    controller: Controller = no_avoidance,
    record_fields: tuple[str, ...] = ALL_FIELDS,
) -> Run:
    """Simulate the batch for its longest duration, recording every step (t = 0
    included). Fields not in ``record_fields`` are left as NaN-free zeros of shape
    (1, E, A) to save memory (the trainer records positions only)."""
    state = on_tracks(batch.state0, batch, 0)
    n = batch.n_steps + 1
    record = {name: np.empty((n, *batch.shape)) for name in record_fields}
    deciding = np.zeros((n, *batch.shape), np.int8)
    for i in range(n):
        t = i * batch.dt_s
        desired = follower.desired(state, batch.targets_ned, batch.k_vad, batch.limits)
        cmd, deciding[i] = controller(t, state, desired)
        for name in record:
            record[name][i] = getattr(state, name)
        if i + 1 < n:
            state = on_tracks(dynamics.step(state, cmd, batch.limits, batch.gains, batch.dt_s,
                                            batch.wind), batch, i + 1)  # fmt: skip
    deciding *= batch.active
    for name in ALL_FIELDS:
        record.setdefault(name, np.zeros((1, *batch.shape)))
    return Run(batch, np.arange(n) * batch.dt_s, State(**record), deciding)
