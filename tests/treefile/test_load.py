"""Loading YAML tree files into py_trees trees: structure, namespaces, ticking, XML round trip."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterator

import py_trees
import pytest
from py_trees.parsers.behaviour_tree_xml import parse_behaviour_tree_xml
from py_trees.ports_utils import strip_trailing_uuid4

from bt_disasm.treefile import TreeFileError, build_tree, load_tree, parse_tree_file, to_xml, validate

ROBOTS = ["r1", "r2"]

MAIN = """
main_tree_to_execute: Main
trees:
  Main:
    Sequence:
      name: main
      memory: true
      children:
        - PerRobot: {ID: Worker, shared: "{shared}"}
        - Reader: {name: final, inp: "{shared}"}
  Worker:
    _ports: {robot: ""}
    Sequence:
      name: work
      memory: true
      children:
        - Reader: {name: before, inp: "{target}"}
        - Writer: {name: write, value: "{robot}", out: "{target}"}
        - Reader: {name: after, inp: "{target}"}
        - Writer: {name: publish, value: "{robot}", out: "{shared}"}
        - Inverter:
            name: not_failing
            child: Fail
        - SubTree: {ID: Measuring, name: measuring, n: 3}
  Measuring:
    _ports: {n: 1}
    Measure: {name: measure, count: "{n}", total: "{total}"}
"""


def preorder(node: py_trees.behaviour.Behaviour) -> Iterator[py_trees.behaviour.Behaviour]:
    yield node
    for child in node.children:
        yield from preorder(child)


def structure(tree: py_trees.behaviour.Behaviour) -> list[tuple[str, str]]:
    """(class name, node name without py_trees' UUID suffix), parents before children."""
    return [(type(n).__name__, strip_trailing_uuid4(n.name)) for n in preorder(tree)]


def by_name(tree: py_trees.behaviour.Behaviour) -> dict[str, py_trees.behaviour.Behaviour]:
    return {strip_trailing_uuid4(n.name): n for n in tree.iterate()}


def test_per_robot_tree_has_expected_structure(write, registry):
    tree = load_tree(write("main.yaml", MAIN), ROBOTS, registry)
    worker = [
        ("Sequence", "main.{r}.work"),
        ("Reader", "main.{r}.work.before"),
        ("Writer", "main.{r}.work.write"),
        ("Reader", "main.{r}.work.after"),
        ("Writer", "main.{r}.work.publish"),
        ("Inverter", "main.{r}.work.not_failing"),
        ("Fail", "main.{r}.work.not_failing.Fail"),
        ("Measure", "main.{r}.work.measuring.measure"),
    ]
    expected = [("Sequence", "main")]
    for robot in ROBOTS:
        expected += [(cls, name.format(r=robot)) for cls, name in worker]
    expected.append(("Reader", "main.final"))
    assert structure(tree) == expected
    nodes = by_name(tree)
    assert nodes["main.r1.work.before"].subtree_namespace == "/r1"
    assert nodes["main.r2.work.write"].subtree_namespace == "/r2"
    assert nodes["main.r1.work.measuring.measure"].subtree_namespace == "/r1/measuring"
    assert nodes["main.final"].subtree_namespace == "/"


def test_ticking_keeps_robots_apart_but_shares_keys_passed_down(write, registry):
    tree = load_tree(write("main.yaml", MAIN), ROBOTS, registry)
    tree.tick_once()
    assert tree.status == py_trees.common.Status.SUCCESS
    nodes = by_name(tree)
    # Each robot's `{target}` lives in its own namespace: r2 does not see what r1 wrote.
    assert nodes["main.r1.work.before"].seen is None
    assert nodes["main.r1.work.after"].seen == "r1"
    assert nodes["main.r2.work.before"].seen is None
    assert nodes["main.r2.work.after"].seen == "r2"
    bb = py_trees.blackboard.Blackboard
    assert bb.get("/r1/target") == "r1"
    assert bb.get("/r2/target") == "r2"
    # `{shared}` is passed down from the main tree, so both robots write the main tree's `/shared`.
    assert bb.get("/shared") == "r2"
    assert nodes["main.final"].seen == "r2"
    # Literal SubTree values reach typed ports, overriding the tree's `_ports` default.
    assert nodes["main.r1.work.measuring.measure"].got == (0.5, 3)
    assert bb.get("/r1/measuring/total") == pytest.approx(1.5)


def test_tree_port_defaults_and_typed_literals(write, registry):
    path = write("typed.yaml", """
        trees:
          Main:
            _ports: {h: 0.25}
            Sequence:
              children:
                - Measure: {name: from_default, height: "{h}", count: 4, total: "{a}"}
                - Measure: {name: literal, height: 2, count: 0x10, total: "{b}"}
                - Measure: {name: port_default, count: 1, total: "{c}"}
                - Wait: {name: wait, seconds: 0.5}
        """)
    tree = load_tree(path, [], registry)
    tree.tick_once()
    nodes = by_name(tree)
    assert nodes["from_default"].got == (0.25, 4)
    assert nodes["literal"].got == (2.0, 16)  # YAML ints (hex too) become XML strings, then ints again
    assert nodes["port_default"].got == (0.5, 1)
    assert nodes["wait"].seconds == 0.5  # constructor argument, converted by py_trees' type hints


def test_builtin_composites_and_decorators(write, registry):
    path = write("decorators.yaml", """
        trees:
          Main:
            _ports: {limit: 2.5}
            Parallel:
              name: par
              policy: success_on_all
              children:
                - Selector: {name: sel, memory: false, children: [Fail, {Writer: {value: x, out: "{o}"}}]}
                - Repeat: {name: rep, num_success: 3, child: {Reader: {inp: "{o}"}}}
                - Retry: {name: retry, num_failures: 2, child: Fail}
                - OneShot: {name: once, policy: ON_COMPLETION, child: Fail}
                - Timeout: {name: timeout, duration: "{limit}", child: Fail}
                - FailureIsSuccess: {name: fis, child: Fail}
        """)
    tree = load_tree(path, [], registry)
    nodes = by_name(tree)
    assert isinstance(nodes["par"], py_trees.composites.Parallel)
    assert isinstance(nodes["par"].policy, py_trees.common.ParallelPolicy.SuccessOnAll)
    assert isinstance(nodes["par.sel"], py_trees.composites.Selector) and nodes["par.sel"].memory is False
    assert nodes["par.rep"].num_success == 3
    assert nodes["par.retry"].num_failures == 2
    assert nodes["par.once"].policy is py_trees.common.OneShotPolicy.ON_COMPLETION
    assert nodes["par.timeout"].duration == 2.5
    assert isinstance(nodes["par.fis"], py_trees.decorators.FailureIsSuccess)


def test_to_xml_is_btcpp_v4_and_matches_py_trees_own_parser(write, registry, tmp_path):
    doc = parse_tree_file(write("main.yaml", MAIN), ROBOTS)
    text = to_xml(doc)
    root = ET.fromstring(text.split("\n", 1)[1])
    assert root.tag == "root"
    assert root.attrib == {"BTCPP_format": "4", "main_tree_to_execute": "Main"}
    assert [bt.get("ID") for bt in root.findall("BehaviorTree")] == ["Main", "Worker", "Measuring"]
    subtrees = root.find("BehaviorTree[@ID='Main']/Sequence").findall("SubTree")
    assert [st.attrib for st in subtrees] == [
        {"ID": "Worker", "name": r, "robot": r, "shared": "{shared}"} for r in ROBOTS
    ]
    assert root.find("BehaviorTree[@ID='Worker']").get("robot") == ""

    xml_path = tmp_path / "exported.xml"
    xml_path.write_text(text)
    ours = structure(build_tree(doc, registry))
    py_trees.blackboard.Blackboard.clear()
    theirs = structure(parse_behaviour_tree_xml(str(xml_path), node_registry=registry))
    assert theirs == ours
    py_trees.blackboard.Blackboard.clear()
    # ... and the exported XML reads back through our own XML reader the same way.
    assert structure(load_tree(xml_path, ROBOTS, registry)) == ours


def test_includes_merge_trees_relative_to_the_including_file(write, registry, tmp_path):
    (tmp_path / "lib").mkdir()
    write("lib/workers.yaml", """
        include: [leaves.xml]
        trees:
          Worker:
            Sequence: {children: [{SubTree: {ID: Leafy, name: leafy}}]}
        """)
    write("lib/leaves.xml", """
        <root BTCPP_format="4">
          <BehaviorTree ID="Leafy"><Writer value="v" out="{x}"/></BehaviorTree>
        </root>
        """)
    main = write("main.yaml", """
        include: [lib/workers.yaml]
        trees:
          Main:
            Parallel: {policy: success_on_all, children: [{PerRobot: {ID: Worker}}]}
        """)
    doc = parse_tree_file(main, ROBOTS)
    assert doc.main_tree_id == "Main"  # the only tree of the main file itself
    assert list(doc.trees) == ["Main", "Worker", "Leafy"]
    tree = build_tree(doc, registry)
    tree.tick_once()
    assert py_trees.blackboard.Blackboard.get("/r2/leafy/x") == "v"


def test_validate_returns_nothing_for_a_good_file(write, registry):
    assert validate(parse_tree_file(write("main.yaml", MAIN), ROBOTS), registry) == []


def test_to_xml_refuses_a_document_with_unreadable_nodes(write):
    doc = parse_tree_file(write("bad.yaml", "trees:\n  Main:\n    {Fail: {}, name: x}\n"), [])
    with pytest.raises(TreeFileError):
        to_xml(doc)
