"""Issue 36 item 6: a user's own training, end to end, at small size (docs/training.md,
"Your own training"): encounters cut from their receiver's recordings, flown on their
aircraft's profile; a GA run; an evaluation on a recording training never saw; and
the file flown by ``fisra-companion --fis`` against the SITL."""

from __future__ import annotations

import json

import yaml
from conftest import CONFIGS, DATA, run_cli
from test_service import fly, min_separation

RECORDED = DATA / "reference" / "recorded"
# What ``fisra fit-aircraft`` writes from a tlog of GUIDED steps (test_fit.py fits
# one; a full fit takes a minute, so this test flies the shipped fitted profile).
PROFILE = CONFIGS / "aircraft" / "arduplane.yaml"


def test_a_users_own_training_end_to_end(tmp_path):
    def cli(*args):
        res = run_cli(*args)
        assert res.returncode == 0, res.stderr
        return res

    rec = ("fisra", "generate", "--from-recordings")
    cli(*rec, RECORDED / "calibration", "--count", 4, "--seed", 1, "--aircraft", PROFILE,
        "--out", tmp_path / "train")  # fmt: skip
    cli(*rec, RECORDED / "gliders", "--count", 2, "--seed", 3, "--adsb-out", 1,
        "--aircraft", PROFILE, "--out", tmp_path / "test")  # fmt: skip
    cli("fisra", "generate", "--count", 2, "--seed", 2, "--out", tmp_path / "val")
    mine = tmp_path / "mine.yaml"
    cli("fisra", "train", "--scenarios", tmp_path / "train", "--validation", tmp_path / "val",
        "--out", mine, "--seed", 1, "--generations", 1, "--population", 4, "--batch", 2,
        "--alone")  # fmt: skip
    prov = yaml.safe_load(mine.read_text())["provenance"]
    assert prov["kind"] == "trained" and prov["training_scenarios"]["count"] == 4
    assert prov["ga"]["batch"] == 2 and prov["alone_scenarios"] == []

    # Held out: the glider recording, which training never saw; ADS-B shows every intruder.
    cli("fisra", "eval", tmp_path / "test", "--fis", mine, "--json", tmp_path / "r.json")
    results = json.loads((tmp_path / "r.json").read_text())["results"]
    assert len(results) == 2 and all(r["baseline"]["nmac"] for r in results)
    assert not any(r["nmac"] for r in results), [r["min_slant_m"] for r in results]

    # Flown by the service on the SITL, the UAV on the same profile as in training.
    scenario = sorted((tmp_path / "test").glob("*.yaml"))[0]
    truth, events = fly(scenario, tmp_path / "sitl", extra=("--fis", mine))
    best, nmac = min_separation(truth)
    assert not nmac, best
    kinds = {e["event"] for e in events["uav"]}
    assert kinds & {"ra", "preventive"}, kinds  # the service alerted on the recorded intruder
