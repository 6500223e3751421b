"""VacuumGrasp: Cartesian approach to the grasp point, contact, attach, Cartesian lift, then the paper's twist.

SUCCESS comes once the lift and the twist are committed, not once they have run: the next behaviour (the move to
the bin) plans from where they end and is committed right behind them, so the other robots see this arm's whole
way out of the pack in time and move in behind it (pipelined picks) instead of waiting for it to stop."""

from __future__ import annotations

import math

import numpy as np
import py_trees
from py_trees.ports import PortInformation

from bt_disasm.perception.payload import ClassWeights
from bt_disasm.planning import pick
from bt_disasm.planning.errors import BlockedError, ConflictError, MotionError
from bt_disasm.sim.urdf import CUP_RADIUS
from bt_disasm.worldmodel import TrackState

from .base import ROBOT_PORT, TARGET_IN, DisasmBehaviour


class VacuumGrasp(DisasmBehaviour):
    """Descend onto the target, attach it by suction on contact (and weigh it: a weight its class cannot have
    changes the class, ``perception.payload``), commit the lift clear of the tray and the twist."""

    OBJECTS_ACCESS = "write"

    INPUT_PORTS = {
        "robot": ROBOT_PORT,
        "target": TARGET_IN,
        "twist_deg": PortInformation(data_type=float, required=False, default_value=30.0, description="twist about the tool axis after the lift"),
    }
    OUTPUT_PORTS = {}

    def initialise(self) -> None:
        self._phase = "descend"
        self._segment = None
        self._error = None
        self._pending = None
        self._retry_at = self.now
        self._keep_corridor = False
        self._guard = None
        sv, robot = self.sv, self.robot
        sv.grippers[robot].seal_failed = False  # GraspSealFailed tells of this attempt only
        self._track = self.objects.tracks.get(self.get_input("target"))
        self._held = self.holds(self.get_input("target"))  # grasped already (chosen again to be put away)
        if self._track is None:
            self._error = "unknown target"
            return
        if self._held:
            return
        # the target and what lies under it may be touched by the cup / held object on the vertical moves
        self._ignore = pick.stack_bodies(sv.motion, self.objects, self._track, self.params.hover_m)
        T = sv.motion.scene.arms[robot].kin.tool_pose(sv.motion.start_q(robot))
        self._above = T  # where the approach starts: the way back out if the cup finds nothing
        self._reason = None
        goal = pick.grasp_pose(self._track, T, self.params.hover_m)  # straight down from the pregrasp
        self._start(lambda: sv.motion.cartesian(robot, [goal], self._ignore, "approach"), "approach")

    def terminate(self, new_status: py_trees.common.Status) -> None:
        # the pick corridor claimed with the pregrasp is done with (unless a regrasp follows: the vacuum failed)
        if self.services is not None and not getattr(self, "_keep_corridor", False):
            self.sv.motion.scene.release(self.robot)
        if self.services is not None and getattr(self, "_guard", None) is not None:
            self.sv.grippers[self.robot].unguard()

    def _start(self, make, label: str, optional: bool = False) -> None:
        """Plan and commit a Cartesian segment; wait (RUNNING) while it conflicts with where others rest."""
        self._pending = (make, label, optional)
        self._give_up_at = self.now + self.params.conflict_give_up_s
        self._try()

    def _try(self) -> None:
        make, label, optional = self._pending
        try:
            self._segment = self.sv.motion.commit(self.robot, make(), label)
            self._pending = None
            if label == "approach":  # stop at once on a surface felt well above the target's top
                self._guard = self.sv.grippers[self.robot].guard(pick.guard_height(self._track, self.params.unseen_margin_m), self.params.guard_gap_m,
                                                                 touch_m=self.params.touch_m)
        except (ConflictError, BlockedError) as e:  # others rest or pick in the way: they move on
            if optional and isinstance(e, BlockedError):
                self._segment = self._pending = None
                self.sv.log("INFO", f"{self.robot}: skipping {label}: {e}")
                return
            self._segment = None
            if e.blockers:
                self.coordinator.blocked(self.robot, e.blockers, f"{label} ({self._track.label})", "in the way of the vertical move", self.now)
            self._retry_at = self.now + self.params.conflict_retry_s
            if self.now >= self._give_up_at:
                self._pending = None
                if not optional:
                    self._error = str(e)
        except MotionError as e:
            self._segment = None
            self._pending = None
            if optional:
                self.sv.log("INFO", f"{self.robot}: skipping {label}: {e}")
            else:
                self._error = str(e)
            if label == "approach":
                # no way down from the pregrasp, with no robot in the way: that says as much about the target as
                # a failure to reach it from home, so it counts towards giving it up (without, a pregrasp that
                # plans but whose descent grazes a wall was tried every few seconds until the watchdog)
                self.coordinator.hold_off(self.robot, self._track.id, self.now, blocked=False, from_home=True)

    def update(self) -> py_trees.common.Status:
        if self._held:
            self.feedback_message = "holds it already"
            return py_trees.common.Status.SUCCESS
        if self._pending is not None and self._pending[1] == "approach" and self.asked_to_yield():
            return self.fail("yielding: the coordinator asks this robot to get out of the way")
        if self._pending is not None and self._error is None and self.now >= self._retry_at:
            self._try()
        sv, robot = self.sv, self.robot
        while True:
            if self._error is not None:
                return self.fail(self._error)
            if self._segment is not None and self._segment.aborted and self._guard is not None and self._guard.tripped:
                if self._guard.touched:  # the face met early, not above the target's top: the cup is down
                    t, felt = self._guard.tripped
                    sv.log("INFO", f"{robot}: the cup met {self._track.label}'s face {(felt - self._track.grasp_point[2]) * 1000:.1f} mm "
                                   f"above its perceived grasp point at t={t:.2f} s")
                    self._segment = None
                    self._on_contact()
                else:
                    self._on_unseen()
                continue
            if self._segment is not None and self._segment.aborted:
                return self.fail("protective stop")
            if self._pending is not None:
                return py_trees.common.Status.RUNNING
            if self._phase in ("descend", "retreat") and self._segment is not None and self.now < self._segment.end:
                return py_trees.common.Status.RUNNING  # contact is felt only once the cup is down
            if self._phase == "descend":
                self._on_contact()
            elif self._phase == "retreat":
                return self.fail(self._reason)
            elif self._phase == "lift":
                self._phase = "twist"
                self._start(lambda: sv.motion.cartesian(robot, [self._twist], frozenset(), "twist"), "twist", optional=True)
            else:
                # lift and twist are committed: succeed now, not when they have run, so the move to the bin
                # is planned from where they end and committed behind them, and the other robots see this
                # arm's whole way out of the pack in time (they time their own moves in right behind it)
                sv.removals.lifted(robot, self._segment.end if self._segment is not None else self.now)
                return py_trees.common.Status.SUCCESS

    def _weigh(self, gripper) -> None:
        """What the cup lifts weighs as its class should (``perception.payload``); where it cannot be that class
        and can be only one other, the track takes that class, so the object goes to that class's bin."""
        tr, sv, robot = self._track, self.sv, self.robot
        kg = gripper.payload_kg()
        weights = ClassWeights.from_pack(sv.pack, self.params.payload_tolerance_kg)
        weighed = weights.weighed_class(tr.object_class, kg)
        if weighed is None:
            return
        if not sv.cell.has_bin(robot, weighed):
            sv.log("WARN", f"{robot}: {tr.label} weighs {kg:.2f} kg, as a {weighed}, not a {tr.object_class}; {robot} has no bin "
                           f"for {weighed}: it goes to the {tr.object_class} bin")
            return
        sv.log("INFO", f"{robot}: {tr.label} weighs {kg:.2f} kg on the cup, as a {weighed}, not a {tr.object_class}: "
                       f"it goes to the {weighed} bin")
        self.objects.reclassify(tr.id, weighed, weights.largest[weighed])

    def _on_unseen(self) -> None:
        """The guard stopped the approach on a surface above the target's top: something perception missed lies
        on the target. Back out the way it came; the target is to be looked at again before anyone picks it."""
        sv, robot, tr = self.sv, self.robot, self._track
        t, felt = self._guard.tripped
        self._guard = None
        sv.log("WARN", f"{robot}: the cup felt a surface {(felt - tr.top_z) * 1000:.0f} mm above the top of {tr.label} "
                       f"at t={t:.2f} s: something not seen lies on it; backing out to look again")
        tr.stale = True
        self.objects_written()
        self._reason = "something not seen lies on the target"
        self._segment = None
        self._back_out()

    def _back_out(self) -> None:
        """Retreat the way the approach came (to the pregrasp); the behaviour fails with ``_reason`` there."""
        sv, robot = self.sv, self.robot
        self._phase = "retreat"
        self._start(lambda: sv.motion.cartesian(robot, [self._above], self._ignore, "retreat"), "retreat")

    def _on_contact(self) -> None:
        """The cup is down: attach what it touches and commit the lift, or back out if it felt nothing."""
        sv, robot = self.sv, self.robot
        gripper = sv.grippers[robot]
        if self._guard is not None:
            gripper.unguard()
            self._guard = None
        touched = gripper.sense()
        attached = touched is not None and gripper.attach(touched)
        if touched is not None and not attached and gripper.seal_failed:
            # the cup felt the object but the vacuum did not seal (an injected fault): the track is right, so
            # the claim and the pick corridor stay for a regrasp from above (GraspSealFailed in the tree)
            self._reason = "the vacuum did not seal"
            self._keep_corridor = True
            self._back_out()
            return
        if touched is not None and not attached and gripper.held_fast:
            # the cup sealed and the object stayed down: the track is right, but something unseen holds it
            self._reason = "it would not come up: something not seen holds it down"
            self._track.object_name = touched  # for the report's reason
            self.coordinator.held_fast(self._track.id, self.now)
            self._back_out()
            return
        if not attached:
            # back out the way it came: left hovering in the pack, every later plan would start in
            # collision with the perceived target
            self._reason = "no contact at the suction cup"
            # the cup was where the track says the top face is and felt nothing: that track is wrong (a
            # stale or misplaced detection, or a phantom); a look that finds the object elsewhere makes a fresh
            # track, one that sees the same thing there again is refused. Within half the cup's radius of its
            # centre, a top face level with the cup would have touched it
            self.objects.felt_nothing(self._track.id, CUP_RADIUS / 2)
            self.objects_written()
            self._back_out()
            return
        tr = self._track
        tr.object_name = touched
        self._weigh(gripper)
        T_now = sv.motion.scene.arms[robot].kin.tool_pose(sv.motion.start_q(robot))
        tr.grasp_tool_yaw = math.atan2(T_now[1, 0], T_now[0, 0])
        self.objects.set_state(tr.id, TrackState.GRASPED, robot)
        self.objects_written()
        sv.removals.approached(robot, tr.id, tr.object_class, self.now)
        sv.removals.grasped(robot, touched, self.now, tr.object_class)
        self.coordinator.grasped(robot)
        q = sv.motion.start_q(robot)
        sv.motion.scene.attach(robot, tr, q)
        sv.motion.sync()
        kin = sv.motion.scene.arms[robot].kin
        up = pick.lift_pose(sv.cell, sv.pack, kin.tool_pose(q))
        twist = up.copy()
        a = math.radians(self.get_input("twist_deg"))
        Rz = np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])
        twist[:3, :3] = up[:3, :3] @ Rz
        self._twist = twist
        self._phase = "lift"
        # straight up out of its resting place, the way the cup came down (pick.lift)
        self._start(lambda: pick.lift(sv.motion, sv.cell, sv.pack, self.objects, robot, tr, self.params.hover_m), "lift")
