"""The encounter figure (issue 18): drawn for a 2- and a 4-aircraft encounter,
from ``fisra eval --plots``, and embedded by ``fisra report``."""

import json

import matplotlib.image as mpimg
import numpy as np
import pytest
from conftest import SCENARIOS, run_cli

from fisra_companion.fasttime import figure
from fisra_companion.formats import trajectory


def assert_nontrivial_png(path, min_bytes=30_000):
    """Written, not blank: a real figure has many distinct pixels."""
    assert path.is_file() and path.stat().st_size > min_bytes, path
    img = mpimg.imread(path)
    assert img.shape[0] > 500 and img.shape[1] > 800
    grey = img[..., :3].mean(-1)
    assert grey.std() > 0.05 and len(np.unique(np.round(grey, 2))) > 20


@pytest.mark.parametrize(("name", "n"), [("adsb-head-on", 2), ("converging-4", 4)])
def test_figure_of_a_flown_encounter(tmp_path, name, n):
    res = run_cli("fisra", "eval", SCENARIOS / f"{name}.yaml", "--trajectories", tmp_path)
    assert res.returncode == 0, res.stderr
    tracks = trajectory.read(tmp_path / f"{name}.csv")
    assert len(tracks) == n
    png = figure.draw(tracks, tmp_path / "fig.png", name, "fis:trained.yaml")
    assert_nontrivial_png(png)
    a, b, _k, nmac = figure.closest_pair(tracks)
    assert {a, b} <= set(tracks) and not nmac


def test_closest_pair_finds_the_nmac():
    t = np.arange(0.0, 10.0, 1.0)
    far = {"t_s": t, "north_m": t * 0, "east_m": t * 0 + 5000, "alt_m": t * 0 + 100}
    a = {"t_s": t, "north_m": 100 * t - 500, "east_m": t * 0, "alt_m": t * 0 + 100}
    b = {"t_s": t, "north_m": -100 * t + 500, "east_m": t * 0 + 10, "alt_m": t * 0 + 110}
    assert figure.closest_pair({"far": far, "a": a, "b": b}) == ("a", "b", 5, True)
    # Only pairs with an aircraft that avoids, as the evaluation counts them.
    a_, b_, _, nmac = figure.closest_pair({"far": far, "a": a, "b": b}, avoids={"far"})
    assert "far" in (a_, b_) and not nmac  # the a-b NMAC is between two blind aircraft


def test_eval_plots_the_closest_and_report_embeds_them(tmp_path):
    paths = [SCENARIOS / f"{n}.yaml" for n in ("adsb-head-on", "head-on", "crossing-90")]
    out = tmp_path / "runs" / "trained.json"
    res = run_cli("fisra", "eval", *paths, "--json", out, "--plots", tmp_path / "plots",
                  "--plots-worst", 2)  # fmt: skip
    assert res.returncode == 0, res.stderr
    doc = json.loads(out.read_text())
    closest = sorted(doc["results"], key=lambda r: r["min_slant_equipped_m"])[:2]
    assert [p.rsplit("/", 1)[1] for p in doc["plots"]] == [f"{r['scenario']}.png" for r in closest]
    for p in doc["plots"]:
        assert_nontrivial_png(tmp_path / "plots" / p.rsplit("/", 1)[1])
    res = run_cli("fisra", "report", tmp_path / "runs", "--out", tmp_path / "report")
    assert res.returncode == 0, res.stderr
    md = (tmp_path / "report" / "report.md").read_text()
    assert "## Closest encounters: fis:trained.yaml" in md
    assert f"encounters/0/{closest[0]['scenario']}.png" in md
    assert (tmp_path / "report" / "encounters" / "0" / f"{closest[0]['scenario']}.png").is_file()
    bad = run_cli("fisra", "eval", paths[0], "--plots", tmp_path / "p", "--plots-worst", 0)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "--plots-worst" in bad.stderr
