"""hexrotor-attack: fly the helix with intruders in the domain and write the attack table of ``docs/reliability.md``.

    hexrotor-attack --out docs/reliability.md

One flight per case and clock mode (:mod:`hexrotor_control.tools.attack.table`); the table
is printed, and with ``--out`` written between its markers in that file. Exit 1 when a
flight did not hold: error above 0.05 m, a non-zero exit, the intruder not named, or the
analysis of the bag not printing the bringup's table.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

from hexrotor_control.tools.attack.table import CASES, MODES, fly, replace_table, table_lines

#: what every flight must hold to (the issue's bound on the helix after the transient)
MAX_ERROR = 0.05


def main(argv: list[str] | None = None) -> int:
    """Entry point ``hexrotor-attack``."""
    ap = argparse.ArgumentParser(prog="hexrotor-attack", description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", help="file whose attack table is rewritten (docs/reliability.md)")
    ap.add_argument("--domain-id", type=int, default=170, help="ROS domain id of the flights (one after another)")
    ap.add_argument("--only", type=int, nargs="*", help="only these cases (indexes: 0 none, 1-5 valid-looking on each input, 6 the flood)")
    ap.add_argument("--modes", nargs="+", choices=MODES, default=list(MODES))
    a = ap.parse_args(argv)
    cases = [c for i, c in enumerate(CASES) if not a.only or i in a.only]
    flights = []
    with tempfile.TemporaryDirectory(prefix="hexrotor-attack-") as tmp:
        for kind, topics in cases:
            for mode in a.modes:
                f = fly(kind, topics, mode, a.domain_id, Path(tmp))
                print(f"{kind} {','.join(topics)} {mode}: {f.status}, {f.error:.4f} m, exit {f.code}, {f.refused} refused", flush=True)
                flights.append(f)
                if a.out:  # after each flight: a long run stopped part way keeps the rows it flew
                    out = Path(a.out)
                    out.write_text(replace_table(out.read_text(encoding="utf-8"), table_lines(flights)), encoding="utf-8")
    print("\n".join(table_lines(flights)))
    if a.out:
        print(f"written: {a.out}")
    held = [f.error <= MAX_ERROR and f.code == 0 and f.named_in_output and f.named_in_diagnostics and f.same_table for f in flights]
    bad = [f for f, ok in zip(flights, held) if f.kind != "none" and not ok]
    for f in bad:
        print(f"error: {f.kind} on {', '.join(f.topics)} ({f.mode}) did not hold:\n{f.output[-3000:]}", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
