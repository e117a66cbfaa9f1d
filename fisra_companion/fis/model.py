"""The FIS as plain data: what a ``fisra-fis/1`` file holds, nothing compiled.

A FIS is a *tree* of small Mamdani sub-systems. Each sub-system's inputs are
either tree inputs or outputs of other sub-systems (matched by name); the
tree is evaluated in topological order. See docs/fis-format.md.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

AND_OPS = ("min", "product")
OR_OPS = ("max", "probsum")
IMPLICATION_OPS = ("min", "product")
AGGREGATION_OPS = ("max", "probsum")
DEFUZZ_METHODS = ("centroid",)


@dataclass(frozen=True)
class Term:
    name: str
    kind: str  # trapezoid | triangle | gaussian | bell
    params: tuple[float, ...]


@dataclass(frozen=True)
class Variable:
    name: str
    universe: tuple[float, float]  # [min, max], in the variable's unit
    terms: tuple[Term, ...]
    unit: str = ""
    default: float | None = None  # outputs only: the value when no rule fires

    def term_index(self, name: str) -> int:
        return [t.name for t in self.terms].index(name)


@dataclass(frozen=True)
class Rule:
    """IF antecedents THEN consequents. Antecedents map input name -> term name."""

    antecedents: tuple[tuple[str, str], ...]
    consequents: tuple[tuple[str, str], ...]
    connective: str = "and"  # and | or
    weight: float = 1.0

    def __repr__(self) -> str:
        join = f" {self.connective} "
        ifs = join.join(f"{v} is {t}" for v, t in self.antecedents)
        thens = " and ".join(f"{v} is {t}" for v, t in self.consequents)
        w = "" if self.weight == 1.0 else f" with {self.weight}"
        return f"Rule(IF {ifs} THEN {thens}{w})"


@dataclass(frozen=True)
class Operators:
    and_: str = "min"
    or_: str = "max"
    implication: str = "min"
    aggregation: str = "max"


@dataclass(frozen=True)
class System:
    """One Mamdani sub-system (A1, B2, ... in the paper's tree)."""

    name: str
    inputs: tuple[Variable, ...]
    outputs: tuple[Variable, ...]
    rules: tuple[Rule, ...]
    operators: Operators = Operators()
    resolution: int = 201  # points of the discretised output universe (centroid)
    description: str = ""


@dataclass(frozen=True)
class TreeInput:
    name: str
    unit: str = ""
    description: str = ""


@dataclass(frozen=True)
class FisModel:
    name: str
    inputs: tuple[TreeInput, ...]
    outputs: tuple[str, ...]
    systems: tuple[System, ...]
    provenance: dict = field(default_factory=dict, compare=True, hash=False)
    description: str = ""

    def system(self, name: str) -> System:
        for s in self.systems:
            if s.name == name:
                return s
        raise KeyError(name)


def scale_output(model: FisModel, name: str, factor: float) -> FisModel:
    """``model`` with the tree output ``name``'s universe, terms and default scaled by
    ``factor`` (> 0): the same rules, reaching ``factor`` times as far. A bell's slope
    is a shape, not a distance, and stays. Raises KeyError for a name that is not one
    of the tree's outputs."""
    if name not in model.outputs:
        raise KeyError(f"{name!r} is not one of the tree's outputs {list(model.outputs)}")

    def term(t: Term) -> Term:
        keep = {1} if t.kind == "bell" else set()
        return replace(
            t, params=tuple(p if i in keep else p * factor for i, p in enumerate(t.params))
        )

    def var(v: Variable) -> Variable:
        if v.name != name:
            return v
        return replace(v, universe=(v.universe[0] * factor, v.universe[1] * factor),
                       terms=tuple(term(t) for t in v.terms),
                       default=None if v.default is None else v.default * factor)  # fmt: skip

    systems = tuple(replace(s, outputs=tuple(var(v) for v in s.outputs)) for s in model.systems)
    rescaled = dict(model.provenance.get("rescaled", {}))
    rescaled[name] = rescaled.get(name, 1.0) * factor
    return replace(model, systems=systems, provenance={**model.provenance, "rescaled": rescaled})
