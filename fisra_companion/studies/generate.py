"""Reproducible encounter generation for small fixed-wing UAS below 1000 ft.

An encounter is built backwards from its closest point of approach (CPA): each
aircraft's heading, speed and CPA point are drawn, then its start is placed
so that, under the target follower's speed law (eq. 18-19 with erratum 2),
it reaches the CPA point at the drawn time. The nominal miss distances are
therefore met to within the inner loops' lag (a few metres).

Distributions (docs/generator.md):

- class: head-on, crossing, overtaking, vertical, converging (3-4 aircraft), by ``mix`` weights;
- time to CPA ~ U(45, 70) s; extra distance from CPA to target ~ U(1000, 2000) m;
- speeds ~ U(18, 30) m/s; CPA height ~ U(120, 280) m above the origin;
- horizontal miss at CPA ~ U(0, 120) m; vertical miss ~ U(-25, 25) m;
- crossing angle ~ U(20, 160) deg; head-on within +-10 deg of 180;
- overtaking: the faster at 1.3-1.8 x the slower's speed, within +-10 deg;
- vertical: one aircraft climbs or descends through the other's level at 1-3 m/s
  (manned-like: 2-5 m/s); in mixed traffic never below TRAFFIC_FLOOR_M;
- wind (``--wind MAX``, default none): per encounter, speed ~ U(0, MAX) m/s from a
  direction ~ U(0, 360) deg, from a random stream of its own; each aircraft's path is
  stretched along its course by its ground speed over airspeed (``wind_stretch``);
- equipage, ``traffic: mixed`` (the default): drawn per aircraft on independent
  axes (``Traffic``): whether it runs this logic, whether it broadcasts ADS-B,
  its sensors; the first aircraft (the UAV) always avoids. Most intruders do
  not avoid, and some of those are manned-like: 40-60 m/s, with limits of
  their own. ``traffic: legacy`` is the mix of earlier releases, one label
  per encounter: cooperative (both avoid, radar + ADS-B), non-cooperative
  intruder (no avoidance, no ADS-B out; the ownship has radar only),
  radar-only, ADS-B-only;
- a fraction ``no_conflict`` of encounters have miss distances of 800-1500 m (false alerts);
  they are two-aircraft encounters (a converging draw is redrawn among the others);
- a fraction ``symmetric`` of the conflicts are exact: no miss, equal speeds and
  distances beyond the CPA, head-ons exactly opposite, converging aircraft evenly
  spaced at one height. Each aircraft then sees the mirror image of what another
  sees, a tie that only a convention can break (docs/generator.md);
- every pair starts at least MIN_START_M apart horizontally: the geometry of a
  draw that starts closer (slow overtakes and climbs) is redrawn, its class,
  equipage and conflict kept, so no encounter begins in, or seconds from, an NMAC.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from fisra_companion.core.dynamics import Limits
from fisra_companion.core.units import FT
from fisra_companion.core.wind import wind_ne
from fisra_companion.formats.scenario import FORMAT

CLASSES = ("head-on", "crossing", "overtaking", "vertical", "converging")
# No aircraft of the mixed traffic starts, or levels off, below this height [m]: a
# climb is slowed to start from it at the latest, and a descent levels off at it after
# the CPA. Until release 6 a manned intruder at 5 m/s could start 200 m underground,
# or descend through the UAV at its 30 m floor on its way to -55 m.
TRAFFIC_FLOOR_M = 60.0
EQUIPAGE = ("cooperative", "noncooperative", "radar-only", "adsb-only")  # the legacy labels
TRAFFIC = ("mixed", "legacy")
SENSOR_SETS = (("radar", "adsb"), ("radar",), ("adsb",))
MIN_START_M = 1000 * FT  # 304.8 m: twice the NMAC's horizontal radius
WIND_STREAM = 1  # the wind's random stream beside the seed's ([seed, WIND_STREAM])
WIND_TRIES = (
    20  # winds drawn before an encounter is left calm (the 5,000 set: 5 at most, 22 redrawn)
)
MAX_WIND_MPS = 14.0  # below the slowest UAV's 15 m/s, so that every course can be held


@dataclass(frozen=True)
class Traffic:
    """Per-aircraft equipage probabilities of ``traffic: mixed`` (docs/generator.md)."""

    intruder_avoids: float = 0.2  # an intruder runs this logic
    adsb_out: float = 0.7  # any aircraft broadcasts ADS-B
    sensors: tuple[float, ...] = (0.5, 0.25, 0.25)  # SENSOR_SETS
    manned: float = 0.4  # an intruder that does not avoid is manned-like
    manned_mps: tuple[float, float] = (40.0, 60.0)  # its speed
    manned_climb_mps: tuple[float, float] = (2.0, 5.0)  # its climb or descent, class vertical
    # Its per-aircraft limits in the scenario (SPEC §3): [m/s].
    manned_limits: tuple[tuple[str, float], ...] = (
        ("v_min_mps", 35.0),
        ("v_max_mps", 65.0),
        ("climb_max_mps", 5.0),
    )


@dataclass(frozen=True)
class Equip:
    """One aircraft's equipage."""

    avoidance: bool
    adsb_out: bool
    sensors: tuple[str, ...]
    manned: bool = False

    @property
    def token(self) -> str:
        """The intruder's part of an equipage label."""
        if self.avoidance:
            return "avoids+adsb-out" if self.adsb_out else "avoids"
        return "adsb-out" if self.adsb_out else "dark"


def equipage_label(equips: list[Equip]) -> str:
    """``OWN-SENSORS vs INTRUDERS``: the UAV's sensors, then the kinds of the
    others, each once, joined by '/' (e.g. ``radar+adsb vs adsb-out/dark``)."""
    kinds = sorted({e.token for e in equips[1:]})
    return f"{'+'.join(equips[0].sensors)} vs {'/'.join(kinds)}"


def parse_equipage(label: str) -> tuple[tuple[str, ...], tuple[str, ...]] | None:
    """(own sensors, intruder kinds) of an ``equipage_label``, or None."""
    own, sep, kinds = label.partition(" vs ")
    if not sep:
        return None
    return tuple(own.split("+")), tuple(kinds.split("/"))


@dataclass(frozen=True)
class Mix:
    classes: tuple[float, ...] = (0.25, 0.3, 0.1, 0.15, 0.2)
    equipage: tuple[float, ...] = (0.55, 0.2, 0.15, 0.1)  # traffic: legacy, by EQUIPAGE
    no_conflict: float = 0.0
    symmetric: float = 0.0  # of the conflicts; with 0 no draw is made, so sets stay as they were
    traffic: str = "mixed"  # mixed | legacy
    weights: Traffic = Traffic()  # traffic: mixed
    wind_mps: float = 0.0  # each encounter's wind: speed ~ U(0, wind_mps), any direction


def distance_covered(v0: float, d0: float, t: float, v_min: float = Limits.v_min_mps) -> float:
    """Distance flown in ``t`` s by an aircraft starting at v0 toward a target d0 away,
    under V = max(v0 / d0 * remaining, v_min) (the follower's speed law), in closed
    form: exponential approach, then v_min once the law asks for less."""
    k = v0 / d0
    if v0 <= v_min:
        return v_min * t
    t1 = math.log(v0 / v_min) / k  # when k * remaining falls to v_min
    if t <= t1:
        return d0 * (1 - math.exp(-k * t))
    return d0 - v_min / k + v_min * (t - t1)


def speed_at(v0: float, d0: float, t: float, v_min: float = Limits.v_min_mps) -> float:
    """The airspeed at time ``t`` under the same law (the derivative of ``distance_covered``)."""
    k = v0 / d0
    return max(v0 * math.exp(-k * t), v_min) if v0 > v_min else v_min


def _start_for(v0: float, t_cpa: float, beyond: float, v_min: float) -> tuple[float, float]:
    """(distance start->CPA, distance start->target) so the CPA point is reached at t_cpa."""
    lo, hi = 1.0, v0 * t_cpa * 1.2 + 10
    for _ in range(40):  # bisection on the start->CPA distance
        mid = (lo + hi) / 2
        if distance_covered(v0, mid + beyond, t_cpa, v_min) < mid:
            hi = mid
        else:
            lo = mid
    return lo, lo + beyond


def wind_stretch(v0: float, course: float, wind=None) -> float:
    """Ground speed over airspeed of an aircraft at ``v0`` [m/s] holding ``course``
    [rad] in ``wind`` (north, east) [m/s], crabbing into it; exactly 1.0 in calm.
    A generator scales an aircraft's distances along its course by it, so that it
    still meets its CPA point at its time (to first order: the follower's speed law
    then decays at the calm rate)."""
    if wind is None or not np.any(wind):
        return 1.0
    along, cross = _along_cross(course, wind)
    return (math.sqrt(max(v0 * v0 - cross * cross, 0.0)) + along) / v0


def crab_heading(v0: float, course: float, wind=None) -> float:
    """The heading [rad] that holds ``course`` [rad] over the ground at airspeed ``v0``
    [m/s] in ``wind`` (north, east) [m/s]: into the crosswind; ``course`` in calm. A
    generated aircraft starts on it, as it would fly: started on its course, it
    drifts while its guidance sets the crab, and its first seconds' straight line
    predicted losses of well clear 800-1400 m wide of what it then flew."""
    if wind is None or not np.any(wind):
        return course
    return course - math.asin(max(-1.0, min(1.0, _along_cross(course, wind)[1] / v0)))


def _along_cross(course: float, wind) -> tuple[float, float]:
    """``wind``'s components along ``course`` [rad] and to its right [m/s]."""
    u = np.array([math.cos(course), math.sin(course)])
    return float(np.dot(wind, u)), float(wind[1] * u[0] - wind[0] * u[1])


def draw_wind(rng: np.random.Generator, max_mps: float) -> dict | None:
    """A scenario's ``wind``: speed ~ U(0, max_mps), from ~ U(0, 360) deg; None for 0."""
    speed, from_deg = rng.uniform(0.0, 1.0) * max_mps, rng.uniform(0.0, 360.0)
    return (
        {"speed_mps": round(float(speed), 2), "from_deg": round(float(from_deg), 1)}
        if max_mps > 0
        else None
    )


def _velocity_at_cpa(
    v0: float, t_cpa: float, beyond: float, heading: float, v_min: float, wind=None
) -> np.ndarray:
    """Horizontal ground velocity (north, east) [m/s] on reaching the CPA point."""
    speed = speed_at(v0, _start_for(v0, t_cpa, beyond, v_min)[1], t_cpa, v_min)
    return (
        speed * wind_stretch(v0, heading, wind) * np.array([math.cos(heading), math.sin(heading)])
    )


def _aircraft(
    ident, cpa_ne, cpa_alt, heading, v0, t_cpa, beyond, target_alt=None, climb=None, wind=None,
    **extra,
):  # fmt: skip
    s_cpa, d0 = _start_for(v0, t_cpa, beyond, extra.get("v_min_mps", Limits.v_min_mps))
    u = np.array([math.cos(heading), math.sin(heading)]) * wind_stretch(v0, heading, wind)
    start = np.asarray(cpa_ne) - s_cpa * u
    target = start + d0 * u
    start_alt = cpa_alt if climb is None else cpa_alt - climb * t_cpa
    a = {
        "id": ident,
        "start": {"north_m": round(float(start[0]), 2), "east_m": round(float(start[1]), 2),
                  "alt_m": round(float(start_alt), 2), "airspeed_mps": round(v0, 3),
                  "heading_deg": round(math.degrees(crab_heading(v0, heading, wind)) % 360, 3)},
        "target": {"north_m": round(float(target[0]), 2), "east_m": round(float(target[1]), 2),
                   "alt_m": round(float(target_alt if target_alt is not None else cpa_alt), 2)},
    }  # fmt: skip
    a.update(extra)
    if climb is not None:
        a["climb_max_mps"] = round(abs(climb), 3)
    return a


INTRUDER_KINDS = (
    Equip(True, True, ("radar", "adsb")),  # avoids+adsb-out
    Equip(True, False, ("radar", "adsb")),  # avoids
    Equip(False, True, ("radar", "adsb")),  # adsb-out
    Equip(False, False, ("radar", "adsb")),  # dark
)
# The cells of a stratified set: (class, UAV sensors, first intruder's kind). 5 x 12
# is 60, and with 5 and 12 coprime the k-th encounter takes class k % 5 and
# equipage k % 12, so any 60 consecutive encounters fill every cell once.
EQUIPAGE_CELLS = [(s, i) for s in SENSOR_SETS for i in range(len(INTRUDER_KINDS))]


def encounter(
    name: str, rng: np.random.Generator, mix: Mix = Mix(), cell: int | None = None,
    wind_rng: np.random.Generator | None = None,
) -> dict:  # fmt: skip
    """One scenario document (``fisra-scenario/1``). The class, equipage and
    conflict are drawn once; the geometry is redrawn until every pair starts at
    least MIN_START_M apart horizontally, so the mix keeps its weights. With
    ``cell`` k (``traffic: mixed`` only), the class is CLASSES[k % 5] and the UAV's
    sensors and the first intruder's avoidance and ADS-B Out are EQUIPAGE_CELLS[k % 12]."""
    if mix.traffic not in TRAFFIC:
        raise ValueError(f"unknown traffic {mix.traffic!r}; expected one of {TRAFFIC}")
    cls = CLASSES[rng.choice(len(CLASSES), p=np.array(mix.classes) / sum(mix.classes))]
    if cell is not None:
        cls = CLASSES[cell % len(CLASSES)]
    if mix.traffic == "legacy":  # drawn where it always was, so old sets stay byte-identical
        equip = EQUIPAGE[rng.choice(len(EQUIPAGE), p=np.array(mix.equipage) / sum(mix.equipage))]
    conflict = rng.random() >= mix.no_conflict
    symmetric = conflict and mix.symmetric > 0 and rng.random() < mix.symmetric
    if not conflict and cls == "converging" and cell is None:
        # 3-4 aircraft converging on one point always conflict somewhere: a
        # no-conflict encounter is drawn from the two-aircraft classes instead.
        w = np.array(mix.classes[:-1])
        cls = CLASSES[rng.choice(len(w), p=w / w.sum())]
    if mix.traffic == "mixed":
        n = int(rng.integers(3, 5)) if cls == "converging" else 2
        equip = draw_equipage(rng, n, mix.weights)
        if cell is not None:
            sensors, kind = EQUIPAGE_CELLS[cell % len(EQUIPAGE_CELLS)]
            k = INTRUDER_KINDS[kind]
            manned = not k.avoidance and equip[1].manned
            equip[0] = Equip(True, equip[0].adsb_out, sensors)
            equip[1] = Equip(k.avoidance, k.adsb_out, equip[1].sensors, manned)
    while True:
        before = copy.deepcopy(rng)
        doc = geometry(name, rng, cls, equip, conflict, symmetric, mix.weights)
        if min_start_separation(doc) >= MIN_START_M:
            break
    if wind_rng is None or mix.wind_mps <= 0:
        return doc
    # The same geometry in a wind drawn from its own stream (``rng`` stays where the
    # calm draw left it, so the set is the calm set encounter for encounter). A wind
    # that would start a pair too close is drawn again.
    for _ in range(WIND_TRIES):
        wind = draw_wind(wind_rng, mix.wind_mps)
        windy = geometry(name, copy.deepcopy(before), cls, equip, conflict, symmetric,
                         mix.weights, wind)  # fmt: skip
        if min_start_separation(windy) >= MIN_START_M:
            return windy
    return doc


def draw_equipage(rng: np.random.Generator, n: int, w: Traffic = Traffic()) -> list[Equip]:
    """Equipage of ``n`` aircraft, each on independent axes; the first is the UAV,
    which always avoids, and only intruders that do not avoid can be manned-like."""
    out = []
    for k in range(n):
        avoids = k == 0 or bool(rng.random() < w.intruder_avoids)
        adsb_out = bool(rng.random() < w.adsb_out)
        sensors = SENSOR_SETS[rng.choice(len(SENSOR_SETS), p=np.array(w.sensors) / sum(w.sensors))]
        manned = not avoids and bool(rng.random() < w.manned)
        out.append(Equip(avoids, adsb_out, sensors, manned))
    return out


def legacy_equipage(label: str, n: int) -> list[Equip]:
    """The equipage of every aircraft under a legacy label (EQUIPAGE)."""
    if label == "noncooperative":  # the others fly blind and unseen by ADS-B
        return [Equip(True, True, ("radar",))] + [Equip(False, False, ("radar",))] * (n - 1)
    sensors = {"cooperative": ("radar", "adsb"), "radar-only": ("radar",), "adsb-only": ("adsb",)}
    return [Equip(True, True, sensors[label])] * n


def min_start_separation(doc: dict) -> float:
    """The smallest horizontal distance between two aircraft's starts [m]."""
    starts = np.array([(a["start"]["north_m"], a["start"]["east_m"]) for a in doc["aircraft"]])
    i, j = np.triu_indices(len(starts), k=1)
    return float(np.hypot(*(starts[i] - starts[j]).T).min())


def geometry(
    name: str,
    rng: np.random.Generator,
    cls: str,
    equip: str | list[Equip],
    conflict: bool,
    symmetric: bool = False,
    weights: Traffic = Traffic(),
    wind: dict | None = None,
) -> dict:
    """One draw of an encounter of the given class, equipage and conflict, with no
    check of its start (the drawing laws of the module docstring, unconditioned).
    ``equip`` is a legacy label (EQUIPAGE) or one ``Equip`` per aircraft; a
    manned-like aircraft draws its speed (and climb) from ``weights``.
    A symmetric draw zeroes what breaks the symmetry (one speed and one distance
    beyond the CPA for all UAVs; an overtake keeps its speeds and heading, so only
    its miss is exact); an ordinary draw makes exactly the draws it always did.
    ``wind`` (a scenario's ``wind``) stretches each aircraft's path along its course
    (``wind_stretch``), so that it meets its CPA point at its time in that wind."""
    w_ne = None if wind is None else wind_ne(wind["speed_mps"], wind["from_deg"])
    t_cpa = rng.uniform(45, 70)
    alt = rng.uniform(120, 280)
    miss_h = rng.uniform(0, 120) if conflict else rng.uniform(800, 1500)
    miss_v = rng.uniform(-25, 25)
    psi0 = rng.uniform(-math.pi, math.pi)
    jitter = 0.0 if symmetric else 1.0
    if symmetric:
        miss_h = miss_v = 0.0
        v_sym, beyond_sym = float(rng.uniform(18, 30)), float(rng.uniform(1000, 2000))
        uav_v = lambda: v_sym  # noqa: E731
        beyond = lambda: beyond_sym  # noqa: E731
    else:
        uav_v = lambda: float(rng.uniform(18, 30))  # noqa: E731
        beyond = lambda: float(rng.uniform(1000, 2000))  # noqa: E731
    manned = [] if isinstance(equip, str) else [e.manned for e in equip]
    is_manned = lambda k: k < len(manned) and manned[k]  # noqa: E731
    extra = lambda k: dict(weights.manned_limits) if is_manned(k) else {}  # noqa: E731
    v_min = lambda k: extra(k).get("v_min_mps", Limits.v_min_mps)  # noqa: E731

    def v(k: int) -> float:
        return float(rng.uniform(*weights.manned_mps)) if is_manned(k) else uav_v()

    side = np.array([-math.sin(psi0), math.cos(psi0)])
    aircraft = []
    if cls == "converging":
        n = int(rng.integers(3, 5)) if isinstance(equip, str) else len(equip)
        for k in range(n):
            hdg = psi0 + 2 * math.pi * k / n + jitter * rng.uniform(-0.2, 0.2)
            p = side * rng.uniform(-miss_h, miss_h) / 2
            h = alt + jitter * rng.uniform(-15, 15)
            aircraft.append(_aircraft(f"uav{k + 1}", p, h, hdg, v(k), t_cpa, beyond(), wind=w_ne,
                                      **extra(k)))  # fmt: skip
    else:
        if cls == "head-on":
            rel = math.pi + jitter * rng.uniform(-0.17, 0.17)
            v1, v2 = v(0), v(1)
        elif cls == "crossing":
            rel = rng.choice([-1, 1]) * rng.uniform(math.radians(20), math.radians(160))
            v1, v2 = v(0), v(1)
        elif cls == "overtaking":  # the second overtakes the first from behind
            rel = rng.uniform(-0.17, 0.17)
            v1 = float(rng.uniform(18, 22))
            v2 = v(1) if is_manned(1) else min(v1 * rng.uniform(1.3, 1.8), 34.0)
        else:  # vertical
            rel = rng.uniform(-math.pi, math.pi)
            v1, v2 = v(0), v(1)
        climb = target_alt = None
        if cls == "vertical":
            rate = weights.manned_climb_mps if is_manned(1) else (1, 3)
            climb = float(rng.choice([-1, 1]) * rng.uniform(*rate))
            # Mixed traffic keeps above the ground: a climb starts at the floor at the
            # lowest, and a descent levels off there after the CPA.
            floor = -math.inf if isinstance(equip, str) else TRAFFIC_FLOOR_M
            climb = min(climb, (alt + miss_v - floor) / t_cpa)
            target_alt = max(alt + climb * 40, floor)
        psi2, b1, b2 = psi0 + rel, beyond(), beyond()
        # uav2's CPA point is offset across the relative velocity at CPA, so that the
        # drawn miss is the closest approach (not just the separation at t_cpa).
        v_rel = _velocity_at_cpa(v2, t_cpa, b2, psi2, v_min(1), w_ne) - _velocity_at_cpa(
            v1, t_cpa, b1, psi0, v_min(0), w_ne
        )
        across = np.array([-v_rel[1], v_rel[0]]) / max(float(np.hypot(*v_rel)), 1e-9)
        a1 = _aircraft("uav1", (0.0, 0.0), alt, psi0, v1, t_cpa, b1, wind=w_ne, **extra(0))
        a2 = _aircraft("uav2", across * miss_h, alt + miss_v, psi2, v2, t_cpa, b2,
                       target_alt=target_alt, climb=climb, wind=w_ne, **extra(1))  # fmt: skip
        aircraft = [a1, a2]
    equips = legacy_equipage(equip, len(aircraft)) if isinstance(equip, str) else equip
    for a, e in zip(aircraft, equips, strict=True):
        a["sensors"] = list(e.sensors)
        if not e.avoidance:
            a["avoidance"] = False
        if not e.adsb_out:
            a["adsb_out"] = False
    label = equip if isinstance(equip, str) else equipage_label(equip)
    doc = {
        "format": FORMAT,
        "name": name,
        "description": f"generated: {cls}, {label}, "
        + ("symmetric conflict" if symmetric else "conflict" if conflict else "no conflict"),
        "duration_s": round(t_cpa + 40.0, 1),
    }
    if wind is not None:
        doc["wind"] = wind
    return doc | {"aircraft": aircraft}


def generate(
    count: int,
    seed: int,
    out_dir: Path,
    prefix: str = "enc",
    mix: Mix = Mix(),
    stratified: bool = False,
) -> list[Path]:
    """Write ``count`` encounters; ``stratified`` sets each one's class and
    equipage cell in turn (``encounter``'s ``cell``) instead of drawing them."""
    rng = np.random.default_rng(seed)
    # Wind from a stream of its own: the same seed gives the same encounters with and
    # without it, only flown in wind.
    wind_rng = np.random.default_rng([seed, WIND_STREAM])
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for k in range(count):
        doc = encounter(f"{prefix}-{k:05d}", rng, mix, k if stratified else None, wind_rng)
        p = out_dir / f"{doc['name']}.yaml"
        p.write_text(yaml.safe_dump(doc, sort_keys=False, width=120))
        paths.append(p)
    return paths
