"""Independent FIS engines for cross-checks: scikit-fuzzy and pyfuzzylite.

Each evaluates a ``System`` of our model (or a whole tree, sub-system by
sub-system in topological order) with the other library's own inference.
"""

from __future__ import annotations

import numpy as np
import skfuzzy as fuzz
from skfuzzy import control as ctrl

from fisra_companion.fis.fll import system_to_fll
from fisra_companion.fis.io import topological_order
from fisra_companion.fis.model import FisModel, System, Variable


def _sk_mf(universe: np.ndarray, kind: str, p):
    if kind == "triangle":
        return fuzz.trimf(universe, list(p))
    if kind == "trapezoid":
        return fuzz.trapmf(universe, list(p))
    if kind == "gaussian":
        return fuzz.gaussmf(universe, p[0], p[1])
    return fuzz.gbellmf(universe, p[0], p[1], p[2])


def _input_universe(v: Variable) -> np.ndarray:
    # skfuzzy interpolates input memberships on this grid: make it fine and
    # include every breakpoint so that piecewise-linear terms are exact.
    pts = [p for t in v.terms for p in t.params if v.universe[0] <= p <= v.universe[1]]
    return np.union1d(np.linspace(*v.universe, 4001), pts)


def skfuzzy_system(s: System) -> ctrl.ControlSystemSimulation:
    ants = {}
    for v in s.inputs:
        a = ctrl.Antecedent(_input_universe(v), v.name)
        for t in v.terms:
            a[t.name] = _sk_mf(a.universe, t.kind, t.params)
        ants[v.name] = a
    cons = {}
    for v in s.outputs:
        c = ctrl.Consequent(
            np.linspace(*v.universe, s.resolution), v.name, defuzzify_method="centroid"
        )
        for t in v.terms:
            c[t.name] = _sk_mf(c.universe, t.kind, t.params)
        if s.operators.aggregation != "max":
            raise ValueError("scikit-fuzzy aggregates across terms by max only")
        cons[v.name] = c
    and_f = np.fmin if s.operators.and_ == "min" else np.multiply
    or_f = np.fmax if s.operators.or_ == "max" else (lambda a, b: a + b - a * b)
    rules = []
    for r in s.rules:
        terms = [ants[v][t] for v, t in r.antecedents]
        ante = terms[0]
        for t in terms[1:]:
            ante = (ante & t) if r.connective == "and" else (ante | t)
        consequents = [cons[v][t] % r.weight for v, t in r.consequents]
        rules.append(ctrl.Rule(ante, consequents, and_func=and_f, or_func=or_f))
    return ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules), clip_to_bounds=True)


def skfuzzy_eval(s: System, inputs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Evaluate sample by sample (scikit-fuzzy's array mode has bugs with unfired rules)."""
    sim = skfuzzy_system(s)
    n = len(next(iter(inputs.values())))
    out = {v.name: np.full(n, np.nan) for v in s.outputs}
    for k in range(n):
        for v in s.inputs:
            sim.input[v.name] = float(inputs[v.name][k])
        try:
            sim.compute()
        except (ValueError, AssertionError):
            continue  # no rule fired: scikit-fuzzy has no default
        for v in s.outputs:
            out[v.name][k] = sim.output.get(v.name, np.nan)
    return out


def fuzzylite_engine(s: System):
    import fuzzylite as fl

    return fl.FllImporter().from_string(system_to_fll(s))


def fuzzylite_eval(s: System, inputs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    engine = fuzzylite_engine(s)
    for v in s.inputs:
        engine.input_variable(v.name).value = np.asarray(inputs[v.name], dtype=float)
    engine.process()
    return {
        v.name: np.asarray(engine.output_variable(v.name).value, dtype=float) for v in s.outputs
    }


def tree_eval(model: FisModel, inputs: dict[str, np.ndarray], system_eval) -> dict[str, np.ndarray]:
    """A whole tree through an independent per-system engine."""
    values = dict(inputs)
    for k in topological_order(model):
        s = model.systems[k]
        out = system_eval(s, {v.name: values[v.name] for v in s.inputs})
        for v in s.outputs:
            # Where no rule fired the other engines give NaN; ours gives the default.
            values[v.name] = np.where(np.isnan(out[v.name]), v.default, out[v.name])
    return {n: values[n] for n in model.outputs}
