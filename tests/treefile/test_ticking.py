"""LeanBehaviourTree ticks as py_trees' BehaviourTree does: same statuses, same visits, same handler calls."""

import py_trees

from bt_disasm.treefile.ticking import LeanBehaviourTree


class _Visitor(py_trees.visitors.VisitorBase):
    def __init__(self, full: bool):
        super().__init__(full=full)
        self.log: list[str] = []

    def initialise(self) -> None:
        self.log.append("init")

    def finalise(self) -> None:
        self.log.append("fin")

    def run(self, behaviour) -> None:
        self.log.append(f"{behaviour.name}:{behaviour.status.value}")


def _root() -> py_trees.behaviour.Behaviour:
    seq = py_trees.composites.Sequence("seq", memory=True)
    seq.add_children([py_trees.behaviours.Success("a"), py_trees.behaviours.Running("b"), py_trees.behaviours.Success("c")])
    sel = py_trees.composites.Selector("sel", memory=False)
    sel.add_children([py_trees.behaviours.Failure("f"), seq])
    return sel


def _trace(cls) -> tuple[list, list, list, list]:
    tree = cls(_root())
    calls: list[str] = []
    tree.add_pre_tick_handler(lambda t: calls.append(f"pre{t.count}"))
    tree.add_post_tick_handler(lambda t: calls.append(f"post{t.count}"))
    part, full = _Visitor(full=False), _Visitor(full=True)
    tree.visitors += [part, full]
    statuses = []
    for _ in range(3):
        tree.tick()
        statuses.append([n.status for n in tree.root.iterate()])
    return statuses, part.log, full.log, calls


def test_same_ticks_visits_and_handlers_as_py_trees():
    assert _trace(LeanBehaviourTree) == _trace(py_trees.trees.BehaviourTree)


def test_without_full_visitors_the_tree_is_not_walked(monkeypatch):
    tree = LeanBehaviourTree(_root())
    part = _Visitor(full=False)
    tree.visitors.append(part)
    walks = []
    monkeypatch.setattr(py_trees.composites.Selector, "iterate", lambda self, *a: walks.append(1) or iter(()))
    tree.tick()
    assert walks == [] and "f:FAILURE" in part.log and tree.root.status == py_trees.common.Status.RUNNING
