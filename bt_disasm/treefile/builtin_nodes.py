"""Node types every tree file may use besides the disassembly behaviours: a sim-time timeout, blackboard
conditions written as data, and BehaviorTree.CPP's built-in nodes (:mod:`.btcpp`).

Why here and not in py_trees: py_trees' ``Timeout`` reads the wall clock, which in a simulation that
runs faster (or slower) than real time fires at the wrong moment; and py_trees' blackboard checks take
Python callables or objects, which a tree file cannot spell. These are ordinary PortsMixin classes, so
the loader validates them like any behaviour (:data:`BUILTIN_NODES` is what a registry adds).

Both need nothing at construction; ``SimTimeout`` needs a clock at ``setup()``: either
``clock=<callable returning sim seconds>`` or ``services=<object with .world.time>`` (what the
executor passes to ``tree.setup``).

No ``from __future__ import annotations``: py_trees converts constructor arguments with the
constructor's runtime type hints.
"""

import enum
import operator
from collections.abc import Callable
from typing import Any

import py_trees
from py_trees.ports import NoDataAvailable, PortInformation, PortsMixin
from py_trees.ports_utils import convert_str_to_type

Status = py_trees.common.Status


class SimTimeout(PortsMixin, py_trees.decorators.Decorator):
    """FAILURE (stopping the child) once the child has run ``duration`` seconds of *sim* time; otherwise
    the child's status. Same semantics as py_trees' ``Timeout``, but on the simulation clock."""

    BT_NODE_KIND = "Decorator"
    INPUT_PORTS = {
        "duration": PortInformation(data_type=float, required=True,
                                    description="sim-time seconds the child may stay RUNNING"),
    }
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour,
                 behaviour_class_name: str | None = None, **kwargs: Any) -> None:
        super().__init__(name=name, child=child, behaviour_class_name=behaviour_class_name, **kwargs)
        self.clock: Callable[[], float] | None = None
        self.finish_time = 0.0

    def setup(self, **kwargs: Any) -> None:
        """Take the sim clock: ``clock=`` (a callable) or ``services=`` (uses ``services.world.time``)."""
        clock = kwargs.get("clock")
        services = kwargs.get("services")
        if clock is None and services is not None:
            def clock() -> float:
                return float(services.world.time)
        if not callable(clock):
            raise RuntimeError(f"{self.name}: SimTimeout.setup() needs clock=<callable> or services=<Services>")
        self.clock = clock

    def _now(self) -> float:
        if self.clock is None:
            raise RuntimeError(f"{self.name}: SimTimeout was ticked before setup() gave it a clock")
        return self.clock()

    def initialise(self) -> None:
        self.finish_time = self._now() + float(self.get_input("duration"))
        self.feedback_message = ""

    def update(self) -> py_trees.common.Status:
        now = self._now()
        if self.decorated.status == Status.RUNNING and now >= self.finish_time:
            self.feedback_message = "timed out (sim time)"
            self.decorated.stop(Status.INVALID)
            return Status.FAILURE
        if self.decorated.status == Status.RUNNING:
            self.feedback_message = f"{self.finish_time - now:.2f} s of sim time left"
        return self.decorated.status


class Comparison(enum.Enum):
    """The operators a :class:`Compare` condition may use (by symbol or by name)."""

    eq = "=="
    ne = "!="
    lt = "<"
    le = "<="
    gt = ">"
    ge = ">="
    contains = "contains"  # `expected` is an element (or substring) of the value
    exists = "exists"  # the key holds a value; `expected` is ignored


_OPERATORS: dict[Comparison, Callable[[Any, Any], bool]] = {
    Comparison.eq: operator.eq,
    Comparison.ne: operator.ne,
    Comparison.lt: operator.lt,
    Comparison.le: operator.le,
    Comparison.gt: operator.gt,
    Comparison.ge: operator.ge,
    Comparison.contains: operator.contains,
}


def coerce_like(text: str, sample: Any) -> Any:
    """Convert the tree file's literal *text* to the type of the blackboard value it is compared with.

    Numbers compare as numbers (``"0.5"`` against an int is fine), booleans accept true/false, strings
    stay strings; for containers (``contains``) the element type of the first element is used.
    """
    if isinstance(sample, bool):
        target: type = bool
    elif isinstance(sample, int | float):
        target = float if not isinstance(sample, int) or any(c in text.lower() for c in ".e") else int
    elif isinstance(sample, str):
        return text
    elif isinstance(sample, list | tuple | set | frozenset) and sample:
        return coerce_like(text, next(iter(sample)))
    else:
        return text
    ok, value = convert_str_to_type(text, target)
    if not ok:
        raise ValueError(f"'{text}' is not a {target.__name__}")
    return value


class Compare(PortsMixin, py_trees.behaviour.Behaviour):
    """SUCCESS if ``value <op> expected`` holds, else FAILURE; FAILURE too while ``value`` has no data.

    ``expected`` is a literal, converted to the type of the value read (no code is evaluated).
    """

    BT_NODE_KIND = "Condition"
    INPUT_PORTS = {
        "value": PortInformation(data_type=object, required=True,
                                 description="the blackboard value to test; bind it to a {key}"),
    }
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def __init__(self, name: str, op: Comparison = Comparison.eq, expected: str = "",
                 behaviour_class_name: str | None = None, **kwargs: Any) -> None:
        super().__init__(name=name, behaviour_class_name=behaviour_class_name, **kwargs)
        self.op = op if isinstance(op, Comparison) else Comparison(op)
        self.expected = str(expected)

    def update(self) -> py_trees.common.Status:
        try:
            value = self.get_input("value")
        except NoDataAvailable:
            self.feedback_message = "no value on the blackboard"
            return Status.FAILURE
        if self.op is Comparison.exists:
            return Status.SUCCESS
        try:
            expected = coerce_like(self.expected, value)
            holds = bool(_OPERATORS[self.op](value, expected))
        except (TypeError, ValueError) as e:
            self.feedback_message = f"cannot compare {value!r} {self.op.value} {self.expected!r}: {e}"
            return Status.FAILURE
        self.feedback_message = f"{value!r} {self.op.value} {expected!r}: {holds}"
        return Status.SUCCESS if holds else Status.FAILURE


from .btcpp import BTCPP_NODES  # noqa: E402  (BT.CPP's built-ins: part of the file format, like these)

BUILTIN_NODES: dict[str, type] = {"SimTimeout": SimTimeout, "Compare": Compare, **BTCPP_NODES}
