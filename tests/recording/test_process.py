"""RecorderProcess: the same file as a Recorder in the loop's process, errors at close, a .part when the parent
goes away, and an episode that records without importing Rerun."""

from __future__ import annotations

import subprocess
import sys
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
from rerun.chunk import RrdReader

from bt_disasm.recording import RecorderProcess
from bt_disasm.recording.process import RecordingError

from test_recorder import CAMERAS, ROBOTS, column, write_episode  # its synthetic episode (tests/recording is on sys.path)


def _rows(path: Path) -> Counter:
    """Rows per (entity, component) of a recording."""
    out: Counter = Counter()
    for ch in RrdReader(path).stream():
        rb = ch.to_record_batch()
        for name in rb.schema.names:
            out[(ch.entity_path, name)] += ch.num_rows
    return out


def test_the_same_calls_make_the_same_recording_as_in_process(tmp_path):
    a, b = tmp_path / "in_process.rrd", tmp_path / "child.rrd"
    write_episode(a, remove_at={120: "screw_0"})
    log = write_episode(b, remove_at={120: "screw_0"}, recorder=RecorderProcess)
    assert log["recorder"].closed and b.exists() and not b.with_name(b.name + ".part").exists()
    rows_a, rows_b = _rows(a), _rows(b)
    assert rows_a and rows_a == rows_b
    (entry,) = RrdReader(b).recordings()
    assert entry.recording_id == "test-episode" and entry.application_id == "bt_disasm"


def test_a_failing_call_is_reported_at_close_and_nothing_is_renamed(tmp_path):
    path = tmp_path / "r.rrd"
    rec = RecorderProcess(path, recording_id="t", robots=ROBOTS, cameras=CAMERAS)
    rec.log_link_poses(0, 0.0, "ur10_1", np.zeros((3, 3)), np.zeros((3, 4)))  # 9 links expected: the Recorder refuses
    with pytest.raises(RecordingError, match="ur10_1"):
        rec.close()
    assert not path.exists()
    rec.close()  # a second close is a no-op
    with pytest.raises(RuntimeError, match="closed"):
        rec.log_event(1, 0.1, "too late")


def test_a_parent_that_goes_away_leaves_a_readable_part_file(tmp_path):
    path = tmp_path / "r.rrd"
    code = (
        "import os, sys\n"
        "from bt_disasm.recording import RecorderProcess, Geometry\n"
        f"rec = RecorderProcess({str(path)!r}, recording_id='gone', robots={ROBOTS!r}, cameras=[])\n"
        "rec.log_static_geometry('world/cell/table', [Geometry('box', (1.0, 1.0, 0.1))])\n"
        "for k in range(50):\n"
        "    rec.log_event(k, k * 0.1, f'tick {k}')\n"
        "    rec.send()\n"
        "raise RuntimeError('the run failed')  # no close\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 1 and "the run failed" in out.stderr
    part = path.with_name(path.name + ".part")
    assert part.exists() and not path.exists()
    texts = column(list(RrdReader(part).stream().filter(content="/log/events")), "TextLog:text")
    assert [t[0] for t in texts] == [f"tick {k}" for k in range(50)]  # every event the run logged, none lost


def test_an_episode_records_without_importing_rerun(tmp_path):
    rrd = tmp_path / "e.rrd"
    code = (
        "import sys\n"
        "from bt_disasm.executor import Episode, RunOptions\n"
        f"ep = Episode(RunOptions(perception='oracle', time_limit_s=1.0, rrd={str(rrd)!r}))\n"
        "r = ep.run(); ep.close()\n"
        "print('rerun' in sys.modules, r.get('recording_error'))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.split()[-2:] == ["False", "None"]
    assert any(ch.num_rows for ch in RrdReader(rrd).stream().filter(content="/world/robots/**"))
