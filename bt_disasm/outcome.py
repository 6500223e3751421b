"""How an episode ended, and why each object that is not in its right bin is not: the report's verdict.

Why apart from the executor: the report used to say SUCCESS for a tree that ended with an object left, and one
mark for "not removed" and "wrong bin". Here the verdict (``complete``: every object in its right bin, no
collision) and a reason per object are decided from what the run left behind, in one place the printed summary,
the JSON and the exit status share.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .config import CellConfig, PackConfig

# why an episode ended
END_TREE = "tree"  # the tree returned SUCCESS or FAILURE
END_STALL = "stall"  # the no-progress watchdog
END_TIME_LIMIT = "time limit"
END_INTERRUPTED = "interrupted"  # Ctrl-C / SIGTERM

# why an object is not in its right bin, most specific first
REASONS = ("wrong bin", "dropped outside a bin", "held", "no bin", "unreachable", "robot down", "held down", "given up",
           "covered",
           "never seen", "stall", "interrupted", "time limit", "tree ended")

EVENTS_KEPT = 5000  # the report keeps the whole event list up to this many, else its tail (and says how many)


def blockers(pack: PackConfig, name: str, gone: set[str], on: Mapping[str, list[str]] | None = None) -> list[str]:
    """The objects still in place that cover, fasten or rest on ``name`` (``on``: what each object rests on,
    ``validation.geometry.resting_on``)."""
    out = []
    for o in pack.objects:
        if o.name == name or o.name in gone:
            continue
        if name in o.holds or name in o.covers or "*" in o.covers or (on is not None and name in on[o.name]):
            out.append(o.name)
    return out


def object_reasons(cell: CellConfig, pack: PackConfig, objects: Iterable[Mapping], *, removed: Mapping[str, bool],
                   held: Mapping[str, str], end: str, downed: Iterable[str] = (),
                   in_way_of_down: Iterable[str] = (), given_up: Iterable[str] = (),
                   never_seen: Iterable[str] = (), held_down: Iterable[str] = ()) -> dict[str, str | None]:
    """``{object: reason}`` with None for an object in its right bin; ``held`` maps object -> robot holding it,
    ``downed`` the robots that are out of the run (faults), ``in_way_of_down`` the objects the robots still up
    left to downed robots (in their way, out of the others' reach, or dropped outside the tray by a robot going
    down), ``given_up`` the objects every robot that could take them gave up (no way to reach them, again and
    again: ``CoordinationParams.give_up_tries``), ``held_down`` those a cup sealed on that would not come up (something
    nobody has seen holds them down; left by every robot until something is removed), ``never_seen`` the objects left uncovered that no track ever lay on
    (perception never found them: a class or shape it was not trained on), ``end`` one of the END_* values."""
    from .config import reach_report
    from .validation.geometry import resting_on

    downed, in_way_of_down, given_up, never_seen = set(downed), set(in_way_of_down), set(given_up), set(never_seen)
    held_down = set(held_down)
    reach = reach_report(cell, pack, cell.coordination.reach_fraction)
    gone = {n for n, r in removed.items() if r} | set(held)
    on = resting_on(pack)
    out: dict[str, str | None] = {}
    for o in objects:
        name, cls = o["name"], o["class"]
        if o["in_correct_bin"]:
            out[name] = None
        elif o["bin"] is not None:
            out[name] = "wrong bin"
        elif removed.get(name):
            out[name] = "dropped outside a bin"
        elif name in held:
            out[name] = "held"
        elif not any(b.object_class == cls for b in cell.bins):
            out[name] = "no bin"
        elif not any(cell.has_bin(r, cls) for r in reach[name]):
            out[name] = "unreachable"
        elif all(r in downed for r in reach[name] if cell.has_bin(r, cls)) or name in in_way_of_down:
            out[name] = "robot down"
        elif name in held_down:
            out[name] = "held down"
        elif name in given_up:
            out[name] = "given up"
        elif blockers(pack, name, gone, on):
            out[name] = "covered"
        elif name in never_seen and end in (END_TREE, END_STALL):  # not "not yet": a time limit cut it short
            out[name] = "never seen"
        elif end == END_STALL:
            out[name] = "stall"
        elif end == END_INTERRUPTED:
            out[name] = "interrupted"
        elif end == END_TIME_LIMIT:
            out[name] = "time limit"
        else:
            out[name] = "tree ended"
    return out


def kept_events(events: list) -> tuple[list, int]:
    """The events a report keeps (all, or the last EVENTS_KEPT) and how many there were."""
    return (events if len(events) <= EVENTS_KEPT else events[-EVENTS_KEPT:]), len(events)


def end_message(report: Mapping) -> str | None:
    """One line saying how an unfinished run ended (None when it is complete)."""
    if report.get("complete"):
        return None
    left = [o for o in report["objects"] if o.get("reason")]
    counts: dict[str, int] = {}
    for o in left:
        counts[o["reason"]] = counts.get(o["reason"], 0) + 1
    why = ", ".join(f"{n} {r}" for r, n in counts.items())
    head = {
        END_TIME_LIMIT: f"TIME LIMIT reached at t={report['sim_time_s']:.1f} s",
        END_INTERRUPTED: f"INTERRUPTED at t={report['sim_time_s']:.1f} s",
        END_STALL: f"STALLED at t={report['sim_time_s']:.1f} s",
    }.get(report.get("end", END_TREE), f"the tree ended {report['status']} at t={report['sim_time_s']:.1f} s")
    text = f"{head}: {report['in_correct_bin']}/{report['total']} objects in their right bin"
    if why:
        text += f"; not: {why}"
    if report.get("collisions"):
        text += f"; {report['collisions']} collision(s)"
    return text
