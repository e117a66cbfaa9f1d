"""``fisra fis show``: membership-function figures (like the paper's Fig. 4) and rule tables."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fisra_companion.errors import UsageError
from fisra_companion.fis import mf
from fisra_companion.fis.model import FisModel, System, Variable


def _pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise UsageError("plots need matplotlib: pip install 'fisra-companion[plots]'") from None
    return plt


def _plot_variable(plt, system: System, v: Variable, path: Path) -> None:
    x = np.linspace(v.universe[0], v.universe[1], 721)
    fig, ax = plt.subplots(figsize=(6, 2.6), dpi=110)
    for t in v.terms:
        p = np.array(mf.as_trapezoid_params(t.kind, list(t.params)))
        ax.plot(x, mf.evaluate(t.kind, x, p), label=t.name)
    unit = f" [{v.unit}]" if v.unit else ""
    ax.set(
        title=f"FIS-{system.name}: {v.name}",
        xlabel=f"{v.name}{unit}",
        ylabel="membership",
        ylim=(-0.02, 1.05),
    )
    ax.legend(loc="center right", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def rule_table(s: System) -> str:
    """Markdown: a 2-D table for two-input systems, else the rule list."""
    lines = [f"## {s.name}", "", s.description, ""] if s.description else [f"## {s.name}", ""]
    if len(s.inputs) == 2 and len(s.outputs) == 1:
        a, b = s.inputs
        cell = {
            dict(r.antecedents).get(a.name, "*")
            + "|"
            + dict(r.antecedents).get(b.name, "*"): r.consequents[0][1]
            for r in s.rules
        }
        lines.append(f"| {a.name} \\ {b.name} | " + " | ".join(t.name for t in b.terms) + " |")
        lines.append("|---" * (len(b.terms) + 1) + "|")
        for ta in a.terms:
            row = [cell.get(f"{ta.name}|{tb.name}", "-") for tb in b.terms]
            lines.append(f"| {ta.name} | " + " | ".join(row) + " |")
        lines.append(f"\nOutput: `{s.outputs[0].name}`.")
    else:
        lines += [f"- `{r!r}`" for r in s.rules]
    return "\n".join(lines) + "\n"


def show(model: FisModel, out_dir: Path) -> list[Path]:
    plt = _pyplot()
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for s in model.systems:
        for v in s.inputs + s.outputs:
            p = out_dir / f"{s.name}_{v.name}.png"
            _plot_variable(plt, s, v, p)
            paths.append(p)
    rules = out_dir / "rules.md"
    rules.write_text(
        f"# Rule tables of {model.name}\n\n" + "\n".join(rule_table(s) for s in model.systems)
    )
    paths.append(rules)
    return paths
