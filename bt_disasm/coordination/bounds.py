"""How much faster N robots could be than one on a pack: the bounds bench prints beside each speed-up.

Why: a speed-up target means little without what the pack leaves room for. Two things cap it however well
the robots share the work. Nothing starts before the cover is off (Amdahl's serial part). And whatever lies on
an object or fastens it must be lifted before that object can be picked: a stack of five cells is five picks
one after the other, however many robots stand round it (the pack's critical path).

Both are timed by one robot's run on the pack (its per-object reach, grasp and carry), so they are estimates,
not proofs: N robots' bins may lie nearer than one robot's, and arms side by side also get in each other's way,
which no bound here counts.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..validation.geometry import must_go_before, resting_on

if TYPE_CHECKING:
    from ..config import PackConfig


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
