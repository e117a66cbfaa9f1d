"""fisra-companion against fisra-sitl: real processes, real UDP, at speedup.

Separation is measured from the SITL's truth CSV."""

from __future__ import annotations

import json
import re
import signal
import threading
import time

import numpy as np
import pytest
from conftest import DATA, HANG_GUARD_S, NICED, SCENARIOS
from mav import free_base_port, mav, mavutil, start, wait_bound

from fisra_companion.decision.config import DECIDERS, LAYERS
from fisra_companion.fasttime import metrics
from fisra_companion.formats import trajectory
from fisra_companion.formats.scenario import load_scenario

SHORT = DATA / "scenarios" / "short-head-on.yaml"
SHORTER = DATA / "scenarios" / "shorter-head-on.yaml"  # 36 s, for the flight at 1x


PACE = re.compile(r"^fisra-sitl: pace: (kept|lost) .*$", re.M)


def fly(scenario, tmp_path, speedup=10, companions=True, extra=(), proxy_for=None, sitl_args=(),
        check=None):  # fmt: skip
    """Run the SITL with one companion per equipped aircraft; returns (truth, events per
    aircraft), after ``check(truth, events)`` if given.

    A run that did not keep pace (the SITL's ``pace`` line: a loaded machine, not the
    logic) is flown again at half, then a quarter, of the speed-up. With a ``check``, a
    run that lost pace but passes it stands: the companion answered later than it would
    in flight and still did what the test asks. A check that fails on such a run may be
    the machine's doing as much as the logic's, so it is flown again. The test fails as such, with the pace line and the
    check's last failure, when no run kept pace."""
    speeds = dict.fromkeys(max(speedup / d, 1) for d in (1, 2, 4))
    failure = None
    for attempt, s in enumerate(speeds):
        truth, events, pace = _fly_once(scenario, tmp_path / f"run{attempt}", s, companions,
                                        extra, proxy_for, sitl_args)  # fmt: skip
        if pace.group(1) == "kept" or not companions:  # alone, the SITL is exact at any pace
            if check:
                check(truth, events)
            return truth, events
        print(f"{pace.group(0)} at {s}x")
        if check:
            try:
                check(truth, events)
                return truth, events
            except AssertionError as e:
                failure = e
    pytest.fail(f"the SITL could not keep pace at {', '.join(f'{s}x' for s in speeds)}: "
                f"{pace.group(0)}" + (f"; the check's last failure: {failure}" if failure else ""))  # fmt: skip


def _fly_once(scenario, tmp_path, speedup, companions, extra, proxy_for, sitl_args):
    if NICED:  # the in-process worker's children would lose pace to the live worker's
        pytest.fail("this test flies the SITL: add its module to conftest.py's _LIVE")
    sc = load_scenario(scenario)
    tmp_path.mkdir(parents=True, exist_ok=True)
    base = free_base_port(2 * sc.n_aircraft)
    procs, logs = [], {}
    proxy = None
    for k, a in enumerate(sc.aircraft):
        if companions and a.avoidance:
            port = base + k
            if proxy_for == k:  # the companion sits behind a proxy the test can inject into
                proxy = Proxy(base + k, base + sc.n_aircraft + k)
                port = base + sc.n_aircraft + k
            logs[a.id] = tmp_path / f"{a.id}.jsonl"
            procs.append(start("fisra-companion", "--udp", port, "--log", logs[a.id], *extra))
    wait_bound(*(base + k if proxy_for != k else base + sc.n_aircraft + k
                 for k, a in enumerate(sc.aircraft) if companions and a.avoidance), procs=procs)  # fmt: skip
    truth = tmp_path / "truth.csv"
    sitl = start(
        "fisra-sitl", scenario, "--port", base, "--speedup", speedup, "--truth", truth, *sitl_args
    )
    try:
        if proxy:
            proxy.run_until(sitl)
        assert sitl.wait(HANG_GUARD_S) == 0, sitl.stderr.read()
        stderr = sitl.stderr.read()
    finally:
        for p in procs:
            p.send_signal(signal.SIGTERM)
        for p in procs:
            assert p.wait(10) == 0, p.stderr.read()
        if proxy:
            proxy.close()
    events = {
        i: [json.loads(line) for line in f.read_text().splitlines()]
        for i, f in logs.items()
        if f.exists()
    }
    pace = PACE.search(stderr)
    assert pace, f"no pace line from fisra-sitl: {stderr}"
    return trajectory.read(truth), events, pace


def min_separation(truth) -> tuple[float, bool]:
    ids = list(truth)
    best, nmac = np.inf, False
    for i in range(len(ids)):
        for j in range(i + 1, len(ids)):
            h, v = metrics.track_separation(truth[ids[i]], truth[ids[j]])
            best = min(best, float(np.hypot(h, v).min()))
            nmac |= bool(metrics.NMAC.contains(h, v).any())
    return best, nmac


class Proxy(threading.Thread):
    """SITL <-> companion relay; ``pilot(mode)`` injects a mode change as a pilot would."""

    def __init__(self, sitl_port: int, companion_port: int):
        super().__init__(daemon=True)
        self.up = mavutil.mavlink_connection(
            f"udpin:127.0.0.1:{sitl_port}", source_system=255, source_component=190
        )
        self.down = mavutil.mavlink_connection(
            f"udpout:127.0.0.1:{companion_port}", source_system=255, source_component=190
        )
        self.guided_seen_at = None
        self.override_done = False
        self.running = True

    def run_until(self, sitl):
        self.sitl = sitl
        self.start()

    def run(self):
        while self.running and self.sitl.poll() is None:
            m = self.up.recv_msg()
            if m is not None and m.get_type() != "BAD_DATA":
                self.down.write(m.get_msgbuf())
                if (
                    m.get_type() == "HEARTBEAT"
                    and m.custom_mode == 15
                    and self.guided_seen_at is None
                ):
                    self.guided_seen_at = time.monotonic()
            r = self.down.recv_msg()
            if r is not None and r.get_type() != "BAD_DATA":
                self.up.write(r.get_msgbuf())
            if (
                self.guided_seen_at
                and not self.override_done
                and time.monotonic() - self.guided_seen_at > 0.3
            ):
                # The pilot selects LOITER mid-resolution.
                self.up.mav.command_long_send(
                    1,
                    1,
                    mav.MAV_CMD_DO_SET_MODE,
                    0,
                    mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED,
                    12,
                    0,
                    0,
                    0,
                    0,
                    0,
                )
                self.override_done = True
            if m is None and r is None:
                time.sleep(0.001)

    def close(self):
        self.running = False
        self.up.close()
        self.down.close()


def no_nmac_and_every_companion_resolved(truth, events, min_sep_m=0.0, every=all):
    """The check of a flight that had to be avoided: no NMAC, at least ``min_sep_m``
    apart, and an RA from every companion (``every=any``: from one at least)."""
    sep, nmac = min_separation(truth)
    assert not nmac and sep > min_sep_m, f"NMAC or too close: minimum separation {sep:.1f} m"
    assert events and every(any(e["event"] == "ra" for e in ev) for ev in events.values())
    # Each RA says what set its command, and its clear what set it in turn.
    for ev in events.values():
        for e in ev:
            if e["event"] == "ra":
                assert e["decider"] in DECIDERS, e
                onset = e["decider"]
            elif e["event"] == "clear":
                assert e["deciders"][0] == onset and set(e["deciders"]) <= set(DECIDERS), e


def test_both_equipped_head_on_no_collision_and_without_it_collides(tmp_path):
    # Radar only: the FIS's vertical escape takes them about 150 m apart in height (the
    # FIS alone, 250 m abeam). Either is far outside the NMAC cylinder (100 ft high).
    fly(SCENARIOS / "paper-head-on.yaml", tmp_path / "with",
        check=lambda t, e: no_nmac_and_every_companion_resolved(t, e, 100.0))  # fmt: skip
    bare, _ = fly(SCENARIOS / "paper-head-on.yaml", tmp_path / "without", speedup=40,
                  companions=False)  # fmt: skip
    sep0, nmac0 = min_separation(bare)
    assert nmac0 and sep0 < 0.3 * 593


def test_restore_auto_and_reach_target(tmp_path):
    sc = load_scenario(DATA / "scenarios" / "reach-target.yaml")

    def check(truth, events):
        assert not min_separation(truth)[1]
        for a in sc.aircraft:
            tr = truth[a.id]
            assert tr["avoiding"].max() == 1  # it did avoid ...
            assert tr["avoiding"][-200:].max() == 0  # ... and was back in AUTO for the last 20 s
            d = np.hypot(tr["north_m"] - a.target_ned[0], tr["east_m"] - a.target_ned[1])
            assert d.min() < 50.0, f"{a.id} never reached its target ({d.min():.0f} m)"
            kinds = [e["event"] for e in events[a.id]]
            assert "ra" in kinds and "clear" in kinds and "restored" in kinds

    fly(DATA / "scenarios" / "reach-target.yaml", tmp_path, speedup=10, check=check)


def test_pilot_override_stops_the_companion(tmp_path):
    truth, events = fly(SHORT, tmp_path, speedup=5, proxy_for=0)
    ev = [e["event"] for e in events["uav1"]]
    assert "override" in ev, ev
    tr = truth["uav1"]
    first_guided = int(np.argmax(tr["avoiding"] > 0))
    after = tr["avoiding"][first_guided:]
    back = int(np.argmax(after == 0))
    assert back > 0 and after[back:].max() == 0  # never GUIDED again after the pilot's LOITER
    assert "take" not in ev[ev.index("override") :]


def first_resolution(track: dict) -> dict:
    """The samples of ``track`` in its first stretch of avoiding."""
    avoiding = track["avoiding"] > 0
    start = int(np.argmax(avoiding))
    rest = avoiding[start:]
    end = start + (rest.size if rest.all() else int(np.argmin(rest)))
    return {k: v[start:end] for k, v in track.items()}


def test_results_do_not_depend_on_speedup(tmp_path):
    """Vehicle time drives the service: 1x and 10x fly the same encounter alike, with
    the same alert at the same vehicle time and the same escape in each aircraft."""
    fast, _ = fly(SHORTER, tmp_path / "x10", speedup=10)
    slow, _ = fly(SHORTER, tmp_path / "x1", speedup=1)
    assert not min_separation(fast)[1] and not min_separation(slow)[1]
    # Not the closest approach: in this symmetric head-on the escape's choice of
    # keeping the FIS's turn hinges on estimates near its margin (TURN_BETTER_BY),
    # sampled at slightly different instants (1x 307 m, 10x 508 m, both clear).
    # The first resolution only: the pair starts 2 s from its alert, clears at 11 s and
    # meets again, and what follows hinges on where each sampled the clear (a loaded
    # machine's 5x run re-alerted on the well-clear layer at 14.1 s, the 1x run on the
    # RA at 13.3 s, and they went on in opposite senses).
    for a in fast:
        onset = [tr[a]["t_s"][np.argmax(tr[a]["avoiding"] > 0)] for tr in (fast, slow)]
        assert abs(onset[0] - onset[1]) <= 0.5, (a, onset)
        away = [first_resolution(tr[a])["alt_m"].mean() - tr[a]["alt_m"][0] for tr in (fast, slow)]
        climb = np.sign(away).tolist()
        assert climb[0] == climb[1] != 0, (a, climb)


# converging-3 at 5x: three companions at 10x would need 1.4 cores for their
# decisions alone (about 4.7 ms each with turning traffic, 100 a second at 10x).
@pytest.mark.parametrize("scenario,speedup", [("noncoop-radar", 10), ("converging-3", 5),
                                              ("adsb-head-on", 10), ("crosswind-head-on", 10)])  # fmt: skip
def test_hard_encounters_no_nmac(tmp_path, scenario, speedup):
    """``adsb-head-on``: one companion, against an intruder that broadcasts ADS-B and
    never avoids (the geometry a real ArduPlane flew into an NMAC at 106 m).
    ``crosswind-head-on``: the same kind of intruder, head-on in a 10 m/s crosswind."""
    fly(SCENARIOS / f"{scenario}.yaml", tmp_path, speedup=speedup,
        check=no_nmac_and_every_companion_resolved)  # fmt: skip


def passes_well_clear(truth, events):
    """No NMAC, an RA from every companion, and every pair passes at 250 ft vertical or
    2000 ft horizontal at its closest approach (ASTM F3442's well clear, issue 37).
    Every resolution names its layer, and the aircraft is back on its mission after."""
    no_nmac_and_every_companion_resolved(truth, events)
    for ev in events.values():
        kinds = [e["event"] for e in ev]
        assert all(e["layer"] in LAYERS for e in ev if e["event"] == "ra"), ev
        assert "restored" in kinds[kinds.index("clear") :], kinds
    ids = list(truth)
    for i in range(len(ids)):
        for j in range(i + 1, len(ids)):
            h, v = metrics.track_separation(truth[ids[i]], truth[ids[j]])
            k = int(np.argmin(np.hypot(h, v)))
            assert not metrics.WELL_CLEAR.contains(h[k], v[k]), (ids[i], ids[j], h[k], v[k])


# The library's head-ons (ADS-B, in a crosswind, and both on radar) and a recorded
# track, on the fitted ArduPlane profile: the well-clear layer's margin over MAVLink.
@pytest.mark.parametrize("scenario", ["adsb-head-on", "crosswind-head-on", "head-on",
                                      "recorded/recorded-00000"])  # fmt: skip
def test_arduplane_head_ons_pass_well_clear(tmp_path, scenario):
    fly(SCENARIOS / f"{scenario}.yaml", tmp_path, speedup=10, sitl_args=("--aircraft", "arduplane"),
        check=passes_well_clear)  # fmt: skip


def test_a_manoeuvring_recorded_glider_on_the_arduplane_profile_ends_clear(tmp_path):
    """A real glider's circling track (configs/scenarios/recorded), flown over
    MAVLink in the SITL with the UAV answering as the fitted ArduPlane does."""
    scenario = SCENARIOS / "recorded" / "recorded-00003.yaml"
    assert "manoeuvring gliders" in scenario.read_text().splitlines()[0]
    fly(scenario, tmp_path, speedup=10, sitl_args=("--aircraft", "arduplane"),
        check=no_nmac_and_every_companion_resolved)  # fmt: skip
    # Without avoidance it is an NMAC: test_recorded.test_the_recorded_library_ends_without_an_nmac.


@pytest.mark.parametrize(("scenario", "every"), [("paper-head-on", all), ("crossing-90", any)])
def test_faulted_link_still_no_nmac(tmp_path, scenario, every):
    """20 % loss each way, 300 ms latency, 30 % ADS-B dropout. The companion asks for a
    mode again after ``mode_timeout_s`` of wall time: 2 s, 10 s of flight at 5x. Scaled
    to the speed-up, so that the flight sees the 2 s it would: unscaled, two lost
    DO_SET_MODE in a row (4 % of runs) took 23 s of flight to take control, and the
    paper's head-on met at 5 m. On the 90-degree crossing the FIS first resolves well
    clear early, and one UAV's resolution can leave the other none to make: with
    release 22's first retrain uav1 avoided 4 s in fast time and, on this faulted
    link, never; so one companion's RA is enough there."""
    cfg = tmp_path / "companion.yaml"
    cfg.write_text("mode_timeout_s: 0.4\n")
    fly(SCENARIOS / f"{scenario}.yaml", tmp_path, speedup=5, extra=("--config", cfg),
        sitl_args=("--loss", "0.2", "--latency", "300", "--adsb-dropout", "0.3"),
        check=lambda t, e: no_nmac_and_every_companion_resolved(t, e, every=every))  # fmt: skip


def test_refused_commands_are_retried_boundedly_and_reported(tmp_path):
    """A companion configured for a faster aircraft (v_min 29 m/s) than the autopilot
    allows (v_max 28): every speed command is DENIED. It reports and backs off; the
    heading and altitude still resolve the conflict."""
    cfg = tmp_path / "fast.yaml"
    cfg.write_text("v_min_mps: 29\nv_max_mps: 35\n")
    truth, events = fly(
        DATA / "scenarios" / "slow-limits.yaml", tmp_path, speedup=5, extra=("--config", cfg)
    )
    ev = events["uav1"]
    refused = [e for e in ev if e["event"] == "refused"]
    assert refused and "speed" in refused[0]["text"]
    avoiding_s = truth["uav1"]["avoiding"].sum() * 0.1
    assert len(refused) <= avoiding_s / 5 + 2  # one report per 5 s back-off at most
    assert not min_separation(truth)[1]


def test_the_pace_check_sees_a_companion_that_falls_behind():
    """The check that ``fly`` relies on can fail: a companion frozen for 0.5 s of wall
    time (5 s of vehicle time at 10x) answers the SITL's TIMESYNC late."""
    base = free_base_port(2)
    companions = [start("fisra-companion", "--udp", base + k) for k in range(2)]
    try:
        wait_bound(base, base + 1, procs=companions)
        sitl = start("fisra-sitl", SHORT, "--port", base, "--speedup", 10)
        time.sleep(3.0)
        companions[0].send_signal(signal.SIGSTOP)
        time.sleep(0.5)
        companions[0].send_signal(signal.SIGCONT)
        assert sitl.wait(120) == 0
        pace = PACE.search(sitl.stderr.read())
        assert pace and pace.group(1) == "lost", pace and pace.group(0)
        assert "uav1" in pace.group(0)
    finally:
        for p in companions:
            p.send_signal(signal.SIGCONT)
            p.send_signal(signal.SIGTERM)
            p.wait(10)
