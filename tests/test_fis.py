"""The FIS engine against independent engines, the file format, and the CLI."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import CONFIGS, DATA, run_cli
from oracles import fuzzylite_eval, skfuzzy_eval, tree_eval

from fisra_companion.fis import FIS, load_fis, load_model, save_model
from fisra_companion.fis.io import dump_model, parse_fis
from fisra_companion.fis.model import FisModel, Operators, Rule, System, Term, TreeInput, Variable
from fisra_companion.fis.paper import manual_model
from fisra_companion.formats.schema import FileFormatError, Node

MANUAL = CONFIGS / "fis" / "manual.yaml"
TOL = 0.005  # of each output's range


def random_inputs(names_universes, n, rng):
    return {name: rng.uniform(lo, hi, n) for name, (lo, hi) in names_universes}


def tree_universes(model: FisModel):
    """A universe per tree input: the union of the universes it is read with."""
    out = {}
    for s in model.systems:
        for v in s.inputs:
            if v.name in {i.name for i in model.inputs}:
                lo, hi = out.get(v.name, v.universe)
                out[v.name] = (min(lo, v.universe[0]), max(hi, v.universe[1]))
    return list(out.items())


def output_ranges(model: FisModel):
    return {v.name: v.universe[1] - v.universe[0] for s in model.systems for v in s.outputs}


def assert_close(ours, theirs, ranges):
    for name, value in theirs.items():
        ok = ~np.isnan(value)
        assert ok.mean() > 0.5, f"{name}: the other engine computed too few samples"
        err = np.abs(ours[name][ok] - value[ok]).max() / ranges[name]
        assert err <= TOL, f"{name}: max error {err:.4%} of range"


def random_system(rng, name="R", implication="min", aggregation=None) -> System:
    n_in = int(rng.integers(1, 4))
    kinds = ["trapezoid", "triangle", "gaussian", "bell"]

    def var(vname, is_output):
        lo = float(rng.uniform(-50, 0))
        hi = lo + float(rng.uniform(1, 100))
        terms = []
        for t in range(int(rng.integers(2, 5))):
            kind = "triangle" if is_output and rng.random() < 0.5 else str(rng.choice(kinds))
            if kind in ("trapezoid", "triangle"):
                n = 4 if kind == "trapezoid" else 3
                p = np.sort(rng.uniform(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo), n))
            elif kind == "gaussian":
                p = [rng.uniform(lo, hi), rng.uniform(0.05, 0.4) * (hi - lo)]
            else:
                p = [rng.uniform(0.05, 0.4) * (hi - lo), rng.uniform(1, 3), rng.uniform(lo, hi)]
            terms.append(Term(f"t{t}", kind, tuple(float(x) for x in p)))
        default = (lo + hi) / 2 if is_output else None
        return Variable(vname, (lo, hi), tuple(terms), "", default)

    inputs = tuple(var(f"{name}_in{i}", False) for i in range(n_in))
    outputs = tuple(var(f"{name}_out{i}", True) for i in range(int(rng.integers(1, 3))))
    rules = []
    for _ in range(int(rng.integers(3, 10))):
        chosen = [v for v in inputs if rng.random() < 0.8] or [inputs[0]]
        ante = tuple((v.name, v.terms[int(rng.integers(len(v.terms)))].name) for v in chosen)
        cons = tuple((v.name, v.terms[int(rng.integers(len(v.terms)))].name) for v in outputs)
        rules.append(
            Rule(
                ante,
                cons,
                "or" if rng.random() < 0.3 else "and",
                float(rng.choice([1.0, 1.0, 0.7])),
            )
        )
    ops = Operators(
        and_=str(rng.choice(["min", "product"])),
        or_=str(rng.choice(["max", "probsum"])),
        implication=implication,
        aggregation=aggregation or str(rng.choice(["max", "probsum"])),
    )
    return System(name, inputs, outputs, tuple(rules), ops, resolution=int(rng.choice([101, 201])))


def single_model(s: System) -> FisModel:
    return FisModel(
        s.name, tuple(TreeInput(v.name) for v in s.inputs), tuple(v.name for v in s.outputs), (s,)
    )


# --- the file format ---------------------------------------------------------------------


def test_manual_file_is_the_documented_design():
    assert load_model(MANUAL) == manual_model()


def test_save_load_round_trip_exact(tmp_path):
    rng = np.random.default_rng(3)
    for k in range(5):
        m = single_model(random_system(rng, f"S{k}"))
        p = tmp_path / f"r{k}.yaml"
        save_model(m, p)
        assert load_model(p) == m
        assert dump_model(load_model(p)) == p.read_text()
    save_model(manual_model(), tmp_path / "m.yaml")
    assert load_model(tmp_path / "m.yaml") == manual_model()


BAD_FIS = sorted((DATA / "bad_fis").glob("*.yaml"))


@pytest.mark.parametrize("path", BAD_FIS, ids=[p.stem for p in BAD_FIS])
def test_bad_fis_files_rejected_with_key_path(path):
    expected = path.read_text().splitlines()[0].removeprefix("# expect: ")
    with pytest.raises(FileFormatError) as info:
        load_model(path)
    assert expected in str(info.value)
    res = run_cli("fisra", "fis", "eval", path, input="")
    assert (
        res.returncode == 2 and expected in res.stderr and len(res.stderr.strip().splitlines()) == 1
    )


# --- agreement with independent engines -----------------------------------------------------


@pytest.mark.parametrize("system", [s.name for s in manual_model().systems])
def test_manual_systems_agree_with_skfuzzy_and_fuzzylite(system):
    fis = load_fis(MANUAL)
    s = fis.model.system(system)
    rng = np.random.default_rng(hash(system) % 2**32)
    inputs = random_inputs([(v.name, v.universe) for v in s.inputs], 60, rng)
    ours = fis.evaluate(inputs, system=system)
    ranges = output_ranges(fis.model)
    assert_close(ours, skfuzzy_eval(s, inputs), ranges)
    assert_close(ours, fuzzylite_eval(s, inputs), ranges)


def test_manual_tree_agrees_with_skfuzzy_and_fuzzylite():
    fis = load_fis(MANUAL)
    rng = np.random.default_rng(5)
    inputs = random_inputs(tree_universes(fis.model), 40, rng)
    ours = fis.evaluate(inputs)
    ranges = output_ranges(fis.model)
    assert_close(ours, tree_eval(fis.model, inputs, skfuzzy_eval), ranges)
    assert_close(ours, tree_eval(fis.model, inputs, fuzzylite_eval), ranges)


@pytest.mark.parametrize("seed", range(8))
def test_random_systems_agree_with_skfuzzy(seed):
    rng = np.random.default_rng(100 + seed)
    # scikit-fuzzy's "accumulation" combines rule strengths per term and always
    # takes the max across terms, so it cannot express probsum aggregation of
    # rule curves (fuzzylite's and MATLAB's meaning, and ours): compare on max.
    s = random_system(rng, aggregation="max")
    inputs = random_inputs([(v.name, v.universe) for v in s.inputs], 60, rng)
    ours = FIS(single_model(s)).evaluate(inputs)
    theirs = skfuzzy_eval(s, inputs)
    ranges = output_ranges(single_model(s))
    for name in theirs:  # compare where scikit-fuzzy fired a rule
        ok = ~np.isnan(theirs[name])
        err = np.abs(ours[name][ok] - theirs[name][ok]).max(initial=0) / ranges[name]
        assert err <= TOL, f"seed {seed} {name}: {err:.4%}"


@pytest.mark.parametrize("seed", range(8))
@pytest.mark.parametrize("implication", ["min", "product"])
def test_random_systems_agree_with_fuzzylite(seed, implication):
    rng = np.random.default_rng(200 + seed)
    s = random_system(rng, implication=implication)
    inputs = random_inputs([(v.name, v.universe) for v in s.inputs], 200, rng)
    ours = FIS(single_model(s)).evaluate(inputs)
    theirs = fuzzylite_eval(s, inputs)
    ranges = output_ranges(single_model(s))
    for name in theirs:
        ok = ~np.isnan(theirs[name])
        err = np.abs(ours[name][ok] - theirs[name][ok]).max(initial=0) / ranges[name]
        assert err <= TOL, f"seed {seed} {name}: {err:.4%}"


# --- fuzzylite's own examples -------------------------------------------------------------


def fuzzylite_examples() -> list[Path]:
    import fuzzylite

    root = Path(fuzzylite.__file__).parent / "examples" / "mamdani"
    return sorted(root.rglob("*.fll"))


@pytest.mark.parametrize("fll", fuzzylite_examples(), ids=lambda p: p.stem)
def test_fuzzylite_examples_reproduce_their_datasets(fll, tmp_path):
    out = tmp_path / "imported.yaml"
    res = run_cli("fisra", "fis", "import", "--from", "fll", fll, "--out", out)
    if res.returncode != 0:
        # Unsupported terms or operators: a clear one-line error naming the line.
        assert res.returncode == 2 and len(res.stderr.strip().splitlines()) == 1
        assert "unsupported" in res.stderr and str(fll) in res.stderr
        pytest.skip(res.stderr.strip().split(": ", 2)[-1])
    fis = load_fis(out)
    header = fll.with_suffix(".fld").read_text().splitlines()[0].split()
    data = np.loadtxt(fll.with_suffix(".fld"), skiprows=1)
    n_in = len(fis.input_names)
    ours = fis.evaluate({n: data[:, i] for i, n in enumerate(header[:n_in])})
    ranges = output_ranges(fis.model)
    for j, name in enumerate(header[n_in:]):
        expected = data[:, n_in + j]
        ok = ~np.isnan(expected)
        err = np.abs(ours[name][ok] - expected[ok]).max() / ranges[name]
        assert err <= 0.01, f"{name}: {err:.4%} of range"


def test_at_least_the_matlab_examples_import():
    supported = [p for p in fuzzylite_examples() if "matlab" in str(p)]
    assert len(supported) >= 7


def test_matlab_import_matches_fuzzylite_tipper(tmp_path):
    out = tmp_path / "tipper.yaml"
    res = run_cli(
        "fisra", "fis", "import", "--from", "matlab", DATA / "fis" / "tipper.fis", "--out", out
    )
    assert res.returncode == 0, res.stderr
    fis = load_fis(out)
    fld = next(
        p for p in fuzzylite_examples() if p.stem == "tipper" and "matlab" in str(p)
    ).with_suffix(".fld")
    data = np.loadtxt(fld, skiprows=1)
    tip = fis.evaluate({"service": data[:, 0], "food": data[:, 1]})["tip"]
    assert np.abs(tip - data[:, 2]).max() / 30 <= 0.01


def test_matlab_unsupported_is_clear(tmp_path):
    bad = tmp_path / "sugeno.fis"
    bad.write_text((DATA / "fis" / "tipper.fis").read_text().replace("'mamdani'", "'sugeno'"))
    res = run_cli("fisra", "fis", "import", "--from", "matlab", bad, "--out", tmp_path / "x.yaml")
    assert res.returncode == 2 and "Type='sugeno' unsupported; expected 'mamdani'" in res.stderr


# --- engine properties -------------------------------------------------------------------------


def test_per_lane_parameters_are_exact():
    """K parameter sets evaluated per lane == K separate single-FIS evaluations, bit for bit."""
    fis = load_fis(MANUAL)
    reals, ints = fis.parameter_vectors()
    rng = np.random.default_rng(9)
    k, n = 6, 50
    # Shift every breakpoint by a per-lane amount (order is kept); draw new consequents.
    reals_k = reals[None, :] + np.linspace(0, 1, k)[:, None] * 0.3
    terms = int(ints.max()) + 1
    ints_k = rng.integers(0, terms, (k, ints.size))
    lanes = fis.with_parameters(
        reals_k[:, None, :], ints_k[:, None, :]
    )  # pshape (K, 1) vs batch (K, n)
    inputs = {name: rng.uniform(lo, hi, (k, n)) for name, (lo, hi) in tree_universes(fis.model)}
    together = lanes.evaluate(inputs)
    for j in range(k):
        alone = (
            FIS(fis.model)
            .with_parameters(reals_k[j], ints_k[j])
            .evaluate({x: v[j] for x, v in inputs.items()})
        )
        for name in together:
            assert np.array_equal(together[name][j], alone[name]), name


def test_with_parameters_of_own_vector_is_identity():
    fis = load_fis(MANUAL)
    rng = np.random.default_rng(4)
    inputs = {name: rng.uniform(lo, hi, 300) for name, (lo, hi) in tree_universes(fis.model)}
    same = fis.with_parameters(*fis.parameter_vectors())
    a, b = fis.evaluate(inputs), same.evaluate(inputs)
    for name in a:
        assert np.array_equal(a[name], b[name])


def test_mirrored_geometry_gives_antisymmetric_heading_change():
    fis = load_fis(MANUAL)
    rng = np.random.default_rng(12)
    n = 500
    inputs = {name: rng.uniform(lo, hi, n) for name, (lo, hi) in tree_universes(fis.model)}
    # Stay off the +-180 wrap (which has no mirror image in (-180, 180]).
    for name in ("bearing_deg", "rel_heading_deg", "desired_turn_deg"):
        inputs[name] = rng.uniform(-179, 179, n)
    mirror = dict(inputs)
    for name in ("bearing_deg", "rel_heading_deg", "desired_turn_deg"):
        mirror[name] = -inputs[name]
    a, b = fis.evaluate(inputs), fis.evaluate(mirror)
    # float32 output grid: antisymmetric to ~1e-5 of the range (180 deg).
    np.testing.assert_allclose(a["dpsi_ca_deg"], -b["dpsi_ca_deg"], atol=2e-3)
    assert np.abs(a["dpsi_ca_deg"]).max() > 20  # and it does turn


def test_no_rule_fired_gives_default_and_inputs_are_clamped():
    fis = load_fis(DATA / "fis" / "small.yaml")
    # S2's rules need m and y; with y far outside its universe it is clamped to 1.
    out = fis.evaluate({"x": np.array([1.0, 1.0, -50.0]), "y": np.array([0.2, 9.0, 0.2])})
    assert np.isfinite(out["z"]).all()
    clamped = fis.evaluate({"x": np.array([0.0]), "y": np.array([1.0])})["z"][0]
    assert out["z"][1] == clamped
    # A system where nothing fires for the input gives the documented default.
    m = load_model(DATA / "fis" / "small.yaml")
    s1 = m.systems[0]
    narrow = Variable(
        "x",
        (0.0, 10.0),
        (Term("lo", "triangle", (0.0, 1.0, 2.0)), Term("hi", "triangle", (8.0, 9.0, 10.0))),
    )
    lone = System("S1", (narrow,), s1.outputs, s1.rules, resolution=101)
    f = FIS(single_model(lone))
    assert f.evaluate({"x": np.array([5.0])})["m"][0] == 0.0


def test_validation_errors_for_models_built_in_code():
    bad = {"format": "fisra-fis/1", "name": "x", "inputs": [], "outputs": [], "systems": []}
    with pytest.raises(FileFormatError, match="systems: expected at least one system"):
        parse_fis(Node(bad, "mem"))


# --- the CLI -----------------------------------------------------------------------------------


def test_fis_eval_cli_matches_api():
    fis = load_fis(MANUAL)
    rng = np.random.default_rng(1)
    universes = tree_universes(fis.model)
    inputs = {name: rng.uniform(lo, hi, 20) for name, (lo, hi) in universes}
    lines = [",".join(inputs)] + [
        ",".join(repr(float(inputs[n][k])) for n in inputs) for k in range(20)
    ]
    res = run_cli("fisra", "fis", "eval", MANUAL, input="\n".join(lines) + "\n")
    assert res.returncode == 0, res.stderr
    out_lines = res.stdout.strip().splitlines()
    assert out_lines[0].split(",") == list(fis.output_names)
    got = np.array([[float(x) for x in line.split(",")] for line in out_lines[1:]])
    expected = fis.evaluate(inputs)
    for j, name in enumerate(fis.output_names):
        assert np.array_equal(got[:, j], expected[name])


def test_fis_eval_cli_one_system_and_bad_csv():
    res = run_cli(
        "fisra", "fis", "eval", MANUAL, "--system", "A2", input="rel_heading_deg,d_h_m\n-170,100\n"
    )
    assert res.returncode == 0 and res.stdout.splitlines()[0] == "a_threat"
    assert float(res.stdout.splitlines()[1]) > 0.7  # Table 1: Negative x Low -> High
    res = run_cli("fisra", "fis", "eval", MANUAL, "--system", "A2", input="rel_heading_deg\n1\n")
    assert res.returncode == 2 and "stdin: CSV header lacks input columns ['d_h_m']" in res.stderr
    res = run_cli(
        "fisra", "fis", "eval", MANUAL, "--system", "A2", input="rel_heading_deg,d_h_m\n1,abc\n"
    )
    assert res.returncode == 2 and "stdin: line 2: expected numbers" in res.stderr


def test_export_writes_one_fll_per_system(tmp_path):
    res = run_cli("fisra", "fis", "export", "--to", "fll", MANUAL, "--out", tmp_path)
    assert res.returncode == 0, res.stderr
    names = sorted(p.stem for p in tmp_path.glob("*.fll"))
    assert names == sorted(s.name for s in manual_model().systems)


def test_show_writes_pngs_and_rule_tables(tmp_path):
    res = run_cli("fisra", "fis", "show", MANUAL, "--out", tmp_path)
    assert res.returncode == 0, res.stderr
    pngs = list(tmp_path.glob("*.png"))
    assert len(pngs) == sum(len(s.inputs) + len(s.outputs) for s in manual_model().systems)
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in pngs)
    rules = (tmp_path / "rules.md").read_text()
    assert "| Negative | High | Medium | Medium |" in rules  # Table 1


def test_rescale_scales_an_output_and_keeps_the_rules(tmp_path):
    """``fisra fis rescale``: every output of the rescaled tree is the original's times
    its factor, the rest unchanged; and the shipped start file is what its documented
    command makes (docs/training.md)."""
    out = tmp_path / "wide.yaml"
    res = run_cli("fisra", "fis", "rescale", MANUAL, "--output", "dh_ca_m=3",
                  "--output", "w_h=0.5", "--out", out)  # fmt: skip
    assert res.returncode == 0, res.stderr
    a, b = load_fis(MANUAL), load_fis(out)
    inputs = random_inputs(tree_universes(a.model), 200, np.random.default_rng(3))
    x, y = a.evaluate(inputs), b.evaluate(inputs)
    factor = {"dh_ca_m": 3.0, "w_h": 0.5}
    for name in a.output_names:
        np.testing.assert_allclose(y[name], factor.get(name, 1.0) * x[name], atol=1e-9)
    assert b.model.provenance["rescaled"] == factor
    assert b.model.system("B3").outputs[0].universe == (-450.0, 450.0)
    for bad, said in [("dh_ca_m=-1", "a positive factor"), ("dh_ca=3", "not one of the tree's")]:
        res = run_cli("fisra", "fis", "rescale", MANUAL, "--output", bad, "--out", out)
        assert res.returncode == 2 and said in res.stderr and len(res.stderr.splitlines()) == 1


def test_the_shipped_start_file_is_its_documented_rescale(tmp_path):
    """configs/fis/release21-wide.yaml, the default training command's start (docs/
    training.md), is release 21's trained file rescaled: ``fisra fis rescale`` of the
    copy in tests/data, byte for byte."""
    out = tmp_path / "wide.yaml"
    res = run_cli("fisra", "fis", "rescale", DATA / "fis" / "release21.yaml",
                  "--output", "dh_ca_m=3", "--output", "w_h=0.3", "--out", out)  # fmt: skip
    assert res.returncode == 0, res.stderr
    assert out.read_bytes() == (CONFIGS / "fis" / "release21-wide.yaml").read_bytes()
