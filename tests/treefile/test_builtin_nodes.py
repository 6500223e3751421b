"""SimTimeout runs on the sim clock, Compare tests blackboard values given as data (no eval)."""

import py_trees
import pytest

from bt_disasm.treefile import TreeFileError, load_tree
from bt_disasm.treefile.builtin_nodes import BUILTIN_NODES, Compare, SimTimeout, coerce_like

Status = py_trees.common.Status


class Clock:
    def __init__(self) -> None:
        self.t = 0.0

    def __call__(self) -> float:
        return self.t


@pytest.fixture
def nodes(registry):
    return {**registry, **BUILTIN_NODES}


class Running(py_trees.behaviour.Behaviour):
    def update(self) -> Status:
        return Status.RUNNING


def test_sim_timeout_fails_after_sim_seconds_not_wall_seconds(write, nodes):
    path = write("t.yaml", """
        trees:
          Main:
            SimTimeout:
              name: limit
              duration: 2.5
              child: {Wait: {name: w, seconds: 1}}
        """)
    root = load_tree(path, [], nodes)
    assert isinstance(root, SimTimeout)
    # swap the leaf for one that keeps running, so only the timeout can end it
    root.children[0] = root.decorated = Running(name="run")
    root.decorated.parent = root
    clock = Clock()
    tree = py_trees.trees.BehaviourTree(root)
    tree.setup(clock=clock)
    tree.tick()
    assert root.status is Status.RUNNING
    clock.t = 2.4
    tree.tick()
    assert root.status is Status.RUNNING
    clock.t = 2.5
    tree.tick()
    assert root.status is Status.FAILURE and root.decorated.status is Status.INVALID


def test_sim_timeout_takes_the_clock_from_services_and_its_duration_from_a_parameter(write, nodes):
    path = write("t.yaml", """
        trees:
          Main:
            _ports: {limit: 1}
            SimTimeout: {duration: "{limit}", child: Fail}
        """)
    root = load_tree(path, [], nodes, overrides={"limit": "4"})

    class World:
        time = 10.0

    class Services:
        world = World()

    root.setup(services=Services())
    root.tick_once()
    assert root.finish_time == pytest.approx(14.0)
    assert root.status is Status.FAILURE  # the child failed: passed through


def test_sim_timeout_without_clock_says_so():
    node = SimTimeout(name="t", child=Running(name="r"))
    with pytest.raises(RuntimeError, match="clock"):
        node.setup()


@pytest.mark.parametrize("op, expected, value, result", [
    ("==", "3", 3, True), ("eq", "3", 4, False), ("!=", "a", "b", True), ("<", "0.5", 0, True),
    ("<=", "2", 2.0, True), (">", "10", 3, False), (">=", "true", True, True), ("contains", "2", [1, 2], True),
    ("contains", "x", "abc", False), ("exists", "", {"anything": 1}, True),
])
def test_compare_converts_the_literal_to_the_value_type(write, nodes, op, expected, value, result):
    path = write("c.yaml", f"""
        trees:
          Main:
            Compare: {{value: "{{v}}", op: "{op}", expected: "{expected}"}}
        """)
    root = load_tree(path, [], nodes)
    assert op in (root.op.value, root.op.name)
    py_trees.blackboard.Blackboard.set("/v", value)
    root.tick_once()
    assert root.status is (Status.SUCCESS if result else Status.FAILURE)


def test_compare_fails_without_data_or_with_incomparable_values(write, nodes):
    path = write("c.yaml", 'trees:\n  Main:\n    Compare: {value: "{v}", op: "<", expected: abc}\n')
    root = load_tree(path, [], nodes)
    root.tick_once()
    assert root.status is Status.FAILURE and "no value" in root.feedback_message
    py_trees.blackboard.Blackboard.set("/v", 3)
    root.tick_once()
    assert root.status is Status.FAILURE and "cannot compare" in root.feedback_message


def test_compare_mistakes_are_validation_errors(write, nodes, line_of):
    path = write("c.yaml", """
        trees:
          Main:
            Sequence:
              children:
                - Compare: {value: "{v}", op: "=~", expected: 1}
                - Compare: {value: 3, op: "=="}
        """)
    with pytest.raises(TreeFileError) as e:
        load_tree(path, [], nodes)
    messages = {(d.line, d.message) for d in e.value.errors}
    assert any(line == line_of(path, "=~") and "'=~' is not a valid Comparison" in m for line, m in messages)
    assert any(line == line_of(path, "value: 3") and "cannot be written as a literal" in m for line, m in messages)


def test_coerce_like():
    assert coerce_like("2", 1) == 2 and coerce_like("2.5", 1) == 2.5 and coerce_like("no", True) is False
    assert coerce_like("x", object()) == "x"
    with pytest.raises(ValueError):
        coerce_like("abc", 1.0)


def test_builtin_nodes_are_ports_classes():
    assert {"SimTimeout", "Compare", "ReactiveSequence", "RetryUntilSuccessful", "Parallel"} <= set(BUILTIN_NODES)
    assert Compare.BT_NODE_KIND == "Condition"
