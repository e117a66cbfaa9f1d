"""``fisra fit-aircraft``: fit the point-mass model's limits and inner-loop gains to
an autopilot's recorded responses to GUIDED commands (docs/dynamics.md).

The recording is a tlog of the companion's link in which the companion sent
absolute heading, height and airspeed targets (ArduPlane's COMMAND_INT
43000-43002, as the project's ArduPlane profile does), and the autopilot
streamed ATTITUDE, GLOBAL_POSITION_INT and VFR_HUD. The model replays the
commands from the recorded state and its gains are chosen to follow the
recorded heading, height and airspeed traces, one channel at a time: speed,
then height (whose energy share depends on the speed loop), then heading. The
bank limit is the recorded peak roll: in the model the roll only reaches it in
large turns, so the traces cannot tell it.

``read_tlog`` is the only I/O; the rest is pure. Vehicle time (``time_boot_ms``)
throughout, in seconds.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from pathlib import Path

import numpy as np
from scipy.optimize import differential_evolution

from fisra_companion.core import dynamics
from fisra_companion.core.angles import wrap_pi
from fisra_companion.core.dynamics import Command, Gains, Limits, State
from fisra_companion.core.units import DEG
from fisra_companion.core.wind import ground_velocity
from fisra_companion.formats.aircraft import AircraftProfile
from fisra_companion.formats.schema import FileFormatError

DT_S = 0.05
GUIDED = 15  # ArduPlane's custom_mode
# MAV_CMD_GUIDED_CHANGE_SPEED, _ALTITUDE, _HEADING (ArduPilot).
CHANGE_SPEED, CHANGE_ALTITUDE, CHANGE_HEADING = 43000, 43001, 43002
# What counts as a step in a channel: a change of the target of at least this much.
MIN_STEP = {"heading": 5 * DEG, "height": 5.0, "airspeed": 1.0}
SAME_STEP_S = 0.4  # target changes closer than this are one step [s]


@dataclass(frozen=True)
class Recording:
    """What the autopilot did under the companion's targets, from the first target
    to the last while it stayed in GUIDED. Traces at ``t_s`` (ATTITUDE's times):
    heading and roll [rad], height above home [m], airspeed [m/s]. Targets: the
    set in force at each time of ``cmd_t_s`` (each a change)."""

    t_s: np.ndarray
    heading: np.ndarray
    roll: np.ndarray
    height: np.ndarray
    airspeed: np.ndarray
    cmd_t_s: np.ndarray
    cmd_heading: np.ndarray
    cmd_height: np.ndarray
    cmd_airspeed: np.ndarray
    source: str = ""
    # Over the ground, from GLOBAL_POSITION_INT's velocity: course (unwrapped) [rad] and
    # ground speed [m/s]. Where the air moves, these part from heading and airspeed.
    course: np.ndarray | None = None
    ground_speed: np.ndarray | None = None

    def targets_at(self, t_s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        k = np.searchsorted(self.cmd_t_s, t_s, side="right") - 1
        k = np.clip(k, 0, len(self.cmd_t_s) - 1)
        return self.cmd_heading[k], self.cmd_height[k], self.cmd_airspeed[k]


def read_tlog(path: str | Path) -> Recording:
    """The GUIDED steps of a tlog: ATTITUDE, GLOBAL_POSITION_INT and VFR_HUD from the
    autopilot, COMMAND_INT or COMMAND_LONG 43000-43002 from the companion. Messages
    without a time of their own take the autopilot's last ``time_boot_ms``."""
    from pymavlink import mavutil

    conn = mavutil.mavlink_connection(str(path), robust_parsing=True)
    att, pos, hud, cmds, modes = [], [], [], [], []
    target = {"heading": np.nan, "height": np.nan, "airspeed": np.nan}
    now = None
    while (m := conn.recv_match()) is not None:
        kind = m.get_type()
        if hasattr(m, "time_boot_ms") and m.get_srcComponent() == 1:
            now = m.time_boot_ms / 1000.0
        if now is None:
            continue
        if kind == "ATTITUDE":
            att.append((now, m.yaw, m.roll))
        elif kind == "GLOBAL_POSITION_INT":
            pos.append((now, m.relative_alt / 1000.0, m.vx / 100.0, m.vy / 100.0))
        elif kind == "VFR_HUD":
            hud.append((now, m.airspeed))
        elif kind == "HEARTBEAT" and m.get_srcComponent() == 1 and m.type != 6:  # not a GCS
            modes.append((now, m.custom_mode))
        elif kind in ("COMMAND_INT", "COMMAND_LONG") and m.get_srcComponent() != 1:
            z = m.z if kind == "COMMAND_INT" else m.param7
            if m.command == CHANGE_HEADING:
                target["heading"] = m.param2 * DEG
            elif m.command == CHANGE_ALTITUDE:
                target["height"] = z
            elif m.command == CHANGE_SPEED and m.param1 == 0:  # airspeed, not ground speed
                target["airspeed"] = m.param2
            else:
                continue
            cmds.append((now, target["heading"], target["height"], target["airspeed"]))
    if not cmds or not att or not pos or not hud:
        raise FileFormatError(
            f"{path}: expected ATTITUDE, GLOBAL_POSITION_INT, VFR_HUD and GUIDED commands "
            f"{CHANGE_SPEED}-{CHANGE_HEADING} from a companion; found {len(att)}, {len(pos)}, "
            f"{len(hud)} and {len(cmds)}"
        )
    c = np.array(cmds)
    t0 = c[0, 0]
    left = [t for t, mode in modes if t > t0 and mode != GUIDED]
    t1 = min(left[0] if left else np.inf, c[-1, 0] + 0.5)
    c = c[(c[:, 0] <= t1) & np.isfinite(c[:, 1:]).all(-1)]
    if not len(c):
        raise FileFormatError(f"{path}: expected heading, height and airspeed targets all set")
    c = c[np.r_[True, (np.abs(np.diff(c[:, 1:], axis=0)) > 1e-6).any(-1)]]
    # A companion sends the three targets one after another: changes within one
    # command cycle are one step, at the time of the first.
    merged = [c[0]]
    for row in c[1:]:
        if row[0] - merged[-1][0] < SAME_STEP_S:
            merged[-1] = np.r_[merged[-1][0], row[1:]]
        else:
            merged.append(row)
    c = np.array(merged)
    a, p, h = np.array(att), np.array(pos), np.array(hud)
    keep = (a[:, 0] >= c[0, 0]) & (a[:, 0] <= t1)
    t = a[keep, 0]
    return Recording(
        t_s=t,
        heading=np.unwrap(a[keep, 1]),
        roll=a[keep, 2],
        height=np.interp(t, p[:, 0], p[:, 1]),
        airspeed=np.interp(t, h[:, 0], h[:, 1]),
        cmd_t_s=c[:, 0],
        cmd_heading=c[:, 1],
        cmd_height=c[:, 2],
        cmd_airspeed=c[:, 3],
        source=Path(path).name,
        course=np.unwrap(np.interp(t, p[:, 0], np.unwrap(np.arctan2(p[:, 3], p[:, 2])))),
        ground_speed=np.interp(t, p[:, 0], np.hypot(p[:, 2], p[:, 3])),
    )


# --- the model's replay ---------------------------------------------------------------


@dataclass(frozen=True)
class Trace:
    """A response at the recording's times: heading (unwrapped) and roll [rad],
    height [m], airspeed [m/s]; each (T,) or (T, P) for P parameter sets."""

    heading: np.ndarray
    roll: np.ndarray
    height: np.ndarray
    airspeed: np.ndarray
    course: np.ndarray | None = None  # over the ground [rad], unwrapped
    ground_speed: np.ndarray | None = None  # [m/s]


def recorded(rec: Recording) -> Trace:
    return Trace(rec.heading, rec.roll, rec.height, rec.airspeed, rec.course, rec.ground_speed)


def replay(rec: Recording, limits: Limits, gains: Gains, dt_s: float = DT_S,
           wind: np.ndarray | None = None) -> Trace:  # fmt: skip
    """The model flown from the recording's state at its first target under its
    targets (headings, as the recordings' HEADING_TYPE_HEADING); ``limits`` and
    ``gains`` may hold (P,) arrays of parameter sets. ``wind`` (2,): the air's
    velocity over the ground [m/s], for the course and ground speed over the ground."""
    shape = np.broadcast(*vars(limits).values(), *vars(gains).values()).shape
    state = State.from_arrays(
        p_n=np.zeros(shape), p_e=0.0, p_d=-rec.height[0], v_a=rec.airspeed[0],
        psi=wrap_pi(rec.heading[0]), gamma=0.0, phi=rec.roll[0], phi_dot=0.0,
    )  # fmt: skip
    n = int(np.ceil((rec.t_s[-1] - rec.t_s[0]) / dt_s)) + 1
    times = rec.t_s[0] + dt_s * np.arange(n)
    psi_c, h_c, va_c = rec.targets_at(times)
    out = np.empty((n, 6, *shape))
    turned = np.zeros(shape)  # heading unwrapped along the flight
    for i in range(n):
        vel = ground_velocity(state, wind)
        course, speed = np.arctan2(vel[..., 1], vel[..., 0]), np.hypot(vel[..., 0], vel[..., 1])
        out[i] = (turned, state.phi, state.h, state.v_a, course, speed)
        cmd = Command(np.full(shape, psi_c[i]), np.full(shape, h_c[i]), np.full(shape, va_c[i]))
        new = dynamics.step(state, cmd, limits, gains, dt_s, wind, track_course=False)
        turned = turned + wrap_pi(new.psi - state.psi)
        state = new
    out[:, 4] = np.unwrap(out[:, 4], axis=0)
    at = lambda k: _interp(rec.t_s, times, out[:, k])  # noqa: E731
    return Trace(rec.heading[0] + at(0), at(1), at(2), at(3), at(4), at(5))


def _interp(t: np.ndarray, times: np.ndarray, values: np.ndarray) -> np.ndarray:
    flat = values.reshape(len(times), -1)
    cols = [np.interp(t, times, flat[:, j]) for j in range(flat.shape[1])]
    return np.stack(cols, -1).reshape(len(t), *values.shape[1:])


# --- per-step measures, of a recording and of the model alike ---------------------------


@dataclass(frozen=True)
class Step:
    """One change of the targets: when, and the channels it moved."""

    index: int  # 1-based, in the recording's order
    t_s: float
    until_s: float
    channels: tuple[str, ...]


def steps(rec: Recording) -> list[Step]:
    out = []
    ends = np.r_[rec.cmd_t_s[1:], rec.t_s[-1]]
    # The first targets step from what the aircraft was doing.
    prev = {"heading": rec.heading[0], "height": rec.height[0], "airspeed": rec.airspeed[0]}
    for k, (t, end) in enumerate(zip(rec.cmd_t_s, ends, strict=True)):
        now = {"heading": rec.cmd_heading[k], "height": rec.cmd_height[k],
               "airspeed": rec.cmd_airspeed[k]}  # fmt: skip
        moved = tuple(c for c in now if abs(_delta(c, now[c], prev[c])) >= MIN_STEP[c])
        if moved:
            out.append(Step(len(out) + 1, float(t), float(end), moved))
        prev = now
    return out


def _delta(channel: str, new: float, old: float) -> float:
    return float(wrap_pi(new - old)) if channel == "heading" else new - old


def measure(rec: Recording, trace: Trace) -> list[dict]:
    """Per step: the time to 90 % of each channel's change [s], the lag to its first
    10 % [s], the peak roll [deg] in turns, the climb or sink rate [m/s] (the slope
    between 20 % and 80 % of the change) and the speed time constant [s] (to 63 %).
    NaN where the trace never gets that far within the step. Each value is a float
    for a (T,) trace, or (P,) for a (T, P) trace of P parameter sets."""
    rows = []
    for st in steps(rec):
        sel = (rec.t_s >= st.t_s) & (rec.t_s < st.until_s)
        t = rec.t_s[sel] - st.t_s
        row = {"step": st.index, "t_s": round(st.t_s, 1), "channels": list(st.channels)}
        goals = dict(
            zip(("heading", "height", "airspeed"), rec.targets_at(np.array([st.t_s])), strict=True)
        )
        for c in st.channels:
            x = getattr(trace, c)[sel]
            start, goal = x[0], float(goals[c][0])
            change = wrap_pi(goal - start) if c == "heading" else goal - start
            frac = (x - start) / change
            row[f"{c}_t90_s"] = _first(t, frac >= 0.9)
            row[f"{c}_lag_s"] = _first(t, frac >= 0.1)
            if c == "heading":
                row["peak_roll_deg"] = np.abs(trace.roll[sel]).max(0) / DEG
            elif c == "height":
                rate = (
                    0.6
                    * np.abs(change)
                    / np.maximum(_first(t, frac >= 0.8) - _first(t, frac >= 0.2), 1e-9)
                )
                row["climb_mps" if np.all(change > 0) else "sink_mps"] = rate
            else:
                row["speed_tau_s"] = _first(t, frac >= 0.632)
        rows.append(row)
    return rows


def _first(t: np.ndarray, hit: np.ndarray):
    """The first time of ``t`` (T,) where ``hit`` (T, ...) holds; NaN where never."""
    return np.where(hit.any(0), t[np.argmax(hit, 0)], np.nan)


# The measures the fit is judged by (the issue: within 20 % of the recording's).
JUDGED = ("heading_t90_s", "climb_mps", "sink_mps", "speed_tau_s", "peak_roll_deg")


def compare(rec: Recording, model: Trace) -> list[dict]:
    """Per step, each measure of the recording beside the model's and the judged
    ones' relative difference (``err``); None where a trace never got that far."""
    out = []
    for r, m in zip(measure(rec, recorded(rec)), measure(rec, model), strict=True):
        row = {"step": r["step"], "t_s": r["t_s"], "channels": r["channels"]}
        for k, v in r.items():
            if k in row:
                continue
            row[k] = {"recorded": _num(v), "model": _num(m[k])}
            if k in JUDGED:
                row[k]["err"] = _num((m[k] - v) / v, 3)
        out.append(row)
    return out


def _num(x, digits: int = 2) -> float | None:
    x = float(x)
    return None if np.isnan(x) else round(x, digits)


def worst_error(table: list[dict]) -> float:
    """The largest relative difference of a judged measure; inf where the model
    never got as far as the recording did."""
    worst = 0.0
    for row in table:
        for k in JUDGED:
            if k in row:
                err = row[k].get("err")
                worst = max(worst, np.inf if err is None else abs(err))
    return worst


def residuals(rec: Recording, model: Trace) -> dict[str, float]:
    """The largest difference along the whole recording, per channel: heading
    [deg], height [m], airspeed [m/s]; and where both have them, course over the
    ground [deg] and ground speed [m/s]."""
    out = {
        "heading_deg": float(np.abs(model.heading - rec.heading).max() / DEG),
        "height_m": float(np.abs(model.height - rec.height).max()),
        "airspeed_mps": float(np.abs(model.airspeed - rec.airspeed).max()),
    }
    if model.course is not None and rec.course is not None:
        out["course_deg"] = float(np.abs(wrap_pi(model.course - rec.course)).max() / DEG)
        out["ground_speed_mps"] = float(np.abs(model.ground_speed - rec.ground_speed).max())
    return out


# --- the fit -----------------------------------------------------------------------------

# Per channel: the gains and limits it fits, with their search bounds, and the
# measures it is fitted to.
_CHANNELS = {
    "airspeed": ({"k_va": (0.05, 2.0), "accel_max_mps2": (0.1, 3.0), "decel_max_mps2": (0.1, 3.0)},
                 ("speed_tau_s", "airspeed_t90_s")),
    "height": ({"k_h": (0.05, 1.5), "k_gamma": (0.1, 4.0), "climb_max_mps": (1.0, 12.0),
                "energy_share": (0.0, 1.0)}, ("climb_mps", "sink_mps", "height_t90_s")),
    "heading": ({"k_psi": (0.05, 1.5), "kp_phi": (1.0, 40.0), "kd_phi": (0.5, 15.0),
                 "turn_efficiency": (0.4, 1.0)}, ("heading_t90_s", "heading_lag_s", "peak_roll_deg")),
}  # fmt: skip
_LIMIT_NAMES = {f.name for f in fields(Limits)}


def _with(limits: Limits, gains: Gains, values: dict) -> tuple[Limits, Gains]:
    lim = {k: v for k, v in values.items() if k in _LIMIT_NAMES}
    return replace(limits, **lim), replace(
        gains, **{k: v for k, v in values.items() if k not in lim}
    )


def _fit_channel(rec: Recording, limits: Limits, gains: Gains, channel: str, seed: int):
    """The parameters of one channel that bring its measures nearest the recording's
    (mean squared relative error over the steps; a measure the model never reaches
    costs as a 100 % error)."""
    bounds, measures = _CHANNELS[channel]
    names = list(bounds)
    want = [(k, row[k]) for row in measure(rec, recorded(rec)) for k in measures if k in row]

    def cost(x: np.ndarray) -> np.ndarray:  # x (n_params, S): every candidate in one replay
        lim, gn = _with(limits, gains, dict(zip(names, x, strict=True)))
        got = [row[k] for row in measure(rec, replay(rec, lim, gn)) for k in measures if k in row]
        err = np.array([(g - w) / w for (_, w), g in zip(want, got, strict=True)])
        return (np.nan_to_num(err, nan=1.0) ** 2).mean(0)

    res = differential_evolution(cost, [bounds[k] for k in names], vectorized=True, seed=seed,
                                 popsize=24, maxiter=12, tol=1e-3, polish=False, updating="deferred")  # fmt: skip
    return _with(limits, gains, dict(zip(names, map(float, res.x), strict=True)))


def fit(rec: Recording, name: str, base: Limits = Limits(), seed: int = 0) -> AircraftProfile:
    """The profile that follows ``rec`` best: speed, height, then heading; the bank
    limit is the recorded peak roll."""
    limits = replace(base, bank_max_rad=float(np.abs(rec.roll).max()))
    # The bank for a heading error is the autopilot's at its cruise speed, whatever
    # the speed (ArduPlane's heading controller).
    gains = Gains(heading_speed_ref_mps=float(np.median(rec.airspeed)))
    for channel in _CHANNELS:  # speed first: the height's energy share depends on it
        limits, gains = _fit_channel(rec, limits, gains, channel, seed)
    return AircraftProfile(
        name=name,
        limits=limits,
        gains=gains,
        description=f"fitted by fisra fit-aircraft to {rec.source}",
        source=rec.source,
    )


def report(rec: Recording, profile: AircraftProfile, wind: np.ndarray | None = None) -> dict:
    """What a profile's replay of ``rec`` (flown in ``wind``, (2,) [m/s]) gives beside
    the recording: the per-step table, the worst judged error and the largest trace
    residuals."""
    model = replay(rec, profile.limits, profile.gains, wind=wind)
    table = compare(rec, model)
    return {"steps": table, "worst_judged_error": round(worst_error(table), 3),
            "max_residual": {k: round(v, 2) for k, v in residuals(rec, model).items()}}  # fmt: skip


_MEASURES = {"heading_t90_s": "heading, 90 % [s]", "peak_roll_deg": "peak roll [deg]",
             "climb_mps": "climb [m/s]", "sink_mps": "sink [m/s]",
             "speed_tau_s": "speed, 63 % [s]"}  # fmt: skip


def markdown(rep: dict) -> str:
    """The per-step table of ``report``: each judged measure, recorded / model."""
    head = ["step", "t [s]", "targets changed", *_MEASURES.values()]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for row in rep["steps"]:
        cells = []
        for k in _MEASURES:
            m = row.get(k)
            err = "" if not m or m.get("err") is None else f" ({100 * m['err']:+.0f} %)"
            cells.append("" if not m else f"{m['recorded']} / {m['model']}{err}")
        lines.append(
            f"| {row['step']} | {row['t_s']} | {', '.join(row['channels'])} | "
            + " | ".join(cells)
            + " |"
        )
    res = rep["max_residual"]
    lines += ["", f"Worst judged error {100 * rep['worst_judged_error']:.1f} %; largest trace "
              f"differences: heading {res['heading_deg']}°, height {res['height_m']} m, "
              f"airspeed {res['airspeed_mps']} m/s."]  # fmt: skip
    return "\n".join(lines) + "\n"
