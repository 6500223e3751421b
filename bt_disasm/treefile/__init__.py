"""Behaviour-tree files: YAML (or BehaviorTree.CPP v4 XML) -> py_trees trees.

A YAML tree file maps one-to-one onto BehaviorTree.CPP v4 XML. The loader turns it into that XML
document (:func:`to_xml` shows it) and builds the py_trees tree with py_trees' own XML machinery
(``py_trees.parsers.behaviour_tree_xml`` and ``py_trees.ports``), so ports, ``{key}`` remapping and
SubTree namespaces behave exactly as py_trees documents them. Mistakes are reported all at once as
:class:`TreeFileError`, each :class:`Diagnostic` pointing at the YAML line and column.

Format
------

.. code-block:: yaml

    main_tree_to_execute: Disassembly      # optional when this file defines only one tree
    include: [library.yaml]                # optional; paths relative to this file (.yaml/.yml/.xml)
    trees:
      Disassembly:                         # <BehaviorTree ID="Disassembly">
        Parallel:                          # a node: a mapping with exactly one key, the node type (XML tag)
          name: robots                     # attributes: XML attributes (ports, parameters, name)
          policy: success_on_all
          children:                        # composites: `children:` list; decorators: `child:` (one node)
            - PerRobot: {ID: RobotWorker}  # one <SubTree ID="RobotWorker" name=R robot=R/> per robot R
      RobotWorker:
        _ports: {robot: "", approach_height: 0.1}   # tree port defaults (attributes of <BehaviorTree>)
        Sequence:
          memory: true
          children:
            - Perceive: {robot: "{robot}"}
            - RankTargets: {robot: "{robot}", target: "{target}"}
            - Inverter:
                child:
                  Wait: {seconds: 0.5}
            - SubTree: {ID: Other, name: x, some_port: "{target}"}

Rules:

* **Top level**: ``trees`` (tree ID -> tree), ``main_tree_to_execute`` and ``include``; nothing else.
  Without ``main_tree_to_execute`` the file must define exactly one tree itself (included trees do
  not count). Included files contribute all their trees (their own main tree is ignored); a file is
  read once however often it is included; include cycles and tree IDs defined twice are errors.
* **A tree** is one node, optionally with ``_ports`` beside the node type: the tree's ports and their
  default values, written as attributes of ``<BehaviorTree>`` (py_trees reads them as defaults that
  a ``SubTree`` may override).
* **A node** is a mapping with exactly one key, the node type, whose value is the attribute mapping
  (or nothing). A node without attributes may be a bare string in a children list (``- Perceive``).
  ``children:`` (a list) and ``child:`` (one node) hold the child nodes; every other key is an XML
  attribute. Composites need at least one child, decorators exactly one, leaves and SubTrees none.
* **Values** are scalars, converted to attribute strings: numbers as Python prints them, booleans as
  ``true``/``false``; quote strings that YAML would read as numbers. Null, lists and mappings are
  errors (XML attributes are single strings).
* **Keys**: ``"{key}"`` (quoted, or YAML reads a mapping) is a blackboard reference as in BT.CPP:
  resolved in the namespace of the enclosing SubTree instance, or remapped by the SubTree's
  attributes. Root keys (``{/key}``, ``{@key}``) are rejected: py_trees 2.6's builder scopes them
  inside the subtree (``/<ns>//key``), so they would silently not be shared. To share a key between
  robots, pass it down from the main tree: ``PerRobot: {ID: RobotWorker, shared: "{shared}"}``
  makes ``{shared}`` in every robot's tree the main tree's ``/shared``.
* **Node types**: leaves are the tags of the registry given to the loader (PortsMixin subclasses);
  their attributes are input/output ports, plain constructor arguments, or ``name``. Output ports
  must be bound to a ``{key}``; required input ports without a default must be set. Built-ins are
  BehaviorTree.CPP's own nodes (:mod:`.btcpp`: ``ReactiveSequence``, ``Parallel(success_count,
  failure_count)``, ``RetryUntilSuccessful(num_attempts)``, ...; docs/trees.md maps them) and what
  py_trees' builder knows: ``Sequence``/``Selector``/``Fallback`` (``memory``, default true),
  ``Parallel`` (``policy``: ``success_on_all`` or ``success_on_one``), every
  ``py_trees.decorators`` class (``Inverter``, ``Repeat(num_success)``, ``Retry(num_failures)``,
  ``OneShot(policy)``, ``Timeout(duration)``, ``FailureIsSuccess``, ...) with its constructor
  arguments as attributes, and ``SubTree`` (``ID``, ``name``, port remappings, each of which must
  be one of the target tree's ``_ports`` or a ``{key}`` used in it). A registry entry overrides a
  built-in of the same name, as in py_trees. Built-in arguments are fixed when the tree is built,
  so a ``{key}`` there must name a port of the enclosing tree (its value then comes from
  ``_ports`` or the SubTree). Constructor arguments are converted by py_trees from the
  constructor's type hints; under ``from __future__ import annotations`` those are strings and
  py_trees passes the raw string, so leaf modules with constructor arguments should not use it.
* **PerRobot** is the only extension: ``PerRobot: {ID: T, extra: ...}`` expands, at load time, to one
  ``<SubTree ID="T" name="R" robot="R" extra="..."/>`` per robot ``R`` of the list given to the
  loader, so every robot runs ``T`` in its own blackboard namespace ``/R``. It takes no children and
  sets ``name`` and ``robot`` itself.
* **Names**: py_trees names nodes ``<parent names>.<name>`` (unnamed ones get a UUID) and needs them
  unique; two SubTrees with the same ``name`` side by side would share a namespace. Both are errors.

* **bt_disasm's own nodes** (:mod:`.builtin_nodes`): ``SimTimeout(duration)``, py_trees' Timeout on the
  sim clock, and ``Compare(value, op, expected)``, a blackboard condition written as data.
* **Parameters**: a main tree's ``_ports`` can be overridden (``--set name=value``,
  ``load_tree(..., overrides={...})``; ``Tree.name`` for another tree), see :mod:`.parameters`.
* **Includes** are looked up relative to the including file, then in ``search_paths`` (``-I DIR``).

``.xml`` files are read as BehaviorTree.CPP v4 XML (``<include path=.../>`` supported) and get the
same checks, with element positions; of ``<TreeNodesModel>`` only SubTree port defaults are read.
:func:`to_xml` writes BT.CPP's own node names (:func:`.btcpp.export_root`).

API
---

``parse_tree_file(path, robots, search_paths=()) -> TreeDocument``, ``validate(doc, registry) ->
[Diagnostic]``, ``build_tree(doc, registry, overrides=None) -> Behaviour``, ``load_tree(path, robots,
registry, overrides=None, search_paths=()) -> Behaviour``, ``to_xml(doc) -> str``. Around them:
:mod:`.plugins` (the registry with entry-point and ``--plugin`` node types), :mod:`.catalogue` (the node
list and Groot2's TreeNodesModel), :mod:`.render` (text/dot/svg views, run statistics) and
:mod:`.commands` (``bt-disasm validate|show|nodes``). The user documentation is docs/trees.md.
"""

from .build import build_tree, load_tree, to_xml
from .diagnostics import Diagnostic, Location, TreeFileError
from .document import SourceMap, TreeDocument
from .reader import parse_tree_file
from .validate import validate

__all__ = [
    "Diagnostic",
    "Location",
    "SourceMap",
    "TreeDocument",
    "TreeFileError",
    "build_tree",
    "load_tree",
    "parse_tree_file",
    "to_xml",
    "validate",
]
