"""Conditions the trees recover from injected faults with (``--faults``; see docs/trees.md, "Faults and recovery").

They only read what the simulator's side of fault injection has set: whether this robot has stopped for good,
and whether its last grasp felt the object but the vacuum did not seal. Without faults both always fail, so a
tree that uses them runs exactly as one that does not.
"""

from __future__ import annotations

import py_trees

from .base import ROBOT_PORT, DisasmBehaviour


class RobotDown(DisasmBehaviour):
    """SUCCESS once this robot has stopped for good (a ``robot_down`` fault); FAILURE while it works. Placed
    first in a reactive Selector over the robot's work, it halts that work at once and ends the branch."""

    BT_NODE_KIND = "Condition"

    INPUT_PORTS = {"robot": ROBOT_PORT}
    OUTPUT_PORTS = {}
    OBJECTS_ACCESS = None

    def update(self) -> py_trees.common.Status:
        faults = self.sv.faults
        if faults is not None and faults.is_down(self.robot):
            self.feedback_message = f"down since t={faults.down[self.robot]:.1f} s"
            return py_trees.common.Status.SUCCESS
        return py_trees.common.Status.FAILURE


class GraspSealFailed(DisasmBehaviour):
    """SUCCESS when this robot's last grasp felt the object but the vacuum did not seal (a ``grasp`` fault): the
    track is right and still claimed, the arm is back above it, so a regrasp may follow at once."""

    BT_NODE_KIND = "Condition"

    INPUT_PORTS = {"robot": ROBOT_PORT}
    OUTPUT_PORTS = {}
    OBJECTS_ACCESS = None

    def update(self) -> py_trees.common.Status:
        failed = self.sv.grippers[self.robot].seal_failed
        return py_trees.common.Status.SUCCESS if failed else py_trees.common.Status.FAILURE
