"""The 10-minute load run of fisra-companion (issue 8): 500 ADS-B targets at
2 Hz and 16 radar tracks at 10 Hz, with a head-on threat every 60 s. Prints
the decision rate, the alert delay of each threat, CPU and RSS per minute.

    python benchmarks/soak_service.py [SECONDS]
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

from load import soak


def main() -> None:
    seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 600.0
    r = soak(Path(tempfile.mkdtemp()) / "soak.jsonl", seconds)
    print(f"wall {r['wall_s']:.0f} s, alive {r['alive']}, exit {r['exit']}")
    print(f"decisions {r['decisions_per_s']:.2f}/s, inputs {r['received_per_s']:.0f}/s, "
          f"tracks held at the end {r['tracks_at_end']}, CPU {r['cpu_pct']:.1f} % of a core")  # fmt: skip
    delays = [t["alert_s"] for t in r["threats"]]
    print(f"threats {len(delays)}, RA after (s): {delays}")
    print("RSS per minute (MiB):", [round(m, 1) for t, m in r["rss_mib"] if t % 60 < 1])
    print("rejected:", r["rejected"])


if __name__ == "__main__":
    main()
