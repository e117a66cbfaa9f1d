"""fuzzylite's FLL, the FuzzyLite Language: export (one engine per sub-system)
and import (a single Mamdani engine).

Written by hand because the format is a dozen line types and the only
library that reads it (pyfuzzylite) is a whole second engine: the runtime
core should not need it. Supported: Triangle, Trapezoid, Gaussian and Bell
terms; Minimum/AlgebraicProduct conjunction and implication;
Maximum/AlgebraicSum disjunction and aggregation; Centroid; rules with
``and``/``or`` (one kind per rule) and ``with`` weights. Anything else is
an error naming the line.
"""

from __future__ import annotations

import math
from pathlib import Path

from fisra_companion.fis.io import validated
from fisra_companion.fis.model import FisModel, Operators, Rule, System, Term, TreeInput, Variable
from fisra_companion.formats.schema import FileFormatError

_TERM_TO_FLL = {
    "triangle": "Triangle",
    "trapezoid": "Trapezoid",
    "gaussian": "Gaussian",
    "bell": "Bell",
}
_AND = {"min": "Minimum", "product": "AlgebraicProduct"}
_OR = {"max": "Maximum", "probsum": "AlgebraicSum"}
_FROM_AND = {v: k for k, v in _AND.items()}
_FROM_OR = {v: k for k, v in _OR.items()}
_HEDGES = {"not", "very", "somewhat", "extremely", "seldom", "any"}
FLL_DEFAULT_RESOLUTION = 1000  # fuzzylite's Centroid default


def _fmt(x: float) -> str:
    return repr(float(x))


def _term_line(t: Term) -> str:
    p = list(t.params)
    if t.kind == "bell":  # ours [width, slope, centre]; fuzzylite: centre width slope
        p = [p[2], p[0], p[1]]
    return f"  term: {t.name} {_TERM_TO_FLL[t.kind]} {' '.join(_fmt(v) for v in p)}"


def system_to_fll(s: System) -> str:
    """One fuzzylite engine for sub-system ``s``."""
    o = s.operators
    lines = [f"Engine: {s.name}"]
    if s.description:
        lines.append(f"  description: {s.description}")
    for v in s.inputs:
        lines += [f"InputVariable: {v.name}", "  enabled: true",
                  f"  range: {_fmt(v.universe[0])} {_fmt(v.universe[1])}", "  lock-range: true"]  # fmt: skip
        lines += [_term_line(t) for t in v.terms]
    for v in s.outputs:
        lines += [
            f"OutputVariable: {v.name}", "  enabled: true",
            f"  range: {_fmt(v.universe[0])} {_fmt(v.universe[1])}", "  lock-range: false",
            f"  aggregation: {_OR[o.aggregation]}", f"  defuzzifier: Centroid {s.resolution}",
            f"  default: {_fmt(v.default if v.default is not None else sum(v.universe) / 2)}",
            "  lock-previous: false",
        ]  # fmt: skip
        lines += [_term_line(t) for t in v.terms]
    lines += [
        "RuleBlock:", "  enabled: true", f"  conjunction: {_AND[o.and_]}",
        f"  disjunction: {_OR[o.or_]}", f"  implication: {_AND[o.implication]}",
        "  activation: General",
    ]  # fmt: skip
    for r in s.rules:
        ifs = f" {r.connective} ".join(f"{v} is {t}" for v, t in r.antecedents)
        thens = " and ".join(f"{v} is {t}" for v, t in r.consequents)
        weight = "" if r.weight == 1.0 else f" with {_fmt(r.weight)}"
        lines.append(f"  rule: if {ifs} then {thens}{weight}")
    return "\n".join(lines) + "\n"


def export_fll(model: FisModel, out_dir: str | Path) -> list[Path]:
    """Write ``<system>.fll`` for every sub-system; returns the paths."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for s in model.systems:
        p = out / f"{s.name}.fll"
        p.write_text(system_to_fll(s), encoding="utf-8")
        paths.append(p)
    return paths


# --- import ----------------------------------------------------------------------------


def _term(source: str, n: int, words: list[str]) -> Term:
    if len(words) < 2:
        raise FileFormatError(f"{source}: line {n}: term: expected 'name Type parameters...'")
    name, kind, *raw = words
    kinds = {v: k for k, v in _TERM_TO_FLL.items()}
    if kind not in kinds:
        raise FileFormatError(
            f"{source}: line {n}: term {name!r}: unsupported type {kind!r}; expected one of {sorted(kinds)}"
        )
    try:
        p = [float(x) for x in raw]
    except ValueError:
        raise FileFormatError(
            f"{source}: line {n}: term {name!r}: parameters must be numbers"
        ) from None
    expected = {"Triangle": 3, "Trapezoid": 4, "Gaussian": 2, "Bell": 3}[kind]
    if len(p) not in (expected, expected + 1):  # fuzzylite allows a trailing height
        raise FileFormatError(
            f"{source}: line {n}: term {name!r}: {kind} takes {expected} parameters"
        )
    if len(p) == expected + 1 and p[-1] != 1.0:
        raise FileFormatError(
            f"{source}: line {n}: term {name!r}: term heights other than 1 are unsupported"
        )
    p = p[:expected]
    if kind == "Bell":
        p = [p[1], p[2], p[0]]
    return Term(name, kinds[kind], tuple(p))


def _rule(source: str, n: int, text: str) -> Rule:
    words = text.split()
    if not words or words[0] != "if" or "then" not in words:
        raise FileFormatError(f"{source}: line {n}: rule: expected 'if ... then ...'")
    k = words.index("then")
    ante, cons = words[1:k], words[k + 1 :]
    weight = 1.0
    if "with" in cons:
        w = cons.index("with")
        weight = float(cons[w + 1])
        cons = cons[:w]

    def clauses(ws: list[str], joiners: set[str]) -> tuple[list[tuple[str, str]], set[str]]:
        out, used = [], set()
        i = 0
        while i < len(ws):
            if len(ws) - i < 3 or ws[i + 1] != "is" or ws[i + 2] in _HEDGES:
                raise FileFormatError(
                    f"{source}: line {n}: rule: only 'variable is term' clauses are supported (no hedges or parentheses)"
                )
            out.append((ws[i], ws[i + 2]))
            i += 3
            if i < len(ws):
                if ws[i] not in joiners:
                    raise FileFormatError(f"{source}: line {n}: rule: unexpected {ws[i]!r}")
                used.add(ws[i])
                i += 1
        return out, used

    a, used = clauses(ante, {"and", "or"})
    if len(used) > 1:
        raise FileFormatError(
            f"{source}: line {n}: rule: mixing 'and' and 'or' in one rule is unsupported"
        )
    c, _ = clauses(cons, {"and"})
    return Rule(tuple(a), tuple(c), used.pop() if used else "and", weight)


def import_fll(path: str | Path) -> FisModel:
    """Read a single-engine Mamdani FLL file into a one-system FIS tree."""
    source = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise FileFormatError(f"{source}: cannot read: {exc.strerror or exc}") from None
    name, section, current = "imported", None, None
    inputs: list[dict] = []
    outputs: list[dict] = []
    rules: list[Rule] = []
    ops = {"conjunction": "min", "disjunction": "max", "implication": "min", "aggregation": "max"}
    resolution = FLL_DEFAULT_RESOLUTION
    engines = 0
    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        key, _, value = line.partition(":")
        key, value = key.strip(), value.strip()
        if key == "Engine":
            engines += 1
            if engines > 1:
                raise FileFormatError(f"{source}: line {n}: only one engine per file is supported")
            name, section = value or name, "engine"
        elif key in ("InputVariable", "OutputVariable"):
            current = {"name": value, "range": None, "terms": [], "default": None, "line": n}
            (inputs if key == "InputVariable" else outputs).append(current)
            section = key
        elif key == "RuleBlock":
            section = "rules"
        elif key == "range" and current is not None:
            lo, hi = (float(x) for x in value.split())
            current["range"] = (lo, hi)
        elif key == "term" and current is not None:
            current["terms"].append(_term(source, n, value.split()))
        elif key == "default" and section == "OutputVariable":
            d = float(value)
            current["default"] = None if math.isnan(d) else d
        elif key == "defuzzifier":
            parts = value.split()
            if parts[0] != "Centroid":
                raise FileFormatError(
                    f"{source}: line {n}: defuzzifier {parts[0]!r} unsupported; expected Centroid"
                )
            if len(parts) > 1:
                resolution = int(float(parts[1]))
        elif key == "aggregation":
            ops["aggregation"] = _op(source, n, key, value, _FROM_OR)
        elif key in ("conjunction", "disjunction", "implication"):
            table = _FROM_OR if key == "disjunction" else _FROM_AND
            if value != "none":
                ops[key] = _op(source, n, key, value, table)
        elif key == "activation":
            if value != "General":
                raise FileFormatError(
                    f"{source}: line {n}: activation {value!r} unsupported; expected General"
                )
        elif key == "rule":
            rules.append(_rule(source, n, value))
        elif key == "type" and value != "Mamdani":  # some FLL files say so
            raise FileFormatError(f"{source}: line {n}: only Mamdani engines are supported")
        elif key in ("enabled", "lock-range", "lock-previous", "description"):
            continue
        else:
            raise FileFormatError(f"{source}: line {n}: unexpected {key!r}")
    if not inputs or not outputs:
        raise FileFormatError(
            f"{source}: expected at least one InputVariable and one OutputVariable"
        )

    def var(d: dict, is_output: bool) -> Variable:
        if d["range"] is None:
            raise FileFormatError(
                f"{source}: line {d['line']}: variable {d['name']!r} has no range"
            )
        if not d["terms"]:
            raise FileFormatError(
                f"{source}: line {d['line']}: variable {d['name']!r}: missing term"
            )
        default = (
            (d["default"] if d["default"] is not None else sum(d["range"]) / 2)
            if is_output
            else None
        )
        return Variable(d["name"], d["range"], tuple(d["terms"]), "", default)

    system = System(
        name=name,
        inputs=tuple(var(d, False) for d in inputs),
        outputs=tuple(var(d, True) for d in outputs),
        rules=tuple(rules),
        operators=Operators(
            ops["conjunction"], ops["disjunction"], ops["implication"], ops["aggregation"]
        ),
        resolution=resolution + 1,
    )
    return validated(
        FisModel(
            name=name,
            inputs=tuple(TreeInput(v.name) for v in system.inputs),
            outputs=tuple(v.name for v in system.outputs),
            systems=(system,),
            provenance={"kind": "imported", "from": "fll", "file": Path(path).name},
        ),
        source,
    )


def _op(source: str, n: int, key: str, value: str, table: dict[str, str]) -> str:
    if value not in table:
        raise FileFormatError(
            f"{source}: line {n}: {key} {value!r} unsupported; expected one of {sorted(table)}"
        )
    return table[value]
