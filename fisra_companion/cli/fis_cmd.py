"""``fisra fis eval|export|import|rescale|show``: the FIS file tools."""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

import numpy as np

from fisra_companion.errors import UsageError
from fisra_companion.fis import FIS, load_model, save_model


def _eval(args: argparse.Namespace) -> int:
    fis = FIS(load_model(args.file))
    try:
        in_names, out_names = fis.system_io(args.system)
    except KeyError as exc:
        raise UsageError(f"--system: {exc.args[0]}") from None
    reader = csv.reader(sys.stdin)
    header = [h.strip() for h in next(reader, [])]
    missing = [n for n in in_names if n not in header]
    if missing:
        raise UsageError(
            f"stdin: CSV header lacks input columns {missing}; expected {list(in_names)}"
        )
    cols = [header.index(n) for n in in_names]
    rows = []
    for line_no, row in enumerate(reader, 2):
        if not row:
            continue
        try:
            rows.append([float(row[c]) for c in cols])
        except (ValueError, IndexError):
            raise UsageError(
                f"stdin: line {line_no}: expected numbers in columns {list(in_names)}"
            ) from None
    data = np.array(rows, dtype=float).reshape(-1, len(in_names))
    if not np.isfinite(data).all():
        bad = int(np.nonzero(~np.isfinite(data).all(axis=1))[0][0]) + 2
        raise UsageError(f"stdin: line {bad}: inputs must be finite numbers")
    out = fis.evaluate({n: data[:, i] for i, n in enumerate(in_names)}, system=args.system)
    w = csv.writer(sys.stdout, lineterminator="\n")
    w.writerow(out_names)
    for k in range(data.shape[0]):
        w.writerow([repr(float(out[n][k])) for n in out_names])
    return 0


def _export(args: argparse.Namespace) -> int:
    from fisra_companion.fis.fll import export_fll

    for p in export_fll(load_model(args.file), args.out):
        print(p)
    return 0


def _import(args: argparse.Namespace) -> int:
    if args.source == "fll":
        from fisra_companion.fis.fll import import_fll as reader
    else:
        from fisra_companion.fis.matlab import import_matlab as reader
    save_model(reader(args.input), args.out)
    print(args.out)
    return 0


def _rescale(args: argparse.Namespace) -> int:
    from fisra_companion.fis.model import scale_output

    model = load_model(args.file)
    for item in args.output:
        name, _, text = item.partition("=")
        try:
            factor = float(text)
        except ValueError:
            factor = float("nan")
        if not (np.isfinite(factor) and factor > 0):
            raise UsageError(f"--output: expected NAME=FACTOR with a positive factor, got {item!r}")
        try:
            model = scale_output(model, name, factor)
        except KeyError as exc:
            raise UsageError(f"--output: {exc.args[0]}") from None
    save_model(model, args.out)
    print(args.out)
    return 0


def _show(args: argparse.Namespace) -> int:
    from fisra_companion.fis.plot import show

    for p in show(load_model(args.file), Path(args.out)):
        print(p)
    return 0


def add_parser(sub) -> None:
    f = sub.add_parser("fis", help="FIS file tools: eval, export, import, rescale, show")
    fs = f.add_subparsers(dest="fis_command", required=True, metavar="ACTION", parser_class=type(f))

    e = fs.add_parser("eval", help="CSV of inputs on stdin -> CSV of outputs on stdout")
    e.add_argument("file", metavar="FILE")
    e.add_argument("--system", metavar="NAME", help="evaluate one sub-system instead of the tree")
    e.set_defaults(func=_eval)

    x = fs.add_parser("export", help="one fuzzylite .fll per sub-system")
    x.add_argument("--to", required=True, choices=["fll"])
    x.add_argument("file", metavar="FILE")
    x.add_argument("--out", required=True, metavar="DIR")
    x.set_defaults(func=_export)

    i = fs.add_parser("import", help="a fuzzylite .fll or MATLAB .fis Mamdani engine -> FIS file")
    i.add_argument("--from", dest="source", required=True, choices=["fll", "matlab"])
    i.add_argument("input", metavar="IN")
    i.add_argument("--out", required=True, metavar="FILE")
    i.set_defaults(func=_import)

    r = fs.add_parser(
        "rescale", help="scale tree outputs' universes and terms (docs/fis-format.md)"
    )
    r.add_argument("file", metavar="FILE")
    r.add_argument(
        "--output",
        action="append",
        required=True,
        metavar="NAME=FACTOR",
        help="a tree output and the factor its universe and terms are scaled by",
    )
    r.add_argument("--out", required=True, metavar="FILE")
    r.set_defaults(func=_rescale)

    s = fs.add_parser("show", help="PNG plots of every membership function, and the rule tables")
    s.add_argument("file", metavar="FILE")
    s.add_argument("--out", required=True, metavar="DIR")
    s.set_defaults(func=_show)
