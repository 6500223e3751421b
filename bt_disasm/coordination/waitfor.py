"""The wait-for graph: robot A waits on robot B when B (where it rests, the corridor it claimed, what it holds)
is all that stands between A and its goal.

Why a graph: robots that each wait for another to move on wait forever when the others wait too (a cycle) or
when the one they wait for has nothing left to do (at rest and waiting on nobody). Both are visible here, and
``resolve`` names, by a deterministic rule, the one robot that must get out of the way.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class WaitEdge:
    waiter: str
    blocker: str
    what: str  # the goal it waits for ("pregrasp over leaf_cell#4")
    why: str  # "rest pose", "claimed corridor", "committed motion", ...
    since: float


@dataclass
class WaitForGraph:
    edges: dict[str, dict[str, WaitEdge]] = field(default_factory=dict)  # waiter -> blocker -> edge

    def wait(self, waiter: str, blockers: set[str] | frozenset[str], what: str, why: str, now: float) -> None:
        """``waiter`` now waits on exactly ``blockers``; an edge that was already there keeps its start time
        (the wait is continuous), edges to robots no longer in the way are dropped."""
        old = self.edges.get(waiter, {})
        new = {b: old[b] if b in old else WaitEdge(waiter, b, what, why, now) for b in sorted(blockers) if b != waiter}
        if new:
            self.edges[waiter] = new
        else:
            self.edges.pop(waiter, None)

    def clear(self, waiter: str) -> None:
        self.edges.pop(waiter, None)

    def waiting(self, robot: str) -> bool:
        return bool(self.edges.get(robot))

    def blockers(self, robot: str) -> list[str]:
        return list(self.edges.get(robot, {}))

    def waited_since(self, robot: str) -> float | None:
        es = self.edges.get(robot)
        return min(e.since for e in es.values()) if es else None

    def all_edges(self) -> list[WaitEdge]:
        return [e for es in self.edges.values() for e in es.values()]

    def cycle_from(self, start: str) -> list[str] | None:
        """A cycle reachable from ``start`` (its robots in order), or None."""
        path: list[str] = []
        on_path: set[str] = set()
        done: set[str] = set()

        def visit(n: str) -> list[str] | None:
            path.append(n)
            on_path.add(n)
            for m in sorted(self.edges.get(n, {})):
                if m in on_path:
                    return path[path.index(m) :]
                if m not in done:
                    found = visit(m)
                    if found:
                        return found
            path.pop()
            on_path.discard(n)
            done.add(n)
            return None

        return visit(start)

    def sinks_from(self, start: str) -> list[str]:
        """Robots reachable from ``start`` that wait on nobody (where a chain of waits ends)."""
        seen, stack, out = {start}, [start], []
        while stack:
            n = stack.pop()
            nxt = sorted(self.edges.get(n, {}))
            if not nxt and n != start:
                out.append(n)
            for m in nxt:
                if m not in seen:
                    seen.add(m)
                    stack.append(m)
        return sorted(out)

    def resolve(
        self, now: float, bound_s: float, at_rest: set[str], can_yield: set[str], order: list[str], yielding: set[str] = frozenset(),
        idle: set[str] = frozenset(),
    ) -> tuple[str, str, str] | None:
        """The robot that must get out of the way now, as (yielder, beneficiary, reason), or None.

        A waiter counts once it has waited ``bound_s``. Rule, in the cell's robot ``order`` (earlier robots have
        priority, so the same situation always resolves the same way):
        - a cycle of robots all at rest: its member of lowest priority that can yield;
        - a robot it waits on that is itself at rest (idle, or waiting in turn): that robot (of several, the
          one of lowest priority);
        - else a chain of waits ending in a robot at rest that waits on nobody (idle): that robot;
        robots still moving are waited for (their motion ends), and so is a wait that involves a robot already
        ``yielding`` (it is being resolved).

        ``idle``: robots standing still that found nothing to take. A wait on them alone counts at once, and they
        count as at rest at once: the bound is for robots that pause between moves and go on by themselves, and a
        robot with nothing to take does not (four robots round a cover that only one has a bin for: the one that
        takes it waited the bound for a neighbour's home pose before that neighbour was told to move)."""
        rank = {n: i for i, n in enumerate(order)}
        for waiter in sorted(self.edges, key=lambda n: (self.waited_since(n), rank.get(n, len(rank)))):
            since, blockers = self.waited_since(waiter), self.blockers(waiter)
            on_idle = bool(blockers) and all(b in idle for b in blockers)
            if since is None or waiter in yielding or not on_idle and (now - since < bound_s or waiter not in at_rest):
                continue
            cycle = self.cycle_from(waiter)
            if cycle is not None:
                if not all(n in at_rest for n in cycle) or any(n in yielding for n in cycle):
                    continue
                able = [n for n in cycle if n in can_yield]
                if not able:
                    continue
                yielder = max(able, key=lambda n: rank.get(n, len(rank)))
                i = cycle.index(yielder)
                waiting_on_it = cycle[i - 1]  # the member whose wait it is in
                return yielder, waiting_on_it, "cycle " + " -> ".join(cycle + [cycle[0]])
            if any(b in yielding for b in blockers):
                continue
            direct = [b for b in blockers if (b in at_rest or b in idle) and b in can_yield]
            if direct:
                yielder = max(direct, key=lambda n: rank.get(n, len(rank)))
                state = "waits on others itself" if self.waiting(yielder) else "waits on nobody"
                return yielder, waiter, f"{waiter} waits on {yielder}, which is at rest and {state}"
            sinks = self.sinks_from(waiter)
            if any(s in yielding for s in sinks):
                continue
            for sink in sinks:
                if sink in at_rest and sink in can_yield:
                    return sink, waiter, f"{waiter} waits on {sink}, which is at rest and waits on nobody"
        return None

    def describe(self, now: float) -> list[str]:
        return [f"{e.waiter} waits on {e.blocker} ({e.why}) for {e.what} since t={e.since:.1f} s ({now - e.since:.1f} s)" for e in self.all_edges()]
