"""MATLAB Fuzzy Logic Toolbox ``.fis`` import (a single Mamdani engine).

Hand-written for the same reason as the FLL reader: an INI-like format of a
few keys. Supported: trimf, trapmf, gaussmf, gbellmf; AndMethod min|prod;
OrMethod max|probor; ImpMethod min|prod; AggMethod max|probor; centroid.
MATLAB evaluates the centroid on 101 points; so does the imported file.
"""

from __future__ import annotations

import re
from pathlib import Path

from fisra_companion.fis.io import validated
from fisra_companion.fis.model import FisModel, Operators, Rule, System, Term, TreeInput, Variable
from fisra_companion.formats.schema import FileFormatError

_MF = {
    "trimf": ("triangle", 3),
    "trapmf": ("trapezoid", 4),
    "gaussmf": ("gaussian", 2),
    "gbellmf": ("bell", 3),
}
_AND = {"min": "min", "prod": "product"}
_OR = {"max": "max", "probor": "probsum"}
MATLAB_RESOLUTION = 101


def _sections(
    source: str, text: str
) -> list[tuple[str, dict[str, tuple[int, str]], list[tuple[int, str]]]]:
    out: list = []
    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.strip()
        if not line or line.startswith("%"):
            continue
        m = re.fullmatch(r"\[(\w+)\]", line)
        if m:
            out.append((m.group(1), {}, []))
            continue
        if not out:
            raise FileFormatError(f"{source}: line {n}: expected a [Section] first")
        name, keys, lines = out[-1]
        if name == "Rules":
            lines.append((n, line))
        else:
            k, eq, v = line.partition("=")
            if not eq:
                raise FileFormatError(f"{source}: line {n}: expected Key=Value")
            keys[k.strip()] = (n, v.strip())
    return out


def _str(v: str) -> str:
    return v.strip().strip("'")


def _get(source: str, section: str, keys: dict, key: str) -> tuple[int, str]:
    if key not in keys:
        raise FileFormatError(f"{source}: [{section}]: missing {key}")
    return keys[key]


def _numbers(source: str, n: int, text: str) -> list[float]:
    try:
        return [float(x) for x in text.strip().strip("[]").replace(",", " ").split()]
    except ValueError:
        raise FileFormatError(
            f"{source}: line {n}: expected numbers in [...], got {text!r}"
        ) from None


def _variable(source: str, section: str, keys: dict, is_output: bool) -> Variable:
    name = _str(_get(source, section, keys, "Name")[1])
    n, rng = _get(source, section, keys, "Range")
    lo, hi = _numbers(source, n, rng)
    n_mfs = int(_get(source, section, keys, "NumMFs")[1])
    terms = []
    for k in range(1, n_mfs + 1):
        n, text = _get(source, section, keys, f"MF{k}")
        m = re.fullmatch(r"'([^']*)'\s*:\s*'(\w+)'\s*,\s*(\[.*\])", text)
        if not m:
            raise FileFormatError(f"{source}: line {n}: expected 'name':'type',[params]")
        tname, kind, params = m.group(1), m.group(2), _numbers(source, n, m.group(3))
        if kind not in _MF:
            raise FileFormatError(
                f"{source}: line {n}: membership type {kind!r} unsupported; expected one of {sorted(_MF)}"
            )
        ours, count = _MF[kind]
        if len(params) != count:
            raise FileFormatError(
                f"{source}: line {n}: {kind} takes {count} parameters, got {len(params)}"
            )
        if kind == "gaussmf":  # MATLAB: [sigma mean]
            params = [params[1], params[0]]
        terms.append(Term(tname, ours, tuple(params)))
    return Variable(name, (lo, hi), tuple(terms), "", (lo + hi) / 2 if is_output else None)


def import_matlab(path: str | Path) -> FisModel:
    source = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise FileFormatError(f"{source}: cannot read: {exc.strerror or exc}") from None
    sections = _sections(source, text)
    by_name = {s[0]: s for s in sections}
    if "System" not in by_name:
        raise FileFormatError(f"{source}: missing [System] section")
    sys_keys = by_name["System"][1]
    kind = _str(_get(source, "System", sys_keys, "Type")[1]).lower()
    if kind != "mamdani":
        raise FileFormatError(f"{source}: Type={kind!r} unsupported; expected 'mamdani'")

    def method(key: str, table: dict[str, str], default: str) -> str:
        n, v = sys_keys.get(key, (0, f"'{default}'"))
        v = _str(v)
        if v not in table:
            raise FileFormatError(
                f"{source}: line {n}: {key}={v!r} unsupported; expected one of {sorted(table)}"
            )
        return table[v]

    ops = Operators(
        and_=method("AndMethod", _AND, "min"),
        or_=method("OrMethod", _OR, "max"),
        implication=method("ImpMethod", _AND, "min"),
        aggregation=method("AggMethod", _OR, "max"),
    )
    method("DefuzzMethod", {"centroid": "centroid"}, "centroid")
    inputs = [
        _variable(source, s[0], s[1], False) for s in sections if re.fullmatch(r"Input\d+", s[0])
    ]
    outputs = [
        _variable(source, s[0], s[1], True) for s in sections if re.fullmatch(r"Output\d+", s[0])
    ]
    rules = []
    for n, line in by_name.get("Rules", ("", {}, []))[2]:
        m = re.fullmatch(r"([-\d\s]+),([-\d\s]+)\(([\d.eE+-]+)\)\s*:\s*(\d)", line)
        if not m:
            raise FileFormatError(f"{source}: line {n}: expected a rule 'a b, c (w) : k'")
        ante = [int(x) for x in m.group(1).split()]
        cons = [int(x) for x in m.group(2).split()]
        if len(ante) != len(inputs) or len(cons) != len(outputs):
            raise FileFormatError(f"{source}: line {n}: rule has the wrong number of indices")
        if any(x < 0 for x in ante + cons):
            raise FileFormatError(f"{source}: line {n}: negated (NOT) terms are unsupported")

        def pick(
            idx: list[int], vars_: list[Variable], line: int = n
        ) -> tuple[tuple[str, str], ...]:
            try:
                return tuple(
                    (v.name, v.terms[i - 1].name) for i, v in zip(idx, vars_, strict=True) if i > 0
                )
            except IndexError:
                raise FileFormatError(
                    f"{source}: line {line}: rule names a membership function that does not exist"
                ) from None

        connective = {"1": "and", "2": "or"}.get(m.group(4))
        if connective is None:
            raise FileFormatError(f"{source}: line {n}: connective must be 1 (and) or 2 (or)")
        rules.append(Rule(pick(ante, inputs), pick(cons, outputs), connective, float(m.group(3))))
    name = _str(sys_keys.get("Name", (0, "'imported'"))[1])
    system = System(name, tuple(inputs), tuple(outputs), tuple(rules), ops, MATLAB_RESOLUTION)
    model = FisModel(
        name=name,
        inputs=tuple(TreeInput(v.name) for v in inputs),
        outputs=tuple(v.name for v in outputs),
        systems=(system,),
        provenance={"kind": "imported", "from": "matlab", "file": Path(path).name},
    )
    return validated(model, source)
