"""Every shipped tree: YAML (py_trees' vocabulary) -> BT.CPP XML (BT.CPP's) -> py_trees' own XML parser (with
bt_disasm's registry, which holds BT.CPP's nodes) gives the same tree as the YAML, exporting that XML again
changes nothing, and running the XML gives the same episode as running the YAML."""

import json
import subprocess
import sys
from pathlib import Path

import py_trees
import pytest
from py_trees.parsers.behaviour_tree_xml import parse_behaviour_tree_xml
from py_trees.ports_utils import strip_trailing_uuid4

from bt_disasm.config import load_cell
from bt_disasm.probe import without_wall_time
from bt_disasm.treefile import build_tree, load_tree, parse_tree_file
from bt_disasm.treefile.btcpp import registration
from bt_disasm.treefile.commands import export_xml
from bt_disasm.treefile.plugins import extended_registry
from bt_disasm.treefile.render import port_bindings

TREES = sorted(Path(__file__).resolve().parents[2].joinpath("trees").glob("*.yaml"))
ROBOTS = [r.name for r in load_cell("ur10_x2").robots]
REGISTRY = extended_registry(entry_points=False)


def structure(root: py_trees.behaviour.Behaviour) -> list[tuple]:
    """BT.CPP node types with their parameters, names, children counts and the leaves' port bindings
    (remappings and constants), parents first. Composites and decorators are compared as the BT.CPP node
    they are, since the two vocabularies build different py_trees classes for the same node."""
    out = []

    def walk(node: py_trees.behaviour.Behaviour, depth: int) -> None:
        tag, parameters = registration(node)
        bindings = port_bindings(node) if not node.children else {}
        out.append((depth, tag, tuple(sorted(parameters.items())), strip_trailing_uuid4(node.name),
                    len(node.children), tuple(sorted(bindings.items()))))
        for child in node.children:
            walk(child, depth + 1)

    walk(root, 0)
    return out


@pytest.fixture(autouse=True)
def _clean():
    py_trees.blackboard.Blackboard.clear()
    yield
    py_trees.blackboard.Blackboard.clear()


@pytest.mark.parametrize("path", TREES, ids=lambda p: p.name)
def test_yaml_to_xml_to_py_trees_parser_gives_the_same_tree(path, tmp_path):
    doc = parse_tree_file(path, ROBOTS)
    from_yaml = structure(build_tree(doc, REGISTRY))
    xml_path = tmp_path / (path.stem + ".xml")
    xml_path.write_text(export_xml(doc, REGISTRY))
    py_trees.blackboard.Blackboard.clear()
    from_xml = structure(parse_behaviour_tree_xml(str(xml_path), node_registry=REGISTRY))
    assert from_xml == from_yaml
    assert any(b for *_, b in from_yaml), "bindings must be compared, not only names"
    py_trees.blackboard.Blackboard.clear()
    assert structure(load_tree(xml_path, ROBOTS, REGISTRY)) == from_yaml  # and our own XML reader agrees
    assert export_xml(parse_tree_file(xml_path, ROBOTS), REGISTRY) == xml_path.read_text()  # a fixed point


def _report(tmp_path: Path, tree: Path, tag: str) -> dict:
    """One episode through ``bt_disasm.cli.main``, in a fresh interpreter (what a user runs, and no state
    left over from other tests); the report without wall-clock figures and the file name."""
    out = tmp_path / f"{tag}.json"
    argv = ["run", str(tree), "--seed", "0", "--time-limit", "20", "--no-rrd", "--quiet", "--report", str(out)]
    code = f"import sys; from bt_disasm.cli import main; sys.exit(main({argv!r}))"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert done.returncode in (0, 1), f"run {tree} failed with {done.returncode}:\n{done.stderr[-2000:]}"
    report = without_wall_time(json.loads(out.read_text()))
    for key in ("planning", "tree"):
        report.pop(key, None)
    return report


def test_running_the_xml_gives_the_same_episode_as_the_yaml(tmp_path):
    yaml_tree = next(p for p in TREES if p.name == "disassembly.yaml")
    xml_tree = tmp_path / "disassembly.xml"
    xml_tree.write_text(export_xml(parse_tree_file(yaml_tree, ROBOTS), REGISTRY))
    from_yaml = _report(tmp_path, yaml_tree, "yaml")
    from_xml = _report(tmp_path, xml_tree, "xml")
    assert from_yaml["removed"] > 0, "the episode must get far enough to compare something"
    if from_xml != from_yaml and _report(tmp_path, yaml_tree, "yaml_again") != from_yaml:
        # Not a tree-file problem: planning budgets are wall-clock limits, so a loaded machine can change
        # an episode. The tree itself is compared exactly by the structure test above.
        pytest.skip("the episode is not reproducible for one seed even from the same YAML file")
    assert from_xml == from_yaml
