"""The vectorised Mamdani engine: a ``FisModel`` compiled once into arrays.

Inputs are batches: every input is an array of one common batch shape, and
one call evaluates them all. Parameters (membership breakpoints and rule
consequents) carry their own leading *parameter shape*, which broadcasts
against the batch shape. A plain FIS has parameter shape ``()``; the GA gives
each lane (or each row of lanes) its own parameter set with
``with_parameters`` — the very same code path, so per-lane and single
evaluation agree bit for bit.

Sub-systems of the same shape on the same level of the tree (the paper's
tree has three levels of 2-input, 9-rule systems) are *stacked* along a
leading system axis and evaluated in one pass: that is what makes a single
evaluation of the whole tree cost a few dozen numpy calls instead of a few
hundred. A lone system is a stack of one; there is one inference code path.

Inference per sub-system:

1. inputs are clamped to their universe;
2. memberships of every term;
3. rule strengths: AND (min|product) or OR (max|probsum) of the antecedents,
   times the rule weight; a missing antecedent is "don't care";
4. implication (min|product) of each consequent term's curve on the
   ``resolution``-point output grid, aggregation (max|probsum) over rules;
5. centroid of the piecewise-linear aggregate (the same integral as
   scikit-fuzzy's ``centroid``); if no rule fires, the output's ``default``.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np

from fisra_companion.fis import mf
from fisra_companion.fis.io import topological_order
from fisra_companion.fis.model import FisModel, System, Variable

_TINY = 1e-30  # keeps 0 / 0 finite where no rule fired (representable in float32)
# The output grid stage (the bulk of the work) runs in float32: it halves the
# memory traffic, and its rounding (1e-7 of the range) is far below any tolerance.
_GRID = np.float32
_CHUNK = 2048  # lanes per block for large shared-parameter batches (keeps blocks in cache)


def _kinds(v: Variable) -> tuple[str, ...]:
    return tuple("trapezoid" if t.kind == "triangle" else t.kind for t in v.terms)


def _term_params(v: Variable) -> np.ndarray:
    """(T, 4) parameters; triangles as trapezoids, shorter types zero-padded."""
    rows = []
    for t in v.terms:
        p = mf.as_trapezoid_params(t.kind, list(t.params))
        rows.append(p + [0.0] * (4 - len(p)))
    return np.array(rows, dtype=float)


_STEEP = 1e300  # slope standing in for a vertical side (a == b or c == d)


def _coefficients(kinds: tuple[str, ...], params: np.ndarray) -> np.ndarray:
    """Precomputed (..., T, 6) form of the terms: for trapezoids
    [a, 1/(b-a), shoulder, d, 1/(d-c), shoulder] so that membership is
    ``clip(min((x-a) k1 + s1, (d-x) k2 + s2), 0, 1)`` with no division and no
    branch; at a vertical side the slope is huge and the shoulder term makes the
    value exactly 1 on the flat side (as scikit-fuzzy and fuzzylite do).
    Other kinds keep their parameters in the first columns."""
    a, b, c, d = (params[..., k] for k in range(4))
    up, down = b - a, d - c
    with np.errstate(divide="ignore"):
        coef = np.stack(
            [a, np.where(up > 0, 1.0 / up, _STEEP), (up <= 0) * 1.0,
             d, np.where(down > 0, 1.0 / down, _STEEP), (down <= 0) * 1.0],
            axis=-1,
        )  # fmt: skip
    trap = np.array([k == "trapezoid" for k in kinds])
    other = np.concatenate([params, np.zeros((*params.shape[:-1], 2))], -1)
    return np.where(trap[:, None], coef, other)


def _membership(kinds: tuple[str, ...], x: np.ndarray, coef: np.ndarray) -> np.ndarray:
    """(..., T) membership of every term at ``x`` (...,); ``coef`` (..., T, 6)."""
    if all(k == "trapezoid" for k in kinds):
        return _trapezoids(x[..., None], coef)
    cols = [
        _trapezoids(x, coef[..., t, :]) if k == "trapezoid" else mf.evaluate(k, x, coef[..., t, :])
        for t, k in enumerate(kinds)
    ]
    return np.stack(cols, axis=-1)


def _trapezoids(x, coef):
    a, k1, s1, d, k2, s2 = (coef[..., i] for i in range(6))
    rise = (x - a) * k1 + s1
    fall = (d - x) * k2 + s2
    mu = np.minimum(np.minimum(rise, fall), 1.0)
    return np.maximum(mu, 0.0, out=mu)


def _centroid_weights(n: int) -> np.ndarray:
    """(N, 2) weights on the unit grid u = linspace(0, 1, N) so that
    centroid_u = (mu @ w[:, 0]) / (mu @ w[:, 1]) is the exact centroid of the
    piecewise-linear interpolant of ``mu`` (scikit-fuzzy's integral). On a
    universe [lo, hi] the centroid is lo + (hi - lo) centroid_u."""
    u = np.linspace(0.0, 1.0, n)
    du = u[1] - u[0]
    w = np.zeros((n, 2))
    # Segment [u_i, u_i+1]: moment = du^2/3 (y_i+1 + y_i/2) + u_i du (y_i + y_i+1)/2.
    w[1:, 0] += du * du / 3 + u[:-1] * du / 2
    w[:-1, 0] += du * du / 6 + u[:-1] * du / 2
    w[:, 1] = du
    w[[0, -1], 1] = du / 2
    return w


@dataclass(frozen=True)
class SystemParams:
    """The tunable arrays of one sub-system, with a leading parameter shape."""

    inputs: tuple[np.ndarray, ...]  # per input (*p, T_i, 4)
    outputs: tuple[np.ndarray, ...]  # per output (*p, T_o, 4)
    consequents: tuple[np.ndarray, ...]  # per output (*p, R) term index, -1 = not set

    @classmethod
    def of(cls, s: System) -> SystemParams:
        cons = []
        for v in s.outputs:
            c = np.full(len(s.rules), -1, dtype=np.intp)
            for r, rule in enumerate(s.rules):
                for var, term in rule.consequents:
                    if var == v.name:
                        c[r] = v.term_index(term)
            cons.append(c)
        return cls(
            tuple(_term_params(v) for v in s.inputs),
            tuple(_term_params(v) for v in s.outputs),
            tuple(cons),
        )

    @property
    def pshape(self) -> tuple[int, ...]:
        return self.inputs[0].shape[:-2]


def _signature(s: System) -> tuple:
    """Systems with equal signatures can be stacked."""
    o = s.operators
    return (
        tuple(_kinds(v) for v in s.inputs),
        tuple(_kinds(v) for v in s.outputs),
        len(s.rules),
        s.resolution,
        (o.and_, o.or_, o.implication, o.aggregation),
        any(r.connective == "or" for r in s.rules),
    )


class Stack:
    """Sub-systems of one signature, evaluated together.

    Arrays are batch-major: ``(*batch, S, ...)`` with the system axis S right
    after the batch axes, so parameters ``(*pshape, S, ...)`` broadcast
    against the batch by plain numpy rules.
    """

    def __init__(self, systems: list[System], params: list[SystemParams]):
        s0 = systems[0]
        n_sys, n_in = len(systems), len(s0.inputs)
        self.names = tuple(s.name for s in systems)
        self.flat_inputs = [s.inputs[i].name for s in systems for i in range(n_in)]
        self.output_names = tuple(tuple(v.name for v in s.outputs) for s in systems)
        self.n_sys, self.n_in = n_sys, n_in
        in_kinds = tuple(_kinds(v) for v in s0.inputs)
        self.in_kinds = in_kinds
        o = s0.operators
        self.and_op, self.or_op, self.implication, self.aggregation = (
            o.and_, o.or_, o.implication, o.aggregation,
        )  # fmt: skip
        pax = len(params[0].pshape)  # where the system axis goes in parameter arrays
        self.lo = np.array([[v.universe[0] for v in s.inputs] for s in systems])  # (S, n_in)
        self.hi = np.array([[v.universe[1] for v in s.inputs] for s in systems])
        # One membership call for all inputs when they share their term kinds.
        self.uniform = len(set(in_kinds)) == 1
        coefs = [
            np.stack([_coefficients(in_kinds[i], p.inputs[i]) for p in params], axis=pax)
            for i in range(n_in)
        ]  # per input (*p, S, T_i, 6)
        self.in_coef = np.stack(coefs, axis=-3) if self.uniform else coefs
        # Antecedents as indices into the flattened (S, n_in, T) memberships; a
        # "don't care" points at an identity column appended at the end.
        sizes = [len(k) for k in in_kinds]
        per_sys = sum(sizes)
        offsets = np.concatenate([[0], np.cumsum(sizes)[:-1]])
        identity = n_sys * per_sys
        gather = np.full((n_sys, n_in, len(s0.rules)), identity, dtype=np.intp)
        for k, s in enumerate(systems):
            names = [v.name for v in s.inputs]
            for r, rule in enumerate(s.rules):
                for var, term in rule.antecedents:
                    i = names.index(var)
                    gather[k, i, r] = k * per_sys + offsets[i] + s.inputs[i].term_index(term)
        self.gather = gather.ravel()
        self.dont_care = bool((gather == identity).any())
        self.n_rules = len(s0.rules)
        self.is_or = np.array([[r.connective == "or" for r in s.rules] for s in systems])
        self.any_or = bool(self.is_or.any())
        self.weight = np.array([[r.weight for r in s.rules] for s in systems])
        self.weighted = bool((self.weight != 1.0).any())
        self.w_centroid = _centroid_weights(s0.resolution).astype(_GRID)
        unit = np.linspace(0.0, 1.0, s0.resolution)
        self.outputs = []
        for j, v0 in enumerate(s0.outputs):
            kinds = _kinds(v0)
            curves = []
            for s, p in zip(systems, params, strict=True):
                lo, hi = s.outputs[j].universe
                coef = _coefficients(kinds, p.outputs[j])[..., None, :, :]
                curves.append(np.swapaxes(_membership(kinds, lo + (hi - lo) * unit, coef), -1, -2))
            cons = np.stack([p.consequents[j] for p in params], axis=pax)  # (*p, S, R)
            self.outputs.append(
                (
                    np.stack(curves, axis=pax).astype(_GRID),  # (*p, S, T, N) on the unit grid
                    cons,
                    (cons[..., None, :] == np.arange(len(kinds))[:, None]) * 1.0,  # (*p, S, T, R)
                    np.array([s.outputs[j].universe[0] for s in systems]),
                    np.array([np.subtract(*s.outputs[j].universe[::-1]) for s in systems]),
                    np.array([float(s.outputs[j].default) for s in systems]),
                )
            )

    def take(self, lanes: np.ndarray) -> Stack:
        """This stack with per-lane parameters gathered at ``lanes`` (M,): lane k of the
        result is lane ``lanes[k]`` of this one. Only for a 1-D parameter shape."""
        out = copy.copy(self)
        coefs = self.in_coef if self.uniform else None
        out.in_coef = coefs[lanes] if coefs is not None else [c[lanes] for c in self.in_coef]
        out.outputs = [
            (c[lanes], k[lanes], o[lanes], lo, span, d) for c, k, o, lo, span, d in self.outputs
        ]
        return out

    def bind(self, columns: dict[str, int]) -> Stack:
        """Fix where this stack reads and writes in a workspace array."""
        self.in_cols = np.array([columns[n] for n in self.flat_inputs], dtype=np.intp)
        self.out_cols = [
            np.array([columns[names[j]] for names in self.output_names], dtype=np.intp)
            for j in range(len(self.outputs))
        ]
        return self

    def run(self, ws: np.ndarray) -> None:
        """Read the inputs from workspace ``ws`` (*b, n_vars), write the outputs into it."""
        batch = ws.shape[:-1]
        x = np.take(ws, self.in_cols, axis=-1).reshape(*batch, self.n_sys, self.n_in)
        x = np.minimum(np.maximum(x, self.lo), self.hi)
        if self.uniform:
            mu = _membership(self.in_kinds[0], x, self.in_coef)  # (*b, S, n_in, T)
        else:
            mu = np.concatenate(
                [
                    _membership(k, x[..., i], c)
                    for i, (k, c) in enumerate(zip(self.in_kinds, self.in_coef, strict=True))
                ],
                axis=-1,
            )
        mu = mu.reshape(*batch, -1)
        strength = self._combine(mu, 1.0, self.and_op, _and)
        if self.any_or:
            strength = np.where(self.is_or, self._combine(mu, 0.0, self.or_op, _or), strength)
        if self.weighted:
            strength = strength * self.weight
        for j, (curves, cons, onehot, lo, span, default) in enumerate(self.outputs):
            agg = self._aggregate(strength, curves, cons, onehot)  # (*b, S, N)
            # Row-wise sums, not a matmul: BLAS may block rows differently with the batch
            # size, and a lane's result must not depend on which other lanes it rides with.
            num = (agg * self.w_centroid[:, 0]).sum(-1)
            den = (agg * self.w_centroid[:, 1]).sum(-1)
            # den > 0: any rule fired with any strength (as scikit-fuzzy and fuzzylite);
            # where none did, num = den = 0 and the default applies.
            crisp = lo + span * (num / np.maximum(den, _TINY))
            ws[..., self.out_cols[j]] = np.where(den > 0.0, crisp, default)

    def _combine(self, mu, identity, op, combine):
        """Rule strengths (*b, S, R): combine each rule's antecedent memberships."""
        if self.dont_care:
            mu = np.concatenate([mu, np.full((*mu.shape[:-1], 1), identity)], axis=-1)
        g = np.take(mu, self.gather, axis=-1).reshape(
            *mu.shape[:-1], self.n_sys, self.n_in, self.n_rules
        )
        w = g[..., 0, :]
        for i in range(1, self.n_in):
            w = combine(op, w, g[..., i, :])
        return w

    def _aggregate(self, strength, curves, cons, onehot):
        """The aggregated output set (*b, S, N) on the unit grid."""
        if self.aggregation == "max":
            # max over rules commutes with min/product implication: one activation
            # per output term, then one implied curve per term (exact).
            alpha = (strength[..., None, :] * onehot).max(axis=-1).astype(_GRID)  # (*b, S, T)
            agg = None
            for t in range(curves.shape[-2]):
                c = _implies(self.implication, alpha[..., t, None], curves[..., t, :])
                agg = c if agg is None else np.maximum(agg, c, out=c)
            return agg
        keep = None  # probsum over rules: 1 - prod_r (1 - curve_r)
        for r in range(self.n_rules):
            t = cons[..., r]
            curve = np.take_along_axis(curves, np.maximum(t, 0)[..., None, None], -2)[..., 0, :]
            c = _implies(self.implication, strength[..., r, None], curve) * (t >= 0)[..., None]
            keep = 1.0 - c if keep is None else keep * (1.0 - c)
        return 1.0 - keep


def _and(op, a, b):
    return np.minimum(a, b) if op == "min" else a * b


def _or(op, a, b):
    return np.maximum(a, b) if op == "max" else a + b - a * b


def _implies(op, strength, curve):
    return np.minimum(strength, curve) if op == "min" else strength * curve


class FIS:
    """A compiled FIS tree. ``evaluate`` takes and returns ``{name: array}``."""

    def __init__(self, model: FisModel, params: tuple[SystemParams, ...] | None = None):
        self.model = model
        self.params = params or tuple(SystemParams.of(s) for s in model.systems)
        self._plan = self._stacks(range(len(model.systems)), by_level=True)
        names = [*self.input_names, *(v.name for s in model.systems for v in s.outputs)]
        self._columns = {n: i for i, n in enumerate(names)}
        for stack in self._plan:
            stack.bind(self._columns)
        self._single: dict[str, Stack] = {}

    def _stacks(self, members, by_level: bool) -> list[Stack]:
        """Group systems into stacks: per tree level, by signature, in order."""
        systems = self.model.systems
        level = _levels(self.model) if by_level else [0] * len(systems)
        groups: dict[tuple, list[int]] = {}
        for k in members:
            groups.setdefault((level[k], _signature(systems[k])), []).append(k)
        ordered = sorted(groups.items(), key=lambda kv: (kv[0][0], kv[1][0]))
        return [Stack([systems[k] for k in ks], [self.params[k] for k in ks]) for _, ks in ordered]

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
        return tuple(s.flat_inputs), s.output_names[0]

    def take_lanes(self, lanes: np.ndarray) -> FIS:
        """For a FIS with parameter shape (L,): the FIS whose lane k is lane ``lanes[k]``."""
        if len(self.params[0].pshape) != 1:
            raise ValueError("take_lanes needs parameters of shape (L,)")
        out = copy.copy(self)
        out._plan = [stack.take(lanes) for stack in self._plan]
        out._single = {}
        return out

    def _system(self, name: str) -> Stack:
        if name not in self._single:
            names = [s.name for s in self.model.systems]
            if name not in names:
                raise KeyError(f"unknown system {name!r}; expected one of {sorted(names)}")
            stack = self._stacks([names.index(name)], by_level=False)[0]
            io = [*stack.flat_inputs, *stack.output_names[0]]
            self._single[name] = stack.bind({n: i for i, n in enumerate(io)})
        return self._single[name]

    def evaluate(
        self, inputs: dict[str, np.ndarray], system: str | None = None
    ) -> dict[str, np.ndarray]:
        """Evaluate the whole tree (or one sub-system) on a batch.

        ``inputs`` maps every input name to an array (or scalar); all broadcast
        to one batch shape. Returns ``{output name: array of the batch shape}``.
        """
        in_names, out_names = self.system_io(system)
        missing = [n for n in in_names if n not in inputs]
        if missing:
            raise KeyError(f"missing inputs {missing}; expected {list(in_names)}")
        if system is None:
            plan, columns = self._plan, self._columns
        else:
            plan = [self._system(system)]
            columns = {n: i for i, n in enumerate([*in_names, *out_names])}
        values = [inputs[n] for n in in_names]
        batch = np.broadcast_shapes(*(np.shape(v) for v in values))
        ws = np.empty((*batch, len(columns)))
        for i, v in enumerate(values):
            ws[..., i] = v  # broadcasts, and converts to float
        if self.params[0].pshape == () and len(batch) == 1 and batch[0] > _CHUNK:
            for i in range(0, batch[0], _CHUNK):  # cache-sized blocks
                self._run(plan, ws[i : i + _CHUNK])
        else:
            self._run(plan, ws)
        return {n: ws[..., columns[n]] for n in out_names}

    @staticmethod
    def _run(plan: list[Stack], ws: np.ndarray) -> None:
        for stack in plan:
            stack.run(ws)

    # --- parameters as vectors (the GA's view) -------------------------------------

    def parameter_layout(
        self,
    ) -> tuple[list[tuple[str, str, str, int]], list[tuple[str, str, int, int]]]:
        """Where each gene goes (see docs/fis-format.md): real genes are
        (system, variable, term, n_params) in file order; integer genes are
        (system, output, rule index, n_terms of that output)."""
        reals, ints = [], []
        for s in self.model.systems:
            for v in s.inputs + s.outputs:
                for t in v.terms:
                    reals.append((s.name, v.name, t.name, mf.N_PARAMS[t.kind]))
            for v in s.outputs:
                for r, rule in enumerate(s.rules):
                    if any(var == v.name for var, _ in rule.consequents):
                        ints.append((s.name, v.name, r, len(v.terms)))
        return reals, ints

    def parameter_vectors(self) -> tuple[np.ndarray, np.ndarray]:
        """This FIS as (real genes, integer genes)."""
        reals: list[float] = []
        ints: list[int] = []
        for s in self.model.systems:
            for v in s.inputs + s.outputs:
                for t in v.terms:
                    reals.extend(t.params)
            for v in s.outputs:
                for rule in s.rules:
                    ints.extend(
                        v.term_index(term) for var, term in rule.consequents if var == v.name
                    )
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

        def take(v: Variable) -> np.ndarray:
            nonlocal ri
            cols = []
            for t in v.terms:
                n = mf.N_PARAMS[t.kind]
                p = reals[..., ri : ri + n]
                ri += n
                if t.kind == "triangle":
                    p = p[..., [0, 1, 1, 2]]
                cols.append(np.concatenate([p, np.zeros((*pshape, 4 - p.shape[-1]))], -1))
            return np.stack(cols, axis=-2)

        params = []
        for s in self.model.systems:
            inputs = tuple(take(v) for v in s.inputs)
            outputs = tuple(take(v) for v in s.outputs)
            cons = []
            for v in s.outputs:
                sets = [
                    r
                    for r, rule in enumerate(s.rules)
                    if any(x == v.name for x, _ in rule.consequents)
                ]
                c = np.full((*pshape, len(s.rules)), -1, dtype=np.intp)
                c[..., sets] = ints[..., ii : ii + len(sets)]
                ii += len(sets)
                cons.append(c)
            params.append(SystemParams(inputs, outputs, tuple(cons)))
        if ri != reals.shape[-1] or ii != ints.shape[-1]:
            raise ValueError(
                f"parameter vectors have {reals.shape[-1]} real and {ints.shape[-1]} integer "
                f"genes; this FIS takes {ri} and {ii}"
            )
        return FIS(self.model, tuple(params))


def _levels(model: FisModel) -> list[int]:
    """Depth of each system in the tree (0 = reads only tree inputs)."""
    producer = {v.name: k for k, s in enumerate(model.systems) for v in s.outputs}
    level = [0] * len(model.systems)
    for k in topological_order(model):
        deps = [producer[v.name] for v in model.systems[k].inputs if v.name in producer]
        level[k] = 1 + max((level[d] for d in deps), default=-1)
    return level
