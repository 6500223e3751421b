"""Read BehaviorTree.CPP v4 XML tree files, keeping the line and column of every element.

``xml.etree`` drops positions, so the element tree is built from expat events directly, recording
each element's start position on the way; attributes share their element's position.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from xml.parsers import expat

from .content import FileContent, TreeDef
from .diagnostics import Location
from .document import BTCPP_FORMAT, MAIN_TREE_ATTR, SourceMap

INCLUDE_TAGS = ("include", "import")  # BT.CPP writes <include path=.../>; py_trees also reads file=/src=
INCLUDE_ATTRS = ("path", "file", "src")
GENERIC_TAGS = ("Action", "Condition", "Decorator", "Control")  # BT.CPP's long form: <Action ID="Perceive" .../>
MODEL_TAG = "TreeNodesModel"  # Groot's node palette; only its SubTree port defaults matter to the trees


class XmlReader:
    """Converts one XML tree file; element positions go to the shared :class:`SourceMap`."""

    def __init__(self, path: str, text: str, source: SourceMap) -> None:
        self.path = path
        self.text = text
        self.source = source
        self.content = FileContent(path)

    def _parse(self) -> ET.Element:
        builder = ET.TreeBuilder()
        parser = expat.ParserCreate()

        def start(tag: str, attrs: dict[str, str]) -> None:
            elem = builder.start(tag, attrs)
            self.source.set_node(elem, Location(self.path, parser.CurrentLineNumber, parser.CurrentColumnNumber + 1))

        parser.StartElementHandler = start
        parser.EndElementHandler = builder.end
        parser.CharacterDataHandler = builder.data
        parser.Parse(self.text, True)
        return builder.close()

    def read(self) -> FileContent:
        """Parse the file; XML syntax errors are fatal, problems in single elements are not."""
        try:
            root = self._parse()
        except expat.ExpatError as e:
            loc = Location(self.path, e.lineno, e.offset + 1)
            return self.content.fail(loc, f"XML syntax error: {expat.ErrorString(e.code)}")
        loc = self.source.node(root)
        if root.tag != "root":
            return self.content.fail(loc, f"the top-level element must be <root>, found <{root.tag}>")
        fmt = root.get("BTCPP_format")
        if fmt is not None and fmt != BTCPP_FORMAT:
            self.content.error(loc, f"BTCPP_format=\"{fmt}\" is not supported", "only BehaviorTree.CPP v4 files are")
        main = root.get(MAIN_TREE_ATTR)
        if main:
            self.content.main_tree = (main, loc)
        for child in root:
            child_loc = self.source.node(child)
            if child.tag == "BehaviorTree":
                tree_id = child.get("ID")
                if not tree_id:
                    self.content.error(child_loc, "<BehaviorTree> needs an ID")
                    continue
                self._short_form(child)
                self.content.trees.append(TreeDef(tree_id, child, child_loc))
            elif child.tag.lower() in INCLUDE_TAGS:
                target = next((child.get(a) for a in INCLUDE_ATTRS if child.get(a)), None)
                if not target:
                    self.content.error(child_loc, f"<{child.tag}> needs a path attribute")
                    continue
                self.content.includes.append((target, child_loc))
            elif child.tag == MODEL_TAG:
                self._subtree_defaults(child)
            else:
                self.content.error(child_loc, f"unexpected <{child.tag}> at the top level",
                                   "expected <BehaviorTree> or <include>")
        return self.content

    @staticmethod
    def _short_form(bt: ET.Element) -> None:
        """``<Action ID="X" .../>`` (and Condition, Decorator, Control) is BT.CPP's long spelling of ``<X .../>``."""
        for elem in bt.iter():
            if elem.tag in GENERIC_TAGS and elem.get("ID"):
                elem.tag = elem.attrib.pop("ID")

    def _subtree_defaults(self, model: ET.Element) -> None:
        """BT.CPP declares a tree's ports in ``<TreeNodesModel><SubTree ID=...>``; make them the tree's ``_ports``
        (an attribute already on ``<BehaviorTree>`` wins). A port without a default gets an empty one."""
        trees = {t.tree_id: t.element for t in self.content.trees}
        for entry in model.findall("SubTree"):
            bt = trees.get(entry.get("ID", ""))
            if bt is None:
                continue
            for port in entry:
                name = port.get("name")
                if port.tag.endswith("_port") and name and name not in bt.attrib:
                    bt.set(name, port.get("default", ""))
                    self.source.set_attr(bt, name, self.source.node(port))
