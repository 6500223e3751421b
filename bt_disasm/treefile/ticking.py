"""The episode's ``BehaviourTree``: py_trees' own, less a walk of the whole tree per tick that nothing uses.

Why: ``py_trees.trees.BehaviourTree.tick`` (2.6.0) walks every node after each tick to run the *full* visitors
(``visitor.full``), even when there are none; the walk is a recursive generator, so it costs a generator frame
per node and level (about 0.35 s of a default episode's 2163 ticks over a 112-node tree). Our visitors
(``RunStats`` of ``--show-tree``) are not full. This subclass walks the tree only when a full visitor is there,
and is otherwise the same tick: the same handlers and visitors called in the same order.
"""

from __future__ import annotations

import typing

import py_trees


class LeanBehaviourTree(py_trees.trees.BehaviourTree):
    def tick(
        self,
        pre_tick_handler: typing.Callable[[py_trees.trees.BehaviourTree], None] | None = None,
        post_tick_handler: typing.Callable[[py_trees.trees.BehaviourTree], None] | None = None,
    ) -> None:
        """py_trees' ``BehaviourTree.tick``; the post-tick walk only for full visitors, if any."""
        if pre_tick_handler is not None:
            pre_tick_handler(self)
        for handler in self.pre_tick_handlers:
            handler(self)
        for visitor in self.visitors:
            visitor.initialise()

        for node in self.root.tick():
            for visitor in [visitor for visitor in self.visitors if not visitor.full]:
                node.visit(visitor)

        full = [visitor for visitor in self.visitors if visitor.full]
        if full:
            for node in self.root.iterate():
                for visitor in full:
                    node.visit(visitor)

        for visitor in self.visitors:
            visitor.finalise()
        for handler in self.post_tick_handlers:
            handler(self)
        if post_tick_handler is not None:
            post_tick_handler(self)
        self.count += 1
