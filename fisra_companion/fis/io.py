"""Reading, validating and writing ``fisra-fis/1`` files (schema: docs/fis-format.md).

Every error is a ``FileFormatError`` naming the file and the key path.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import yaml

from fisra_companion.fis import mf
from fisra_companion.fis.model import (
    AGGREGATION_OPS,
    AND_OPS,
    DEFUZZ_METHODS,
    IMPLICATION_OPS,
    OR_OPS,
    FisModel,
    Operators,
    Rule,
    System,
    Term,
    TreeInput,
    Variable,
)
from fisra_companion.formats.schema import FileFormatError, Node, load_yaml

FORMAT = "fisra-fis/1"

_TOP = {"format", "name", "description", "provenance", "inputs", "outputs", "systems",
        "operators", "defuzzification", "inputs_outside_universe"}  # fmt: skip
_SYSTEM = {"name", "description", "inputs", "outputs", "rules", "operators", "defuzzification"}
_VARIABLE = {"name", "universe", "unit", "terms", "default"}
_TERM = {"name", "type", "params"}
_RULE = {"if", "then", "connective", "weight"}
_OPS = {"and", "or", "implication", "aggregation"}
_DEFUZZ = {"method", "resolution"}


def _operators(node: Node, base: Operators) -> Operators:
    if node.value is None:
        return base
    node.mapping(_OPS)
    return Operators(
        and_=node.get("and", base.and_).string(list(AND_OPS)),
        or_=node.get("or", base.or_).string(list(OR_OPS)),
        implication=node.get("implication", base.implication).string(list(IMPLICATION_OPS)),
        aggregation=node.get("aggregation", base.aggregation).string(list(AGGREGATION_OPS)),
    )


def _resolution(node: Node, base: int) -> int:
    if node.value is None:
        return base
    node.mapping(_DEFUZZ)
    node.get("method", "centroid").string(list(DEFUZZ_METHODS))
    return node.get("resolution", base).integer(minimum=3)


def _term(node: Node) -> Term:
    node.mapping(_TERM)
    kind = node["type"].string(list(mf.N_PARAMS))
    params = node["params"].numbers(mf.N_PARAMS[kind])
    if kind in ("trapezoid", "triangle") and any(b < a for a, b in itertools.pairwise(params)):
        raise node["params"].error(f"expected non-decreasing breakpoints, got {params}")
    if kind == "gaussian" and params[1] <= 0:
        raise node["params"].error(f"expected sigma > 0, got {params[1]}")
    if kind == "bell" and params[0] == 0:
        raise node["params"].error("expected a non-zero bell width")
    return Term(node["name"].string(), kind, tuple(params))


def _variable(node: Node, is_output: bool) -> Variable:
    node.mapping(_VARIABLE)
    lo, hi = node["universe"].numbers(2)
    if not hi > lo:
        raise node["universe"].error(f"expected [min, max] with max > min, got [{lo}, {hi}]")
    term_nodes = node["terms"].list()
    if not term_nodes:
        raise node["terms"].error("missing term: expected at least one term")
    terms = tuple(_term(t) for t in term_nodes)
    _unique([t.name for t in terms], term_nodes, "name", "term")
    default = None
    if is_output:
        default = node.get("default", (lo + hi) / 2).number()
    elif node.has("default"):
        raise node["default"].error("only outputs take a default")
    return Variable(
        node["name"].string(), (lo, hi), terms, node.get("unit", "").value or "", default
    )


def _unique(names: list[str], nodes: list[Node], key: str, what: str) -> None:
    seen: set[str] = set()
    for name, n in zip(names, nodes, strict=True):
        if name in seen:
            raise n[key].error(f"duplicate {what} name {name!r}")
        seen.add(name)


def _clause(node: Node, variables: dict[str, Variable], role: str) -> tuple[tuple[str, str], ...]:
    out = []
    for var_name, term_node in node.items():
        if var_name not in variables:
            raise term_node.error(f"unknown {role} variable; expected one of {sorted(variables)}")
        term = term_node.string()
        names = [t.name for t in variables[var_name].terms]
        if term not in names:
            raise term_node.error(f"unknown term {term!r}; expected one of {names}")
        out.append((var_name, term))
    if not out:
        raise node.error(f"expected at least one {role} clause")
    return tuple(out)


def _system(node: Node, ops: Operators, resolution: int) -> System:
    node.mapping(_SYSTEM)
    in_nodes, out_nodes = node["inputs"].list(), node["outputs"].list()
    inputs = tuple(_variable(n, False) for n in in_nodes)
    outputs = tuple(_variable(n, True) for n in out_nodes)
    _unique([v.name for v in inputs + outputs], in_nodes + out_nodes, "name", "variable")
    in_vars = {v.name: v for v in inputs}
    out_vars = {v.name: v for v in outputs}
    rules = []
    for r in node["rules"].list():
        r.mapping(_RULE)
        rules.append(
            Rule(
                antecedents=_clause(r["if"], in_vars, "input"),
                consequents=_clause(r["then"], out_vars, "output"),
                connective=r.get("connective", "and").string(["and", "or"]),
                weight=r.get("weight", 1.0).number(minimum=0.0),
            )
        )
    if not rules:
        raise node["rules"].error("expected at least one rule")
    return System(
        name=node["name"].string(),
        inputs=inputs,
        outputs=outputs,
        rules=tuple(rules),
        operators=_operators(node.get("operators", None), ops),
        resolution=_resolution(node.get("defuzzification", None), resolution),
        description=node.get("description", "").value or "",
    )


def parse_fis(root: Node) -> FisModel:
    root.mapping(_TOP)
    fmt = root["format"]
    if fmt.value != FORMAT:
        raise fmt.error(f"expected {FORMAT!r}, got {fmt.value!r}")
    clamp = root.get("inputs_outside_universe", "clamp")
    clamp.string(["clamp"])
    ops = _operators(root.get("operators", None), Operators())
    resolution = _resolution(root.get("defuzzification", None), 201)
    input_nodes = root["inputs"].list()
    inputs = []
    for n in input_nodes:
        n.mapping({"name", "unit", "description"})
        inputs.append(
            TreeInput(
                n["name"].string(),
                n.get("unit", "").value or "",
                n.get("description", "").value or "",
            )
        )
    _unique([i.name for i in inputs], input_nodes, "name", "tree input")
    system_nodes = root["systems"].list()
    if not system_nodes:
        raise root["systems"].error("expected at least one system")
    systems = tuple(_system(n, ops, resolution) for n in system_nodes)
    _unique([s.name for s in systems], system_nodes, "name", "system")
    provenance = root.get("provenance", {}).mapping().value
    model = FisModel(
        name=root["name"].string(),
        inputs=tuple(inputs),
        outputs=tuple(o.string() for o in root["outputs"].list()),
        systems=systems,
        provenance=dict(provenance),
        description=root.get("description", "").value or "",
    )
    _check_tree(model, root, system_nodes)
    return model


def _check_tree(model: FisModel, root: Node, system_nodes: list[Node]) -> None:
    """Wiring: no dangling input, no output produced twice, no cycle."""
    producer: dict[str, int] = {}
    for k, (s, n) in enumerate(zip(model.systems, system_nodes, strict=True)):
        for j, v in enumerate(s.outputs):
            if v.name in producer or v.name in {i.name for i in model.inputs}:
                raise (
                    n["outputs"]
                    .list()[j]["name"]
                    .error(f"output {v.name!r} is already a tree input or another system's output")
                )
            producer[v.name] = k
    tree_inputs = {i.name for i in model.inputs}
    for s, n in zip(model.systems, system_nodes, strict=True):
        for j, v in enumerate(s.inputs):
            if v.name not in tree_inputs and v.name not in producer:
                raise (
                    n["inputs"]
                    .list()[j]["name"]
                    .error(f"dangling input {v.name!r}: not a tree input nor any system's output")
                )
    for j, name in enumerate(model.outputs):
        if name not in producer:
            raise root["outputs"].list()[j].error(f"tree output {name!r} is produced by no system")
    try:
        topological_order(model)
    except ValueError as exc:
        raise root["systems"].error(str(exc)) from None


def topological_order(model: FisModel) -> list[int]:
    """System indices so that every system comes after those feeding it."""
    producer = {v.name: k for k, s in enumerate(model.systems) for v in s.outputs}
    deps = [{producer[v.name] for v in s.inputs if v.name in producer} for s in model.systems]
    order: list[int] = []
    state = [0] * len(deps)  # 0 new, 1 on the stack, 2 done

    def visit(k: int, chain: list[str]) -> None:
        if state[k] == 2:
            return
        if state[k] == 1:
            cycle = " -> ".join(
                [*chain[chain.index(model.systems[k].name) :], model.systems[k].name]
            )
            raise ValueError(f"tree cycle: {cycle}")
        state[k] = 1
        for d in sorted(deps[k]):
            visit(d, [*chain, model.systems[k].name])
        state[k] = 2
        order.append(k)

    for k in range(len(deps)):
        visit(k, [])
    return order


def validated(model: FisModel, source: str) -> FisModel:
    """Run a model built in code (an import) through the file validation."""
    return parse_fis(Node(model_to_dict(model), source))


def load_model(path: str | Path) -> FisModel:
    return parse_fis(load_yaml(path))


# --- writing -------------------------------------------------------------------------


def _num(x: float) -> float | int:
    return int(x) if float(x).is_integer() and abs(x) < 1e15 else float(x)


def _var_dict(v: Variable, is_output: bool) -> dict:
    d: dict = {"name": v.name, "universe": [_num(v.universe[0]), _num(v.universe[1])]}
    if v.unit:
        d["unit"] = v.unit
    if is_output:
        d["default"] = _num(v.default if v.default is not None else sum(v.universe) / 2)
    d["terms"] = [
        {"name": t.name, "type": t.kind, "params": [_num(p) for p in t.params]} for t in v.terms
    ]
    return d


def model_to_dict(model: FisModel) -> dict:
    systems = []
    for s in model.systems:
        rules = []
        for r in s.rules:
            rd: dict = {"if": dict(r.antecedents), "then": dict(r.consequents)}
            if r.connective != "and":
                rd["connective"] = r.connective
            if r.weight != 1.0:
                rd["weight"] = _num(r.weight)
            rules.append(rd)
        o = s.operators
        sd: dict = {"name": s.name}
        if s.description:
            sd["description"] = s.description
        sd.update(
            inputs=[_var_dict(v, False) for v in s.inputs],
            outputs=[_var_dict(v, True) for v in s.outputs],
            operators={
                "and": o.and_,
                "or": o.or_,
                "implication": o.implication,
                "aggregation": o.aggregation,
            },
            defuzzification={"method": "centroid", "resolution": s.resolution},
            rules=rules,
        )
        systems.append(sd)
    out: dict = {"format": FORMAT, "name": model.name}
    if model.description:
        out["description"] = model.description
    out["provenance"] = model.provenance
    out["inputs_outside_universe"] = "clamp"
    out["inputs"] = [
        {k: v for k, v in (("name", i.name), ("unit", i.unit), ("description", i.description)) if v}
        for i in model.inputs
    ]
    out["outputs"] = list(model.outputs)
    out["systems"] = systems
    return out


class _Dumper(yaml.SafeDumper):
    pass


def _flow_list(dumper, data):
    flow = all(isinstance(x, int | float | str) for x in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)


def _flow_small_dict(dumper, data):
    flow = len(data) <= 4 and all(isinstance(v, int | float | str) for v in data.values())
    return dumper.represent_mapping("tag:yaml.org,2002:map", data.items(), flow_style=flow)


_Dumper.add_representer(list, _flow_list)
_Dumper.add_representer(dict, _flow_small_dict)


def dump_model(model: FisModel) -> str:
    return yaml.dump(
        model_to_dict(model), Dumper=_Dumper, sort_keys=False, width=120, allow_unicode=True
    )


def save_model(model: FisModel, path: str | Path) -> None:
    Path(path).write_text(dump_model(model), encoding="utf-8")


__all__ = ["FORMAT", "FileFormatError", "dump_model", "load_model", "parse_fis", "save_model"]
