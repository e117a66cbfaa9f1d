"""GA training of a FIS file (paper §2.6.3, eq. 30-31), with DEAP.

The genome (docs/training.md):

- real genes: every membership-function parameter of every variable, in file
  order (``FIS.parameter_layout``). Trapezoids and triangles are *repaired*
  after crossover and mutation (breakpoints sorted, kept within one span of
  the universe), so no individual is invalid;
- integer genes: every rule consequent, as a term index.

Fitness (lower is better) is the mean over the training encounters of a
per-encounter cost, evaluated by the lock-step simulator for the whole
population at once (each individual is a parameter lane of one FIS):

- ``normalised`` (default, SPEC §6 erratum 6): 5 x the sum over aircraft of the
  extra path fraction versus no avoidance (capped at 5), + 10 per NMAC, + 10 per
  collision, + 2 x the shortfall from well clear, max(0, 1 - least max(h / 2000 ft,
  v / 250 ft)) over the flight. Any NMAC or collision
  therefore costs more than any detour. Each individual also flies the ``alone``
  encounters (by default the paper's own training scenario, its head-on) without
  the escape, and ``alone_weight`` x the mean of that flight's safety terms (NMACs,
  collisions, and the shortfall from 1,000 ft of slant range, max(0, 1 - min slant /
  304.8 m); not its path) is added. With ``override_weight``, each
  aircraft that avoided also costs that much x the share of its avoiding time that an
  escape, not the FIS's own command, decided (``DECIDERS``): the charge that makes
  the FIS resolve, not the escape behind it (issue 36);
- ``paper``: eq. 30-31 as printed, sum of path lengths [m] + 30 / d_CPA [m].

Separations, NMACs and collisions are those of the pairs with an aircraft that
avoids (``metrics``' ``*_equipped`` keys): two blind intruders that collide
with each other cost every individual the same, and would hide the ownship's
own result from the GA.

Training is deterministic: DEAP draws from a ``random.Random(seed)`` of its
own; fitness is a pure function of the genome (a lane's result does not
depend on the other lanes in its batch), so distributing it on Dask changes
nothing.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import math
import pickle
import random
import sys
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from fisra_companion.core.detection import detector
from fisra_companion.decision.config import DECIDERS, AvoidanceConfig
from fisra_companion.fasttime import metrics, simulate
from fisra_companion.fasttime.encounter_controller import EncounterController
from fisra_companion.fis import FIS
from fisra_companion.fis.model import FisModel, Rule, Term
from fisra_companion.formats.scenario import Scenario

FITNESSES = ("normalised", "paper")
NMAC_PENALTY = 10.0
DETOUR_CAP = 5.0
# A 10 % detour of both aircraft costs 1: at weight 1 the GA bought one training
# NMAC with 13 % more path on every encounter, which validation did not reward.
DETOUR_WEIGHT = 5.0


@dataclass(frozen=True)
class GaSettings:
    population: int = 32
    generations: int = 30
    cxpb: float = 0.6  # probability that a pair is crossed over
    mutpb: float = 0.5  # probability that an individual is mutated
    indpb: float = 0.08  # per-gene mutation probability
    sigma_frac: float = 0.06  # Gaussian mutation sigma, as a fraction of the universe width
    tournament: int = 3
    elite: int = 2
    fitness: str = "normalised"
    validate_every: int = 5
    # The vertical/horizontal weight W_h (eq. 32-33) whose rules are also seeded at
    # each of its terms, so the first population holds all-vertical to all-horizontal
    # variants of the start FIS: a turn-only start rarely finds climbs by mutation.
    seed_output: str = "w_h"
    # Weight of the FIS-alone flight of the ``alone`` encounters (``normalised`` only).
    # Trained with its escape alone, the GA made a FIS that leaned on the escape: release
    # 6's run, flown alone, met the paper's head-on in an NMAC. That flight's detours are
    # not charged: they are not what the service flies. Flying every encounter alone
    # (release 5), or the 19 exact ones (release 7), drove the validation median path
    # to 30-36 %: a FIS that resolves those alone turns hard everywhere.
    alone_weight: float = 1.0
    # Weight of the escape-override charge (``normalised`` only): 1 costs an encounter
    # flown on the escape throughout as much as a 20 % detour.
    override_weight: float = 0.0
    # Encounters each generation flies (0: every one). Every individual, the elites too,
    # is flown on the same batch, and the batches walk through the training set in a
    # seeded order, one shuffled pass after another (``batch_indices``): a set of
    # 500 costs a generation what 60 do, and the GA cannot fit the noise of one
    # fixed small set (Gathercole and Ross's subset selection, without its weights).
    batch: int = 0


# --- genome -----------------------------------------------------------------------------


@dataclass(frozen=True)
class Genome:
    """Where the genes go and how to keep them valid."""

    n_real: int
    n_int: int
    sigma: np.ndarray  # (n_real,) mutation sigma per real gene
    lo: np.ndarray  # (n_real,) bounds for repair
    hi: np.ndarray
    sort_groups: tuple[tuple[int, int], ...]  # (start, stop) of each trapezoid/triangle term
    positive: tuple[int, ...]  # genes that must stay > 0 (Gaussian sigma, bell width)
    n_terms: np.ndarray  # (n_int,) terms of the output each integer gene indexes

    @classmethod
    def of(cls, fis: FIS, sigma_frac: float) -> Genome:
        reals, ints = fis.parameter_layout()
        spans, groups, positive, i = [], [], [], 0
        lows, highs = [], []
        for s in fis.model.systems:
            for v in s.inputs + s.outputs:
                lo, hi = v.universe
                for t in v.terms:
                    n = len(t.params)
                    spans += [hi - lo] * n
                    lows += [lo - (hi - lo)] * n
                    highs += [hi + (hi - lo)] * n
                    if t.kind in ("trapezoid", "triangle"):
                        groups.append((i, i + n))
                    elif t.kind == "gaussian":
                        positive.append(i + 1)
                    else:
                        positive.append(i)
                    i += n
        assert i == sum(n for *_, n in reals)
        return cls(
            n_real=i,
            n_int=len(ints),
            sigma=np.array(spans) * sigma_frac,
            lo=np.array(lows),
            hi=np.array(highs),
            sort_groups=tuple(groups),
            positive=tuple(positive),
            n_terms=np.array([n for *_, n in ints]),
        )

    def split(self, genes) -> tuple[np.ndarray, np.ndarray]:
        g = np.asarray(genes, dtype=float)
        return g[..., : self.n_real], np.rint(g[..., self.n_real :]).astype(np.intp)

    def repair(self, genes: list[float]) -> None:
        """In place: clip, order breakpoints, keep widths positive, ints in range."""
        g = np.asarray(genes, dtype=float)
        r = np.clip(g[: self.n_real], self.lo, self.hi)
        for a, b in self.sort_groups:
            r[a:b] = np.sort(r[a:b])
        for k in self.positive:
            r[k] = max(abs(r[k]), 1e-6)
        ints = np.clip(np.rint(g[self.n_real :]), 0, self.n_terms - 1)
        genes[:] = [*r.tolist(), *ints.tolist()]


def model_with_genes(model: FisModel, reals: np.ndarray, ints: np.ndarray) -> FisModel:
    """The FIS model whose parameters are the given gene vectors (file order)."""
    ri = ii = 0
    systems = []
    for s in model.systems:
        new_vars = []
        for v in s.inputs + s.outputs:
            terms = []
            for t in v.terms:
                n = len(t.params)
                terms.append(Term(t.name, t.kind, tuple(float(x) for x in reals[ri : ri + n])))
                ri += n
            new_vars.append(replace(v, terms=tuple(terms)))
        inputs, outputs = tuple(new_vars[: len(s.inputs)]), tuple(new_vars[len(s.inputs) :])
        rules = [list(r.consequents) for r in s.rules]
        for v in outputs:
            for r, rule in enumerate(s.rules):
                for c, (var, _) in enumerate(rule.consequents):
                    if var == v.name:
                        rules[r][c] = (var, v.terms[int(ints[ii])].name)
                        ii += 1
        new_rules = tuple(
            Rule(r.antecedents, tuple(c), r.connective, r.weight)
            for r, c in zip(s.rules, rules, strict=True)
        )
        systems.append(replace(s, inputs=inputs, outputs=outputs, rules=new_rules))
    return replace(model, systems=tuple(systems))


# --- fitness ----------------------------------------------------------------------------


def encounter_cost(
    result: dict, baseline: dict, fitness: str, override_weight: float = 0.0
) -> float:
    if fitness == "paper":  # eq. 30-31 as printed: path lengths [m] + rho_x / d_CPA
        slant = result["min_slant_equipped_m"]
        slant = math.inf if slant is None else slant
        return sum(result["path_length_m"].values()) + 30.0 / max(slant, 1e-3)
    detour = 0.0
    for a, c in result["path_cost_m"].items():
        b = baseline["path_cost_m"][a]
        detour += (c - b) / b if b > 0 else 0.0
    detour_cost = min(DETOUR_WEIGHT * max(detour, 0.0), DETOUR_CAP)
    return detour_cost + safety_cost(result) + override_weight * override_share(result)


def override_share(result: dict) -> float:
    """Summed over the aircraft that avoided: the share of each one's avoiding time
    decided by an escape (every ``DECIDERS`` entry but the logic's own command)."""
    share = 0.0
    for parts in result.get("time_deciding_s", {}).values():
        total = sum(parts.values())
        if total > 0:
            share += 1.0 - parts.get(DECIDERS[0], 0.0) / total
    return share


def safety_cost(result: dict, alone: bool = False) -> float:
    """The ``normalised`` cost's safety terms: NMACs, collisions and the shortfall of the
    pass from its margin. With the escape behind the FIS the margin is F3442's well clear
    (how deep the pass went into it, ``well_clear_ratio_equipped``); for the FIS flown
    ``alone`` it is 1,000 ft of slant range (twice the NMAC radius)."""
    if alone:
        # Alone, the FIS's own margin is all there is between it and an NMAC.
        slant = result["min_slant_equipped_m"]
        slant = math.inf if slant is None else slant
        shortfall = max(0.0, 1.0 - slant / (2 * metrics.NMAC_HORIZONTAL_M))
    else:
        # Judged on the well-clear volume, not on slant range: until release 24 the term
        # paid for slant up to 1,000 ft, which a climb buys only at 305 m, four times the
        # 250 ft that keep well clear. The GA bought it: the trained file passed the
        # 5,000 set's intruders a median 240 m apart vertically, at twice release 16's path.
        ratio = result["well_clear_ratio_equipped"]
        shortfall = 0.0 if ratio is None else max(0.0, 1.0 - ratio)
    return NMAC_PENALTY * (result["nmac_equipped"] + result["collision_equipped"]) + 2.0 * shortfall


def simulate_population(
    model: FisModel, genes: np.ndarray, scenarios: list[Scenario], cfg: AvoidanceConfig
) -> list[list[dict]]:
    """Fly every individual (row of ``genes``) on every scenario in one lock-step batch;
    returns results[individual][scenario]."""
    base = FIS(model)
    n_real = base.parameter_vectors()[0].size
    fis = base.with_parameters(genes[:, :n_real], np.rint(genes[:, n_real:]).astype(np.intp))
    n_ind, n_sc = genes.shape[0], len(scenarios)
    batch = simulate.pack(list(scenarios) * n_ind)
    lanes = np.repeat(np.arange(n_ind), n_sc)[:, None] * np.ones(batch.shape[1], dtype=np.intp)
    ctrl = EncounterController(batch, fis, cfg, seed=0, fis_lane=lanes)
    run = simulate.run(batch, ctrl, record_fields=simulate.POSITIONS)
    ra = detector(cfg.thresholds).ra
    res = metrics.encounter_metrics(run, metrics.Volume(0.3 * ra.dmod_m, 0.3 * ra.zthr_m))
    return [res[i * n_sc : (i + 1) * n_sc] for i in range(n_ind)]


def population_fitness(
    model, genes, scenarios, baseline, fitness, cfg, alone=(), alone_weight: float = 0.0,
    override_weight: float = 0.0, batch=None,
) -> np.ndarray:  # fmt: skip
    """Mean encounter cost per individual, plus ``alone_cost``; a pure function (safe
    to distribute). ``batch``: the indices of the scenarios flown (None: all)."""
    genes = np.asarray(genes, dtype=float)
    if batch is not None:
        scenarios, baseline = [scenarios[i] for i in batch], [baseline[i] for i in batch]
    results = simulate_population(model, genes, scenarios, cfg)
    cost = np.array([mean_cost(rs, baseline, fitness, override_weight) for rs in results])
    return cost + alone_cost(model, genes, alone, fitness, cfg, alone_weight)


def mean_cost(results: list[dict], baseline: list[dict], fitness: str,
              override_weight: float = 0.0) -> float:  # fmt: skip
    """Mean ``encounter_cost`` of one individual's results."""
    pairs = zip(results, baseline, strict=True)
    return float(np.mean([encounter_cost(r, b, fitness, override_weight) for r, b in pairs]))


def alone_cost(model, genes, alone, fitness, cfg, alone_weight: float) -> np.ndarray:
    """Per individual: ``alone_weight`` x the mean safety cost of the ``alone``
    encounters flown without the escape (``normalised`` only; else 0)."""
    if not (alone_weight and fitness == "normalised" and alone):
        return np.zeros(len(genes))
    res = simulate_population(model, genes, list(alone), replace(cfg, escape="none"))
    return alone_weight * np.array([np.mean([safety_cost(r, alone=True) for r in rs])
                                    for rs in res])  # fmt: skip


def batch_indices(n: int, size: int, seed: int, generation: int) -> np.ndarray | None:
    """The training scenarios generation ``generation`` flies (None: all ``n``): the
    slice of ``size`` at ``generation * size`` of one endless sequence of shuffled
    passes over the set, pass ``p`` shuffled by ``default_rng([seed, p])``. A pure
    function of its arguments, so a resumed run flies the batches it would have."""
    if not 0 < size < n:
        return None
    start = generation * size
    passes = range(start // n, (start + size - 1) // n + 1)
    order = np.concatenate([np.random.default_rng([seed, p]).permutation(n) for p in passes])
    first = start - passes[0] * n
    return np.sort(order[first : first + size])


def baseline_results(scenarios: list[Scenario]) -> list[dict]:
    from fisra_companion.fasttime.evaluate import run_scenarios

    return run_scenarios(scenarios)[0]


def summary(results: list[dict], baseline: list[dict]) -> dict:
    """Validation figures: NMAC risk ratio, induced NMACs, collisions, median extra
    path; NMACs and collisions of the pairs with an aircraft that avoids."""
    nmac = sum(r["nmac_equipped"] for r in results)
    nmac0 = sum(b["nmac_equipped"] for b in baseline)
    induced = sum(
        r["nmac_equipped"] and not b["nmac_equipped"]
        for r, b in zip(results, baseline, strict=True)
    )
    extra = [
        100.0 * (c - b["path_cost_m"][a]) / b["path_cost_m"][a]
        for r, b in zip(results, baseline, strict=True)
        for a, c in r["path_cost_m"].items()
        if r["time_avoiding_s"][a]
    ]
    return {
        "encounters": len(results),
        "nmac": nmac,
        "nmac_without": nmac0,
        "risk_ratio": nmac / nmac0 if nmac0 else 0.0,
        "induced_nmac": induced,
        "collisions": sum(r["collision_equipped"] for r in results),
        "median_extra_path_pct": float(np.median(extra)) if extra else 0.0,
    }


# --- the GA -----------------------------------------------------------------------------


class Evaluator:
    """Fitness of a list of genomes, in process or on Dask."""

    def __init__(
        self, model, scenarios, baseline, fitness, cfg, alone=(), alone_weight=0.0,
        override_weight=0.0, client=None, chunks=1,
    ):  # fmt: skip
        self.args = (model, scenarios, baseline, fitness, cfg, alone, alone_weight,
                     override_weight)  # fmt: skip
        self.client = client
        self.chunks = chunks
        if client is not None:
            self.remote = client.scatter(list(self.args), broadcast=True)

    def __call__(self, genes: np.ndarray, batch: np.ndarray | None = None) -> np.ndarray:
        """Fitness per row of ``genes``, on the training scenarios ``batch`` (None: all)."""
        if self.client is None:
            return population_fitness(self.args[0], genes, *self.args[1:], batch=batch)
        parts = np.array_split(np.arange(len(genes)), min(self.chunks, len(genes)))
        m, s, b, f, c, a, w, o = self.remote
        futures = [
            self.client.submit(
                population_fitness, m, genes[p], s, b, f, c, a, w, o, batch, pure=False
            )
            for p in parts
            if p.size
        ]
        return np.concatenate(self.client.gather(futures))


def _progress(
    gen: int, total: int, best: float, mean: float, started: float, done_before: int
) -> None:
    done = gen - done_before
    eta = (time.time() - started) / max(done, 1) * (total - gen)
    bar = "#" * int(30 * gen / total)
    line = f"[{bar:<30}] gen {gen}/{total} best {best:.4f} mean {mean:.4f} ETA {int(eta // 60)}m{int(eta % 60):02d}s"
    end = "\r" if sys.stderr.isatty() and gen < total else "\n"
    print(line, end=end, file=sys.stderr, flush=True)


def scenarios_hash(paths: list[Path]) -> str:
    h = hashlib.sha256()
    for p in sorted(paths, key=lambda q: q.name):
        h.update(p.name.encode())
        h.update(p.read_bytes())
    return h.hexdigest()


@contextlib.contextmanager
def _deap_random(rng: random.Random):
    """DEAP's operators draw from the module-level ``random``; so may any library
    running threads beside us (Dask's client does). Give DEAP a generator of its
    own so that the same seed gives the same file however fitness is computed."""
    from deap import tools

    modules = [tools.selection, tools.crossover, tools.mutation]
    saved = [m.random for m in modules]
    for m in modules:
        m.random = rng
    try:
        yield
    finally:
        for m, r in zip(modules, saved, strict=True):
            m.random = r


def train(
    start: FisModel,
    train_scenarios: list[Scenario],
    validation: list[Scenario],
    settings: GaSettings,
    seed: int,
    checkpoint: Path,
    resume: Path | None = None,
    evaluator_factory=None,
    log=print,
    alone: list[Scenario] = (),
    cfg: AvoidanceConfig = AvoidanceConfig(),
) -> dict:
    """Run the GA; returns the state dict (best genes, logbook, validation history).
    ``alone`` are flown without the escape as well, in the fitness and in the
    validation fitness that selects the result (``GaSettings.alone_weight``). ``cfg``:
    the logic every individual flies with (its radar, its well-clear layer)."""
    rng = random.Random(seed)
    with _deap_random(rng):
        from deap import base, creator, tools

        if not hasattr(creator, "FisraFitness"):
            creator.create("FisraFitness", base.Fitness, weights=(-1.0,))
            creator.create("FisraIndividual", list, fitness=creator.FisraFitness)
        fis0 = FIS(start)
        genome = Genome.of(fis0, settings.sigma_frac)
        baseline = baseline_results(train_scenarios)
        val_baseline = baseline_results(validation) if validation else []
        evaluate = (evaluator_factory or Evaluator)(
            start, train_scenarios, baseline, settings.fitness, cfg, alone, settings.alone_weight,
            settings.override_weight,
        )  # fmt: skip

        toolbox = base.Toolbox()
        toolbox.register("mate", tools.cxUniform, indpb=0.5)
        toolbox.register("select", tools.selTournament, tournsize=settings.tournament)

        def mutate(ind):
            reals = ind[: genome.n_real]
            tools.mutGaussian(reals, mu=0.0, sigma=genome.sigma.tolist(), indpb=settings.indpb)
            ints = [int(x) for x in ind[genome.n_real :]]
            ints = tools.mutUniformInt(
                ints,
                low=[0] * genome.n_int,
                up=(genome.n_terms - 1).tolist(),
                indpb=settings.indpb / 2,
            )[0]
            ind[:] = [*reals, *map(float, ints)]

        n_train = len(train_scenarios)
        batched = batch_indices(n_train, settings.batch, seed, 0) is not None

        def assign(pop, gen):
            # Fitness is a pure function of the genes and the batch, so each distinct
            # genome is flown once: a converged population holds many copies.
            batch = batch_indices(n_train, settings.batch, seed, gen)
            if batched:  # a new batch: every individual is flown on it
                for ind in pop:
                    if ind.fitness.valid:
                        del ind.fitness.values
            todo = [ind for ind in pop if not ind.fitness.valid]
            unique = list(dict.fromkeys(tuple(ind) for ind in todo))
            if unique:
                genes = np.array(unique, dtype=float)
                found = dict(zip(unique, evaluate(genes, batch), strict=True))
                for ind in todo:
                    ind.fitness.values = (float(found[tuple(ind)]),)

        def copy(ind):
            new = creator.FisraIndividual(ind)
            new.fitness.values = ind.fitness.values
            return new

        if resume:
            state = pickle.loads(Path(resume).read_bytes())
            rng.setstate(state["random"])
            pop = [creator.FisraIndividual(g) for g in state["population"]]
            for ind, f in zip(pop, state["fitness"], strict=True):
                ind.fitness.values = (f,)
            first_gen = state["generation"] + 1
        else:
            seeds = [creator.FisraIndividual(g) for g in seed_genes(fis0, settings.seed_output)]
            pop = list(seeds)
            while len(pop) < settings.population:
                ind = creator.FisraIndividual(list(seeds[len(pop) % len(seeds)]))
                mutate(ind)
                genome.repair(ind)
                pop.append(ind)
            assign(pop, 0)
            state = {"logbook": [], "validation": [], "settings": settings.__dict__, "seed": seed}
            first_gen = 1
            state["logbook"].append(_log_entry(0, pop))

        started = time.time()
        for gen in range(first_gen, settings.generations + 1):
            elite = [copy(i) for i in tools.selBest(pop, settings.elite)]
            offspring = [copy(i) for i in toolbox.select(pop, len(pop) - settings.elite)]
            before = [list(i) for i in offspring]
            for a, b in zip(offspring[::2], offspring[1::2], strict=False):
                if rng.random() < settings.cxpb:
                    toolbox.mate(a, b)
            for ind, genes in zip(offspring, before, strict=True):
                if rng.random() < settings.mutpb:
                    mutate(ind)
                genome.repair(ind)
                if list(ind) != genes:  # a selected copy left unchanged keeps its fitness
                    del ind.fitness.values
            pop = elite + offspring
            assign(pop, gen)
            entry = _log_entry(gen, pop)
            state["logbook"].append(entry)
            if validation and (gen % settings.validate_every == 0 or gen == settings.generations):
                best = tools.selBest(pop, 1)[0]
                res = simulate_population(start, np.array([best], dtype=float), validation, cfg)[0]
                v = {"generation": gen, **summary(res, val_baseline)}
                v["fitness"] = mean_cost(res, val_baseline, settings.fitness,
                                         settings.override_weight) + float(
                    alone_cost(start, np.array([best], dtype=float), alone, settings.fitness, cfg,
                               settings.alone_weight)[0])  # fmt: skip
                state["validation"].append(v)
                if v["fitness"] < state.get("selected_fitness", np.inf):
                    state.update(selected_genes=list(best), selected_fitness=v["fitness"],
                                 selected_generation=gen)  # fmt: skip
                log(f"validation gen {gen}: NMAC {v['nmac']}/{v['nmac_without']} (risk ratio {v['risk_ratio']:.3f}), "
                    f"collisions {v['collisions']}, median extra path {v['median_extra_path_pct']:.2f} %")  # fmt: skip
            state.update(
                generation=gen,
                population=[list(i) for i in pop],
                fitness=[i.fitness.values[0] for i in pop],
                random=rng.getstate(),
            )
            tmp = checkpoint.with_suffix(checkpoint.suffix + ".tmp")
            tmp.write_bytes(pickle.dumps(state))
            tmp.replace(checkpoint)
            _progress(
                gen, settings.generations, entry["best"], entry["mean"], started, first_gen - 1
            )
        best = tools.selBest(pop, 1)[0]
        # Early stopping: with a validation set, the checked individual that did best on
        # it is the result (the claims are made on a third, independent set).
        if "selected_genes" in state:
            kept = [i for i in pop if list(i) == state["selected_genes"]]
            best = kept[0] if kept else creator.FisraIndividual(state["selected_genes"])
        else:
            state["selected_generation"] = settings.generations
        state["best_genes"] = list(best)
        if not batched:
            state["best_fitness"] = _train_fitness(best, evaluate)
            state["start_fitness"] = state["logbook"][0]["start"]
        else:  # each generation's figures are its batch's: these two are the whole set's
            both = evaluate(
                np.array([seed_genes(fis0, settings.seed_output)[0], best], dtype=float)
            )
            state["start_fitness"], state["best_fitness"] = map(float, both)
        state["genome"] = genome
        return state


def seed_genes(fis: FIS, output: str) -> list[list[float]]:
    """The start FIS, then one variant per term of ``output`` with every rule that
    concludes on it set to that term (nothing more if no system outputs it)."""
    r0, i0 = fis.parameter_vectors()
    _, ints = fis.parameter_layout()
    at = [k for k, (_, name, _, _) in enumerate(ints) if name == output]
    seeds = [[*r0.tolist(), *map(float, i0.tolist())]]
    n_terms = ints[at[0]][3] if at else 0
    for term in range(n_terms):
        i = i0.copy()
        i[at] = term
        if not np.array_equal(i, i0):
            seeds.append([*r0.tolist(), *map(float, i.tolist())])
    return seeds


def _train_fitness(ind, evaluate) -> float:
    """Training fitness of an individual; evaluated again only if it was not kept."""
    if ind.fitness.valid:
        return ind.fitness.values[0]
    return float(evaluate(np.array([ind], dtype=float))[0])


def _log_entry(gen: int, pop) -> dict:
    f = [i.fitness.values[0] for i in pop]
    return {
        "generation": gen,
        "best": float(min(f)),
        "mean": float(np.mean(f)),
        "start": float(pop[0].fitness.values[0]),
    }


def trained_model(start: FisModel, state: dict, provenance: dict) -> FisModel:
    genome: Genome = state["genome"]
    reals, ints = genome.split(state["best_genes"])
    model = model_with_genes(start, reals, ints)
    name = start.name if start.name.endswith("-trained") else f"{start.name}-trained"
    return replace(model, name=name, provenance=provenance)


def write_report(state: dict, out_dir: Path) -> list[Path]:
    """Fitness curve PNG and a validation table (Markdown)."""
    from fisra_companion.fis.plot import _pyplot

    plt = _pyplot()
    out_dir.mkdir(parents=True, exist_ok=True)
    gens = [e["generation"] for e in state["logbook"]]
    fig, ax = plt.subplots(figsize=(6, 3.5), dpi=110)
    ax.plot(gens, [e["best"] for e in state["logbook"]], label="best")
    ax.plot(gens, [e["mean"] for e in state["logbook"]], label="mean", alpha=0.7)
    ax.set(
        xlabel="generation",
        ylabel=f"fitness ({state['settings']['fitness']}, lower is better)",
        yscale="log",
    )
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    curve = out_dir / "fitness.png"
    fig.savefig(curve)
    plt.close(fig)
    lines = ["| generation | NMAC | NMAC without | risk ratio | induced NMAC | collisions | median extra path [%] | fitness |",
             "|---|---|---|---|---|---|---|---|"]  # fmt: skip
    for v in state["validation"]:
        mark = " (selected)" if v["generation"] == state.get("selected_generation") else ""
        lines.append(f"| {v['generation']}{mark} | {v['nmac']} | {v['nmac_without']} | {v['risk_ratio']:.3f} | "
                     f"{v['induced_nmac']} | {v['collisions']} | {v['median_extra_path_pct']:.2f} | "
                     f"{v.get('fitness', float('nan')):.4f} |")  # fmt: skip
    table = out_dir / "validation.md"
    table.write_text("\n".join(lines) + "\n")
    (out_dir / "logbook.json").write_text(
        json.dumps({"logbook": state["logbook"], "validation": state["validation"]}, indent=1)
    )
    return [curve, table, out_dir / "logbook.json"]
