"""Dynamics core (eq. 7-15) and target follower (eq. 16-19)."""

import numpy as np
import pytest

from fisra_companion.core import dynamics, follower
from fisra_companion.core.angles import wrap_pi
from fisra_companion.core.dynamics import Command, Gains, Limits, State
from fisra_companion.core.units import DEG, G

DT = 0.05


def level(n=1, v=25.0, psi=0.0, h=300.0, **kw) -> State:
    base = dict(p_n=0.0, p_e=0.0, p_d=-h, v_a=v, psi=psi, gamma=0.0, phi=0.0, phi_dot=0.0)
    base.update(kw)
    return State.from_arrays(**{k: np.broadcast_to(v, (n,)) for k, v in base.items()})


def fly(state, cmd, seconds, limits=Limits(), gains=Gains()):
    out = [state]
    for _ in range(round(seconds / DT)):
        state = dynamics.step(state, cmd, limits, gains, DT)
        out.append(state)
    return out


def test_wrap_pi_range():
    x = np.array([-np.pi, np.pi, 3 * np.pi, -3 * np.pi, 0.1, 2 * np.pi - 0.1])
    w = wrap_pi(x)
    assert np.all(w > -np.pi) and np.all(w <= np.pi)
    np.testing.assert_allclose(w, [np.pi, np.pi, np.pi, np.pi, 0.1, -0.1], atol=1e-12)


@pytest.mark.parametrize("bank_deg", [10.0, 25.0, 40.0])
def test_coordinated_turn_rate(bank_deg):
    """Hold the bank at its limit: the heading rate is g tan(phi) / V within 1 %."""
    lim = Limits(bank_max_rad=bank_deg * DEG)
    s = level(v=22.0)
    # A heading command far to the right saturates the bank demand at the limit.
    traj = fly(s, Command(psi_c=np.array([0.0]), h_c=np.array([300.0]), va_c=np.array([22.0])), 0)
    state = traj[-1]
    rates = []
    for _ in range(200):
        cmd = Command(psi_c=state.psi + 170 * DEG, h_c=np.array([300.0]), va_c=np.array([22.0]))
        new = dynamics.step(state, cmd, lim, Gains(), DT)
        if abs(new.phi[0] - bank_deg * DEG) < 1e-9 and abs(state.phi[0] - bank_deg * DEG) < 1e-9:
            rates.append(wrap_pi(new.psi[0] - state.psi[0]) / DT)
        state = new
    assert len(rates) > 50, "the bank never settled on its limit"
    expected = G * np.tan(bank_deg * DEG) / 22.0
    np.testing.assert_allclose(np.mean(rates), expected, rtol=0.01)
    # The turn also traces a circle of radius V^2 / (g tan phi) — checked from positions.


def test_turn_radius_from_positions():
    """Positions (eq. 7-8) of a steady 30 deg turn lie on a circle of radius V^2/(g tan phi)."""
    lim = Limits(bank_max_rad=30 * DEG)
    state = level(v=20.0)
    pts = []
    for k in range(1600):
        cmd = Command(psi_c=state.psi + 170 * DEG, h_c=np.array([300.0]), va_c=np.array([20.0]))
        state = dynamics.step(state, cmd, lim, Gains(), DT)
        if k > 200:
            pts.append((state.p_n[0], state.p_e[0]))
    pts = np.array(pts)
    centre = pts.mean(axis=0)
    radius = np.linalg.norm(pts - centre, axis=1)
    expected = 20.0**2 / (G * np.tan(30 * DEG))
    np.testing.assert_allclose(radius.mean(), expected, rtol=0.01)


@pytest.mark.parametrize(("dpsi_deg", "dh_m"), [(180.0, 500.0), (-179.0, -500.0), (90.0, 0.0)])
def test_limits_hold_for_step_commands(dpsi_deg, dh_m):
    lim = Limits()
    s = level(v=25.0)
    cmd = Command(
        psi_c=np.array([dpsi_deg * DEG]), h_c=np.array([300.0 + dh_m]), va_c=np.array([80.0])
    )
    traj = fly(s, cmd, 120, lim)
    phi = np.array([t.phi[0] for t in traj])
    gamma = np.array([t.gamma[0] for t in traj])
    v = np.array([t.v_a[0] for t in traj])
    climb = np.array([t.v_a[0] * np.sin(t.gamma[0]) for t in traj])
    assert np.abs(phi).max() <= lim.bank_max_rad + 1e-12
    assert np.abs(gamma).max() <= lim.gamma_max_rad + 1e-12
    assert v.max() <= lim.v_max_mps + 1e-12 and v.min() >= lim.v_min_mps - 1e-12
    assert np.abs(climb).max() <= lim.climb_max_mps + 1e-9
    assert np.abs(phi).max() > 40 * DEG if dpsi_deg != 0 else True


@pytest.mark.parametrize("step_m", [20.0, 100.0, 500.0, -300.0])
def test_altitude_step_overshoot_below_10_percent(step_m):
    s = level(v=25.0, h=300.0)
    cmd = Command(psi_c=np.array([0.0]), h_c=np.array([300.0 + step_m]), va_c=np.array([25.0]))
    traj = fly(s, cmd, 300)
    h = np.array([t.h[0] for t in traj])
    overshoot = (h - (300.0 + step_m)) * np.sign(step_m)
    assert overshoot.max() <= 0.10 * abs(step_m)
    assert abs(h[-1] - (300.0 + step_m)) < 0.02 * abs(step_m), "did not settle"


def test_heading_step_settles():
    s = level(v=25.0)
    cmd = Command(psi_c=np.array([90 * DEG]), h_c=np.array([300.0]), va_c=np.array([25.0]))
    traj = fly(s, cmd, 60)
    psi = np.degrees([t.psi[0] for t in traj])
    assert psi.max() < 90 * 1.10
    assert abs(psi[-1] - 90) < 0.5


def test_vectorised_equals_single_bit_for_bit():
    rng = np.random.default_rng(7)
    n = 1000
    s = State.from_arrays(
        p_n=rng.uniform(-5e3, 5e3, n),
        p_e=rng.uniform(-5e3, 5e3, n),
        p_d=-rng.uniform(50, 900, n),
        v_a=rng.uniform(16, 34, n),
        psi=rng.uniform(-np.pi, np.pi, n),
        gamma=rng.uniform(-0.2, 0.2, n),
        phi=rng.uniform(-0.5, 0.5, n),
        phi_dot=rng.uniform(-0.2, 0.2, n),
    )
    cmd = Command(
        psi_c=rng.uniform(-np.pi, np.pi, n),
        h_c=rng.uniform(0, 1000, n),
        va_c=rng.uniform(10, 40, n),
    )
    lim = Limits(v_min_mps=rng.uniform(12, 15, n), v_max_mps=rng.uniform(35, 40, n))
    together = s
    for _ in range(100):
        together = dynamics.step(together, cmd, lim, Gains(), DT)
    for k in rng.choice(n, 25, replace=False):
        one = s.take(slice(k, k + 1))
        c1 = Command(cmd.psi_c[k : k + 1], cmd.h_c[k : k + 1], cmd.va_c[k : k + 1])
        l1 = Limits(v_min_mps=lim.v_min_mps[k : k + 1], v_max_mps=lim.v_max_mps[k : k + 1])
        for _ in range(100):
            one = dynamics.step(one, c1, l1, Gains(), DT)
        for name in ("p_n", "p_e", "p_d", "v_a", "psi", "gamma", "phi", "phi_dot"):
            assert getattr(one, name)[0] == getattr(together, name)[k], name


def test_target_reaching_from_anywhere():
    """Aircraft 2-5 km from a target, any heading, reach it within 50 m in the expected time."""
    rng = np.random.default_rng(11)
    n = 200
    dist = rng.uniform(2000, 5000, n)
    bearing = rng.uniform(-np.pi, np.pi, n)
    v0 = rng.uniform(18, 30, n)
    target = np.stack([dist * np.cos(bearing), dist * np.sin(bearing), np.full(n, -300.0)], -1)
    s = level(n=n, v=v0, psi=rng.uniform(-np.pi, np.pi, n), h=rng.uniform(150, 450, n))
    lim = Limits()
    k_vad = follower.speed_gain(v0, follower.slant_to_target(s, target))
    closest = np.full(n, np.inf)
    t_closest = np.zeros(n)
    t_max = 5000 / 15 + 60
    for k in range(int(t_max / DT)):
        cmd = follower.desired(s, target, k_vad, lim)
        s = dynamics.step(s, cmd, lim, Gains(), DT)
        d = np.hypot(target[:, 0] - s.p_n, target[:, 1] - s.p_e)
        better = d < closest
        closest = np.where(better, d, closest)
        t_closest = np.where(better, (k + 1) * DT, t_closest)
    assert closest.max() < 50.0
    # Expected time: no faster than at v_max, no slower than at v_min plus a 180 deg turn.
    turn_s = np.pi / (G * np.tan(lim.bank_max_rad) / lim.v_min_mps) + 15
    assert np.all(t_closest >= dist / lim.v_max_mps)
    assert np.all(t_closest <= dist / lim.v_min_mps + turn_s)


def test_follower_speed_is_clamped_and_positive():
    s = level(n=3, v=25.0)
    target = np.array([[10.0, 0, -300], [4000.0, 0, -300], [1e6, 0, -300]])
    cmd = follower.desired(s, target, np.full(3, 25 / 4000), Limits())
    np.testing.assert_allclose(cmd.va_c, [15.0, 25.0, 35.0])
    np.testing.assert_allclose(follower.height_to_target(s, target), 0.0)
