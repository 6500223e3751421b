"""BehaviorTree.CPP v4's own node vocabulary: its built-in nodes as py_trees behaviours, and the export to it.

Why: a tree file is BT.CPP v4 XML (or YAML that maps onto it), so a file written for BT.CPP or Groot2 must run
here with BT.CPP's meaning, and what ``bt-disasm show --format xml`` writes must load in BT.CPP itself. py_trees
has its own names for most of these nodes (``Selector``, ``Retry(num_failures)``, ``Parallel(policy)``, ...);
both vocabularies are accepted, and :func:`export_root` rewrites py_trees' names into BT.CPP's.

The classes are ordinary PortsMixin behaviours (validated like any registry node); BT.CPP's numeric parameters
are input ports, as in BT.CPP, so they may be literals or ``{key}`` references read when the node starts.
Where a BT.CPP tag is also a py_trees built-in (``Parallel``, ``Repeat``, ``Timeout``), the class accepts both
spellings: BT.CPP's ports, or py_trees' constructor argument. Deliberate differences from BT.CPP are listed
in docs/trees.md ("BehaviorTree.CPP v4, both ways").

No ``from __future__ import annotations``: py_trees converts constructor arguments with runtime type hints.
"""

import copy
import time
import xml.etree.ElementTree as ET
from collections.abc import Iterator, Sequence
from typing import Any

import py_trees
from py_trees.ports import NoDataAvailable, PortInformation, PortsMixin

from .diagnostics import did_you_mean

Status = py_trees.common.Status

# Every node BehaviorTree.CPP 4.8 registers in a new BehaviorTreeFactory (bt_factory.cpp).
BTCPP_BUILTINS = frozenset({
    "Fallback", "AsyncFallback", "Sequence", "AsyncSequence", "SequenceWithMemory", "Parallel", "ParallelAll",
    "ReactiveSequence", "ReactiveFallback", "IfThenElse", "WhileDoElse", "Inverter", "RetryUntilSuccessful",
    "KeepRunningUntilFailure", "Repeat", "Timeout", "Delay", "RunOnce", "ForceSuccess", "ForceFailure",
    "AlwaysSuccess", "AlwaysFailure", "Script", "ScriptCondition", "SetBlackboard", "Sleep", "UnsetBlackboard",
    "SubTree", "Precondition", "Switch2", "Switch3", "Switch4", "Switch5", "Switch6", "LoopInt", "LoopBool",
    "LoopDouble", "LoopString", "WasEntryUpdated", "SkipUnlessUpdated", "WaitValueUpdate",
})
# py_trees names that the export always writes as their BT.CPP twin (so they never need a model entry).
RENAMED = {"Selector": "Fallback", "Retry": "RetryUntilSuccessful", "FailureIsSuccess": "ForceSuccess",
           "SuccessIsFailure": "ForceFailure"}
# Attributes BT.CPP writes or reads that are not ports: Groot2 metadata (ignored) and scripting (unsupported).
METADATA_ATTRIBUTES = ("_uid", "_fullpath")
SCRIPT_ATTRIBUTES = ("_skipIf", "_successIf", "_failureIf", "_while", "_onSuccess", "_onFailure", "_onHalted",
                     "_post")
AUTOREMAP = "_autoremap"


def _port(data_type: type, description: str, default: Any = None, required: bool = True) -> PortInformation:
    return PortInformation(data_type=data_type, required=required and default is None, description=description,
                           default_value=default)


def _threshold(value: int, children: int) -> int:
    """BT.CPP's reading of a Parallel threshold: negative counts from the end (-1: all children)."""
    return max(children + value + 1, 0) if value < 0 else value


class _Parameters:
    """BT.CPP's numeric ports, read when the ports are set up (so a literal or a tree parameter is known right
    after building, as py_trees' constructor arguments are) and again each time the node starts (a ``{key}``
    is read then, as BT.CPP reads it). Subclasses say what the values mean in :meth:`apply`."""

    given_ports: frozenset[str] = frozenset()

    def setup_ports(self, port_remappings: dict | None = None, subtree_namespace: str = "/",
                    logger: Any = None) -> None:
        super().setup_ports(port_remappings, subtree_namespace, logger)  # type: ignore[misc]
        self.given_ports = frozenset(port_remappings or ())
        self.read_parameters(starting=False)

    def read_parameters(self, starting: bool = True) -> None:
        values: dict[str, Any] = {}
        for port in self.given_ports:
            try:
                values[port] = self.get_input(port)  # type: ignore[attr-defined]
            except NoDataAvailable:
                if starting:
                    raise
        self.apply(values)

    def apply(self, values: dict[str, Any]) -> None:
        raise NotImplementedError

    def initialise(self) -> None:
        self.read_parameters()
        super().initialise()  # type: ignore[misc]


# -- controls --------------------------------------------------------------------------------------------
class _Reactive:
    """BT.CPP's reactive composites are py_trees' Sequence and Selector without memory."""

    BT_NODE_KIND = "Control"
    INPUT_PORTS: dict[str, PortInformation] = {}
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def __init__(self, name: str, children: Sequence[py_trees.behaviour.Behaviour] | None = None,
                 behaviour_class_name: str | None = None, **kwargs: Any) -> None:
        super().__init__(name=name, memory=False, children=children,  # type: ignore[call-arg]
                         behaviour_class_name=behaviour_class_name, **kwargs)


class ReactiveSequence(_Reactive, PortsMixin, py_trees.composites.Sequence, register=False):
    """BT.CPP's ReactiveSequence: every tick starts again at the first child (py_trees: Sequence, memory false)."""


class ReactiveFallback(_Reactive, PortsMixin, py_trees.composites.Selector, register=False):
    """BT.CPP's ReactiveFallback: every tick starts again at the first child (py_trees: Selector, memory false)."""


PARALLEL_POLICIES = {"success_on_all": (-1, 1), "success_on_one": (1, 1)}


class Parallel(_Parameters, PortsMixin, py_trees.composites.Parallel, register=False):
    """BT.CPP's Parallel: SUCCESS once ``success_count`` children succeeded, FAILURE once ``failure_count`` failed
    (or success became impossible); finished children are not ticked again. Also takes py_trees' ``policy``."""

    BT_NODE_KIND = "Control"
    INPUT_PORTS = {
        "success_count": _port(int, "children that must succeed; -1: all", default=-1),
        "failure_count": _port(int, "children that must fail for FAILURE; -1: all", default=1),
    }
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def __init__(self, name: str, children: Sequence[py_trees.behaviour.Behaviour] | None = None,
                 policy: str = "", behaviour_class_name: str | None = None, **kwargs: Any) -> None:
        self.policy_name = policy  # py_trees' spelling, fixed when built; "" when BT.CPP's counts are used
        counts = PARALLEL_POLICIES.get(policy, (-1, 1))
        py_policy = (py_trees.common.ParallelPolicy.SuccessOnOne() if counts == (1, 1)
                     else py_trees.common.ParallelPolicy.SuccessOnAll())
        super().__init__(name=name, policy=py_policy, children=children, behaviour_class_name=behaviour_class_name,
                         **kwargs)
        self.counts = counts

    @classmethod
    def check_tree_attributes(cls, elem: ET.Element) -> list[tuple[str | None, str, str]]:
        """File-level checks the port types cannot express (called by the validator)."""
        problems: list[tuple[str | None, str, str]] = []
        policy = elem.get("policy")
        if policy is not None:
            if policy not in PARALLEL_POLICIES:
                hint = ("py_trees' builder cannot construct it (it needs the selected children)"
                        if policy == "success_on_selected" else did_you_mean(policy, PARALLEL_POLICIES)
                        or "or write BT.CPP's success_count/failure_count")
                problems.append(("policy", f"Parallel policy must be one of {', '.join(PARALLEL_POLICIES)}, "
                                           f"not '{policy}'", hint))
            for attr in ("success_count", "failure_count"):
                if attr in elem.attrib:
                    problems.append((attr, f"Parallel takes either py_trees' policy or BT.CPP's {attr}, not both",
                                     "success_on_all is success_count=-1, success_on_one is success_count=1"))
        children = len(elem)
        for attr in ("success_count", "failure_count"):
            try:
                need = _threshold(int(elem.get(attr, "0")), children)
            except ValueError:
                continue  # a key or a mistyped value: reported elsewhere
            if children and need > children:
                problems.append((attr, f"Parallel {attr}={elem.get(attr)} but it has only {children} children",
                                 "BT.CPP refuses it: the count can never be reached"))
        return problems

    def apply(self, values: dict[str, Any]) -> None:
        if not self.policy_name:
            self.counts = (int(values.get("success_count", -1)), int(values.get("failure_count", 1)))

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status != Status.RUNNING:
            for child in self.children:
                if child.status != Status.INVALID:
                    child.stop(Status.INVALID)
            self.current_child = None
            self.initialise()
        if not self.children:
            self.stop(Status.SUCCESS)
            yield self
            return
        n = len(self.children)
        need_success, need_failure = (_threshold(c, n) for c in self.counts)
        new_status = Status.RUNNING
        for child in self.children:
            if child.status not in (Status.SUCCESS, Status.FAILURE):  # finished children wait for the others
                yield from child.tick()
                self.current_child = child
            successes = sum(c.status == Status.SUCCESS for c in self.children)
            failures = sum(c.status == Status.FAILURE for c in self.children)
            if successes >= need_success:
                new_status = Status.SUCCESS
                break
            if failures >= need_failure or n - failures < need_success:
                new_status = Status.FAILURE
                break
        if new_status != Status.RUNNING:
            self.stop(new_status)
        self.status = new_status
        yield self


# -- decorators ------------------------------------------------------------------------------------------
def _either(elem: ET.Element, ours: str, theirs: str, tag: str) -> list[tuple[str | None, str, str]]:
    """Exactly one of BT.CPP's port *ours* and py_trees' argument *theirs* must be written."""
    if ours in elem.attrib and theirs in elem.attrib:
        return [(theirs, f"{tag} takes either BT.CPP's {ours} or py_trees' {theirs}, not both", "")]
    if ours not in elem.attrib and theirs not in elem.attrib:
        return [(None, f"required input port '{ours}' of '{tag}' is not set", f"or write py_trees' {theirs}")]
    return []


class Repeat(_Parameters, PortsMixin, py_trees.decorators.Repeat, register=False):
    """BT.CPP's Repeat: run the child ``num_cycles`` times (-1: forever) while it succeeds; FAILURE on its first
    failure. Also takes py_trees' ``num_success``."""

    BT_NODE_KIND = "Decorator"
    INPUT_PORTS = {"num_cycles": _port(int, "how many successful runs; -1: forever", required=False),
                   "num_success": _port(int, "py_trees' name for num_cycles", required=False)}
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour,
                 behaviour_class_name: str | None = None, **kwargs: Any) -> None:
        super().__init__(name=name, child=child, num_success=-1, behaviour_class_name=behaviour_class_name,
                         **kwargs)

    @classmethod
    def check_tree_attributes(cls, elem: ET.Element) -> list[tuple[str | None, str, str]]:
        return _either(elem, "num_cycles", "num_success", "Repeat")

    def apply(self, values: dict[str, Any]) -> None:
        self.num_success = int(values.get("num_cycles", values.get("num_success", self.num_success)))


class RetryUntilSuccessful(_Parameters, PortsMixin, py_trees.decorators.Retry, register=False):
    """BT.CPP's RetryUntilSuccessful: run the child up to ``num_attempts`` times (-1: until it succeeds)."""

    BT_NODE_KIND = "Decorator"
    INPUT_PORTS = {"num_attempts": _port(int, "attempts before FAILURE; -1: retry forever")}
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour,
                 behaviour_class_name: str | None = None, **kwargs: Any) -> None:
        super().__init__(name=name, child=child, num_failures=1, behaviour_class_name=behaviour_class_name,
                         **kwargs)

    def apply(self, values: dict[str, Any]) -> None:
        self.num_failures = int(values.get("num_attempts", self.num_failures))

    def update(self) -> py_trees.common.Status:
        if self.num_failures < 0 and self.decorated.status == Status.FAILURE:
            self.failures += 1
            self.feedback_message = f"attempt {self.failures} failed, retrying (no limit)"
            return Status.RUNNING
        return super().update()


class ForceSuccess(PortsMixin, py_trees.decorators.FailureIsSuccess, register=False):
    """BT.CPP's ForceSuccess: SUCCESS whenever the child finishes (py_trees: FailureIsSuccess)."""

    BT_NODE_KIND = "Decorator"
    INPUT_PORTS: dict[str, PortInformation] = {}
    OUTPUT_PORTS: dict[str, PortInformation] = {}


class ForceFailure(PortsMixin, py_trees.decorators.SuccessIsFailure, register=False):
    """BT.CPP's ForceFailure: FAILURE whenever the child finishes (py_trees: SuccessIsFailure)."""

    BT_NODE_KIND = "Decorator"
    INPUT_PORTS: dict[str, PortInformation] = {}
    OUTPUT_PORTS: dict[str, PortInformation] = {}


class KeepRunningUntilFailure(PortsMixin, py_trees.decorators.Decorator, register=False):
    """BT.CPP's KeepRunningUntilFailure: RUNNING (restarting the child) while it succeeds; FAILURE when it fails."""

    BT_NODE_KIND = "Decorator"
    INPUT_PORTS: dict[str, PortInformation] = {}
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def update(self) -> py_trees.common.Status:
        return Status.FAILURE if self.decorated.status == Status.FAILURE else Status.RUNNING


class Timeout(_Parameters, PortsMixin, py_trees.decorators.Timeout, register=False):
    """BT.CPP's Timeout: FAILURE (halting the child) once it has run ``msec`` milliseconds of wall-clock time.
    Also takes py_trees' ``duration`` (seconds). For simulated time use SimTimeout."""

    BT_NODE_KIND = "Decorator"
    INPUT_PORTS = {"msec": _port(int, "wall-clock milliseconds the child may run", required=False),
                   "duration": _port(float, "py_trees' spelling: wall-clock seconds", required=False)}
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    @classmethod
    def check_tree_attributes(cls, elem: ET.Element) -> list[tuple[str | None, str, str]]:
        return _either(elem, "msec", "duration", "Timeout")

    def apply(self, values: dict[str, Any]) -> None:
        if "msec" in values:
            self.duration = int(values["msec"]) / 1000.0
        elif "duration" in values:
            self.duration = float(values["duration"])


class Delay(_Parameters, PortsMixin, py_trees.decorators.Decorator, register=False):
    """BT.CPP's Delay: RUNNING for ``delay_msec`` milliseconds of wall-clock time, then the child's status."""

    BT_NODE_KIND = "Decorator"
    INPUT_PORTS = {"delay_msec": _port(int, "wall-clock milliseconds to wait before ticking the child")}
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour,
                 behaviour_class_name: str | None = None, **kwargs: Any) -> None:
        super().__init__(name=name, child=child, behaviour_class_name=behaviour_class_name, **kwargs)
        self.ready_at = 0.0
        self.delay_s = 0.0

    def apply(self, values: dict[str, Any]) -> None:
        self.delay_s = int(values.get("delay_msec", 0)) / 1000.0

    def initialise(self) -> None:
        super().initialise()
        self.ready_at = time.monotonic() + self.delay_s

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status != Status.RUNNING:
            self.initialise()
        if time.monotonic() < self.ready_at:
            self.status = Status.RUNNING
            self.feedback_message = f"{self.ready_at - time.monotonic():.2f} s to wait"
            yield self
            return
        yield from super().tick()

    def update(self) -> py_trees.common.Status:
        return self.decorated.status


class RunOnce(PortsMixin, py_trees.decorators.OneShot, register=False):
    """BT.CPP's RunOnce with ``then_skip="false"``: run the child until it finishes once, then keep returning
    that status (py_trees: OneShot, policy ON_COMPLETION)."""

    BT_NODE_KIND = "Decorator"
    INPUT_PORTS: dict[str, PortInformation] = {}
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour, then_skip: bool = True,
                 behaviour_class_name: str | None = None, **kwargs: Any) -> None:
        super().__init__(name=name, child=child, policy=py_trees.common.OneShotPolicy.ON_COMPLETION,
                         behaviour_class_name=behaviour_class_name, **kwargs)
        self.then_skip = then_skip

    @classmethod
    def check_tree_attributes(cls, elem: ET.Element) -> list[tuple[str | None, str, str]]:
        if elem.get("then_skip", "true").lower() != "false":
            where = "then_skip" if "then_skip" in elem.attrib else None
            return [(where, "RunOnce with then_skip=\"true\" (BT.CPP's default) needs BT.CPP's SKIPPED status, "
                            "which py_trees does not have", "write then_skip=\"false\": the child's final status "
                                                            "is then returned on every later tick")]
        return []


# -- leaves ----------------------------------------------------------------------------------------------
class AlwaysSuccess(PortsMixin, py_trees.behaviour.Behaviour, register=False):
    """BT.CPP's AlwaysSuccess: SUCCESS."""

    BT_NODE_KIND = "Action"
    INPUT_PORTS: dict[str, PortInformation] = {}
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def update(self) -> py_trees.common.Status:
        return Status.SUCCESS


class AlwaysFailure(PortsMixin, py_trees.behaviour.Behaviour, register=False):
    """BT.CPP's AlwaysFailure: FAILURE."""

    BT_NODE_KIND = "Action"
    INPUT_PORTS: dict[str, PortInformation] = {}
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def update(self) -> py_trees.common.Status:
        return Status.FAILURE


BTCPP_NODES: dict[str, type] = {cls.__name__: cls for cls in (
    ReactiveSequence, ReactiveFallback, Parallel, Repeat, RetryUntilSuccessful, ForceSuccess, ForceFailure,
    KeepRunningUntilFailure, Timeout, Delay, RunOnce, AlwaysSuccess, AlwaysFailure)}


# -- export ----------------------------------------------------------------------------------------------
class ExportError(ValueError):
    """A node written in py_trees' vocabulary that has no faithful BT.CPP spelling."""

    def __init__(self, elem: ET.Element, message: str) -> None:
        super().__init__(message)
        self.elem = elem


def _rename(elem: ET.Element, tag: str, attrs: dict[str, str]) -> None:
    elem.tag = tag
    elem.attrib.clear()
    elem.attrib.update(attrs)


def _export_node(elem: ET.Element) -> None:
    """Rewrite one element written in py_trees' vocabulary into BT.CPP's, in place (children untouched)."""
    attrs = dict(elem.attrib)
    tag = elem.tag
    lowered = tag.lower()
    if lowered in ("sequence", "selector", "fallback"):
        reactive = attrs.pop("memory", "true").lower() == "false"
        base = "Sequence" if lowered == "sequence" else "Fallback"
        _rename(elem, f"Reactive{base}" if reactive else base, attrs)
    elif tag == "Parallel" and "policy" in attrs:
        success, failure = PARALLEL_POLICIES[attrs.pop("policy")]
        _rename(elem, "Parallel", {**attrs, "success_count": str(success), "failure_count": str(failure)})
    elif tag == "Retry" and "num_failures" in attrs:
        attrs["num_attempts"] = attrs.pop("num_failures")
        _rename(elem, "RetryUntilSuccessful", attrs)
    elif tag == "Repeat" and "num_success" in attrs:
        attrs["num_cycles"] = attrs.pop("num_success")
        _rename(elem, "Repeat", attrs)
    elif tag == "Timeout" and "duration" in attrs:
        duration = attrs.pop("duration")
        try:
            attrs["msec"] = str(round(float(duration) * 1000))
        except ValueError:
            raise ExportError(elem, f"Timeout duration '{duration}' cannot be written as BT.CPP's msec "
                                    "(a parameter in seconds cannot be scaled); write msec instead") from None
        _rename(elem, "Timeout", attrs)
    elif tag in ("FailureIsSuccess", "SuccessIsFailure"):
        _rename(elem, RENAMED[tag], attrs)
    elif tag == "OneShot" and attrs.get("policy") in ("ON_COMPLETION", "on_completion"):
        attrs.pop("policy")
        _rename(elem, "RunOnce", {**attrs, "then_skip": "false"})


def export_root(root: ET.Element) -> ET.Element:
    """A copy of a document's ``<root>`` in BT.CPP's vocabulary; raises :class:`ExportError` (on the copy)."""
    out = copy.deepcopy(root)
    originals = dict(zip(out.iter(), root.iter()))
    for elem in list(out.iter()):
        if elem is out or elem.tag == "BehaviorTree":
            continue
        try:
            _export_node(elem)
        except ExportError as e:
            raise ExportError(originals[elem], str(e)) from None
    return out


def registration(node: py_trees.behaviour.Behaviour) -> tuple[str, dict[str, str]]:
    """The BT.CPP node a *built* composite or decorator is, with its BT.CPP parameters: the same node whichever
    vocabulary the file used (``Retry(num_failures=3)`` and ``RetryUntilSuccessful(num_attempts=3)`` alike).
    Other nodes: their tag and no parameters."""
    if isinstance(node, Parallel):
        success, failure = node.counts
        return "Parallel", {"success_count": str(success), "failure_count": str(failure)}
    if isinstance(node, py_trees.composites.Parallel):
        counts = (1, 1) if isinstance(node.policy, py_trees.common.ParallelPolicy.SuccessOnOne) else (-1, 1)
        return "Parallel", {"success_count": str(counts[0]), "failure_count": str(counts[1])}
    if isinstance(node, py_trees.composites.Sequence | py_trees.composites.Selector):
        base = "Sequence" if isinstance(node, py_trees.composites.Sequence) else "Fallback"
        return (base if node.memory else f"Reactive{base}"), {}
    if isinstance(node, py_trees.decorators.Retry):
        return "RetryUntilSuccessful", {"num_attempts": str(node.num_failures)}
    if isinstance(node, py_trees.decorators.Repeat):
        return "Repeat", {"num_cycles": str(node.num_success)}
    if isinstance(node, py_trees.decorators.Timeout):
        return "Timeout", {"msec": str(round(node.duration * 1000))}
    if isinstance(node, py_trees.decorators.FailureIsSuccess):
        return "ForceSuccess", {}
    if isinstance(node, py_trees.decorators.SuccessIsFailure):
        return "ForceFailure", {}
    if isinstance(node, py_trees.decorators.OneShot) and node.policy is py_trees.common.OneShotPolicy.ON_COMPLETION:
        return "RunOnce", {"then_skip": "false"}
    return getattr(node, "behaviour_class_name", None) or type(node).__name__, {}


def model_skips(tag: str) -> bool:
    """Whether *tag* stays out of a ``<TreeNodesModel>``: BT.CPP knows it, or the export never writes it."""
    return tag in BTCPP_BUILTINS or tag in RENAMED


# -- import ----------------------------------------------------------------------------------------------
def lower_for_build(root: ET.Element, used_keys: Any) -> ET.Element:
    """A copy of *root* that py_trees' builder can read: Groot2 metadata dropped and ``_autoremap`` expanded.

    ``_autoremap="true"`` on a SubTree (BT.CPP: every key of the subtree that is not remapped is the parent's
    key of the same name) becomes one explicit ``key="{key}"`` per key the subtree uses; *used_keys(tree_id)*
    says which those are.
    """
    out = copy.deepcopy(root)
    for elem in out.iter():
        for attr in METADATA_ATTRIBUTES:
            elem.attrib.pop(attr, None)
        flag = elem.attrib.pop(AUTOREMAP, None)
        if flag is not None and flag.lower() == "true" and elem.tag.lower() == "subtree":
            for key in sorted(used_keys(elem.get("ID", ""))):
                elem.attrib.setdefault(key, "{" + key + "}")
    return out


__all__ = ["BTCPP_BUILTINS", "BTCPP_NODES", "ExportError", "export_root", "lower_for_build", "model_skips",
           "registration"]
