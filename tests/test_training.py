"""GA training: improvement, exact resume, Dask equals in-process, provenance."""

from __future__ import annotations

import pytest
import yaml
from conftest import CONFIGS, run_cli

TRAIN = sorted((CONFIGS / "scenarios" / "train").glob("*.yaml"))[:3]
VAL = sorted((CONFIGS / "scenarios" / "validation").glob("*.yaml"))[:2]


def without_provenance(path) -> dict:
    """A FIS file's content but its provenance (which names its own --out path)."""
    return {k: v for k, v in yaml.safe_load(path.read_text()).items() if k != "provenance"}


def train(tmp_path, name, *extra, generations=3):
    out = tmp_path / f"{name}.yaml"
    res = run_cli(
        "fisra", "train", "--scenarios", *TRAIN, "--validation", *VAL, "--out", out,
        "--seed", 7, "--generations", generations, "--population", 4, *extra,
    )  # fmt: skip
    assert res.returncode == 0, res.stderr
    return out


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Training runs shared by the tests (each takes half a minute): ``runs(name,
    generations)`` trains once per name."""
    folder, made = tmp_path_factory.mktemp("training"), {}

    def get(name: str, generations: int = 3):
        if name not in made:
            made[name] = train(folder, name, generations=generations)
        return made[name]

    return get


def test_short_run_improves_on_manual_and_records_provenance(runs):
    out = runs("full")
    doc = yaml.safe_load(out.read_text())
    prov = doc["provenance"]
    assert prov["kind"] == "trained" and prov["seed"] == 7 and prov["generations"] == 3
    assert (
        prov["fitness"]["best"] < prov["fitness"]["start"]
    )  # better than the manual FIS it started from
    assert (
        len(prov["training_scenarios"]["sha256"]) == 64 and prov["training_scenarios"]["count"] == 3
    )
    assert prov["validation"]["encounters"] == 2
    assert prov["alone_scenarios"] == ["paper-head-on.yaml"]  # the default --alone
    assert prov["config"] == {
        "file": None,
        "well_clear": True,
        "well_clear_fis_first": False,
        "fis_first": True,
        "fis_reference": "desired",
    }
    assert (out.parent / "full-report" / "fitness.png").exists()
    # The file is a valid FIS that the evaluator can fly.
    assert run_cli("fisra", "eval", VAL[0], "--fis", out).returncode == 0


def test_same_seed_same_file_and_resume_is_exact(runs, tmp_path):
    """Killed after 2 generations (a 2-generation run) and resumed to 3, the seed's run
    ends in the whole run's file, its provenance too but for the command line: two
    processes, one of them resumed, make the same file."""
    full = runs("full")
    part = runs("part", generations=2)
    res = run_cli(
        "fisra", "train", "--scenarios", *TRAIN, "--validation", *VAL, "--out", tmp_path / "resumed.yaml",
        "--seed", 7, "--generations", 3, "--population", 4, "--resume", part.with_suffix(".ckpt"),
    )  # fmt: skip
    assert res.returncode == 0, res.stderr
    resumed, whole = (yaml.safe_load(p.read_text()) for p in (tmp_path / "resumed.yaml", full))
    assert "--resume" in resumed["provenance"].pop("command")
    whole["provenance"].pop("command")
    assert resumed == whole


def test_dask_local_cluster_equals_in_process(runs, tmp_path):
    local = runs("part", generations=2)
    dask = train(tmp_path, "dask", "--workers", 2, generations=2)
    assert without_provenance(local) == without_provenance(dask)


def test_fis_alone_flight_is_charged_for_safety_only():
    """The fitness adds the ``alone`` encounters (the paper's head-on by default)
    flown without the escape: their NMACs, collisions and shortfall, never their
    path; with a weight of 0, none, or the ``paper`` fitness, it is the plain fitness."""
    import numpy as np

    from fisra_companion.decision.config import AvoidanceConfig
    from fisra_companion.fis import FIS, load_model
    from fisra_companion.formats.scenario import load_scenario
    from fisra_companion.studies import training

    model = load_model(CONFIGS / "fis" / "manual.yaml")
    r0, i0 = FIS(model).parameter_vectors()
    genes = np.array([[*r0, *i0]], dtype=float)
    scenarios = [load_scenario(p) for p in TRAIN]
    alone = [load_scenario(CONFIGS / "scenarios" / "paper-head-on.yaml")]
    baseline = training.baseline_results(scenarios)
    cfg = AvoidanceConfig()
    fitness = lambda w, a=alone: training.population_fitness(  # noqa: E731
        model, genes, scenarios, baseline, "normalised", cfg, a, w
    )[0]
    flown = training.simulate_population(model, genes, alone, AvoidanceConfig(escape="none"))[0]
    expected = training.safety_cost(flown[0], alone=True)
    assert expected >= training.NMAC_PENALTY  # the manual FIS alone collides in it
    assert np.isclose(fitness(2.0) - fitness(0.0), 2.0 * expected)
    assert fitness(2.0, ()) == fitness(0.0)
    assert training.alone_cost(model, genes, alone, "paper", cfg, 1.0) == 0.0


def test_the_shortfall_is_charged_inside_well_clear_only():
    """The safety cost's margin term: 2 x how deep the pass went into F3442's well
    clear (``well_clear_ratio_equipped``), nothing for a pass that stayed outside,
    however close in slant range; an NMAC costs its penalty on top. The FIS flown
    alone, with no escape behind it, is charged short of 1,000 ft of slant range."""
    from fisra_companion.studies import training

    def cost(ratio, nmac=False, alone=False):
        return training.safety_cost(
            {"well_clear_ratio_equipped": ratio, "nmac_equipped": nmac,
             "collision_equipped": False, "min_slant_equipped_m": 80.0}, alone
        )  # fmt: skip

    assert cost(1.05) == cost(None) == 0.0  # 80 m straight over, 250 ft kept: no charge
    assert cost(0.75) == pytest.approx(0.5)
    assert cost(0.1, nmac=True) == pytest.approx(training.NMAC_PENALTY + 1.8)
    assert cost(1.05, alone=True) == pytest.approx(2 * (1 - 80.0 / 304.8))


def test_a_missing_alone_file_is_a_one_line_error(tmp_path):
    res = run_cli(
        "fisra", "train", "--scenarios", *TRAIN, "--out", tmp_path / "x.yaml",
        "--alone", tmp_path / "nowhere.yaml",
    )  # fmt: skip
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "--alone" in lines[0] and "nowhere.yaml" in lines[0]


def test_escape_overrides_are_charged_by_their_share_of_avoiding_time():
    """``override_weight`` adds, per aircraft that avoided, that weight x the share of
    its avoiding time decided by an escape: computed from the flight's own
    ``time_deciding_s``, 0 at weight 0. With the escape first (``fis_first: false``)
    the escapes fly wherever they do better; FIS-first, the FIS's own command flies
    where it resolves, and the share falls."""
    import numpy as np

    from fisra_companion.decision.config import DECIDERS, AvoidanceConfig
    from fisra_companion.fis import FIS, load_model
    from fisra_companion.formats.scenario import load_scenario
    from fisra_companion.studies import training

    model = load_model(CONFIGS / "fis" / "trained.yaml")
    r0, i0 = FIS(model).parameter_vectors()
    genes = np.array([[*r0, *i0]], dtype=float)
    scenarios = [load_scenario(CONFIGS / "scenarios" / "crossing-90.yaml")]
    baseline = training.baseline_results(scenarios)

    def flown(cfg):
        (result,) = training.simulate_population(model, genes, scenarios, cfg)[0]
        cost = [training.population_fitness(model, genes, scenarios, baseline, "normalised",
                                            cfg, (), 0.0, w)[0] for w in (0.0, 3.0)]  # fmt: skip
        return result, cost

    result, (plain, charged) = flown(AvoidanceConfig(fis_first=False))
    parts = result["time_deciding_s"]
    expected = sum(
        1.0 - p[DECIDERS[0]] / sum(p.values()) for p in parts.values() if sum(p.values())
    )
    assert expected > 0.5  # both aircraft avoid, mostly on the escape
    assert np.isclose(training.override_share(result), expected)
    assert np.isclose(charged - plain, 3.0 * expected)
    first, _ = flown(AvoidanceConfig())
    assert training.override_share(first) < expected - 0.3, (first["time_deciding_s"], parts)


def test_batches_walk_through_the_set_in_seeded_passes():
    """``batch_indices``: every pass over the set flies each encounter once, the
    batches straddle passes, the order is a pure function of seed and generation,
    and a batch of 0 or of the whole set is every encounter (None)."""
    import numpy as np

    from fisra_companion.studies.training import batch_indices

    n, size = 10, 4
    flown = np.concatenate([batch_indices(n, size, 3, g) for g in range(5)])  # 2 passes
    assert np.array_equal(np.sort(flown), np.repeat(np.arange(n), 2))
    assert all(np.unique(batch_indices(n, size, 3, g)).size == size for g in range(9))
    assert np.array_equal(batch_indices(n, size, 3, 7), batch_indices(n, size, 3, 7))
    assert any(
        not np.array_equal(batch_indices(n, size, 3, g), batch_indices(n, size, 4, g))
        for g in range(3)
    )
    assert batch_indices(n, 0, 3, 1) is None and batch_indices(n, n, 3, 1) is None


def test_batched_training_is_deterministic_and_resumes_exactly(tmp_path):
    """With ``--batch`` each generation flies its own batch: a resumed run flies the
    batches the whole run would have, and ends in the same file."""
    full = train(tmp_path, "batched", "--batch", 2, generations=2)
    prov = yaml.safe_load(full.read_text())["provenance"]
    assert prov["ga"]["batch"] == 2
    part = train(tmp_path, "batched-part", "--batch", 2, generations=1)
    res = run_cli(
        "fisra", "train", "--scenarios", *TRAIN, "--validation", *VAL, "--out", tmp_path / "resumed.yaml",
        "--seed", 7, "--generations", 2, "--population", 4, "--batch", 2,
        "--resume", part.with_suffix(".ckpt"),
    )  # fmt: skip
    assert res.returncode == 0, res.stderr
    assert without_provenance(tmp_path / "resumed.yaml") == without_provenance(full)
    bad = run_cli("fisra", "train", "--scenarios", *TRAIN, "--out", tmp_path / "x.yaml",
                  "--batch", -1)  # fmt: skip
    assert bad.returncode == 2 and "--batch" in bad.stderr.strip().splitlines()[-1]
