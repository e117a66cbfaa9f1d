"""``fisra report``: the risk-ratio report from ``fisra eval --json`` files.

Definitions (docs/evaluation.md):

- NMACs and collisions are those of the pairs with at least one aircraft that
  avoids (``*_equipped`` result keys): an NMAC between two aircraft that fly
  blind is outside any logic's reach. Those are counted apart (``nmac_blind``);
- a *conflict* is an encounter with an NMAC when flown without avoidance
  (each result carries that run under ``baseline``);
- NMAC risk ratio = NMACs with the logic / NMACs without, on the same
  encounters, with a 95 % Wilson score interval on that proportion (NMACs
  with the logic are capped at the count without for the interval);
- induced NMAC: an NMAC with the logic in an encounter that had none without;
- an unalerted NMAC is one in which no aircraft ever had an RA: the sensors
  (range, field of view) missed it, not the resolution;
- an NMAC is *lost but avoidable* when some constant manoeuvre, started one
  decision period after the sensors first showed the intruder, keeps clear of
  it (``fasttime.avoidability``, the ``avoidable`` result key), and
  *unavoidable with this sensor* otherwise: a logic's real gap is the first;
- a loss of well clear (LoWC) is a pair inside 2000 ft horizontally and 250 ft
  vertically at once (ASTM F3442's small-UAS volume); the LoWC ratio is LoWCs
  with the logic / LoWCs without, on the pairs with an aircraft that avoids;
- a *non-conflict* is an encounter the generator labelled "no conflict"
  (unlabelled: one whose unmitigated minimum slant range is >= 1000 ft), and
  the alert rate is the fraction of non-conflicts in which any aircraft alerted.
  Of those alerts, the ones whose unmitigated flight loses well clear are counted
  apart: the well-clear layer is meant to alert there (F3442), where an RA is not;
- extra path: per aircraft that manoeuvred (time avoiding > 0), against its
  own no-avoidance path cost.

The numbers are pure functions of the results (``summarise``); files and
plots are the shell (``load``, ``write``).
"""

from __future__ import annotations

import html
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fisra_companion.core.units import FT
from fisra_companion.decision.config import DECIDERS
from fisra_companion.errors import UsageError
from fisra_companion.formats.files import expand_folders
from fisra_companion.studies.generate import CLASSES, EQUIPAGE, parse_equipage

Z95 = 1.959963984540054  # the two-sided 95 % normal quantile
NON_CONFLICT_SLANT_M = 1000 * FT
_KEYS = ("scenario", "nmac", "collision", "alerted", "time_avoiding_s", "baseline")


def wilson(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of the proportion k/n; (nan, nan) when n = 0."""
    if n == 0:
        return math.nan, math.nan
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def _ratio(k: int, n: int) -> float:
    return k / n if n else math.nan


def scoped(result: dict, key: str):
    """``nmac``, ``collision`` or ``min_slant_m`` of the pairs with an aircraft that
    avoids; the all-pairs figure in files of earlier versions, which lack them."""
    name = "min_slant_equipped_m" if key == "min_slant_m" else f"{key}_equipped"
    return result.get(name, result[key])


def classify(result: dict) -> tuple[str, str, bool]:
    """(class, equipage, non-conflict) from the generator's description, else
    ("other", "other", unmitigated slant >= 1000 ft)."""
    desc = result.get("description") or ""
    for prefix in ("generated: ", "recorded: "):  # recorded: the class is the traffic's kind
        if desc.startswith(prefix):
            parts = [p.strip() for p in desc.removeprefix(prefix).split(",")]
            known = parts[1:2] and (parts[1] in EQUIPAGE or parse_equipage(parts[1]))
            if len(parts) == 3 and (parts[0] in CLASSES or prefix == "recorded: ") and known:
                return parts[0], parts[1], parts[2] == "no conflict"
    slant = scoped(result["baseline"], "min_slant_m")
    return "other", "other", slant is not None and slant >= NON_CONFLICT_SLANT_M


@dataclass(frozen=True)
class Summary:
    encounters: int
    conflicts: int  # NMACs without avoidance
    nmac: int
    nmac_unalerted: int  # NMACs in which no aircraft alerted: what sensing, not the logic, missed
    nmac_avoidable: (
        int  # NMACs that some manoeuvre from the first detection avoids: the logic's gap
    )
    nmac_unavoidable: int  # NMACs that no manoeuvre from the first detection avoids
    nmac_blind: int  # encounters whose only NMACs are between aircraft that do not avoid
    induced_nmac: int
    collisions: int
    collisions_without: int
    non_conflicts: int
    false_alerts: int
    extra_path_pct: tuple[float, ...]  # per manoeuvring aircraft
    time_avoiding_s: tuple[float, ...]  # per manoeuvring aircraft
    lowc: int = 0  # losses of well clear with the logic
    lowc_without: int = 0  # ... and without avoidance
    # Alerts on non-conflicts whose flight without avoidance loses well clear.
    alerts_losing_well_clear: int = 0
    # Avoiding time [s] summed over the aircraft, by what set the command (DECIDERS);
    # empty for results files of versions that did not record it.
    deciding_s: tuple[float, ...] = ()
    # Encounters in which an aircraft avoided (resolutions), and the miss at the
    # closest approach [m] of each: horizontal and vertical, at the least slant range.
    resolutions: int = 0
    cpa_horizontal_m: tuple[float, ...] = ()
    cpa_vertical_m: tuple[float, ...] = ()

    @property
    def decider_shares(self) -> tuple[float, ...]:
        """The share of the avoiding time each part of the logic decided (DECIDERS)."""
        total = sum(self.deciding_s)
        return tuple(t / total for t in self.deciding_s) if total else ()

    @property
    def lowc_ratio(self) -> float:
        return _ratio(self.lowc, self.lowc_without)

    @property
    def risk_ratio(self) -> float:
        return _ratio(self.nmac, self.conflicts)

    @property
    def risk_ratio_ci(self) -> tuple[float, float]:
        return wilson(min(self.nmac, self.conflicts), self.conflicts)

    @property
    def collision_ratio(self) -> float:
        return _ratio(self.collisions, self.collisions_without)

    @property
    def induced_rate(self) -> float:
        return _ratio(self.induced_nmac, self.encounters)

    @property
    def alert_rate(self) -> float:
        return _ratio(self.false_alerts, self.non_conflicts)

    def extra_path(self, q: float) -> float:
        return float(np.percentile(self.extra_path_pct, q)) if self.extra_path_pct else math.nan

    def extra_path_text(self, q: float) -> str:
        return f"{self.extra_path(q):.2f} %" if self.extra_path_pct else "n/a"

    @property
    def time_avoiding_text(self) -> str:
        return f"{np.mean(self.time_avoiding_s):.1f} s" if self.time_avoiding_s else "n/a"


def summarise(results: list[dict]) -> Summary:
    extra, avoiding = [], []
    non_conflicts = false_alerts = alerts_lowc = 0
    decided = np.zeros(len(DECIDERS))
    recorded = any("time_deciding_s" in r for r in results)
    for r in results:
        for parts in r.get("time_deciding_s", {}).values():
            decided += [parts.get(name, 0.0) for name in DECIDERS]
        for a, t in r["time_avoiding_s"].items():
            if t:
                avoiding.append(t)
                extra.append(r.get("extra_path_pct", {}).get(a, 0.0))
        if classify(r)[2]:
            non_conflicts += 1
            alerted = any(r["alerted"].values())
            false_alerts += alerted
            alerts_lowc += alerted and bool(r["baseline"].get("lowc_equipped"))
    return Summary(
        encounters=len(results),
        conflicts=sum(scoped(r["baseline"], "nmac") for r in results),
        nmac=sum(scoped(r, "nmac") for r in results),
        nmac_unalerted=sum(scoped(r, "nmac") and not any(r["alerted"].values()) for r in results),
        nmac_avoidable=sum(scoped(r, "nmac") and r.get("avoidable") is True for r in results),
        nmac_unavoidable=sum(scoped(r, "nmac") and r.get("avoidable") is False for r in results),
        nmac_blind=sum(r["nmac"] and not scoped(r, "nmac") for r in results),
        induced_nmac=sum(scoped(r, "nmac") and not scoped(r["baseline"], "nmac") for r in results),
        collisions=sum(scoped(r, "collision") for r in results),
        collisions_without=sum(scoped(r["baseline"], "collision") for r in results),
        non_conflicts=non_conflicts,
        false_alerts=false_alerts,
        extra_path_pct=tuple(extra),
        time_avoiding_s=tuple(avoiding),
        lowc=sum(bool(r.get("lowc_equipped")) for r in results),
        lowc_without=sum(bool(r["baseline"].get("lowc_equipped")) for r in results),
        alerts_losing_well_clear=alerts_lowc,
        deciding_s=tuple(float(t) for t in decided) if recorded else (),
        **_misses(results),
    )


def _misses(results: list[dict]) -> dict:
    """``Summary``'s resolutions and their misses at the closest approach (files of
    versions that did not record the misses give none)."""
    resolved = [r for r in results if any(r["alerted"].values())]
    misses = {k: tuple(float(r[k]) for r in resolved if r.get(k) is not None)
              for k in ("cpa_horizontal_m", "cpa_vertical_m")}  # fmt: skip
    return {"resolutions": len(resolved), **misses}


SENSING = (
    "ADS-B, no intruder avoids",
    "ADS-B, some intruders avoid",
    "radar needed",
    "unobservable",
)


def sensing(equipage: str) -> str:
    """What can show the intruders to the UAV (the first aircraft), from an equipage
    label: ADS-B (the UAV receives it and every intruder broadcasts it; split by
    whether any intruder avoids), radar (some intruder is seen by radar only), or
    nothing (the UAV has no radar and some intruder no ADS-B Out: no logic can
    resolve it, and its NMACs are unalerted). Legacy labels map by their meaning."""
    legacy = {"cooperative": "ADS-B, some intruders avoid", "adsb-only": SENSING[1],
              "noncooperative": "radar needed", "radar-only": "radar needed"}  # fmt: skip
    if equipage in legacy:
        return legacy[equipage]
    parsed = parse_equipage(equipage)
    if parsed is None:
        return "other"
    own, kinds = parsed
    broadcast = all(k.endswith("adsb-out") for k in kinds)
    if "adsb" in own and broadcast:
        return SENSING[0] if all(k == "adsb-out" for k in kinds) else SENSING[1]
    return "radar needed" if "radar" in own else "unobservable"


def breakdown(results: list[dict], by: int) -> dict[str, Summary]:
    """Summaries per encounter class (by=0), equipage (by=1) or sensing (by=2,
    ``sensing``), in the generator's order (new equipage labels sorted)."""
    groups: dict[str, list[dict]] = {}
    for r in results:
        c = classify(r)
        key = sensing(c[1]) if by == 2 else c[by]
        groups.setdefault(key, []).append(r)
    known = {0: CLASSES, 1: EQUIPAGE, 2: SENSING}[by]
    order = [*known, *sorted(k for k in groups if k not in known and k != "other"), "other"]
    return {k: summarise(groups[k]) for k in order if k in groups}


# --- input ---------------------------------------------------------------------------------


def load(inputs: list[str], figures: dict[str, list[Path]] | None = None) -> dict[str, list[dict]]:
    """Results per logic label from ``fisra eval --json`` files (or folders of
    ``*.json``). Files with the same label are shards and are joined. With
    ``figures``, the encounter figures each file lists (``fisra eval --plots``)
    are added to it per label, those that exist."""
    files = expand_folders(inputs, "*.json")
    missing = next((p for p in files if not p.is_file()), None)
    if missing is not None:
        raise UsageError(f"{missing}: no such file or folder")
    by_logic: dict[str, list[dict]] = {}
    for f in files:
        label, results, plots = _read(f)
        if figures is not None:
            listed = (p if p.is_absolute() else f.parent / p for p in map(Path, plots))
            figures.setdefault(label, []).extend(p for p in listed if p.is_file())
        joined = by_logic.setdefault(label, [])
        names = {r["scenario"] for r in joined}
        dup = next((r["scenario"] for r in results if r["scenario"] in names), None)
        if dup is not None:
            raise UsageError(f"{f}: scenario {dup!r} of logic {label!r} is already in another file")
        joined += results
    return _ordered(by_logic)


def _ordered(by_logic: dict[str, list[dict]]) -> dict[str, list[dict]]:
    """``none`` first, then the baselines, then the FIS files in input order."""
    rank = {name: k for k, name in enumerate(("none", "vertical", "perpendicular", "geometric"))}
    labels = sorted(by_logic, key=lambda lab: rank.get(lab, len(rank)))  # stable for FIS files
    return {lab: by_logic[lab] for lab in labels}


def _read(path: Path) -> tuple[str, list[dict], list[str]]:
    """(label, results, the encounter figures it lists) of one ``fisra eval --json`` file."""
    try:
        doc = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise UsageError(f"{path}: not JSON ({exc.msg} at line {exc.lineno})") from None
    if not isinstance(doc, dict) or not isinstance(doc.get("results"), list):
        raise UsageError(f"{path}: expected a `fisra eval --json` document with a results list")
    if not isinstance(doc.get("logic"), str):
        raise UsageError(f"{path}: logic: expected the logic's label (a string)")
    for i, r in enumerate(doc["results"]):
        missing = [k for k in _KEYS if not isinstance(r, dict) or k not in r]
        if missing:
            raise UsageError(
                f"{path}: results[{i}]: missing {missing}; expected the output of this "
                "version's `fisra eval --json`"
            )
    return doc["logic"], doc["results"], [p for p in doc.get("plots", []) if isinstance(p, str)]


# --- output --------------------------------------------------------------------------------


def _pct(x: float, digits: int = 1) -> str:
    return "n/a" if math.isnan(x) else f"{100 * x:.{digits}f} %"


def _num(x: float, digits: int = 3) -> str:
    return "n/a" if math.isnan(x) else f"{x:.{digits}f}"


def _rr(s: Summary) -> str:
    lo, hi = s.risk_ratio_ci
    return f"{_num(s.risk_ratio)} [{_num(lo)}, {_num(hi)}]"


def summary_table(by_logic: dict[str, list[dict]]) -> tuple[list[str], list[list[str]]]:
    head = ["logic", "encounters", "NMAC / conflicts", "risk ratio [95 % CI]", "NMAC unalerted",
            "NMAC lost but avoidable", "NMAC unavoidable with this sensor",
            "NMAC between blind aircraft only", "LoWC ratio (LoWC / without)", "collisions",
            "collision ratio", "induced NMAC", "alert rate (non-conflicts)",
            "extra path median", "extra path p95", "time avoiding (mean)",
            "what decides (" + " / ".join(DECIDERS) + ")"]  # fmt: skip
    rows = []
    for label, results in by_logic.items():
        s = summarise(results)
        rows.append(
            [
                label,
                str(s.encounters),
                f"{s.nmac} / {s.conflicts}",
                _rr(s),
                "-" if label == "none" else str(s.nmac_unalerted),
                str(s.nmac_avoidable),
                str(s.nmac_unavoidable),
                str(s.nmac_blind),
                f"{_num(s.lowc_ratio)} ({s.lowc} / {s.lowc_without})",
                f"{s.collisions} (without: {s.collisions_without})",
                _num(s.collision_ratio),
                f"{s.induced_nmac} ({_pct(s.induced_rate, 2)})",
                f"{s.false_alerts} / {s.non_conflicts} ({_pct(s.alert_rate)}); "
                f"{s.alerts_losing_well_clear} lose well clear unmitigated"
                if s.non_conflicts
                else "n/a (no non-conflicts)",
                s.extra_path_text(50),
                s.extra_path_text(95),
                s.time_avoiding_text,
                " / ".join(f"{100 * x:.0f}" for x in s.decider_shares) + " %"
                if s.decider_shares
                else "n/a",
            ]
        )
    return head, rows


def breakdown_table(by_logic: dict[str, list[dict]], by: int) -> tuple[list[str], list[list[str]]]:
    parts = {label: breakdown(results, by) for label, results in by_logic.items()}
    keys = list(dict.fromkeys(k for p in parts.values() for k in p))
    head = [("class", "equipage", "what shows the intruders")[by], "encounters", *parts]
    rows = []
    for k in keys:
        n = max(p[k].encounters for p in parts.values() if k in p)
        cells = [_cell(p[k]) if k in p else "-" for p in parts.values()]
        lost = by != 0 and sensing(k) == "unobservable"
        rows.append([k + (" (no sensor can see it)" if lost else ""), str(n), *cells])
    return head, rows


def resolution_table(by_logic: dict[str, list[dict]]) -> tuple[list[str], list[list[str]]]:
    """What a user judges a resolution by, per logic, all encounters and then by what
    shows the intruders: the well-clear ratio, the miss at the closest approach
    (median and 5th percentile over the resolutions), the time avoiding and the path."""
    head = ["logic", "what shows the intruders", "resolutions", "LoWC ratio (LoWC / without)",
            "miss at CPA, horizontal: median / p5", "vertical: median / p5",
            "time avoiding (mean)", "extra path median"]  # fmt: skip
    rows = []
    for label, results in by_logic.items():
        if label == "none":
            continue
        groups = {"all": summarise(results), **breakdown(results, 2)}
        for k, s in groups.items():
            rows.append([label, k, str(s.resolutions),
                         f"{_num(s.lowc_ratio)} ({s.lowc} / {s.lowc_without})",
                         _quantiles(s.cpa_horizontal_m), _quantiles(s.cpa_vertical_m),
                         s.time_avoiding_text, s.extra_path_text(50)])  # fmt: skip
    return head, rows


def _quantiles(miss: tuple[float, ...]) -> str:
    if not miss:
        return "n/a"
    return f"{np.percentile(miss, 50):.0f} m / {np.percentile(miss, 5):.0f} m"


def _cell(s: Summary) -> str:
    """NMACs / conflicts (risk ratio [95 % Wilson]), and how many of the NMACs were
    unalerted, lost but avoidable, and unavoidable with this sensor."""
    lo, hi = s.risk_ratio_ci
    text = f"{s.nmac}/{s.conflicts} ({_num(s.risk_ratio, 2)} [{_num(lo, 2)}, {_num(hi, 2)}])"
    notes = [f"{n} {what}" for n, what in ((s.nmac_unalerted, "unalerted"),
             (s.nmac_avoidable, "avoidable"), (s.nmac_unavoidable, "unavoidable")) if n]  # fmt: skip
    return text + "".join(f", {n}" for n in notes)


def _plots(by_logic: dict[str, list[dict]], out: Path) -> list[Path]:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return []
    paths = []
    fig, ax = plt.subplots(figsize=(7, 4.2))
    curves = {
        label: [scoped(r, "min_slant_m") for r in results if scoped(r["baseline"], "nmac")]
        for label, results in by_logic.items()
    }
    if "none" not in curves:  # the unmitigated curve, from the first file's baselines
        first = next(iter(by_logic.values()))
        curves = {"none": [scoped(r["baseline"], "min_slant_m") for r in first
                           if scoped(r["baseline"], "nmac")],
                  **curves}  # fmt: skip
    for label, miss in curves.items():
        miss = np.sort(np.maximum([m or 0.0 for m in miss], 1.0))  # log axis: 1 m floor
        if miss.size:
            ax.step(miss, np.arange(1, miss.size + 1) / miss.size, where="post", label=label)
    ax.axvline(152.4, color="grey", ls=":", lw=1)
    ax.text(
        152.4, 0.02, " 500 ft (an NMAC also needs < 100 ft vertically)", color="grey", fontsize=8
    )
    ax.set(xscale="log", xlim=(1.0, None), xlabel="minimum slant range [m] (1 m floor)",
           ylabel="fraction of conflicts",
           title="Miss distance, encounters that are NMACs without avoidance")  # fmt: skip
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    paths.append(out / "miss-distance-cdf.png")
    fig.tight_layout()
    fig.savefig(paths[-1], dpi=110)
    plt.close(fig)

    parts = {lab: breakdown(res, 0) for lab, res in by_logic.items() if lab != "none"}
    classes = list(dict.fromkeys(k for p in parts.values() for k in p))
    fig, ax = plt.subplots(figsize=(8, 4.2))
    width = 0.8 / max(1, len(parts))
    for j, (label, p) in enumerate(parts.items()):
        x = np.arange(len(classes)) + (j - (len(parts) - 1) / 2) * width
        rr = np.array([p[c].risk_ratio if c in p else np.nan for c in classes])
        ci = np.array([p[c].risk_ratio_ci if c in p else (np.nan, np.nan) for c in classes])
        err = np.abs(np.stack([rr - ci[:, 0], ci[:, 1] - rr]))
        ax.bar(x, rr, width, label=label, yerr=np.nan_to_num(err), capsize=2)
    ax.set_xticks(np.arange(len(classes)), classes)
    ax.set(ylabel="NMAC risk ratio (95 % Wilson)", title="Risk ratio per encounter class")
    ax.axhline(0.05, color="grey", ls=":", lw=1)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, axis="y")
    paths.append(out / "risk-ratio-by-class.png")
    fig.tight_layout()
    fig.savefig(paths[-1], dpi=110)
    plt.close(fig)
    return paths


def _markdown_table(head: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    return "\n".join(lines + ["| " + " | ".join(r) + " |" for r in rows])


def _html_table(head: list[str], rows: list[list[str]]) -> str:
    th = "".join(f"<th>{html.escape(h)}</th>" for h in head)
    body = "".join(
        "<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>" for r in rows
    )
    return f"<table><thead><tr>{th}</tr></thead><tbody>{body}</tbody></table>"


def write(
    by_logic: dict[str, list[dict]],
    out: Path,
    title: str,
    encounters: dict[str, list[Path]] | None = None,
) -> list[Path]:
    """Write ``report.md``, ``report.html`` and the figures into ``out``; the
    ``encounters`` figures per label (the closest encounters) are copied in too."""
    if not by_logic:
        raise UsageError("no results to report")
    out.mkdir(parents=True, exist_ok=True)
    figures = _plots(by_logic, out)
    closest = _copy_encounters(encounters or {}, out)
    sections = [
        ("Summary", summary_table(by_logic)),
        ("NMACs / conflicts (risk ratio) by encounter class", breakdown_table(by_logic, 0)),
        ("NMACs / conflicts (risk ratio) by equipage", breakdown_table(by_logic, 1)),
        (
            "NMACs / conflicts (risk ratio) by what shows the intruders",
            breakdown_table(by_logic, 2),
        ),
        (
            "Resolutions: well clear, the miss at the closest approach, time and path",
            resolution_table(by_logic),
        ),
    ]
    note = (
        "A conflict is an encounter with an NMAC (500 ft horizontally and 100 ft "
        "vertically at once) when flown without avoidance. NMACs count in the pairs "
        "with at least one aircraft that avoids; NMACs between two blind aircraft are "
        "outside any logic's reach and are counted apart. Risk ratio = NMACs with the "
        "logic / NMACs without; the interval is the 95 % Wilson score interval. An NMAC is "
        "avoidable when some constant manoeuvre (turn, climb or descent at the limit, speed, "
        "and their combinations) from one decision period after the sensors first showed "
        "the intruder keeps clear of it, and unavoidable with this sensor otherwise. LoWC: "
        "inside 2000 ft and 250 ft at once (ASTM F3442). Extra path is per aircraft that "
        "manoeuvred. A resolution is an encounter in which an aircraft avoided; its miss "
        "at the closest approach is the horizontal and vertical separation when the pairs "
        "with an aircraft that avoids are closest in slant range."
    )
    md = [f"# {title}", "", note, ""]
    body = [f"<h1>{html.escape(title)}</h1>", f"<p>{html.escape(note)}</p>"]
    for heading, (head, rows) in sections:
        md += [f"## {heading}", "", _markdown_table(head, rows), ""]
        body += [f"<h2>{html.escape(heading)}</h2>", _html_table(head, rows)]
    if figures:
        md += ["## Figures", ""] + [f"![{p.stem}]({p.name})" for p in figures] + [""]
        body += ["<h2>Figures</h2>"] + [f'<img src="{p.name}" alt="{p.stem}">' for p in figures]
    else:
        md += ["(No figures: matplotlib is not installed.)", ""]
    for label, pngs in closest.items():
        heading = f"Closest encounters: {label}"
        rel = [p.relative_to(out).as_posix() for p in pngs]
        md += [f"## {heading}", ""] + [f"![{Path(r).stem}]({r})" for r in rel] + [""]
        body += [f"<h2>{html.escape(heading)}</h2>"]
        body += [
            f'<img src="{html.escape(r)}" alt="{html.escape(Path(r).stem)}" width="900">'
            for r in rel
        ]
    style = "table{border-collapse:collapse}td,th{border:1px solid #999;padding:2px 6px}"
    page = (
        f"<!doctype html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
        f"<style>{style}</style></head><body>{''.join(body)}</body></html>\n"
    )
    (out / "report.md").write_text("\n".join(md))
    (out / "report.html").write_text(page)
    copied = [p for pngs in closest.values() for p in pngs]
    return [out / "report.md", out / "report.html", *figures, *copied]


def _copy_encounters(encounters: dict[str, list[Path]], out: Path) -> dict[str, list[Path]]:
    """Copy each label's encounter figures into ``out/encounters/<k>/`` (k: the label's
    index, since labels hold characters no folder name should). A numbered folder of
    an earlier report into the same ``out`` that this one does not write is removed:
    with a logic added, its figures would sit there under another logic's number."""
    import shutil

    copied = {}
    for k, (label, pngs) in enumerate(encounters.items()):
        if pngs:
            folder = out / "encounters" / str(k)
            folder.mkdir(parents=True, exist_ok=True)
            copied[label] = [Path(shutil.copy2(p, folder / p.name)) for p in pngs]
    written = {pngs[0].parent for pngs in copied.values()}
    for folder in (out / "encounters").glob("*"):
        if folder.is_dir() and folder.name.isdigit() and folder not in written:
            shutil.rmtree(folder)
    return copied
