"""The Groot2 server, checked with an independent client (btview's Groot2Client) against BehaviorTree.CPP's own
Groot2Publisher (behaviortreepy) on the same tree, and during a real ``bt-disasm run --groot2`` episode."""

import itertools
import json
import os
import subprocess
import sys
import time

import btcpp_harness as harness
import py_trees
import pytest
from btview.client import ConnectionError_, Groot2Client
from btview.model import NodeStatus
from btview.parser import parse_bt_xml

from bt_disasm.monitoring.groot2 import Groot2Error, Groot2Server, describe
from bt_disasm.monitoring.realtime import RealtimePacer
from bt_disasm.treefile import load_tree, parse_tree_file
from bt_disasm.treefile.build import btcpp_root

_ports = itertools.count(17400, 2)

TREE = """\
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="main">
      <Step name="a_s"/>
      <SubTree ID="Inner" name="inner" plan="x"/>
      <Step name="c_s"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Inner" plan="">
    <ReactiveFallback name="inner_fallback">
      <Inverter name="inv"><Step name="b_s"/></Inverter>
      <Step name="d_rrs"/>
    </ReactiveFallback>
  </BehaviorTree>
</root>
"""


def _tree_nodes(xml: str) -> list[tuple]:
    """What a monitor shows of a tree: every node's uid, type, name and path, as btview parses it."""
    return [(n.uid, n.registration, n.name, n.path) for n in parse_bt_xml(xml).walk()]


def _statuses(client: Groot2Client) -> dict[int, NodeStatus]:
    return {uid: state.status for uid, state in client.poll().statuses.items()}


def _raw(client: Groot2Client) -> dict[int, int]:
    return {uid: state.raw for uid, state in client.poll().statuses.items()}


def test_same_tree_and_statuses_as_btcpps_own_groot2_publisher(tmp_path):
    path = tmp_path / "tree.xml"
    path.write_text(TREE)
    loaded = harness.load(TREE)
    btcpp_port, our_port = next(_ports), next(_ports)
    publisher = harness.bt.Groot2Publisher(loaded.tree, btcpp_port)
    root = load_tree(path, [], {"Step": harness.Step})
    server = Groot2Server(describe(btcpp_root(parse_tree_file(path)), "Main", root), our_port)
    theirs, ours = Groot2Client(port=btcpp_port, timeout_ms=3000), Groot2Client(port=our_port, timeout_ms=3000)
    try:
        assert _tree_nodes(ours.fetch_tree_xml()) == _tree_nodes(theirs.fetch_tree_xml())
        assert len(_tree_nodes(ours.fetch_tree_xml())) == 8  # SubTree nodes count, as in BT.CPP
        assert set(_statuses(ours).values()) == set(_statuses(theirs).values()) == {NodeStatus.IDLE}
        tree = py_trees.trees.BehaviourTree(root)
        for _ in range(2):  # a_s, then the subtree runs d_rrs: everything is RUNNING or done
            loaded.tree.tick_exactly_once()
            tree.tick()
            server.update()
            assert _raw(ours) == _raw(theirs)  # byte for byte, finished children shown IDLE as BT.CPP does
        assert NodeStatus.RUNNING in _statuses(ours).values()
        running = {uid for uid, status in _statuses(theirs).items() if status is NodeStatus.RUNNING}
        assert running == {uid for uid, status in _statuses(ours).items() if status is NodeStatus.RUNNING}
        # both answer blackboard requests by SubTree instance name with MessagePack maps
        assert set(theirs.fetch_blackboard(["inner"])) == set(ours.fetch_blackboard(["inner"])) == {"inner"}
        assert theirs.fetch_blackboard(["inner", "Main"]).keys() == ours.fetch_blackboard(["inner", "Main"]).keys()
    finally:
        theirs.close()
        ours.close()
        server.close()
        del publisher


@pytest.mark.parametrize("case", sorted(harness.SEMANTICS), ids=str)
def test_status_buffer_is_btcpps_byte_for_byte_tick_by_tick(case, tmp_path):
    """Every tick of each BT.CPP node case: our buffer equals BT.CPP's Groot2Publisher's, finished children
    shown back at IDLE (``10 + status``) exactly when BT.CPP resets them."""
    body = harness.SEMANTICS[case]
    loaded = harness.load(f'<root BTCPP_format="4"><BehaviorTree ID="Main">{body}</BehaviorTree></root>')
    btcpp_port, our_port = next(_ports), next(_ports)
    publisher = harness.bt.Groot2Publisher(loaded.tree, btcpp_port)
    path = tmp_path / "case.xml"
    path.write_text(f'<root BTCPP_format="4"><BehaviorTree ID="Main">{harness.name_composites(body)}'
                    '</BehaviorTree></root>')
    root = load_tree(path, [], {"Step": harness.Step})
    server = Groot2Server(describe(btcpp_root(parse_tree_file(path)), "Main", root), our_port)
    theirs, ours = Groot2Client(port=btcpp_port, timeout_ms=3000), Groot2Client(port=our_port, timeout_ms=3000)
    tree = py_trees.trees.BehaviourTree(root)
    try:
        for tick in range(8):
            status = loaded.tree.tick_exactly_once()
            tree.tick()
            server.update()
            assert _raw(ours) == _raw(theirs), f"tick {tick + 1}"
            if status.name != "RUNNING":
                break
    finally:
        theirs.close()
        ours.close()
        server.close()
        del publisher


def test_a_taken_port_is_a_clear_error():
    port = next(_ports)
    with Groot2Server(describe(*_empty_tree()), port):
        with pytest.raises(Groot2Error, match=f"cannot serve Groot2 on ports {port} and {port + 1}"):
            Groot2Server(describe(*_empty_tree()), port)


def _empty_tree():
    import xml.etree.ElementTree as ET

    from bt_disasm.treefile.btcpp import AlwaysSuccess

    root = ET.fromstring('<root><BehaviorTree ID="M"><AlwaysSuccess name="ok"/></BehaviorTree></root>')
    node = AlwaysSuccess(name="ok", behaviour_class_name="AlwaysSuccess")
    return root, "M", node


def test_breakpoints_are_refused_and_hook_housekeeping_answered():
    import struct

    with Groot2Server(describe(*_empty_tree()), next(_ports)) as server:
        for kind, answer in ((b"I", b"error"), (b"A", None), (b"H", b"[]"), (b"X", b"error")):
            reply = server.answer([struct.pack("<BBI", 2, kind[0], 7)])
            assert (reply[0] if answer == b"error" else reply[-1] if answer else len(reply)) == (answer or 1)


def test_realtime_pacer_holds_sim_time_to_wall_time():
    pacer = RealtimePacer(4.0)
    start = time.monotonic()
    for step in range(11):
        pacer(step * 0.1)  # one simulated second
    assert 0.24 <= time.monotonic() - start <= 1.0  # 0.25 s; targets are absolute, so overshoot does not add up
    with pytest.raises(ValueError, match="positive"):
        RealtimePacer(0)


def test_btview_watches_a_running_episode(tmp_path):
    """`bt-disasm run --groot2 PORT --realtime`: btview fetches the tree and sees statuses change."""
    port = next(_ports)
    report = tmp_path / "r.json"
    cmd = [sys.executable, "-m", "bt_disasm", "run", "disassembly", "--groot2", str(port), "--realtime", "3",
           "--time-limit", "12", "--no-rrd", "--quiet", "--report", str(report)]
    run = subprocess.Popen(cmd, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                           env={**os.environ, "PYTHONUNBUFFERED": "1"})
    client = Groot2Client(port=port, timeout_ms=500)
    snapshots: list[dict[int, NodeStatus]] = []
    tree_nodes: list[tuple] = []
    blackboard = None
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and run.poll() is None and len(snapshots) < 30:
            try:
                if not tree_nodes:
                    tree_nodes = _tree_nodes(client.fetch_tree_xml())
                snapshots.append(_statuses(client))
                blackboard = client.fetch_blackboard(["ur10_1", "Disassembly"]) or blackboard
            except ConnectionError_:
                pass  # still building the world, or between runs
            time.sleep(0.1)
    finally:
        client.close()
        out, err = run.communicate(timeout=180)
    assert run.returncode in (0, 1), err
    assert "pybullet build time" not in err
    assert ("Parallel", "robots") in {(r, n) for _, r, n, _ in tree_nodes}
    assert {p for *_, p in tree_nodes} >= {"ur10_1", "ur10_2"}  # one BehaviorTree block per robot's SubTree
    distinct = {tuple(sorted((u, s.value) for u, s in snap.items())) for snap in snapshots}
    assert len(distinct) >= 3, "statuses must change while the episode runs"
    assert any(NodeStatus.RUNNING in snap.values() for snap in snapshots)
    assert blackboard is not None and set(blackboard) == {"ur10_1", "Disassembly"}
    assert "target" in (blackboard["ur10_1"] or {}), blackboard  # RankTargets' output, in robot ur10_1's namespace
    assert json.loads(report.read_text())["sim_time_s"] >= 12.0


def test_cli_reports_a_taken_port_and_a_bad_factor_with_exit_2(tmp_path, capsys):
    from bt_disasm.cli import main

    port = next(_ports)
    args = ["run", "--time-limit", "0.1", "--no-rrd", "--quiet", "--report", str(tmp_path / "r.json")]
    with Groot2Server(describe(*_empty_tree()), port):
        assert main([*args, "--groot2", str(port)]) == 2
    assert f"cannot serve Groot2 on ports {port} and {port + 1}" in capsys.readouterr().err
    assert main([*args, "--realtime", "0"]) == 2
    assert "--realtime factor must be positive" in capsys.readouterr().err
