"""``fisra detect ENCOUNTER.daa [--thresholds NAME]``: replay DAIDALUS encounters
through the detection logic; CSV per step and intruder on stdout."""

from __future__ import annotations

import argparse
import csv
import sys

import numpy as np

from fisra_companion.core.detection import DETECTORS, LEVEL_NAMES, detector
from fisra_companion.core.geometry import relative
from fisra_companion.formats.daa import read_daa

COLUMNS = ("time_s", "ownship", "traffic", "alert", "time_to_alert_s", "tcpa_s", "dcpa_m",
           "tau_range_s", "tau_vertical_s", "horizontal_m", "vertical_m")  # fmt: skip


def _fmt(x: float) -> str:
    return "" if not np.isfinite(x) else f"{x:.6f}"


def _run(args: argparse.Namespace) -> int:
    det = detector(args.thresholds)
    volume = det.ta if args.alert_level == "TA" else det.ra
    w = csv.writer(sys.stdout, lineterminator="\n")
    w.writerow(COLUMNS)
    for step in read_daa(args.encounter):
        if not step.traffic:
            continue
        rel = relative(step.own_pos, step.own_vel, step.int_pos, step.int_vel)
        level = det.level(rel)
        tta = det.time_to_violation(step.own_pos, step.own_vel, step.int_pos, step.int_vel, volume)
        for k, name in enumerate(step.traffic):
            w.writerow([
                f"{step.t_s:.3f}", step.ownship, name, LEVEL_NAMES[level[k]], _fmt(tta[k]),
                _fmt(rel.tcpa_s[k]), _fmt(rel.dcpa_m[k]), _fmt(rel.tau_range_s[k]),
                _fmt(rel.tau_vertical_s[k]), _fmt(rel.d_h_m[k]), _fmt(abs(rel.d_v_m[k])),
            ])  # fmt: skip
    return 0


def add_parser(sub) -> None:
    d = sub.add_parser("detect", help="replay a DAIDALUS .daa encounter through detection")
    d.add_argument("encounter", metavar="ENCOUNTER.daa")
    d.add_argument("--thresholds", default="paper", choices=sorted(DETECTORS), metavar="NAME",
                   help=f"one of {', '.join(sorted(DETECTORS))} (default paper)")  # fmt: skip
    d.add_argument("--alert-level", default="TA", choices=["TA", "RA"],
                   help="which level time_to_alert_s predicts (default TA)")  # fmt: skip
    d.set_defaults(func=_run)
