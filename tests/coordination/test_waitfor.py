"""The wait-for graph: cycles and idle blockers are found and resolved by one deterministic rule; robots
still moving, or waits shorter than the bound, are left alone."""

from bt_disasm.coordination import WaitForGraph

ORDER = ["r1", "r2", "r3", "r4"]


def _graph(*edges, since=0.0) -> WaitForGraph:
    g = WaitForGraph()
    by_waiter: dict[str, set[str]] = {}
    for a, b in edges:
        by_waiter.setdefault(a, set()).add(b)
    for a, bs in by_waiter.items():
        g.wait(a, bs, "pregrasp", "rest pose", since)
    return g


def test_a_two_robot_cycle_makes_the_lower_priority_robot_yield():
    g = _graph(("r1", "r2"), ("r2", "r1"))
    assert g.cycle_from("r1") == ["r1", "r2"]
    yielder, beneficiary, reason = g.resolve(2.0, 1.5, {"r1", "r2"}, {"r1", "r2"}, ORDER)
    assert (yielder, beneficiary) == ("r2", "r1") and "cycle" in reason


def test_the_same_situation_always_resolves_the_same_way():
    a = _graph(("r1", "r2"), ("r2", "r3"), ("r3", "r1"))
    b = _graph(("r3", "r1"), ("r1", "r2"), ("r2", "r3"))
    ra = a.resolve(5.0, 1.5, set(ORDER), set(ORDER), ORDER)
    rb = b.resolve(5.0, 1.5, set(ORDER), set(ORDER), ORDER)
    assert ra[0] == rb[0] == "r3"


def test_a_robot_that_cannot_yield_is_passed_over():
    g = _graph(("r1", "r2"), ("r2", "r1"))
    assert g.resolve(2.0, 1.5, {"r1", "r2"}, {"r1"}, ORDER)[0] == "r1"  # r2 holds an object
    assert g.resolve(2.0, 1.5, {"r1", "r2"}, set(), ORDER) is None


def test_waits_shorter_than_the_bound_are_left_alone():
    g = _graph(("r1", "r2"), ("r2", "r1"), since=1.0)
    assert g.resolve(2.0, 1.5, {"r1", "r2"}, {"r1", "r2"}, ORDER) is None
    assert g.resolve(2.6, 1.5, {"r1", "r2"}, {"r1", "r2"}, ORDER) is not None


def test_a_blocker_that_is_moving_is_waited_for():
    g = _graph(("r1", "r2"))
    assert g.resolve(9.0, 1.5, {"r1"}, {"r1", "r2"}, ORDER) is None  # r2 moves: its motion ends
    assert g.resolve(9.0, 1.5, {"r1", "r2"}, {"r1", "r2"}, ORDER)[:2] == ("r2", "r1")  # r2 idle: it yields


def test_a_blocker_at_rest_yields_even_when_it_waits_itself():
    g = _graph(("r1", "r2"), ("r2", "r3"))
    assert g.resolve(9.0, 1.5, {"r1", "r2"}, set(ORDER), ORDER)[0] == "r2"  # r3 moves; r2 just stands there


def test_a_chain_of_waits_ends_at_the_idle_robot_when_the_blocker_cannot_move():
    g = _graph(("r1", "r2"), ("r2", "r3"))
    assert g.sinks_from("r1") == ["r3"]
    assert g.resolve(9.0, 1.5, {"r1", "r2", "r3"}, {"r1", "r3"}, ORDER)[0] == "r3"  # r2 holds an object


def test_a_wait_involving_a_robot_already_yielding_is_not_resolved_twice():
    g = _graph(("r1", "r2"), ("r2", "r1"))
    assert g.resolve(9.0, 1.5, {"r1", "r2"}, {"r1"}, ORDER, yielding={"r2"}) is None


def test_a_continued_wait_keeps_its_start_and_a_cleared_one_is_gone():
    g = WaitForGraph()
    g.wait("r1", {"r2"}, "pregrasp", "rest pose", 1.0)
    g.wait("r1", {"r2", "r3"}, "pregrasp", "rest pose", 4.0)
    assert g.edges["r1"]["r2"].since == 1.0 and g.edges["r1"]["r3"].since == 4.0
    g.wait("r1", {"r3"}, "pregrasp", "rest pose", 5.0)
    assert g.blockers("r1") == ["r3"]
    g.clear("r1")
    assert not g.waiting("r1") and g.describe(6.0) == []


def test_a_wait_on_robots_with_nothing_to_take_is_resolved_at_once():
    g = _graph(("r1", "r2"), since=0.0)
    # r2 found nothing to take: it stands still of its own accord, so r1 need not wait the bound to see it go on
    assert g.resolve(0.0, 1.5, set(), {"r1", "r2"}, ORDER, idle={"r2"})[:2] == ("r2", "r1")
    # a robot merely pausing between moves is given the bound, as before
    assert g.resolve(0.0, 1.5, {"r1", "r2"}, {"r1", "r2"}, ORDER) is None
    # one idle blocker among others still moving: the wait is the others' too, and they go on by themselves
    g = _graph(("r1", "r2"), ("r1", "r3"), since=0.0)
    assert g.resolve(0.0, 1.5, set(), set(ORDER), ORDER, idle={"r2"}) is None
    # an idle robot holding an object cannot yield: nothing is decided for it
    assert _graph(("r1", "r2")).resolve(0.0, 1.5, set(), {"r1"}, ORDER, idle={"r2"}) is None
