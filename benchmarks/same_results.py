"""Do two episode reports hold the same results? Everything but the fields that time the host is compared.

    .venv/bin/python benchmarks/same_results.py BEFORE.json AFTER.json [MORE_BEFORE.json MORE_AFTER.json ...]

Why: a speed change must not change an episode (makespan, events, object times, path lengths, ...). The fields
left out measure this machine (``wall_s``, ``wall_time_s``, ``wall_breakdown_s``, the planning times
``median_ms``/``p95_ms``); everything else must be equal, floats bit for bit. Exit status 1 on any difference,
with the first differences listed.
"""

from __future__ import annotations

import json
import sys

HOST_TIMING = {"wall_s", "wall_time_s", "wall_breakdown_s", "median_ms", "p95_ms"}


def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if k not in HOST_TIMING}
    if isinstance(o, list):
        return [strip(v) for v in o]
    return o


def differences(a, b, path: str = "") -> list[str]:
    if type(a) is not type(b):
        return [f"{path}: {a!r:.80} != {b!r:.80}"]
    if isinstance(a, dict):
        out = []
        for k in sorted(set(a) | set(b)):
            out += [f"{path}.{k}: only on one side"] if k not in a or k not in b else differences(a[k], b[k], f"{path}.{k}")
        return out
    if isinstance(a, list):
        out = [f"{path}: {len(a)} != {len(b)} items"] if len(a) != len(b) else []
        for i, (x, y) in enumerate(zip(a, b)):
            out += differences(x, y, f"{path}[{i}]")
        return out
    return [] if a == b else [f"{path}: {a!r:.80} != {b!r:.80}"]


def main(argv: list[str]) -> int:
    if len(argv) < 2 or len(argv) % 2:
        print(__doc__, file=sys.stderr)
        return 2
    ok = True
    for before, after in zip(argv[::2], argv[1::2]):
        with open(before) as fa, open(after) as fb:
            d = differences(strip(json.load(fa)), strip(json.load(fb)))
        print(f"{before} vs {after}: " + ("identical" if not d else f"{len(d)} differences"))
        for line in d[:20]:
            print("  " + line)
        ok &= not d
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
