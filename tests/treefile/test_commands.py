"""`bt-disasm validate | show | nodes`, --set parameters, include search paths and plugins."""

import importlib.metadata
import xml.etree.ElementTree as ET
from pathlib import Path

import py_trees
import pytest
from py_trees.parsers.behaviour_tree_xml import parse_behaviour_tree_xml

from bt_disasm.cli import main
from bt_disasm.treefile import TreeFileError, load_tree, parse_tree_file
from bt_disasm.treefile.parameters import parse_assignments
from bt_disasm.treefile.plugins import ENTRY_POINT_GROUP, PluginError, extended_registry
from bt_disasm.treefile.render import RunStats, port_bindings, text_tree

TREES = Path(__file__).resolve().parents[2] / "trees"
SHIPPED = sorted(str(p) for p in TREES.glob("*.yaml"))

BROKEN = """\
trees:
  Main:
    Sequence:
      children:
        - Perceiv: {robot: ur10_1}
        - WaitSim: {seconds: soon}
"""

PARAMS = """\
main_tree_to_execute: Main
trees:
  Main:
    _ports: {pause: 0.5, who: ur10_1}
    Sequence:
      name: main
      children:
        - Perceive: {name: look, robot: "{who}"}
        - WaitSim: {name: wait, seconds: "{pause}"}
"""


def run_cli(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_validate_shipped_trees_exits_0(capsys):
    code, out, err = run_cli(capsys, "validate", *SHIPPED)
    assert code == 0, err
    assert out.count(": ok") == len(SHIPPED)


def test_validate_accepts_shipped_names(capsys):
    assert run_cli(capsys, "validate", "disassembly", "-q")[0] == 0


def test_validate_broken_file_exits_2_with_every_error_and_no_traceback(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(BROKEN)
    good = SHIPPED[0]
    code, out, err = run_cli(capsys, "validate", good, str(bad))
    assert code == 2
    assert f"{bad}:5:11: error: unknown node type 'Perceiv' (hint: did you mean 'Perceive'?)" in err
    assert f"{bad}:6:21: error: input port 'seconds' of 'WaitSim': 'soon' is not a valid float" in err
    assert "1 of 2 files have errors" in err
    assert "Traceback" not in err and ": ok" in out


def test_validate_missing_file_and_bad_options_exit_2(tmp_path, capsys):
    code, _, err = run_cli(capsys, "validate", str(tmp_path / "nope.yaml"))
    assert code == 2 and "nope.yaml:1:1: error: cannot read" in err
    code, _, err = run_cli(capsys, "validate", SHIPPED[0], "--set", "novalue")
    assert code == 2 and "error: --set expects name=value" in err
    code, _, err = run_cli(capsys, "validate", SHIPPED[0], "--cell", "no_such_cell")
    assert code == 2 and "error: --cell no_such_cell" in err
    code, _, err = run_cli(capsys, "validate", SHIPPED[0], "--plugin", "no_such_module_xyz")
    assert code == 2 and "cannot import 'no_such_module_xyz'" in err
    assert "Traceback" not in err


def test_set_overrides_tree_parameters(tmp_path, capsys):
    path = tmp_path / "p.yaml"
    path.write_text(PARAMS)
    registry = extended_registry()
    root = load_tree(path, ["ur10_1"], registry, overrides={"pause": "2", "who": "ur10_2"})
    nodes = {n.name: n for n in root.iterate()}
    assert port_bindings(nodes["main.wait"]) == {"seconds": "=2.0"}
    assert port_bindings(nodes["main.look"]) == {"robot": "=ur10_2"}
    code, out, err = run_cli(capsys, "validate", str(path), "--set", "pause=later", "--set", "Main.wh=x")
    assert code == 2
    assert f"{path}:4:14: error: --set pause=later: parameter 'pause' of tree 'Main' is used as input port " \
           f"'seconds' of 'WaitSim': 'later' is not a valid float" in err
    assert f"{path}:3:3: error: --set Main.wh=x: tree 'Main' has no parameter 'wh' (hint: did you mean 'who'?" in err
    assert parse_assignments(["a=1", "T.b=x=y", "c="]) == {"a": "1", "T.b": "x=y", "c": ""}
    # a parameter of a tree the main tree uses, set without its tree's name: the message names the tree
    code, _, err = run_cli(capsys, "validate", "disassembly", "--set", "straight_on=false")
    assert code == 2 and "tree 'Disassembly' has no parameter 'straight_on' (hint: tree 'RobotWorker' declares it: " \
        "--set RobotWorker.straight_on=false" in err
    code, out, _ = run_cli(capsys, "validate", "disassembly", "--set", "RobotWorker.straight_on=false")
    assert code == 0 and "ok (tree 'Disassembly'" in out  # the --set the hint gives works
    # ... unless every call passes it itself: then the hint says where
    code, _, err = run_cli(capsys, "validate", "disassembly", "--set", "precedence=class")
    assert code == 2 and "tree 'RobotWorker' declares it, and every call of 'RobotWorker' passes it ('physical' at " in err


def test_show_text_has_short_names_types_and_bindings(capsys):
    code, out, _ = run_cli(capsys, "show", "disassembly")
    assert code == 0
    lines = out.splitlines()
    assert lines[0].endswith("robots [Parallel]")
    assert any("perceive [Perceive robot=ur10_2]" in line for line in lines)
    assert any("target→/ur10_1/target" in line for line in lines)
    code, out, _ = run_cli(capsys, "show", "disassembly", "--full-names")
    assert "robots.ur10_1.unless_down.until_no_work.cycles" in out


def test_show_xml_loads_in_py_trees_own_parser_and_carries_a_node_model(tmp_path, capsys):
    out_path = tmp_path / "tree.xml"
    code, _, err = run_cli(capsys, "show", SHIPPED[0], "--format", "xml", "-o", str(out_path))
    assert code == 0, err
    root = ET.parse(out_path).getroot()
    model = root.find("TreeNodesModel")
    ids = {e.get("ID") for e in model}
    assert ids >= {"Perceive", "PlanMove"}
    assert not ids & {"Retry", "RetryUntilSuccessful", "Inverter", "Parallel"}  # BT.CPP's own: no model entry
    assert model.find("Action[@ID='PlanMove']/input_port[@name='goal']").get("type") == "str"
    tree = parse_behaviour_tree_xml(str(out_path), node_registry=extended_registry())
    assert isinstance(tree, py_trees.composites.Parallel)


def test_show_dot_and_images(tmp_path, capsys, monkeypatch):
    code, out, _ = run_cli(capsys, "show", SHIPPED[0], "--format", "dot")
    assert code == 0 and out.startswith("digraph") and 'label="perceive\\nPerceive"' in out
    monkeypatch.setattr("bt_disasm.treefile.render.graphviz_available", lambda: False)
    code, _, err = run_cli(capsys, "show", SHIPPED[0], "--format", "svg", "-o", str(tmp_path / "t.svg"))
    assert code == 2 and "needs graphviz's `dot` program" in err and "Traceback" not in err


def test_nodes_lists_every_type_with_ports(capsys):
    code, out, _ = run_cli(capsys, "nodes")
    assert code == 0
    for tag in ("Perceive", "PlanMove", "SimTimeout", "Compare", "Sequence", "Parallel", "Retry", "SubTree"):
        assert f"\n{tag}  [" in "\n" + out
    assert "input    goal" in out and "output   target" in out
    code, out, _ = run_cli(capsys, "nodes", "--format", "xml")
    root = ET.fromstring(out.split("\n", 1)[1])
    assert root.get("BTCPP_format") == "4"
    assert root.find("TreeNodesModel/Action[@ID='RankTargets']/output_port[@name='target']") is not None
    assert root.find("TreeNodesModel/Decorator[@ID='SimTimeout']/input_port[@name='duration']") is not None


def test_include_search_paths(tmp_path, capsys):
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "leaf.yaml").write_text("trees:\n  Leaf:\n    WaitSim: {seconds: 1}\n")
    main_file = tmp_path / "main.yaml"
    main_file.write_text("include: [leaf.yaml]\ntrees:\n  Main:\n    SubTree: {ID: Leaf, name: l}\n")
    code, _, err = run_cli(capsys, "validate", str(main_file))
    assert code == 2 and "cannot read" in err
    assert run_cli(capsys, "validate", str(main_file), "-I", str(tmp_path / "lib"))[0] == 0
    doc = parse_tree_file(main_file, [], search_paths=[tmp_path / "lib"])
    assert list(doc.trees) == ["Main", "Leaf"]


PLUGIN = '''
import py_trees
from py_trees.ports import BehaviourWithPorts, PortInformation


class Beep(BehaviourWithPorts, register=False):
    """Says beep."""

    INPUT_PORTS = {"loudness": PortInformation(data_type=int, default_value=3, description="how loud")}
    OUTPUT_PORTS = {}

    def update(self):
        return py_trees.common.Status.SUCCESS
'''


@pytest.fixture
def plugin_module(tmp_path, monkeypatch):
    (tmp_path / "my_beeps.py").write_text(PLUGIN)
    monkeypatch.syspath_prepend(str(tmp_path))
    return "my_beeps"


def test_plugin_module_nodes_are_validated_like_builtins(tmp_path, capsys, plugin_module):
    path = tmp_path / "beep.yaml"
    path.write_text("trees:\n  Main:\n    Sequence:\n      children:\n        - Beep: {loudness: 5}\n"
                    "        - Beep: {loudnes: 5}\n")
    code, _, err = run_cli(capsys, "validate", str(path))
    assert code == 2 and "unknown node type 'Beep'" in err
    code, _, err = run_cli(capsys, "validate", str(path), "--plugin", plugin_module)
    assert code == 2 and "6:18: error: 'Beep' has no port or argument 'loudnes' (hint: did you mean 'loudness'?)" in err
    assert "unknown node type" not in err
    code, out, _ = run_cli(capsys, "nodes", "--plugin", f"{plugin_module}:Beep")
    assert "Beep  [action]  my_beeps.Beep" in out and "default '3'" in out


def test_entry_point_plugins(monkeypatch, plugin_module):
    ep = importlib.metadata.EntryPoint(name="beeps", value=plugin_module, group=ENTRY_POINT_GROUP)
    real = importlib.metadata.entry_points

    def fake(**kw):
        return [ep] if kw.get("group") == ENTRY_POINT_GROUP else real(**kw)

    monkeypatch.setattr(importlib.metadata, "entry_points", fake)
    assert "Beep" in extended_registry()
    assert "Beep" not in extended_registry(entry_points=False)


def test_plugin_errors(plugin_module):
    with pytest.raises(PluginError, match="defines no PortsMixin behaviours"):
        extended_registry(plugins=["json"], entry_points=False)
    with pytest.raises(PluginError, match="has no 'Nope'"):
        extended_registry(plugins=[f"{plugin_module}:Nope"], entry_points=False)
    with pytest.raises(PluginError, match="already defined"):
        extended_registry(base={"Beep": object}, plugins=[plugin_module], entry_points=False)


def test_run_stats_show_status_and_tick_counts(tmp_path):
    path = tmp_path / "p.yaml"
    path.write_text(PARAMS)
    root = load_tree(path, ["ur10_1"], extended_registry())
    root.children[0] = py_trees.behaviours.Success(name="main.look")  # no services needed
    root.children[0].parent = root
    root.children[1] = py_trees.behaviours.Running(name="main.wait")
    root.children[1].parent = root
    tree = py_trees.trees.BehaviourTree(root)
    stats = RunStats()
    tree.visitors.append(stats)
    for _ in range(3):
        tree.tick()
    text = text_tree(tree.root, stats=stats)
    assert "look [Success]  SUCCESS ×1" in text  # memory: ticked once, then skipped
    assert "wait [Running]  RUNNING ×3" in text
    with pytest.raises(TreeFileError):
        load_tree(path, ["ur10_1"], extended_registry(), overrides={"nope": "1"})


@pytest.mark.skipif(__import__("shutil").which("dot") is None, reason="graphviz's dot is not installed (make installs it where it can)")
@pytest.mark.parametrize("fmt,magic", [("svg", b"<svg"), ("png", b"\x89PNG")])
def test_show_renders_images_with_graphviz(tmp_path, capsys, fmt, magic):
    out = tmp_path / f"t.{fmt}"
    code, _, err = run_cli(capsys, "show", SHIPPED[0], "--format", fmt, "-o", str(out))
    assert code == 0, err
    assert magic in out.read_bytes()[:400]
