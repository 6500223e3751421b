"""Serve a running py_trees tree over Groot2's protocol, as BehaviorTree.CPP's ``Groot2Publisher`` does.

Why: Groot2 (and other monitors, such as btview) watch BT.CPP trees through ``Groot2Publisher``: a ZMQ REP
socket on a port (1667 by default) answering ``FULLTREE`` with the tree's XML, ``STATUS`` with the status of
every node, and ``BLACKBOARD`` with blackboard contents (MessagePack), plus a PUB socket on the next port.
Speaking that protocol lets anyone who watches BT.CPP trees watch a bt-disasm episode, unchanged.

What is served mirrors ``Groot2Publisher`` (BehaviorTree.CPP 4.x, ``src/loggers/groot2_publisher.cpp``):

* the tree XML as ``WriteTreeToXML`` writes it: one ``<BehaviorTree ID=... _fullpath=...>`` per tree
  instance (the main tree, then every SubTree instance depth first), every node with ``name`` and a ``_uid``
  numbered in creation order (SubTree nodes included), ports as attributes, then a ``<TreeNodesModel>``;
* the status buffer: ``uint16 uid, uint8 status`` per node, little-endian, with BT.CPP's codes (IDLE 0,
  RUNNING 1, SUCCESS 2, FAILURE 3) and ``10 + previous`` for a node that went back to IDLE: halted (py_trees:
  INVALID) or, as BT.CPP does, reset by its parent once finished (:meth:`Groot2Server.update`). py_trees has
  no SubTree node, so a SubTree shows the status of its tree's root node;
* blackboards by SubTree instance path (``ur10_1``; the main tree by its ID), each key of that namespace;
* recording (``TOGGLE_RECORDING``/``GET_TRANSITIONS``), and empty answers to the hook requests that Groot2
  sends on connecting. Breakpoints (``HOOK_INSERT``, ``BREAKPOINT_UNLOCK``) are refused with an error reply:
  stopping the tick thread would also stop the simulation clock.

:meth:`Groot2Server.update` is called from the thread that ticks the tree, after each tick; requests are
answered from a thread of the server's own.
"""

from __future__ import annotations

import itertools
import json
import struct
import threading
import time
import uuid
import xml.etree.ElementTree as ET
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import py_trees
import zmq

DEFAULT_PORT = 1667  # Groot2Publisher's default; it also binds DEFAULT_PORT + 1 (PUB)
PROTOCOL_ID = 2  # BT::Monitor::kProtocolID
_HEADER = struct.Struct("<BBI")  # protocol, request type, unique id
FULLTREE, STATUS, BLACKBOARD = ord("T"), ord("S"), ord("B")
HOOK_INSERT, HOOK_REMOVE, BREAKPOINT_UNLOCK = ord("I"), ord("R"), ord("U")
REMOVE_ALL_HOOKS, DISABLE_ALL_HOOKS, HOOKS_DUMP = ord("A"), ord("D"), ord("H")
TOGGLE_RECORDING, GET_TRANSITIONS = ord("O"), ord("P")
BTCPP_STATUS = {py_trees.common.Status.INVALID: 0, py_trees.common.Status.RUNNING: 1,
                py_trees.common.Status.SUCCESS: 2, py_trees.common.Status.FAILURE: 3}
IDLE_FROM = 10  # BT.CPP: IDLE_FROM_SUCCESS = 10 + SUCCESS, ...
RUNNING, SUCCESS, FAILURE = 1, 2, 3
# BT.CPP's nodes that keep their finished children's status while they run; every other node resets a child
# to IDLE as soon as it finishes (decorators, reactive composites, SubTree), and every node resets all its
# children when it finishes itself.
KEEPS_FINISHED_CHILDREN = frozenset({"Sequence", "Fallback", "Parallel"})


class Groot2Error(RuntimeError):
    """The server cannot run (e.g. its port is taken) or the tree cannot be described."""


@dataclass
class MonitoredNode:
    """One node as Groot2 sees it: its uid, and the py_trees behaviour whose status it shows."""

    uid: int
    tag: str
    parent: int | None  # index of the parent in TreeDescription.nodes (a block's root: its SubTree node)
    behaviour: py_trees.behaviour.Behaviour | None = None  # a SubTree gets its tree's root once built


@dataclass
class TreeDescription:
    """The tree XML Groot2 is given, its nodes by uid, and blackboard namespaces by Groot2's names."""

    xml: str
    nodes: list[MonitoredNode]
    namespaces: dict[str, str] = field(default_factory=dict)


def _preorder(node: py_trees.behaviour.Behaviour) -> Iterator[py_trees.behaviour.Behaviour]:
    yield node
    for child in node.children:
        yield from _preorder(child)


def describe(btcpp_root: ET.Element, main_tree_id: str, root: py_trees.behaviour.Behaviour,
             model: ET.Element | None = None) -> TreeDescription:
    """Describe the built tree *root* as ``Groot2Publisher`` would describe the same tree built by BT.CPP.

    *btcpp_root* is the tree file in BT.CPP's vocabulary (:func:`bt_disasm.treefile.build.btcpp_root`);
    its elements, SubTrees expanded, are matched one by one with *root*'s behaviours in the order py_trees'
    builder made them, so each node is named and written as the file has it.
    """
    from bt_disasm.treefile.btcpp import registration

    trees = {bt.get("ID", ""): bt for bt in btcpp_root.findall("BehaviorTree")}
    out = ET.Element("root", {"BTCPP_format": "4"})
    behaviours = _preorder(root)
    uids = itertools.count(1)
    nodes: list[MonitoredNode] = []
    namespaces = {main_tree_id: "/"}

    def instance(tree_id: str, path: str, parent_index: int | None) -> MonitoredNode:
        block = ET.SubElement(out, "BehaviorTree", {"ID": tree_id, "_fullpath": path})
        first = len(nodes)
        for child in trees[tree_id]:
            add(child, block, path, parent_index)
        return nodes[first]

    def add(elem: ET.Element, parent: ET.Element, path: str, parent_index: int | None) -> None:
        uid = next(uids)
        attrs = {k: v for k, v in elem.attrib.items() if k not in ("ID", "name", "_uid", "_fullpath")}
        if elem.tag == "SubTree":
            tree_id = elem.get("ID", "")
            sub_path = "/".join(p for p in (path, elem.get("name") or f"{tree_id}::{uid}") if p)
            ET.SubElement(parent, "SubTree", {"ID": tree_id, "_fullpath": sub_path, "_uid": str(uid), **attrs})
            entry = MonitoredNode(uid, "SubTree", parent_index)
            nodes.append(entry)
            namespaces[sub_path] = "/" + sub_path
            entry.behaviour = instance(tree_id, sub_path, len(nodes) - 1).behaviour
            return
        behaviour = next(behaviours, None)
        tag = registration(behaviour)[0] if behaviour is not None else None
        if tag != elem.tag:
            raise Groot2Error(f"the built tree does not match the file at <{elem.tag} name={elem.get('name')!r}> "
                              f"(built: {tag})")
        node = ET.SubElement(parent, elem.tag, {"name": elem.get("name", elem.tag), "_uid": str(uid), **attrs})
        nodes.append(MonitoredNode(uid, elem.tag, parent_index, behaviour))
        index = len(nodes) - 1
        for child in elem:
            add(child, node, path, index)

    instance(main_tree_id, "", None)
    if next(behaviours, None) is not None:
        raise Groot2Error("the built tree has more nodes than the file")
    if model is not None:
        out.append(model)
    ET.indent(out, space="  ")
    return TreeDescription(ET.tostring(out, encoding="unicode"), nodes, namespaces)


def describe_file(path: str, robots: Sequence[str], root: py_trees.behaviour.Behaviour,
                  registry: Mapping[str, Any], overrides: Mapping[str, str] | None = None,
                  search_paths: Sequence[str] = ()) -> TreeDescription:
    """:func:`describe` for a tree file as ``bt-disasm run`` loaded it (same robots, parameters, includes)."""
    from bt_disasm.treefile import parse_tree_file
    from bt_disasm.treefile.build import btcpp_root
    from bt_disasm.treefile.catalogue import catalogue, model_element
    from bt_disasm.treefile.parameters import apply_overrides
    from bt_disasm.treefile.yieldguard import add_yield_guards

    doc = parse_tree_file(path, robots, search_paths)
    add_yield_guards(doc, registry)  # as build_tree does: the guard is part of the tree that runs
    if overrides:
        apply_overrides(doc, overrides)
    exported = btcpp_root(doc)
    used = {e.tag for e in exported.iter()}
    model = model_element([n for n in catalogue(registry) if n.tag in used])
    return describe(exported, doc.main_tree_id or "", root, model)


def _plain(value: Any) -> Any:
    """A blackboard value as MessagePack can carry it (what BT.CPP's JSON export would show)."""
    if value is None or isinstance(value, bool | int | float | str):
        return value
    if hasattr(value, "item") and getattr(value, "ndim", 1) == 0:
        return value.item()  # numpy scalar
    if isinstance(value, list | tuple) and all(isinstance(v, bool | int | float | str) for v in value):
        return list(value)
    if hasattr(value, "tolist") and getattr(value, "size", 1000) <= 64:
        return value.tolist()
    text = repr(value) if isinstance(value, Mapping) else str(value)
    return text if len(text) <= 200 else text[:197] + "..."


class Groot2Server:
    """Groot2's side of ``Groot2Publisher`` for one py_trees tree (see the module docstring)."""

    def __init__(self, description: TreeDescription, port: int = DEFAULT_PORT, host: str = "*") -> None:
        self.description = description
        self.port = port
        self.tree_uuid = uuid.uuid4().bytes
        self._lock = threading.Lock()
        self._last: dict[int, int] = {}  # uid -> last non-idle BT.CPP status
        self._shown: dict[int, int] = {}  # uid -> status last shown (0: idle)
        self._kept: dict[int, int] = {}  # uid -> status a child finished with while its parent still runs
        self._buffer = b""
        self._recording: float | None = None  # wall time recording started (s)
        self._transitions: list[tuple[int, int, int]] = []  # (usec since start, uid, status)
        self._stop = threading.Event()
        self._context = zmq.Context()
        self._server = self._context.socket(zmq.REP)
        self._publisher = self._context.socket(zmq.PUB)
        for sock in (self._server, self._publisher):
            sock.setsockopt(zmq.LINGER, 0)
        try:
            self._server.bind(f"tcp://{host}:{port}")
            self._publisher.bind(f"tcp://{host}:{port + 1}")
        except zmq.ZMQError as e:
            self._context.destroy(linger=0)
            raise Groot2Error(f"cannot serve Groot2 on ports {port} and {port + 1}: {e}") from None
        self.update()
        self._thread = threading.Thread(target=self._serve, name=f"groot2:{port}", daemon=True)
        self._thread.start()

    # -- the ticking side -------------------------------------------------------------------------------
    def update(self) -> None:
        """Take every node's status now (call after each tick).

        py_trees keeps a finished node's status until it runs again; BT.CPP sets it back to IDLE (remembering
        it: ``10 + status``) as soon as its parent moves on. The buffer shows what BT.CPP's publisher would.
        """
        now = time.monotonic()
        nodes = self.description.nodes
        out = bytearray()
        with self._lock:
            current = [BTCPP_STATUS[n.behaviour.status] if n.behaviour is not None else 0 for n in nodes]
            idle = [False] * len(nodes)  # shown as reset by its parent
            for i, node in enumerate(nodes):
                if node.parent is not None and current[node.parent] == RUNNING and \
                        nodes[node.parent].tag in KEEPS_FINISHED_CHILDREN:
                    if current[i] in (SUCCESS, FAILURE):
                        self._kept[node.uid] = current[i]
                    elif current[i] == 0 and node.uid in self._kept:
                        current[i] = self._kept[node.uid]  # py_trees let go of it, BT.CPP keeps it
                    else:
                        self._kept.pop(node.uid, None)
                else:
                    self._kept.pop(node.uid, None)
                if current[i]:
                    self._last[node.uid] = current[i]
                if node.parent is None:  # BT.CPP's tickRoot resets a finished root too
                    idle[i] = current[i] in (SUCCESS, FAILURE)
                else:
                    parent, status = node.parent, current[node.parent]
                    idle[i] = (idle[parent] or status != RUNNING or (
                        nodes[parent].tag not in KEEPS_FINISHED_CHILDREN and current[i] in (SUCCESS, FAILURE)))
                shown = 0 if idle[i] or not current[i] else current[i]
                code = shown or (IDLE_FROM + self._last[node.uid] if node.uid in self._last else 0)
                if self._recording is not None and shown != self._shown.get(node.uid, 0):
                    self._transitions.append((int((now - self._recording) * 1e6), node.uid, shown))
                    del self._transitions[:-1000]  # Groot2Publisher keeps the last 1000
                self._shown[node.uid] = shown
                out += struct.pack("<HB", node.uid, code)
            self._buffer = bytes(out)

    def close(self) -> None:
        """Stop answering and release both ports."""
        self._stop.set()
        self._thread.join(timeout=2.0)
        self._context.destroy(linger=0)

    def __enter__(self) -> Groot2Server:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- the serving side -------------------------------------------------------------------------------
    def _serve(self) -> None:
        poller = zmq.Poller()
        poller.register(self._server, zmq.POLLIN)
        while not self._stop.is_set():
            try:
                if not poller.poll(100):
                    continue
                frames = self._server.recv_multipart()
                try:
                    reply = self.answer(frames)
                except Exception as e:  # a REP socket must answer every request, or it is stuck for good
                    reply = [b"error", f"{type(e).__name__}: {e}".encode()]
                self._server.send_multipart(reply)
            except zmq.ZMQError:
                if self._stop.is_set():
                    return
                raise

    def answer(self, frames: Sequence[bytes]) -> list[bytes]:
        """The reply to one request (``[header, payload]`` or ``[b"error", message]``)."""
        if not frames or len(frames[0]) != _HEADER.size:
            return [b"error", b"wrong request header"]
        _, kind, request_id = _HEADER.unpack(frames[0])
        header = _HEADER.pack(PROTOCOL_ID, kind, request_id) + self.tree_uuid
        payload = frames[1] if len(frames) > 1 else None
        if kind == FULLTREE:
            return [header, self.description.xml.encode()]
        if kind == STATUS:
            with self._lock:
                return [header, self._buffer]
        if kind == BLACKBOARD:
            if payload is None:
                return [b"error", b"must be 2 parts message"]
            return [header, self.blackboards(payload.decode().split(";"))]
        if kind in (REMOVE_ALL_HOOKS, DISABLE_ALL_HOOKS):
            return [header]
        if kind == HOOKS_DUMP:
            return [header, b"[]"]
        if kind == TOGGLE_RECORDING:
            return self._toggle_recording(header, payload)
        if kind == GET_TRANSITIONS:
            with self._lock:
                done, self._transitions = self._transitions, []
            data = b"".join(struct.pack("<Q", t)[:6] + struct.pack("<HB", uid, s) for t, uid, s in done)
            return [header, data]
        if kind in (HOOK_INSERT, HOOK_REMOVE, BREAKPOINT_UNLOCK):
            return [b"error", b"breakpoints are not supported by bt-disasm: a paused tick would stop the simulation"]
        return [b"error", b"Request not recognized"]

    def _toggle_recording(self, header: bytes, payload: bytes | None) -> list[bytes]:
        if payload is None:
            return [b"error", b"must be 2 parts message"]
        with self._lock:
            if payload == b"start":
                self._recording = time.monotonic()
                self._transitions = []
                return [header, str(int(time.time() * 1e6)).encode()]
            self._recording = None
        return [header]

    def blackboards(self, names: Sequence[str]) -> bytes:
        """MessagePack of ``{name: {key: value}}`` for each known name (null for an empty blackboard)."""
        import msgpack

        storage = dict(py_trees.blackboard.Blackboard.storage)
        out: dict[str, Any] = {}
        for name in names:
            namespace = self.description.namespaces.get(name)
            if namespace is None:
                continue
            prefix = namespace.rstrip("/") + "/"
            entries = {key[len(prefix):]: _plain(value) for key, value in storage.items()
                       if key.startswith(prefix) and "/" not in key[len(prefix):] and "__" not in key}
            out[name] = entries or None
        return msgpack.packb(json.loads(json.dumps(out, default=str)), use_bin_type=True)


__all__ = ["DEFAULT_PORT", "Groot2Error", "Groot2Server", "MonitoredNode", "TreeDescription", "describe",
           "describe_file"]
