"""The vectorised Mamdani engine: a ``FisModel`` compiled once into arrays.

Inputs are batches: every input is an array of one common batch shape, and
one call evaluates them all. Parameters (membership breakpoints and rule
consequents) carry their own leading *parameter shape*, which broadcasts
against the batch shape. A plain FIS has parameter shape ``()``; the GA gives
each lane (or each row of lanes) its own parameter set with
``with_parameters`` — the very same code path, so per-lane and single
evaluation agree bit for bit.

Inference per sub-system:

1. inputs are clamped to their universe;
2. memberships of every term, ``(..., terms)``;
3. rule strengths: AND (min|product) or OR (max|probsum) of the antecedents,
   times the rule weight; a missing antecedent is "don't care";
4. implication (min|product) of each consequent term curve on the
   ``resolution``-point output grid, aggregation (max|probsum) over rules;
5. centroid of the piecewise-linear aggregate (the same integral as
   scikit-fuzzy's ``centroid``); if no rule fires, the output's ``default``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from fisra_companion.fis import mf
from fisra_companion.fis.io import topological_order
from fisra_companion.fis.model import FisModel, System, Variable

_CHUNK = 8192  # lanes per block for large shared-parameter batches (keeps blocks in cache)


def _pad4(params) -> list[float]:
    p = list(params)
    return p + [0.0] * (4 - len(p))


@dataclass(frozen=True)
class _Var:
    """A compiled variable: universe, term kinds and the (*pshape, T, 4) parameter array."""

    name: str
    lo: float
    hi: float
    kinds: tuple[str, ...]
    params: np.ndarray

    @classmethod
    def of(cls, v: Variable) -> _Var:
        kinds = tuple("trapezoid" if t.kind == "triangle" else t.kind for t in v.terms)
        p = [_pad4(mf.as_trapezoid_params(t.kind, list(t.params))) for t in v.terms]
        return cls(v.name, v.universe[0], v.universe[1], kinds, np.array(p, dtype=float))

    def membership(self, x: np.ndarray) -> np.ndarray:
        """(..., T) membership of every term at x (...,)."""
        x = x[..., None]
        if all(k == "trapezoid" for k in self.kinds):
            return mf.evaluate("trapezoid", x, self.params)
        cols = [mf.evaluate(k, x[..., 0], self.params[..., t, :]) for t, k in enumerate(self.kinds)]
        return np.stack(cols, axis=-1)

    def term_curves(self, grid: np.ndarray) -> np.ndarray:
        """(*pshape, T, N): every term's membership on the output grid (N,)."""
        # A grid axis before the term axis: params (*pshape, 1, T, 4) against grid (N,).
        on_grid = replace(self, params=self.params[..., None, :, :])
        return np.swapaxes(on_grid.membership(grid), -1, -2)


@dataclass(frozen=True)
class _Out:
    var: _Var
    default: float
    grid: np.ndarray  # (N,)
    curves: np.ndarray  # (*pshape, T, N) term memberships on the grid
    consequent: np.ndarray  # (*pshape, R) term index per rule, -1 = rule does not set it
    w_num: np.ndarray  # (N,) centroid weights: numerator
    w_den: np.ndarray  # (N,) centroid weights: denominator


def _centroid_weights(grid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Weights so that centroid = (mu @ w_num) / (mu @ w_den) is the exact centroid of
    the piecewise-linear interpolant of ``mu`` on the uniform ``grid`` (scikit-fuzzy's)."""
    dx = grid[1] - grid[0]
    w_den = np.full(grid.size, dx)
    w_den[[0, -1]] = dx / 2
    w_num = np.zeros(grid.size)
    # Segment [x_i, x_i+1]: moment = dx^2/3 (y_i+1 + y_i/2) + x_i dx (y_i + y_i+1)/2.
    w_num[1:] += dx * dx / 3 + grid[:-1] * dx / 2
    w_num[:-1] += dx * dx / 6 + grid[:-1] * dx / 2
    return w_num, w_den


@dataclass(frozen=True)
class CompiledSystem:
    name: str
    inputs: tuple[_Var, ...]
    outputs: tuple[_Out, ...]
    antecedent: np.ndarray  # (R, n_in) term index, -1 = don't care
    is_or: np.ndarray  # (R,) bool
    weight: np.ndarray  # (R,)
    and_op: str
    or_op: str
    implication: str
    aggregation: str

    @classmethod
    def of(cls, s: System) -> CompiledSystem:
        in_names = [v.name for v in s.inputs]
        ant = np.full((len(s.rules), len(s.inputs)), -1, dtype=np.intp)
        for r, rule in enumerate(s.rules):
            for var, term in rule.antecedents:
                i = in_names.index(var)
                ant[r, i] = s.inputs[i].term_index(term)
        outs = []
        for v in s.outputs:
            cons = np.full(len(s.rules), -1, dtype=np.intp)
            for r, rule in enumerate(s.rules):
                for var, term in rule.consequents:
                    if var == v.name:
                        cons[r] = v.term_index(term)
            cv = _Var.of(v)
            grid = np.linspace(v.universe[0], v.universe[1], s.resolution)
            w_num, w_den = _centroid_weights(grid)
            outs.append(_Out(cv, float(v.default), grid, cv.term_curves(grid), cons, w_num, w_den))
        o = s.operators
        return cls(
            name=s.name,
            inputs=tuple(_Var.of(v) for v in s.inputs),
            outputs=tuple(outs),
            antecedent=ant,
            is_or=np.array([r.connective == "or" for r in s.rules]),
            weight=np.array([r.weight for r in s.rules], dtype=float),
            and_op=o.and_,
            or_op=o.or_,
            implication=o.implication,
            aggregation=o.aggregation,
        )

    @property
    def input_names(self) -> tuple[str, ...]:
        return tuple(v.name for v in self.inputs)

    @property
    def output_names(self) -> tuple[str, ...]:
        return tuple(o.var.name for o in self.outputs)

    def strengths(self, x: list[np.ndarray]) -> np.ndarray:
        """Rule firing strengths (..., R) for clamped inputs."""
        w_and = w_or = None
        for i, var in enumerate(self.inputs):
            mu = var.membership(x[i])
            idx = self.antecedent[:, i]
            ones = np.ones((*mu.shape[:-1], 1))
            g_and = np.concatenate([mu, ones], -1)[..., np.where(idx < 0, mu.shape[-1], idx)]
            w_and = g_and if w_and is None else _and(self.and_op, w_and, g_and)
            if self.is_or.any():
                g_or = np.concatenate([mu, 0 * ones], -1)[..., np.where(idx < 0, mu.shape[-1], idx)]
                w_or = g_or if w_or is None else _or(self.or_op, w_or, g_or)
        w = w_and if w_or is None else np.where(self.is_or, w_or, w_and)
        return w * self.weight

    def evaluate(self, x: list[np.ndarray]) -> list[np.ndarray]:
        """Crisp outputs for inputs ``x`` (one array per input, common batch shape)."""
        x = [np.clip(xi, v.lo, v.hi) for xi, v in zip(x, self.inputs, strict=True)]
        w = self.strengths(x)
        return [self._defuzzify(o, w) for o in self.outputs]

    def _defuzzify(self, o: _Out, w: np.ndarray) -> np.ndarray:
        n_terms = o.curves.shape[-2]
        cons = o.consequent
        if self.aggregation == "max":
            # max over rules commutes with min/product implication: reduce to one
            # activation per output term, then one curve per term (exact).
            hit = cons[..., None, :] == np.arange(n_terms)[:, None]  # (*p, T, R)
            alpha = np.where(hit, w[..., None, :], 0.0).max(axis=-1)  # (..., T)
            agg = None
            for t in range(n_terms):
                c = _implies(self.implication, alpha[..., t, None], o.curves[..., t, :])
                agg = c if agg is None else np.maximum(agg, c)
        else:  # probsum over rules: 1 - prod(1 - curve_r)
            keep = None
            for r in range(w.shape[-1]):
                t = cons[..., r]
                curve = np.take_along_axis(o.curves, np.maximum(t, 0)[..., None, None], -2)[
                    ..., 0, :
                ]
                c = _implies(self.implication, w[..., r, None], curve) * (t >= 0)[..., None]
                keep = 1.0 - c if keep is None else keep * (1.0 - c)
            agg = 1.0 - keep
        num = (agg * o.w_num).sum(axis=-1)
        den = (agg * o.w_den).sum(axis=-1)
        fired = den > 1e-12
        return np.where(fired, num / np.where(fired, den, 1.0), o.default)


def _and(op, a, b):
    return np.minimum(a, b) if op == "min" else a * b


def _or(op, a, b):
    return np.maximum(a, b) if op == "max" else a + b - a * b


def _implies(op, strength, curve):
    return np.minimum(strength, curve) if op == "min" else strength * curve


class FIS:
    """A compiled FIS tree. ``evaluate`` takes and returns ``{name: array}``."""

    def __init__(self, model: FisModel, systems: tuple[CompiledSystem, ...] | None = None):
        self.model = model
        self.order = topological_order(model)
        self.systems = systems or tuple(CompiledSystem.of(s) for s in model.systems)
        self._by_name = {s.name: s for s in self.systems}

    @property
    def input_names(self) -> tuple[str, ...]:
        return tuple(i.name for i in self.model.inputs)

    @property
    def output_names(self) -> tuple[str, ...]:
        return self.model.outputs

    def system_io(self, system: str | None) -> tuple[tuple[str, ...], tuple[str, ...]]:
        """(input names, output names) of the tree or of one sub-system."""
        if system is None:
            return self.input_names, self.output_names
        s = self._system(system)
        return s.input_names, s.output_names

    def _system(self, name: str) -> CompiledSystem:
        if name not in self._by_name:
            raise KeyError(f"unknown system {name!r}; expected one of {sorted(self._by_name)}")
        return self._by_name[name]

    def evaluate(
        self, inputs: dict[str, np.ndarray], system: str | None = None
    ) -> dict[str, np.ndarray]:
        """Evaluate the whole tree (or one sub-system) on a batch.

        ``inputs`` maps every input name to an array (or scalar); all broadcast
        to one batch shape. Returns ``{output name: array of the batch shape}``.
        """
        in_names, _ = self.system_io(system)
        missing = [n for n in in_names if n not in inputs]
        if missing:
            raise KeyError(f"missing inputs {missing}; expected {list(in_names)}")
        arrays = np.broadcast_arrays(*(np.asarray(inputs[n], dtype=float) for n in in_names))
        values = dict(zip(in_names, arrays, strict=True))
        shared = all(s.outputs[0].curves.ndim == 2 for s in self.systems)
        if shared and arrays[0].ndim == 1 and arrays[0].size > _CHUNK:
            parts = [
                self._run({k: v[i : i + _CHUNK] for k, v in values.items()}, system)
                for i in range(0, arrays[0].size, _CHUNK)
            ]
            return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
        return self._run(values, system)

    def _run(self, values: dict[str, np.ndarray], system: str | None) -> dict[str, np.ndarray]:
        if system is not None:
            s = self._system(system)
            out = s.evaluate([values[n] for n in s.input_names])
            return dict(zip(s.output_names, out, strict=True))
        for k in self.order:
            s = self.systems[k]
            out = s.evaluate([values[n] for n in s.input_names])
            values.update(zip(s.output_names, out, strict=True))
        return {n: values[n] for n in self.output_names}

    # --- parameters as vectors (the GA's view) -------------------------------------

    def parameter_layout(
        self,
    ) -> tuple[list[tuple[str, str, str, int]], list[tuple[str, str, int]]]:
        """Where each gene goes: real genes (system, variable, term, n_params) and
        integer genes (system, output, rule index). See docs/fis-format.md."""
        reals, ints = [], []
        for s in self.model.systems:
            for v in s.inputs + s.outputs:
                for t in v.terms:
                    reals.append((s.name, v.name, t.name, mf.N_PARAMS[t.kind]))
            for v in s.outputs:
                for r, rule in enumerate(s.rules):
                    if any(var == v.name for var, _ in rule.consequents):
                        ints.append((s.name, v.name, r))
        return reals, ints

    def parameter_vectors(self) -> tuple[np.ndarray, np.ndarray]:
        """This FIS as (real genes, integer genes)."""
        reals, ints = [], []
        for s in self.model.systems:
            for v in s.inputs + s.outputs:
                for t in v.terms:
                    reals.extend(t.params)
            for v in s.outputs:
                for rule in s.rules:
                    for var, term in rule.consequents:
                        if var == v.name:
                            ints.append(v.term_index(term))
        return np.array(reals, dtype=float), np.array(ints, dtype=np.intp)

    def with_parameters(self, reals: np.ndarray, ints: np.ndarray) -> FIS:
        """A FIS whose parameters are arrays ``(*pshape, n_real)`` and ``(*pshape, n_int)``.

        The result broadcasts ``pshape`` against the batch shape of every
        ``evaluate`` call. Breakpoints must already be ordered (the trainer
        repairs them).
        """
        reals = np.asarray(reals, dtype=float)
        ints = np.asarray(ints, dtype=np.intp)
        pshape = reals.shape[:-1]
        ri = ii = 0
        systems = []
        for model_sys, cs in zip(self.model.systems, self.systems, strict=True):

            def take_var(v: Variable, cv: _Var):
                nonlocal ri
                cols = []
                for t in v.terms:
                    n = mf.N_PARAMS[t.kind]
                    p = reals[..., ri : ri + n]
                    ri += n
                    if t.kind == "triangle":
                        p = p[..., [0, 1, 1, 2]]
                    cols.append(np.concatenate([p, np.zeros((*pshape, 4 - p.shape[-1]))], -1))
                return replace(cv, params=np.stack(cols, axis=-2))

            new_inputs = tuple(
                take_var(v, cv) for v, cv in zip(model_sys.inputs, cs.inputs, strict=True)
            )
            new_outputs = []
            for v, o in zip(model_sys.outputs, cs.outputs, strict=True):
                var = take_var(v, o.var)
                new_outputs.append(replace(o, var=var, curves=var.term_curves(o.grid)))
            for k, o in enumerate(new_outputs):
                cons = np.broadcast_to(o.consequent, (*pshape, o.consequent.size)).copy()
                sets = np.nonzero(o.consequent >= 0)[0]
                cons[..., sets] = ints[..., ii : ii + sets.size]
                ii += sets.size
                new_outputs[k] = replace(o, consequent=cons)
            systems.append(replace(cs, inputs=new_inputs, outputs=tuple(new_outputs)))
        if ri != reals.shape[-1] or ii != ints.shape[-1]:
            raise ValueError(
                f"parameter vectors have {reals.shape[-1]} real and {ints.shape[-1]} integer genes; "
                f"this FIS takes {ri} and {ii}"
            )
        return FIS(self.model, tuple(systems))
