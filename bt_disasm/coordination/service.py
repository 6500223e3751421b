"""The coordinator: the one place that knows who waits on whom, who must yield, and whether the cell still
makes progress.

Behaviours report (``blocked``: only these robots stand in my way; ``committed``: I move again; ``grasped``),
and poll (``yield_order``: must I get out of the way?; ``released``: may I come back?). The executor calls
``update`` once a tick with what it sees of the robots; nothing here touches PyBullet.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .holdoffs import HoldOffs
from .params import CoordinationParams
from .waitfor import WaitForGraph
from .watchdog import StallWatchdog


@dataclass
class YieldOrder:
    robot: str
    beneficiary: str
    reason: str
    since: float
    grasps_at_order: int  # the beneficiary's grasp count when the order was given
    parked_at: float | None = None


@dataclass
class Coordinator:
    params: CoordinationParams
    robots: tuple[str, ...]  # the cell's order: earlier robots have priority when one must yield
    holdoffs: HoldOffs = field(default_factory=HoldOffs)
    graph: WaitForGraph = field(default_factory=WaitForGraph)
    orders: dict[str, YieldOrder] = field(default_factory=dict)
    watchdog: StallWatchdog | None = None
    grasps: dict[str, int] = field(default_factory=dict)
    last_commit: dict[str, float] = field(default_factory=dict)
    refreshed: dict[str, float] = field(default_factory=dict)  # waiter -> when its wait was last reported
    rest_since: dict[str, float] = field(default_factory=dict)  # robot -> since when it has stood still
    history: list[tuple[float, str]] = field(default_factory=list)  # (time, what was decided), for the log
    down: set[str] = field(default_factory=set)  # robots stopped for good (an injected fault): they cannot yield
    fixed: set[str] = field(default_factory=set)  # down robots that stand still and wait on nobody: obstacles for now
    failed_at: dict[str, bytes] = field(default_factory=dict)  # robot -> the start from which it last failed to reach a target
    held_down: set[int] = field(default_factory=set)  # tracks a cup sealed on that would not come up, until something is removed
    _removed: int = 0  # objects removed at the last update (a change ends the targets given up)
    out_of_work: set[str] = field(default_factory=set)  # robots that found no work left and have not moved since
    idle: set[str] = field(default_factory=set)  # robots whose last choice found nothing to take, until they choose or move

    def __post_init__(self) -> None:
        if self.watchdog is None:
            self.watchdog = StallWatchdog(self.params.stall_s)

    # ------------------------------------------------------------ reports from behaviours
    def blocked(self, robot: str, blockers: set[str] | frozenset[str], what: str, why: str, now: float) -> None:
        """Only ``blockers`` stand between ``robot`` and ``what``."""
        self.graph.wait(robot, set(blockers), what, why, now)
        self.refreshed[robot] = now

    def committed(self, robot: str, now: float) -> None:
        """``robot`` committed a motion: it waits on nobody now."""
        self.graph.clear(robot)
        self.refreshed.pop(robot, None)
        self.last_commit[robot] = now
        self.out_of_work.discard(robot)
        self.idle.discard(robot)
        self.holdoffs.moved_on(robot)

    def chose(self, robot: str, found: bool) -> None:
        """``robot`` chose a target (``found``) or found nothing to take now: such a robot stands still of its own
        accord, so a robot it is in the way of need not wait to see whether it goes on (``update``)."""
        if found:
            self.idle.discard(robot)
        else:
            self.idle.add(robot)

    def no_work_left(self, robot: str) -> list[str]:
        """``robot`` found no work left; the robots still up that have not found the same (empty: all may stop).
        Why: a robot whose tree ends stands where it stopped for good and cannot yield any more. On a pack none
        of it was tuned on, the alternating tree's ur10_1 found the last cell given up and ended at home; ur10_2
        then tried the cell again, and ur10_1's arm stood in the way of its descent until the watchdog."""
        self.out_of_work.add(robot)
        return [r for r in self.robots if r not in self.out_of_work and r not in self.down]

    def grasped(self, robot: str) -> None:
        self.grasps[robot] = self.grasps.get(robot, 0) + 1

    def hold_off(self, robot: str, track_id: int, now: float, blocked: bool, blockers: frozenset[str] = frozenset(),
                 from_home: bool = True) -> None:
        """Leave ``track_id`` alone for the blocked or the unreachable hold-off. For as long as the downed robots
        stand where they are, when only such robots (``blockers``) are in the way (nobody will move them out of
        the way: waiting for them waits for ever), or when, with a robot down, this one has failed to reach it
        from home ``down_give_up_tries`` times (it was the downed robot's to take; a failure from elsewhere, a
        posture wound round at a bin, says little about the target). With every robot up, ``give_up_tries``
        failures from home leave it until something is removed."""
        if blocked and blockers and set(blockers) <= self.fixed:
            if not self.holdoffs.is_held_by_down(robot, track_id):
                self.history.append((now, f"{robot} leaves #{track_id}: only {', '.join(sorted(blockers))} (down) stand in the way"))
            self.holdoffs.hold_for_good(robot, track_id, frozenset(blockers))
            return
        if not blocked and from_home and robot not in self.down:
            h, key = self.holdoffs, (robot, track_id)
            n = h.tries[key] = h.tries.get(key, 0) + 1
            if self.down and n >= self.params.down_give_up_tries:
                # the robots that are up cannot reach it, so retrying waits for ever; ended when a downed robot
                # moves (it may have stood in the way of the plan)
                if not h.is_held_by_down(robot, track_id):
                    self.history.append((now, f"{robot} leaves #{track_id}: failed to reach it {n} times with {', '.join(sorted(self.down))} down"))
                h.hold_for_good(robot, track_id, frozenset(self.down))
                return
            if not self.down and n >= self.params.give_up_tries:
                if not h.is_given_up(robot, track_id):
                    self.history.append((now, f"{robot} leaves #{track_id} until something is removed: failed to reach it {n} times from home"))
                h.give_up(robot, track_id)
                return
        secs = self.params.blocked_hold_s if blocked else self.params.unreachable_hold_s
        self.holdoffs.hold_off(robot, track_id, now + secs, now, blocked, blockers)

    def held_fast(self, track_id: int, now: float) -> None:
        """A cup sealed on the track's object and it would not come up: something holds it down that no robot has
        seen (a screw read as part of it, say). Every robot leaves it until something is removed; retrying sooner
        would fail the same way, and each look that finds it again would start the loop over."""
        self.history.append((now, f"every robot leaves #{track_id} until something is removed: it is held down"))
        self.held_down.add(track_id)
        for r in self.robots:
            self.holdoffs.give_up(r, track_id)

    def failed_from(self, robot: str, start: bytes) -> None:
        """``robot`` found no way to a target from ``start`` (its configuration, as bytes), no robot in the way."""
        self.failed_at[robot] = start

    def may_wait_at(self, robot: str, start: bytes) -> bool:
        """May ``robot`` wait where it stands for work in sight? Not where it has just failed to reach a target
        (a posture wound far round at a bin, say): the next target's plan would start there too; from home
        the planner has the whole cell in front of it."""
        return self.failed_at.get(robot) != start

    def left_to_down(self, track_id: int, takers: list[str]) -> bool:
        """Has every robot of ``takers`` (the live robots that could take the track) left it because only
        downed robots stand in its way? Then it is nobody's work."""
        return self.left_by_all(track_id, takers, down_only=True)

    def left_by_all(self, track_id: int, takers: list[str], down_only: bool = False) -> bool:
        """Has every robot of ``takers`` left the track, to downed robots or (unless ``down_only``) given up
        until something is removed? Then it is nobody's work now."""
        h = self.holdoffs
        return bool(takers) and all(h.is_held_by_down(r, track_id) or (not down_only and h.is_given_up(r, track_id)) for r in takers)

    # ------------------------------------------------------------ polls from behaviours
    def yield_order(self, robot: str) -> YieldOrder | None:
        return self.orders.get(robot)

    def parked(self, robot: str, now: float) -> None:
        o = self.orders.get(robot)
        if o is not None and o.parked_at is None:
            o.parked_at = now

    def cancel_yield(self, robot: str, now: float, why: str) -> None:
        if self.orders.pop(robot, None) is not None:
            self.history.append((now, f"{robot} cannot yield ({why})"))

    def released(self, robot: str) -> bool:
        return robot not in self.orders

    def robot_down(self, robot: str, now: float) -> None:
        """``robot`` stopped for good: it waits on nobody, is never told to yield, and yields no more."""
        self.down.add(robot)
        self.graph.clear(robot)
        self.refreshed.pop(robot, None)
        if self.orders.pop(robot, None) is not None:
            self.history.append((now, f"{robot} is down: its yield order ends"))

    # ------------------------------------------------------------ once a tick
    def update(self, now: float, at_rest: set[str], hands_free: set[str], removed: int) -> list[str]:
        """Drop waits nobody re-reported, end yield orders whose reason is gone, give a new one if the graph
        needs it, feed the watchdog. Returns what was decided this tick (for the log)."""
        p = self.params
        said: list[str] = []
        for r in self.robots:
            if r not in at_rest:
                self.rest_since.pop(r, None)
            else:
                self.rest_since.setdefault(r, now)
        # a robot counts as at rest for the graph once it has stood still the bound: one that pauses for a
        # drop or a look between moves goes on by itself
        settled = {r for r, t in self.rest_since.items() if now - t >= p.yield_after_s}
        if removed != self._removed:
            self._removed = removed
            self.held_down.clear()
            if self.holdoffs.scene_changed():
                said.append("something was removed: the targets given up are tried again")
        moving_down = self.down - at_rest
        if moving_down and self.holdoffs.moved(moving_down):
            said.append(f"{', '.join(sorted(moving_down))} (down) moved: what only they stood in the way of is tried again")
        self.fixed = {r for r in self.down if r in settled and not self.graph.waiting(r)}
        stale_after = p.blocked_hold_s + p.idle_poll_s + 1.0
        for waiter in [w for w, t in self.refreshed.items() if now - t > stale_after]:
            self.graph.clear(waiter)
            del self.refreshed[waiter]
        for robot, o in list(self.orders.items()):
            b = o.beneficiary
            done = self.grasps.get(b, 0) > o.grasps_at_order
            # it no longer waits on this robot and has stood still a while since: it does not need the room
            quiet_since = max(self.last_commit.get(b, o.since), o.since)
            moved_on = robot not in self.graph.blockers(b) and b in settled and now - quiet_since > p.yield_after_s
            if o.parked_at is not None and (done or moved_on) or now - o.since > p.park_hold_max_s:
                del self.orders[robot]
                why = "has its object" if done else "no longer waits on it" if moved_on else f"still waits; the order stood {p.park_hold_max_s:.0f} s, the most"
                said.append(f"{robot} may come back ({b} {why})")
        free = {r for r in hands_free if r not in self.orders and r not in self.down}
        idle = {r for r in self.idle if r in at_rest and r not in self.down}
        decided = self.graph.resolve(now, p.yield_after_s, settled, free, list(self.robots), set(self.orders), idle)
        if decided is not None:
            yielder, beneficiary, reason = decided
            self.orders[yielder] = YieldOrder(yielder, beneficiary, reason, now, self.grasps.get(beneficiary, 0))
            said.append(f"{yielder} yields to {beneficiary}: {reason}")
        self.watchdog.progress(removed, now)
        self.history += [(now, s) for s in said]
        return said

    def stalled(self, now: float) -> bool:
        return self.watchdog.stalled(now)

    def stall_report(self, now: float, tips: dict[str, str]) -> dict:
        """Who waits on whom and for what, and where each robot's tree stands."""
        waits = self.graph.describe(now)
        idle = self.params.stall_s
        parts = waits + [f"{r} at {tip}" for r, tip in tips.items()]
        return {
            "t": round(now, 3),
            "no_removal_for_s": round(now - self.watchdog.last_progress, 3),
            "message": f"nothing removed for {idle:.0f} s: " + "; ".join(parts),
            "waits": [vars(e) for e in self.graph.all_edges()],
            "robots": tips,
        }
