"""BehaviorTree.CPP v4 both ways, judged by BehaviorTree.CPP itself (``behaviortreepy``, see btcpp_harness).

* export: every shipped tree's XML builds in BT.CPP's factory, written in BT.CPP's names;
* import: a file in BT.CPP's vocabulary (XML and YAML) validates and runs here with BT.CPP's semantics,
  checked tick by tick against the same tree ticked by BT.CPP;
* round trip: BT.CPP XML -> bt-disasm -> XML -> BT.CPP gives the same tree, as BT.CPP's Groot2Publisher
  describes it.
"""

import itertools
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import btcpp_harness as harness
import py_trees
import pytest

from bt_disasm.cli import main
from bt_disasm.treefile import TreeFileError, build_tree, load_tree, parse_tree_file, validate
from bt_disasm.treefile.btcpp import BTCPP_BUILTINS
from bt_disasm.treefile.commands import export_xml
from bt_disasm.treefile.plugins import extended_registry

REPO = Path(__file__).resolve().parents[2]
SHIPPED = sorted((REPO / "trees").glob("*.yaml"))
ROBOTS = ["ur10_1", "ur10_2"]
REGISTRY = extended_registry(entry_points=False)
PY_TREES_ONLY = {"Selector", "Retry", "FailureIsSuccess", "SuccessIsFailure", "OneShot"}
_ports = itertools.count(17100)


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
def test_every_shipped_tree_builds_in_btcpp_in_btcpp_names(path):
    text = export_xml(parse_tree_file(path, ROBOTS), REGISTRY)
    root = ET.fromstring(text.split("\n", 1)[1])
    trees = [e for bt in root.findall("BehaviorTree") for e in bt.iter() if e.tag != "BehaviorTree"]
    assert not {e.tag for e in trees} & PY_TREES_ONLY
    assert not [e for e in trees if {"memory", "policy", "num_success", "num_failures"} & set(e.attrib)]
    custom = {e.tag for e in trees} - BTCPP_BUILTINS
    assert custom and custom <= set(harness.model_ports(root))  # every custom node is declared for BT.CPP
    loaded = harness.load(text)
    status = loaded.tree.tick_exactly_once()
    assert status in (harness.bt.NodeStatus.RUNNING, harness.bt.NodeStatus.SUCCESS, harness.bt.NodeStatus.FAILURE)


# One tree in BT.CPP's vocabulary with everything the export writes: Perceive and WaitSim are bt_disasm's
# leaves (declared in the model, as Groot2 writes them), the rest is BT.CPP's own.
BTCPP_XML = """\
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Parallel name="both" success_count="-1" failure_count="1">
      <ReactiveSequence name="guarded">
        <Inverter name="not_failing"><AlwaysFailure name="never"/></Inverter>
        <RetryUntilSuccessful name="retry" num_attempts="3"><Perceive name="look" robot="ur10_1"/></RetryUntilSuccessful>
      </ReactiveSequence>
      <Fallback name="choose">
        <ForceFailure name="no"><AlwaysSuccess name="yes"/></ForceFailure>
        <ReactiveFallback name="reactive">
          <Timeout name="limit" msec="5000"><WaitSim name="pause" seconds="0.5"/></Timeout>
        </ReactiveFallback>
      </Fallback>
      <Repeat name="twice" num_cycles="2">
        <ForceSuccess name="anyway"><Delay name="later" delay_msec="1"><AlwaysSuccess name="done"/></Delay></ForceSuccess>
      </Repeat>
      <RunOnce name="once" then_skip="false"><SubTree ID="Look" name="looker" who="ur10_2"/></RunOnce>
      <SubTree ID="Look" name="auto" _autoremap="true"/>
    </Parallel>
  </BehaviorTree>
  <BehaviorTree ID="Look">
    <Sequence name="seq">
      <Perceive name="look" robot="{who}"/>
      <Inverter name="keep"><KeepRunningUntilFailure name="loop"><AlwaysFailure name="stop"/></KeepRunningUntilFailure></Inverter>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="Perceive"><input_port name="robot" type="str"/></Action>
    <Action ID="WaitSim"><input_port name="seconds" type="float"/></Action>
    <SubTree ID="Look"><input_port name="who" default="ur10_1"/></SubTree>
  </TreeNodesModel>
</root>
"""

BTCPP_YAML = """\
main_tree_to_execute: Main
trees:
  Main:
    ReactiveSequence:
      name: main
      children:
        - RetryUntilSuccessful: {name: retry, num_attempts: 2, child: {Perceive: {robot: ur10_1}}}
        - Repeat: {name: twice, num_cycles: 2, child: {ForceSuccess: {child: {AlwaysFailure: {name: f}}}}}
        - Parallel:
            name: par
            success_count: 1
            failure_count: 2
            children: [{WaitSim: {seconds: 0.1}}, {AlwaysSuccess: {name: s}}]
        - SubTree: {ID: Inner, name: inner, _autoremap: true}
  Inner:
    _ports: {robot: ur10_2}
    Fallback: {name: f, children: [{Perceive: {robot: "{robot}"}}, {AlwaysSuccess: {name: ok}}]}
"""


def test_btcpp_vocabulary_validates_in_xml_and_yaml(tmp_path, capsys):
    (tmp_path / "btcpp.xml").write_text(BTCPP_XML)
    (tmp_path / "btcpp.yaml").write_text(BTCPP_YAML)
    code = main(["validate", str(tmp_path / "btcpp.xml"), str(tmp_path / "btcpp.yaml")])
    out, err = capsys.readouterr()
    assert code == 0, out + err
    assert out.count(": ok") == 2
    harness.load(BTCPP_XML).tree.tick_exactly_once()  # and the same XML is valid for BT.CPP


def test_btcpp_round_trip_gives_btcpp_the_same_tree(tmp_path):
    path = tmp_path / "btcpp.xml"
    path.write_text(BTCPP_XML)
    again = export_xml(parse_tree_file(path, ROBOTS), REGISTRY)
    assert harness.shape(harness.load(again).text) == harness.shape(harness.load(BTCPP_XML).text)
    original = harness.groot2_tree_xml(harness.load(BTCPP_XML), next(_ports))
    round_trip = harness.groot2_tree_xml(harness.load(again), next(_ports))
    assert harness.shape(round_trip) == harness.shape(original)
    assert "_autoremap" in again and 'then_skip="false"' in again


def test_btcpps_long_form_action_id_reads_as_the_short_form(tmp_path):
    path = tmp_path / "long.xml"
    path.write_text('<root BTCPP_format="4"><BehaviorTree ID="M"><Control ID="ReactiveSequence" name="s">'
                    '<Action ID="Perceive" robot="ur10_1"/><Condition ID="Holding" robot="ur10_1"/>'
                    '</Control></BehaviorTree></root>')
    doc = parse_tree_file(path, ROBOTS)
    assert [e.tag for e in doc.trees["M"].iter()] == ["BehaviorTree", "ReactiveSequence", "Perceive", "Holding"]
    assert validate(doc, REGISTRY) == []


def test_subtree_port_defaults_come_from_btcpp_subtree_models(tmp_path):
    path = tmp_path / "btcpp.xml"
    path.write_text(BTCPP_XML)
    doc = parse_tree_file(path, ROBOTS)
    assert doc.trees["Look"].get("who") == "ur10_1"  # from <TreeNodesModel><SubTree ID="Look">
    assert validate(doc, REGISTRY) == []


def _btcpp_ticks(body: str, ticks: int) -> list[tuple[str, list[str]]]:
    loaded = harness.load(f'<root BTCPP_format="4"><BehaviorTree ID="Main">{body}</BehaviorTree></root>')
    out = []
    for _ in range(ticks):
        start = len(loaded.log)
        status = loaded.tree.tick_exactly_once()
        out.append((status.name, loaded.log[start:]))
        if status.name != "RUNNING":
            break
    return out


def _our_ticks(body: str, ticks: int, tmp_path: Path) -> list[tuple[str, list[str]]]:
    body = harness.name_composites(body)
    path = tmp_path / "semantics.xml"
    path.write_text(f'<root BTCPP_format="4"><BehaviorTree ID="Main">{body}</BehaviorTree></root>')
    root = load_tree(path, [], {"Step": harness.Step})
    tree = py_trees.trees.BehaviourTree(root)
    harness.Step.log = []
    out = []
    for _ in range(ticks):
        start = len(harness.Step.log)
        tree.tick()
        out.append((root.status.name, harness.Step.log[start:]))
        if root.status.name != "RUNNING":
            break
    return out


@pytest.mark.parametrize("case", harness.SEMANTICS, ids=str)
def test_btcpp_nodes_tick_as_btcpp_ticks_them(case, tmp_path):
    expected = _btcpp_ticks(harness.SEMANTICS[case], 8)
    assert expected[-1][0] != "RUNNING" or case == "keep_running"
    assert _our_ticks(harness.SEMANTICS[case], 8, tmp_path) == expected


@pytest.mark.xfail(strict=True, reason="documented gap (docs/trees.md): after a RUNNING child finishes, BT.CPP's "
                                       "Repeat/RetryUntilSuccessful start it again in the same tick, bt-disasm on "
                                       "the next tick (each tick advances simulated time)")
def test_known_gap_retry_after_an_asynchronous_failure(tmp_path):
    body = '<RetryUntilSuccessful num_attempts="3"><Step name="a_rf"/></RetryUntilSuccessful>'
    assert _our_ticks(body, 8, tmp_path) == _btcpp_ticks(body, 8)


def test_autoremap_shares_the_subtree_keys_with_the_parent(write, registry):
    path = write("auto.yaml", """
        main_tree_to_execute: Main
        trees:
          Main:
            Sequence:
              name: main
              children:
                - SubTree: {ID: Inner, name: inner, _autoremap: true}
                - Reader: {name: read, inp: "{shared}"}
          Inner:
            Writer: {name: write, value: hello, out: "{shared}"}
        """)
    root = load_tree(path, [], registry)
    root.tick_once()
    assert root.status == py_trees.common.Status.SUCCESS
    assert next(n for n in root.iterate() if n.name == "main.read").seen == "hello"


@pytest.mark.parametrize("xml, fragment, hint", [
    ('<RunOnce name="r"><AlwaysSuccess name="s"/></RunOnce>', "then_skip=\"true\" (BT.CPP's default)",
     'then_skip="false"'),
    ('<Parallel name="p" success_count="3"><AlwaysSuccess name="s"/></Parallel>',
     "success_count=3 but it has only 1 children", "BT.CPP refuses it"),
    ('<Parallel name="p" policy="success_on_all" success_count="1"><AlwaysSuccess name="s"/></Parallel>',
     "either py_trees' policy or BT.CPP's success_count", ""),
    ('<Repeat name="r"><AlwaysSuccess name="s"/></Repeat>', "required input port 'num_cycles' of 'Repeat'",
     "num_success"),
    ('<Script name="s" code="x:=1"/>', "BT.CPP node 'Script' is not supported", "docs/trees.md"),
    ('<AlwaysSuccess name="s" _skipIf="x"/>', "has no port or argument '_skipIf'", "pre/post conditions"),
    ('<Timeout name="t" msec="soon"><AlwaysSuccess name="s"/></Timeout>', "'soon' is not a valid int", ""),
])
def test_btcpp_mistakes_are_reported_with_their_line(tmp_path, xml, fragment, hint):
    path = tmp_path / "bad.xml"
    path.write_text(f'<root BTCPP_format="4">\n<BehaviorTree ID="Main">\n{xml}\n</BehaviorTree>\n</root>\n')
    with pytest.raises(TreeFileError) as e:
        load_tree(path, [], {})
    text = str(e.value)
    assert f"{path}:3:" in text and fragment in text and hint in text, text


def test_export_of_a_py_trees_tree_builds_the_same_nodes(write, registry):
    path = write("py_trees.yaml", textwrap.dedent("""
        trees:
          Main:
            Sequence:
              name: main
              memory: false
              children:
                - Selector: {name: sel, memory: true, children: [Fail]}
                - Retry: {name: retry, num_failures: 2, child: Fail}
                - Repeat: {name: rep, num_success: 3, child: Fail}
                - Timeout: {name: t, duration: 1.5, child: Fail}
                - OneShot: {name: once, policy: ON_COMPLETION, child: Fail}
                - FailureIsSuccess: {name: fis, child: Fail}
                - Parallel: {name: par, policy: success_on_one, children: [Fail]}
                - OneShot: {name: latch, policy: ON_SUCCESSFUL_COMPLETION, child: Fail}
                - PassThrough: {name: through, child: Fail}
        """))
    text = export_xml(parse_tree_file(path, []), registry)
    for expected in ('<ReactiveSequence name="main">', '<Fallback name="sel">',
                     '<RetryUntilSuccessful name="retry" num_attempts="2">', '<Repeat name="rep" num_cycles="3">',
                     '<Timeout name="t" msec="1500">', '<RunOnce name="once" then_skip="false">',
                     '<ForceSuccess name="fis">', '<Parallel name="par" success_count="1" failure_count="1">'):
        assert expected in text
    models = harness.model_ports(ET.fromstring(text.split("\n", 1)[1]))
    assert models["OneShot"][0] == models["PassThrough"][0] == "Decorator"  # no twin: declared as custom nodes
    assert "policy" in models["OneShot"][1]
    harness.load(text).tree.tick_exactly_once()  # and BT.CPP builds it all
    xml_path = path.with_suffix(".xml")
    xml_path.write_text(text)
    built = build_tree(parse_tree_file(xml_path, []), registry)
    assert [type(n).__name__ for n in built.children] == [
        "Selector", "RetryUntilSuccessful", "Repeat", "Timeout", "RunOnce", "ForceSuccess",
        "Parallel", "OneShot", "PassThrough"]
    assert [n.num_failures for n in built.children if type(n).__name__ == "RetryUntilSuccessful"] == [2]
    assert built.children[3].duration == 1.5


def test_the_docs_btcpp_example_is_the_same_tree_in_xml_and_yaml(tmp_path):
    from test_docs import EXAMPLES

    texts = {name: body for name, body, *_ in EXAMPLES}
    for name in ("worker.xml", "btcpp.yaml"):
        (tmp_path / name).write_text(texts[name])
    exported = [export_xml(parse_tree_file(tmp_path / name, ROBOTS), REGISTRY) for name in ("worker.xml", "btcpp.yaml")]
    assert exported[0] == exported[1]
    harness.load(exported[0]).tree.tick_exactly_once()


def test_a_btcpp_vocabulary_tree_runs_an_episode(tmp_path):
    """The docs' BT.CPP example (real leaves, _autoremap, a model default) as a `bt-disasm run` episode."""
    import json
    import subprocess
    import sys

    from test_docs import EXAMPLES

    tree = tmp_path / "worker.xml"
    tree.write_text(next(body for name, body, *_ in EXAMPLES if name == "worker.xml"))
    argv = ["run", str(tree), "--time-limit", "10", "--no-rrd", "--quiet", "--report", "r.json", "--show-tree"]
    done = subprocess.run([sys.executable, "-m", "bt_disasm", *argv], cwd=tmp_path, capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 1, done.stderr  # the tree succeeds without taking anything apart: exit 1
    assert json.loads((tmp_path / "r.json").read_text())["status"] == "SUCCESS"
    assert "Compare [Compare value→/target]  SUCCESS" in done.stdout  # _autoremap: the subtree's key is /target
    assert "WaitSim [WaitSim seconds=0.5]" in done.stdout  # the default from <TreeNodesModel>
