"""How much faster N robots could be than one on a pack: the bounds bench prints beside each speed-up.

Why: a speed-up target means little without what the pack leaves room for. Two things cap it however well
the robots share the work. Nothing starts before the cover is off (Amdahl's serial part). And whatever lies on
an object or fastens it must be lifted before that object can be picked: a stack of five cells is five picks
one after the other, however many robots stand round it (the pack's critical path).

Both are timed by one robot's run on the pack (its per-object reach, grasp and carry), so they are estimates,
not proofs: N robots' bins may lie nearer than one robot's, and arms side by side also get in each other's way,
which no bound here counts.

Between that bound and what a cell reaches lies a third figure, ``scheduled_s``: the shortest makespan found
by scheduling the one robot's picks over N robots that never get in each other's way, each object taken only by
a robot with a bin for it and in reach, the next one under a lifted object begun only once the lift is done.
It is a schedule, not a bound (a better one may exist), but it counts what the bound leaves out: whole picks
that cannot be split among robots, the cover only one robot has a bin for, the lift before the next cell.
"""

from __future__ import annotations

import math
import random
from typing import TYPE_CHECKING

from ..validation.geometry import must_go_before, resting_on

if TYPE_CHECKING:
    from ..config import CellConfig, PackConfig


def must_go_first(pack: PackConfig) -> dict[str, set[str]]:
    """Object -> the objects that must be lifted before it can be picked: what covers it (``covers``, "*" for
    all), what fastens it (``holds``) and what rests on it (stacks, which the pack file does not declare)."""
    first = {n: set(before) for n, before in must_go_before(pack).items()}
    for upper, lowers in resting_on(pack).items():
        for lower in lowers:
            first[lower].add(upper)
    return first


def critical_path_s(objects: list[dict], first: dict[str, set[str]]) -> float | None:
    """The longest chain of picks the precedence forces, timed by one run's objects (rows with ``t_start``,
    ``t_grasp``, ``t_end``): an object's reach and grasp (``t_start`` to ``t_grasp``) can begin once everything
    that must go first has been grasped; its carry and drop (``t_grasp`` to ``t_end``) follow. None unless every
    object was removed (an unfinished run times nothing)."""
    rows = {o["name"]: o for o in objects}
    if not rows or any(o.get("t_grasp") is None or o.get("t_end") is None or o.get("t_start") is None for o in rows.values()):
        return None
    grasped: dict[str, float] = {}

    def earliest_grasp(name: str, seen: frozenset[str] = frozenset()) -> float:
        if name not in grasped:
            o = rows[name]
            before = [earliest_grasp(p, seen | {name}) for p in first.get(name, ()) if p in rows and p not in seen]
            grasped[name] = max(before, default=0.0) + (o["t_grasp"] - o["t_start"])
        return grasped[name]

    return max(earliest_grasp(n) + rows[n]["t_end"] - rows[n]["t_grasp"] for n in rows)


def speedup_bound(t1_s: float, n: int, serial_s: float | None = None, critical_s: float | None = None) -> float:
    """The most ``n`` robots could gain over one robot's makespan ``t1_s``: no faster than the serial part plus
    the rest shared out (Amdahl), nor than the critical path."""
    fastest = t1_s / n
    if serial_s is not None:
        fastest = max(fastest, serial_s + (t1_s - serial_s) / n)
    if critical_s is not None:
        fastest = max(fastest, critical_s)
    return t1_s / fastest if fastest > 0 else float(n)


def takers(cell: CellConfig, pack: PackConfig, reach_fraction: float) -> dict[str, list[str]]:
    """Object -> the robots of ``cell`` that could take it: a bin for its class and its top in reach."""
    from ..config import reach_report

    reach = reach_report(cell, pack, reach_fraction)
    return {o.name: [r for r in reach[o.name] if cell.has_bin(r, o.object_class)] for o in pack.objects}


def scheduled_s(objects: list[dict], first: dict[str, set[str]], takers: dict[str, list[str]], robots: list[str],
                tries: int = 200, seed: int = 0) -> float | None:
    """The shortest makespan found for ``robots`` doing one robot's picks (rows with ``t_start``, ``t_grasp``,
    ``t_lifted`` (lift and twist done) and ``t_end``, as its run timed them) without ever getting in each
    other's way: list scheduling, the robot free first taking the available object of the longest chain of
    picks still behind it (then ``tries`` - 1 more times with those chains' lengths jittered by up to 20 %, the
    best kept; ``seed`` makes it repeatable). An object is available once all of ``first`` before it have been
    lifted; ``takers`` says which robots may take it. None unless every object was removed, or if some object
    has no taker."""
    rows = {o["name"]: o for o in objects}
    keys = ("t_start", "t_grasp", "t_lifted", "t_end")
    if not rows or any(o.get(k) is None for o in rows.values() for k in keys):
        return None
    if any(not takers.get(n) for n in rows):
        return None
    reach = {n: o["t_grasp"] - o["t_start"] for n, o in rows.items()}
    clear = {n: max(0.0, o["t_lifted"] - o["t_grasp"]) for n, o in rows.items()}
    rest = {n: o["t_end"] - o["t_grasp"] for n, o in rows.items()}
    before = {n: [p for p in first.get(n, ()) if p in rows and p != n] for n in rows}
    after = {n: [m for m in rows if n in before[m]] for n in rows}
    chain: dict[str, float] = {}

    def behind(n: str, seen: frozenset[str] = frozenset()) -> float:
        if n not in chain:
            chain[n] = reach[n] + max(clear[n] + max((behind(m, seen | {n}) for m in after[n] if m not in seen), default=0.0), rest[n])
        return chain[n]

    rng = random.Random(seed)
    best = math.inf
    for k in range(max(1, tries)):
        prio = {n: behind(n) * (1.0 if k == 0 else rng.uniform(0.8, 1.2)) for n in rows}
        free = {r: 0.0 for r in robots}
        lifted: dict[str, float] = {}
        left = sorted(rows, key=lambda n: (-prio[n], n))
        end = 0.0
        while left:
            pick = None
            for r in sorted(free, key=lambda r: (free[r], r)):
                for n in left:
                    if r in takers[n] and all(p in lifted for p in before[n]):
                        start = max([free[r]] + [lifted[p] for p in before[n]])
                        if pick is None or start < pick[0] - 1e-9:
                            pick = (start, r, n)
                        break
            if pick is None:
                return None  # a cycle of "must go first": no schedule
            start, r, n = pick
            grasp = start + reach[n]
            lifted[n] = grasp + clear[n]
            free[r] = grasp + rest[n]
            end = max(end, free[r])
            left.remove(n)
            if end >= best:
                break
        else:
            best = min(best, end)
    return best
