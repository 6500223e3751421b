"""BehaviorTree.CPP itself (the ``behaviortreepy`` binding of BT.CPP 4.8) as the judge of our XML.

Why a harness: bt_disasm's leaves are Python behaviours, so BT.CPP needs stand-ins for them. The binding can
register a node type by name only (``register_simple_action`` takes no port list), and BT.CPP refuses any
attribute that is not a declared port. So each custom node type declared in the file's ``<TreeNodesModel>``
is registered under its own tag (an Action, Condition or Decorator, as the model says), and its attributes
are checked here against the ports that model declares before they are taken off the element. Everything
else, every built-in BT.CPP node with its attributes, SubTrees with their remapping, the tree structure, is
left exactly as exported and judged by BT.CPP's own parser and factory.
"""

from __future__ import annotations

import itertools
import re
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass, field

import behaviortreepy as bt
import py_trees
from py_trees.ports import BehaviourWithPorts, PortInformation

Plan = Callable[[str], "bt.NodeStatus"]
STATUS = {"s": bt.NodeStatus.SUCCESS, "f": bt.NodeStatus.FAILURE, "r": bt.NodeStatus.RUNNING}


@dataclass
class Loaded:
    """A tree built by BT.CPP, the XML text BT.CPP was given, and the stand-ins' tick log."""

    tree: object
    text: str
    factory: object
    log: list[str] = field(default_factory=list)


def model_ports(root: ET.Element) -> dict[str, tuple[str, dict[str, ET.Element]]]:
    """``{node ID: (model tag, {port name: port element})}`` from the file's ``<TreeNodesModel>``."""
    out: dict[str, tuple[str, dict[str, ET.Element]]] = {}
    model = root.find("TreeNodesModel")
    for entry in model if model is not None else ():
        if entry.tag != "SubTree":
            out[entry.get("ID", "")] = (entry.tag, {p.get("name", ""): p for p in entry if p.tag.endswith("_port")})
    return out


def strip_custom_ports(root: ET.Element, models: dict[str, tuple[str, dict[str, ET.Element]]]) -> None:
    """Check every custom node's attributes against its model, then remove them (see the module docstring)."""
    for elem in root.iter():
        if elem.tag not in models:
            continue
        ports = models[elem.tag][1]
        for attr in [a for a in elem.attrib if a != "name"]:
            assert attr in ports, f"<{elem.tag}> sets '{attr}', which its TreeNodesModel entry does not declare"
            if ports[attr].tag == "output_port":
                value = elem.get(attr, "")
                assert value.startswith("{") and value.endswith("}"), f"output port {attr}={value} is not a key"
            del elem.attrib[attr]


def stepper(log: list[str]) -> tuple[Callable, Callable, Callable]:
    """Stand-in callbacks for a stateful action whose name says its statuses: ``a_rrs`` is RUNNING twice,
    then SUCCESS; the last letter repeats. Every tick is logged by node name."""
    counters: dict[str, int] = {}

    def status(node: object) -> bt.NodeStatus:
        name = node.name()  # type: ignore[attr-defined]
        plan = name.rsplit("_", 1)[-1]
        i = counters.get(name, 0)
        counters[name] = i + 1
        log.append(name)
        return STATUS[plan[min(i, len(plan) - 1)]]

    def start(node: object) -> bt.NodeStatus:
        counters[node.name()] = 0  # type: ignore[attr-defined]
        return status(node)

    return start, status, lambda node: None


def load(xml_text: str, leaf_status: bt.NodeStatus = bt.NodeStatus.SUCCESS) -> Loaded:
    """Build *xml_text* in a fresh BT.CPP factory with stand-ins for its custom nodes (and ``Step``)."""
    root = ET.fromstring(xml_text.split("?>", 1)[-1] if xml_text.startswith("<?xml") else xml_text)
    models = model_ports(root)
    strip_custom_ports(root, models)
    factory = bt.BehaviorTreeFactory()
    log: list[str] = []
    for node_id, (kind, _) in models.items():
        if kind == "Action":
            factory.register_simple_action(node_id, lambda node, s=leaf_status: s)
        elif kind == "Condition":
            factory.register_simple_condition(node_id, lambda node, s=leaf_status: s)
        elif kind == "Decorator":
            factory.register_simple_decorator(node_id, lambda status, node: status)
        else:
            raise AssertionError(f"no stand-in for a custom {kind} ({node_id})")
    factory.register_simple_stateful_action("Step", *stepper(log))
    text = ET.tostring(root, encoding="unicode")
    return Loaded(factory.create_tree_from_text(text), text, factory, log)


def groot2_tree_xml(loaded: Loaded, port: int) -> str:
    """The tree as BT.CPP's own Groot2Publisher serves it, fetched with btview's Groot2 client."""
    from btview.client import Groot2Client

    publisher = bt.Groot2Publisher(loaded.tree, port)
    client = Groot2Client(port=port, timeout_ms=3000)
    try:
        return client.fetch_tree_xml()
    finally:
        client.close()
        del publisher


def shape(xml_text: str) -> list[tuple[int, str, tuple[tuple[str, str], ...]]]:
    """Pre-order (depth, tag, attributes) of every tree element, ignoring Groot2's ``_uid`` and the attributes of
    ``<BehaviorTree>`` other than ID and ``_fullpath`` (BT.CPP ignores them; port defaults are in the model)."""
    out: list[tuple[int, str, tuple[tuple[str, str], ...]]] = []

    def walk(elem: ET.Element, depth: int) -> None:
        attrs = tuple(sorted((k, v) for k, v in elem.attrib.items() if k != "_uid" and (
            elem.tag != "BehaviorTree" or k in ("ID", "_fullpath"))))
        out.append((depth, elem.tag, attrs))
        for child in elem:
            walk(child, depth + 1)

    for bt_elem in ET.fromstring(xml_text).findall("BehaviorTree"):
        walk(bt_elem, 0)
    return out


def name_composites(body: str) -> str:
    """*body* with a unique ``name`` on every element but ``Step`` that has none: py_trees needs unique node
    names (it joins them into paths), BT.CPP does not, so trees written for BT.CPP may lack them."""
    counter = itertools.count()

    def named(tag: str) -> str:
        return tag if "name=" in tag else tag.replace(">", f' name="n{next(counter)}">', 1)

    return re.sub(r"<(?!Step|/)[A-Za-z]+(?: [^>]*)?>", lambda m: named(m.group(0)), body)


class Step(BehaviourWithPorts, register=False):
    """The py_trees twin of the stand-in of :func:`stepper`: its name says its statuses (``a_rrs``)."""

    INPUT_PORTS: dict[str, PortInformation] = {}
    OUTPUT_PORTS: dict[str, PortInformation] = {}
    log: list[str] = []

    def initialise(self) -> None:
        self.count = 0

    def update(self) -> py_trees.common.Status:
        name = self.name.rsplit(".", 1)[-1]
        plan = name.rsplit("_", 1)[-1]
        Step.log.append(name)
        status = {"s": "SUCCESS", "f": "FAILURE", "r": "RUNNING"}[plan[min(self.count, len(plan) - 1)]]
        self.count += 1
        return py_trees.common.Status[status]


SEMANTICS = {
    "sequence_resumes": '<Sequence><Step name="a_s"/><Step name="b_rrs"/><Step name="c_s"/></Sequence>',
    "reactive_sequence_rechecks": '<ReactiveSequence><Step name="a_s"/><Step name="b_rrs"/></ReactiveSequence>',
    "fallback_resumes": '<Fallback><Step name="a_f"/><Step name="b_rrs"/><Step name="c_s"/></Fallback>',
    "reactive_fallback_rechecks": '<ReactiveFallback><Step name="a_f"/><Step name="b_rrf"/>'
                                  '<Step name="c_s"/></ReactiveFallback>',
    "parallel_all": '<Parallel success_count="-1"><Step name="a_rs"/><Step name="b_rrrs"/></Parallel>',
    "parallel_one": '<Parallel success_count="1" failure_count="1"><Step name="a_rrs"/><Step name="b_rrrs"/>'
                    '</Parallel>',
    "parallel_two_failures": '<Parallel success_count="3" failure_count="2"><Step name="a_rf"/><Step name="b_rs"/>'
                             '<Step name="c_rrf"/></Parallel>',
    "repeat": '<Repeat num_cycles="3"><Step name="a_s"/></Repeat>',
    "repeat_fails": '<Repeat num_cycles="3"><Sequence><Step name="a_s"/><Step name="b_sf"/></Sequence></Repeat>',
    "retry": '<RetryUntilSuccessful num_attempts="3"><Step name="a_f"/></RetryUntilSuccessful>',
    "retry_then_success": '<RetryUntilSuccessful num_attempts="4"><Step name="a_ffs"/></RetryUntilSuccessful>',
    "force": '<Sequence><ForceSuccess><Step name="a_f"/></ForceSuccess><Inverter><ForceFailure>'
             '<Step name="b_rs"/></ForceFailure></Inverter></Sequence>',
    "keep_running": '<KeepRunningUntilFailure><Step name="a_ssf"/></KeepRunningUntilFailure>',
    "run_once": '<Sequence><RunOnce then_skip="false"><Step name="a_rs"/></RunOnce><Step name="b_f"/></Sequence>',
}
