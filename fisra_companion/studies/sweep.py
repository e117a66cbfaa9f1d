"""``fisra sweep``: which radar a user needs. An encounter set flown over a grid of
radar range and field of view, for each logic (docs/sensors.md).

Each cell is ``fisra eval`` with that radar: risk ratio, what was lost although
some manoeuvre from the first detection would have avoided it, and the loss of
well clear. Work that every cell shares is done once (``sweep_chunk``): each
chunk of encounters is flown without avoidance, and blind, once for all its
cells; a cell reuses any earlier flight its radar would have seen alike
(``Views``); the cells fly in stages (``stages``), what is left of a stage in
one batch, each encounter's flights side by side; and there, ownships alike in
all the decision reads (one encounter's flights under several radars, until
their views differ) are decided for once (``Avoidance(share_rows=True)``).

Pure but for ``write`` (the table, the JSON and the figures).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from fisra_companion.core.sensing import GEOMETRY_FIELDS, RadarConfig, radar_polar
from fisra_companion.core.units import DEG
from fisra_companion.errors import UsageError
from fisra_companion.fasttime import simulate
from fisra_companion.fasttime.evaluate import Logic, finish, plan_chunks, run_scenarios
from fisra_companion.formats.scenario import Scenario
from fisra_companion.studies.report import SENSING, Summary, classify, sensing, summarise

RANGES_M = (500.0, 1000.0, 2000.0, 3000.0, 4000.0)
AZIMUTHS_DEG = (60.0, 90.0, 110.0)
ELEVATIONS_DEG = (30.0, 45.0)
RADAR_NEEDED = SENSING[2]
# Flights per lock-step batch: larger than ``fisra eval``'s, since a sweep flies each
# encounter many times and per-step Python overhead is shared by more flights (a worker
# reached about 2.4 GB on the 5,000 set's four-aircraft encounters).
CHUNK = 3000
# Encounters per task: every cell of a chunk is flown in one task, so that what the
# cells share is done once; small enough that two workers stay busy on 5,000.
TASK = 500
# The result keys that ``report.summarise`` reads: what a cell keeps of each encounter.
_KEEP = ("scenario", "description", "nmac", "nmac_equipped", "collision", "collision_equipped",
         "alerted", "time_avoiding_s", "extra_path_pct", "baseline", "avoidable", "lowc_equipped")  # fmt: skip


@dataclass(frozen=True)
class Cell:
    """One radar: range [m], half-angles of its field of view [deg]."""

    range_m: float
    azimuth_deg: float
    elevation_deg: float

    @property
    def fov(self) -> str:
        return f"±{self.azimuth_deg:g}° / ±{self.elevation_deg:g}°"

    def radar(self, base: RadarConfig = RadarConfig()) -> RadarConfig:
        return replace(base, range_m=self.range_m, azimuth_max_rad=self.azimuth_deg * DEG,
                       elevation_max_rad=self.elevation_deg * DEG)  # fmt: skip


def grid(ranges=RANGES_M, azimuths=AZIMUTHS_DEG, elevations=ELEVATIONS_DEG) -> list[Cell]:
    return [Cell(r, a, e) for a in azimuths for e in elevations for r in ranges]


def radar_matters(sc: Scenario) -> bool:
    """Whether the radar's range and view can change the encounter: some aircraft
    that avoids has one."""
    return any(a.avoidance and "radar" in a.sensors for a in sc.aircraft)


def sweep_chunk(scenarios: list[Scenario], logics: list[Logic], cells: list[Cell],
                seed) -> dict[tuple[str, Cell], list[dict]]:  # fmt: skip
    """One chunk flown without avoidance once, then with each logic in each cell:
    the slim results per (logic label, cell).

    The radar is the only input a cell changes. So each logic first flies the chunk
    with a radar that sees nothing, then the cells stage by stage (``stages``): an
    encounter with an earlier flight (blind, or of an earlier stage) that would have
    shown this cell's radar exactly what it showed the radar it was flown with, at
    every decision time, would fly that flight again, and is not flown. The others
    of every cell of a stage fly together, in one lock-step batch (each encounter
    with its cell's radar), since the per-step cost is the decision's, shared by all.
    Sensor noise is drawn otherwise than in ``fisra eval``. An encounter in which no
    aircraft that avoids has a radar flies once."""
    baseline, base_runs = run_scenarios(scenarios, chunk=CHUNK)
    axes = STAGED if all(sc.n_aircraft == 2 for sc in scenarios) else ()
    out = {}
    for logic in logics:
        blind = replace(logic.radar, range_m=0.0)
        asked = [blind, *(c.radar(logic.radar) for c in cells)]
        flights = {
            name: [f] for name, f in _fly([(blind, scenarios)], logic, seed, asked)[0].items()
        }
        for here in stages(cells, axes):
            radars = [c.radar(logic.radar) for c in here]
            same = [_reuse(flights, radar) for radar in radars]
            again = [[sc for sc in scenarios if s[sc.name] is None] for s in same]
            flown = _fly(list(zip(radars, again, strict=True)), logic, seed, asked)
            for cell, radar, s, f in zip(here, radars, same, flown, strict=True):
                results = [dict((s[sc.name] or f[sc.name]).results) for sc in scenarios]
                finish(results, scenarios, baseline, base_runs, replace(logic, radar=radar).config)
                out[(logic.label, cell)] = [{k: r[k] for k in _KEEP} for r in results]
            for f in flown:
                for name, flight in f.items():
                    flights[name].append(flight)
    return out


# The axes along which a chunk of two-aircraft encounters is flown in stages (``stages``).
# There a cell often reuses an earlier flight: of 120 such encounters of the 5,000 set
# whose radar matters, 43 % of the cells flown range by range, 61 % in these stages.
# With three or four aircraft some aircraft is nearly always where two views differ
# (of 45 four-aircraft encounters, 14 % range by range), and one stage for all cells
# is cheaper: fewer batches, and an encounter's flights decide as one while their
# views agree, across ranges too (docs/benchmarks.md, release 15).
STAGED = ("range_m", "elevation_deg")


def stages(cells: list[Cell], axes: tuple[str, ...] = STAGED) -> list[list[Cell]]:
    """The cells in the order they are flown: stage k holds the cells whose ranks
    along ``axes`` sum to k (one stage for all with no axes). No cell of a stage
    sees more than another of it on every axis, so none could have reused
    another's flight; a stage reuses the flights of all before it, and flies in
    one batch (cut at ``CHUNK``)."""
    ranks = [sorted({getattr(c, f) for c in cells}) for f in axes]
    level = lambda c: sum(r.index(getattr(c, f)) for f, r in zip(axes, ranks, strict=True))  # noqa: E731
    out: dict[int, list[Cell]] = {}
    for c in sorted(cells, key=lambda c: (c.range_m, c.fov)):
        out.setdefault(level(c), []).append(c)
    return [out[k] for k in sorted(out)]


def _reuse(flights: dict[str, list[_Flight]], radar: RadarConfig) -> dict[str, _Flight | None]:
    """Per encounter, an earlier flight that ``radar`` would have seen alike, or None."""
    # Per batch's Views and radar flown with: one batch flies several radars.
    differs: dict[tuple[int, RadarConfig], np.ndarray] = {}
    for f in (f for fs in flights.values() for f in fs):
        if (id(f.views), f.radar) not in differs:
            differs[(id(f.views), f.radar)] = f.views.differs(f.radar, radar)
    return {name: next((f for f in fs if not differs[(id(f.views), f.radar)][f.index]), None)
            for name, fs in flights.items()}  # fmt: skip


@dataclass(frozen=True)
class _Flight:
    """An encounter flown with a radar: its results, and where it is in the Views
    of its batch."""

    results: dict
    views: Views
    index: int
    radar: RadarConfig


def _fly(groups: list[tuple[RadarConfig, list[Scenario]]], logic: Logic, seed,
         asked: list[RadarConfig] = ()) -> list[dict[str, _Flight]]:  # fmt: skip
    """Each group's encounters flown with its radar, all groups in one lock-step
    batch: per group, its flights by scenario name. The radars may differ only in
    range and field of view (their other fields are ``logic.radar``'s). The flights'
    views can tell apart the radars ``asked`` (by default the groups')."""
    # One encounter may fly in several groups: a name per group, and its flights side
    # by side, in one batch, so that they decide once while they are alike.
    member = {}
    for k, (_, scs) in enumerate(groups):
        for sc in scs:
            member.setdefault(sc.name, (sc, []))[1].append(k)
    tagged, radar_of = [], {}
    for sc, ks in member.values():
        for k in ks:
            tag = f"{sc.name}\x00{k}"
            tagged.append(replace(sc, name=tag))
            radar_of[tag] = groups[k][0]
    out: list[dict[str, _Flight]] = [{} for _ in groups]
    if not tagged:
        return out
    base = logic.config

    def config(batch):  # each encounter's radar geometry, (E,) (``SimulatedSensors``)
        names = [sc.name for sc in batch.scenarios]
        geo = {f: np.array([getattr(radar_of[n], f) for n in names]) for f in GEOMETRY_FIELDS}
        return replace(base, radar=replace(base.radar, **geo))

    factory, made = logic.factory(seed, config, share_rows=True), []  # made: as ``runs``

    def controller(batch):
        c = factory(batch)
        c.sensors.stale_views = []  # what ``Views`` needs of the tracker
        made.append(c)
        return c

    results, runs = run_scenarios(tagged, controller, record_fields=VIEW_FIELDS, chunk=CHUNK)
    where = {}
    for run, c in zip(runs, made, strict=True):
        v = Views.of(run, base.decision_period_s, asked or radar_of.values(), c.sensors.stale_views)
        where |= {sc.name: (v, e) for e, sc in enumerate(run.batch.scenarios)}
    for sc, r in zip(tagged, results, strict=True):
        name, k = sc.name.split("\x00")
        out[int(k)][name] = _Flight(r | {"scenario": name}, *where[sc.name], radar_of[sc.name])
    return out


# What ``Views.of`` reads of a flight besides what the metrics need.
VIEW_FIELDS = (*simulate.POSITIONS, "psi", "gamma", "phi")
SLICE = 64  # decision times binned at once: bounds the memory of ``Views.of``


@dataclass(frozen=True)
class Views:
    """What the radars asked about would have seen along a recorded flight, per
    encounter: which bins of range, |azimuth| and |elevation| (cut at those radars'
    limits) held anything that a radar's view decides on, at any decision time. That
    is every other aircraft, about the nose of each aircraft that avoids and has a
    radar, and where the flight's tracker coasted a stale track, its prediction
    (``SimulatedSensors.stale_views``). Two of the radars see the flight alike when
    no bin that occurs is inside one's view and not the other's: then, by induction
    over the decisions, they fly it alike."""

    cuts: tuple[tuple[float, ...], ...]  # sorted limits of ``GEOMETRY_FIELDS`` [m, rad]
    occurs: np.ndarray  # (E, bins) bool

    @classmethod
    def of(cls, run: simulate.Run, period_s: float, radars, stale=()) -> Views:
        cuts = tuple(tuple(sorted({float(getattr(r, f)) for r in radars})) for f in GEOMETRY_FIELDS)
        b, s = run.batch, run.states
        occurs = np.zeros((b.shape[0], math.prod(len(c) + 1 for c in cuts)), bool)
        n = b.shape[1]
        looks = (b.has_radar & b.avoidance & b.active)[:, :, None]
        pairs = looks & b.active[:, None, :] & ~np.eye(n, dtype=bool)  # (E, looking, seen)
        e, i, j = np.nonzero(pairs)
        times = np.arange(0, s.p_n.shape[0], max(1, round(period_s / b.dt_s)))
        for t in (times[k : k + SLICE] for k in range(0, times.size, SLICE)):
            pos = np.stack([s.p_n[t], s.p_e[t], s.p_d[t]], -1)  # (T', E, A, 3)
            att = (getattr(s, f)[t][:, e, i] for f in ("psi", "gamma", "phi"))  # (T', pairs)
            polar = radar_polar(pos[:, e, j] - pos[:, e, i], *att)
            occurs[e, _bins(cuts, *polar)] = True
        for enc, *polar in stale:
            occurs[enc, _bins(cuts, *polar)] = True
        return cls(cuts, occurs)

    def differs(self, a: RadarConfig, b: RadarConfig) -> np.ndarray:
        """(E,) whether radars ``a`` and ``b`` would have seen differently at some
        decision time of the flight."""
        return (self.occurs & (self._seen(a) != self._seen(b))).any(1)

    def _seen(self, radar: RadarConfig) -> np.ndarray:
        """(bins,) which bins ``radar`` sees: each of its limits is one of the cuts."""
        limits = []
        for f, c in zip(GEOMETRY_FIELDS, self.cuts, strict=True):
            if float(getattr(radar, f)) not in c:
                raise ValueError(f"{f} = {getattr(radar, f)} is not among the views' cuts {c}")
            limits.append(c.index(float(getattr(radar, f))))
        bins = np.indices([len(c) + 1 for c in self.cuts])
        return np.logical_and.reduce([k <= j for k, j in zip(bins, limits, strict=True)]).ravel()


def _bins(cuts, rng, az, el) -> np.ndarray:
    """The bin of each sighting: per axis, how many cuts lie under it, so that a radar
    whose limit is cut j sees it where that count is at most j (``in_view``'s <=).
    NaN counts past every cut: nothing sees it."""
    code = np.zeros(np.shape(rng), int)
    for x, c in zip((rng, np.abs(az), np.abs(el)), cuts, strict=True):
        code = code * (len(c) + 1) + np.searchsorted(c, x, side="left")
    return code


def sweep(scenarios: list[Scenario], logics: list[Logic], cells: list[Cell], seed: int = 0,
          client=None) -> dict[tuple[str, Cell], list[dict]]:  # fmt: skip
    """Results per (logic label, cell), each in the input order of ``scenarios``.
    One task per chunk of encounters, for all cells, on Dask when ``client`` is
    given."""
    names = [sc.name for sc in scenarios]
    if len(set(names)) != len(names):
        dup = sorted({n for n in names if names.count(n) > 1})[:5]
        raise UsageError(f"scenario names must be unique, {dup} repeat")
    # A batch flies as long as its longest encounter: chunks of like durations waste least.
    order = sorted(range(len(scenarios)), key=lambda i: scenarios[i].duration_s)
    tasks = [[order[i] for i in planned]
             for planned in plan_chunks([scenarios[i] for i in order], TASK)]  # fmt: skip
    parts = [[scenarios[i] for i in t] for t in tasks]
    seeds = [np.random.SeedSequence([seed, k]) for k in range(len(tasks))]
    if client is None:
        done = [sweep_chunk(p, logics, cells, s) for p, s in zip(parts, seeds, strict=True)]
    else:
        # The dearest first, so that no worker is left alone with one at the end: a task
        # costs about as its encounters, their steps and their pairs of aircraft. Submitted
        # in that order too: a task starts on an idle worker as it is submitted, before
        # the priority of those after it counts (seen in Dask's task stream).
        cost = [
            round(len(p) * p[0].n_aircraft ** 2 * max(sc.duration_s for sc in p)) for p in parts
        ]
        first = sorted(range(len(parts)), key=lambda k: -cost[k])
        futures = {k: client.submit(sweep_chunk, parts[k], logics, cells, seeds[k], pure=False,
                                    priority=cost[k]) for k in first}  # fmt: skip
        done = client.gather([futures[k] for k in range(len(parts))])
    out: dict[tuple[str, Cell], list] = {
        (lg.label, c): [None] * len(scenarios) for lg in logics for c in cells
    }
    for members, res in zip(tasks, done, strict=True):
        for key, got in res.items():
            for i, r in zip(members, got, strict=True):
                out[key][i] = r
    return out


@dataclass(frozen=True)
class Row:
    label: str
    cell: Cell
    overall: Summary
    radar_needed: Summary


def rows(results: dict[tuple[str, Cell], list[dict]]) -> list[Row]:
    out = []
    for (label, cell), rs in results.items():
        needed = [r for r in rs if sensing(classify(r)[1]) == RADAR_NEEDED]
        out.append(Row(label, cell, summarise(rs), summarise(needed)))
    return out


def smallest_range(table: list[Row], label: str, below: float) -> dict[str, float | None]:
    """Per field of view, the smallest swept range whose radar-needed risk ratio is
    under ``below`` (None if none is)."""
    best: dict[str, float | None] = {}
    for r in sorted((r for r in table if r.label == label), key=lambda r: r.cell.range_m):
        rr = r.radar_needed.risk_ratio
        best.setdefault(r.cell.fov, None)
        if best[r.cell.fov] is None and not math.isnan(rr) and rr < below:
            best[r.cell.fov] = r.cell.range_m
    return best


# --- output ---------------------------------------------------------------------------------


def _num(x: float, digits: int = 3) -> str:
    return "n/a" if math.isnan(x) else f"{x:.{digits}f}"


def markdown(table: list[Row]) -> str:
    head = ["logic", "range [m]", "field of view (az / el)", "NMAC / conflicts", "risk ratio",
            "radar needed: NMAC / conflicts", "radar needed: risk ratio [95 %]",
            "radar needed: lost but avoidable", "radar needed: unavoidable", "LoWC ratio"]  # fmt: skip
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in table:
        o, n = r.overall, r.radar_needed
        lo, hi = n.risk_ratio_ci
        lines.append("| " + " | ".join([
            r.label, f"{r.cell.range_m:g}", r.cell.fov, f"{o.nmac} / {o.conflicts}", _num(o.risk_ratio),
            f"{n.nmac} / {n.conflicts}", f"{_num(n.risk_ratio)} [{_num(lo)}, {_num(hi)}]",
            str(n.nmac_avoidable), str(n.nmac_unavoidable), _num(o.lowc_ratio)]) + " |")  # fmt: skip
    labels = list(dict.fromkeys(r.label for r in table))
    for label in labels:
        for below in (0.1, 0.05):
            found = smallest_range(table, label, below)
            text = ", ".join(
                f"{fov}: {'none swept' if m is None else f'{m:g} m'}" for fov, m in found.items()
            )
            lines += ["", f"{label}, radar-needed risk ratio under {below:g}: {text}"]
    return "\n".join(lines) + "\n"


def figure(doc: list[dict], label: str, path: Path) -> Path:
    """Risk ratio (radar needed, and overall) and lost-but-avoidable against range,
    one line per field of view, from ``sweep.json``'s records of one logic."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    mine = [d for d in doc if d["logic"] == label]
    fov = lambda d: f"±{d['azimuth_deg']:g}° / ±{d['elevation_deg']:g}°"  # noqa: E731
    nan = lambda x: math.nan if x is None else x  # noqa: E731
    for view in dict.fromkeys(map(fov, mine)):
        line = sorted((d for d in mine if fov(d) == view), key=lambda d: d["range_m"])
        x = [d["range_m"] for d in line]
        (p,) = a.plot(x, [nan(d["radar_needed_risk_ratio"]) for d in line], marker="o", label=view)
        a.plot(x, [nan(d["risk_ratio"]) for d in line], ls=":", color=p.get_color())
        b.plot(x, [d["radar_needed_avoidable"] for d in line], marker="o", label=view)
    for y in (0.1, 0.05):
        a.axhline(y, color="grey", ls="--", lw=0.8)
    a.set(xlabel="radar range [m]", ylabel="NMAC risk ratio", yscale="log",
          title="radar needed (solid), all encounters (dotted)")  # fmt: skip
    b.set(xlabel="radar range [m]", ylabel="NMACs", title="radar needed: lost but avoidable")
    for ax in (a, b):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, title="azimuth / elevation", title_fontsize=8)
    fig.suptitle(f"fisra sweep: {label}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def records(table: list[Row]) -> list[dict]:
    """``sweep.json``: one record per logic and cell (NaN written as null)."""
    doc = [{"logic": r.label, "range_m": r.cell.range_m, "azimuth_deg": r.cell.azimuth_deg,
            "elevation_deg": r.cell.elevation_deg, "nmac": r.overall.nmac,
            "conflicts": r.overall.conflicts, "risk_ratio": r.overall.risk_ratio,
            "radar_needed_nmac": r.radar_needed.nmac, "radar_needed_conflicts": r.radar_needed.conflicts,
            "radar_needed_risk_ratio": r.radar_needed.risk_ratio,
            "radar_needed_avoidable": r.radar_needed.nmac_avoidable,
            "radar_needed_unavoidable": r.radar_needed.nmac_unavoidable,
            "lowc_ratio": r.overall.lowc_ratio} for r in table]  # fmt: skip
    return [
        {k: None if isinstance(v, float) and math.isnan(v) else v for k, v in d.items()}
        for d in doc
    ]


def write(results: dict[tuple[str, Cell], list[dict]], out: Path, plots: bool = True) -> list[Path]:
    """``sweep.md``, ``sweep.json`` and one ``sweep-<k>.png`` per logic into ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    table = rows(results)
    (out / "sweep.md").write_text(markdown(table))
    doc = records(table)
    (out / "sweep.json").write_text(json.dumps(doc, indent=2) + "\n")
    paths = [out / "sweep.md", out / "sweep.json"]
    if plots:
        labels = list(dict.fromkeys(r.label for r in table))
        paths += [figure(doc, lab, out / f"sweep-{k}.png") for k, lab in enumerate(labels)]
    return paths
