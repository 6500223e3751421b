"""RankTargets: the paper's rule: class priority, then Euclidean distance, within 85% of the reach."""

from __future__ import annotations

import math

import numpy as np
import py_trees
from py_trees.ports import PortInformation

from bt_disasm.config import UR10_REACH_M
from bt_disasm.worldmodel import TrackState

from .base import ROBOT_PORT, DisasmBehaviour


class RankTargets(DisasmBehaviour):
    INPUT_PORTS = {
        "robot": ROBOT_PORT,
        "reach_fraction": PortInformation(data_type=float, required=False, default_value=0.85, description="of the 1.3 m UR10 reach"),
    }
    OUTPUT_PORTS = {"target": PortInformation(data_type=int, required=True, description="chosen track id")}

    def candidates(self) -> list:
        sv = self.sv
        rc = sv.cell.robot(self.robot)
        shoulder = np.array([rc.base_xyz[0], rc.base_xyz[1], rc.base_xyz[2] + 0.1273])
        reach = self.get_input("reach_fraction") * UR10_REACH_M
        priority = {c: i for i, c in enumerate(sv.pack.classes)}
        active = sv.model.active()
        if not active:
            return []
        # strict precedence by class: nothing of a lower class while a higher one is still in the pack
        top = min(priority.get(t.object_class, len(priority)) for t in active)
        out = []
        for t in active:
            if t.state != TrackState.DETECTED or priority.get(t.object_class, len(priority)) != top:
                continue
            if sv.model.covered(t) or np.linalg.norm(t.grasp_point - shoulder) > reach:
                continue
            out.append(t)
        base = np.array(rc.base_xyz)
        out.sort(key=lambda t: (math.dist(t.grasp_point, base), t.id))
        return out

    def update(self) -> py_trees.common.Status:
        cands = self.candidates()
        if not cands:
            self.feedback_message = "no reachable candidate"
            return py_trees.common.Status.FAILURE
        self._set_output("target", cands[0].id)
        self.feedback_message = f"target {cands[0].label}"
        return py_trees.common.Status.SUCCESS
