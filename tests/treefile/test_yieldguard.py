"""The default yield guard (bt_disasm.treefile.yieldguard): a tree for several robots with no YieldRequested
gets one round each robot's subtree; a tree that has its own is left as written. What the guard does in an
episode is tested in tests/test_coordination_episodes.py (the wide tray, with a user's first tree)."""

import xml.etree.ElementTree as ET
from pathlib import Path

import btcpp_harness as harness

from bt_disasm.resources import resolve_named
from bt_disasm.treefile import build_tree, parse_tree_file
from bt_disasm.treefile.commands import export_xml
from bt_disasm.treefile.plugins import extended_registry
from bt_disasm.treefile.yieldguard import add_yield_guards

SIMPLE = Path(__file__).resolve().parents[1] / "data" / "user_trees" / "simple.yaml"
ROBOTS = ["ur10_1", "ur10_2", "ur10_3"]
REGISTRY = extended_registry(entry_points=False)


def _shape(elem: ET.Element) -> tuple:
    return (elem.tag, elem.get("goal"), tuple(_shape(c) for c in elem))


def test_each_robots_subtree_of_a_tree_without_a_yield_node_is_guarded():
    doc = parse_tree_file(SIMPLE, ROBOTS)
    assert add_yield_guards(doc, REGISTRY) == doc.yield_guarded == ROBOTS
    assert add_yield_guards(doc, REGISTRY) == []  # once guarded, it has a YieldRequested
    guards = doc.trees["Main"].findall("./Parallel/Selector")
    assert [g.get("name") for g in guards] == [f"{r}_yield_guard" for r in ROBOTS]
    for robot, guard in zip(ROBOTS, guards):
        asked, work = list(guard)
        assert guard.get("memory") == asked.get("memory") == "false"  # both checked every tick
        assert _shape(asked) == ("Sequence", None, (("YieldRequested", None, ()), ("Sequence", None, (
            ("ReleaseReservations", None, ()), ("PlanMove", "park", ()), ("AwaitRelease", None, ())))))
        assert {e.get("robot") for e in asked.iter() if e.tag not in ("Sequence",)} == {robot}
        assert (work.tag, work.get("ID"), work.get("robot")) == ("SubTree", "Worker", robot)
        # a problem in the inserted nodes points at the PerRobot line that made them
        assert doc.location(guard).line == doc.location(work).line == 12
    root = build_tree(doc, REGISTRY)  # builds what was guarded, and guards nothing twice
    assert [c.name for c in root.children] == [f"robots.{r}_yield_guard" for r in ROBOTS]


def test_one_robot_a_tree_with_its_own_yield_node_or_a_registry_without_the_nodes_is_left_as_written():
    assert add_yield_guards(parse_tree_file(SIMPLE, ["ur10_1"]), REGISTRY) == []
    assert add_yield_guards(parse_tree_file(SIMPLE, ROBOTS), {}) == []  # the tree language alone knows no robots
    for shipped in ("disassembly", "paper_alternating"):
        doc = parse_tree_file(resolve_named(shipped, "trees"), ROBOTS)
        build_tree(doc, REGISTRY)
        assert doc.yield_guarded == []
        assert not [e for e in doc.root.iter() if (e.get("name") or "").endswith("_yield_guard")]


def test_the_guarded_tree_builds_in_btcpp_in_its_own_reactive_nodes():
    doc = parse_tree_file(SIMPLE, ROBOTS[:2])
    assert "yield_guard" not in export_xml(doc, REGISTRY)  # the file as written (a BT.CPP file comes back as it was)
    build_tree(doc, REGISTRY)  # what `bt-disasm show` and a run do
    text = export_xml(doc, REGISTRY)
    root = ET.fromstring(text.split("\n", 1)[1])
    guards = [e for e in root.iter("ReactiveFallback") if e.get("name", "").endswith("_yield_guard")]
    assert [[c.tag for c in g] for g in guards] == [["ReactiveSequence", "SubTree"]] * 2
    status = harness.load(text).tree.tick_exactly_once()
    assert status in (harness.bt.NodeStatus.RUNNING, harness.bt.NodeStatus.SUCCESS, harness.bt.NodeStatus.FAILURE)


INLINE = """\
main_tree_to_execute: Main
trees:
  Main:
    Parallel:
      name: robots
      policy: success_on_all
      children:
        - Sequence:
            name: first
            children:
              - Perceive: {name: look, robot: ur10_1}
              - WaitSim: {name: pause}
        - Sequence:
            name: second
            children:
              - Perceive: {name: look, robot: ur10_2}
              - WaitSim: {name: pause}
        - SubTree: {ID: Helper, name: helper}
  Helper:
    Sequence:
      name: both
      children:
        - Perceive: {name: look, robot: ur10_1}
        - Perceive: {name: look2, robot: ur10_2}
"""


def test_a_branch_written_out_for_one_robot_is_guarded_and_one_the_main_tree_cannot_tell_is_not(tmp_path):
    path = tmp_path / "inline.yaml"
    path.write_text(INLINE)
    doc = parse_tree_file(path, ROBOTS[:2])
    build_tree(doc, REGISTRY)
    assert doc.yield_guarded == ["ur10_1", "ur10_2"]
    branches = doc.trees["Main"].find("Parallel")
    assert [(e.tag, e.get("name")) for e in branches] == [("Selector", "ur10_1_yield_guard"), ("Selector", "ur10_2_yield_guard"),
                                                          ("SubTree", "helper")]  # whom Helper acts for is not the main tree's to say
    assert [list(g)[1].get("name") for g in list(branches)[:2]] == ["first", "second"]
    assert doc.location(branches[0]).line == 8  # the line of the branch it guards
