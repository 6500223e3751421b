"""Recorder: write a synthetic episode, read the .rrd back with rerun.chunk.RrdReader and check what landed."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pyarrow as pa
import pytest
from rerun.chunk import RrdReader

from bt_disasm.recording import CameraFrame, Detection2D, Geometry, Recorder, make_blueprint

LINKS = ["base_link", "shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link",
         "wrist_3_link", "flange", "tool0"]
ROBOTS = {"ur10_1": LINKS, "ur10_2": LINKS}
CAMERAS = ["ur10_1_cam", "ur10_2_cam"]
DT = 0.02


# ------------------------------------------------------------------------------------------------ synthetic data
def _quat_z_to(d: np.ndarray) -> np.ndarray:
    """Quaternions (xyzw) rotating +z onto each direction in d (N,3)."""
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    z = np.array([0.0, 0.0, 1.0])
    axis = np.cross(z, d)
    s = np.linalg.norm(axis, axis=-1, keepdims=True)
    c = d @ z
    ang = np.arctan2(s[..., 0], c)
    axis = np.where(s > 1e-9, axis / np.maximum(s, 1e-12), np.array([1.0, 0, 0]))
    return np.concatenate([axis * np.sin(ang / 2)[..., None], np.cos(ang / 2)[..., None]], axis=-1)


def arm_links(base: np.ndarray, t: float, phase: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A plausible 9-link chain (joint positions, link centre positions, link quaternions) at time t."""
    yaw = phase + 0.6 * np.sin(0.5 * t + phase)
    lift = 0.5 + 0.3 * np.sin(0.7 * t + phase)
    seg = [(0.0, 0.0, 0.13), (0.0, 0.0, 0.05)]  # base, shoulder: straight up
    seg += [(np.cos(lift) * 0.61, 0.0, np.sin(lift) * 0.61)]  # upper arm
    seg += [(np.cos(lift - 1.6) * 0.57, 0.0, np.sin(lift - 1.6) * 0.57)]  # forearm
    seg += [(0.06, 0.0, -0.02), (0.0, 0.0, -0.11), (0.0, 0.0, -0.09), (0.0, 0.0, -0.02), (0.0, 0.0, -0.05)]
    seg_arr = np.array(seg, np.float64)
    rot = np.array([[np.cos(yaw), -np.sin(yaw), 0], [np.sin(yaw), np.cos(yaw), 0], [0, 0, 1]])
    seg_arr = seg_arr @ rot.T
    joints = base + np.vstack([np.zeros(3), np.cumsum(seg_arr, axis=0)])
    centres = (joints[:-1] + joints[1:]) / 2
    return joints, centres, _quat_z_to(seg_arr)


def arm_geometry() -> list[tuple[str, list[Geometry]]]:
    lengths = [0.13, 0.05, 0.61, 0.57, 0.063, 0.11, 0.09, 0.02, 0.05]
    radii = [0.08, 0.075, 0.065, 0.055, 0.05, 0.05, 0.045, 0.04, 0.02]
    colors = [(70, 70, 80), (60, 130, 200), (210, 210, 215), (210, 210, 215), (60, 130, 200), (60, 130, 200),
              (60, 130, 200), (40, 40, 40), (240, 180, 30)]
    out = []
    for name, r, ln, c in zip(LINKS, radii, lengths, colors):
        geoms = [Geometry("cylinder", (r, ln), color=c)]
        if name in ("upper_arm_link", "forearm_link"):
            geoms.append(Geometry("sphere", (r * 1.25,), position=(0, 0, -ln / 2), color=(60, 130, 200)))
        if name == "tool0":
            geoms.append(Geometry("capsule", (0.012, 0.03), position=(0, 0, 0.03), color=(30, 30, 30)))
        out.append((name, geoms))
    return out


OBJ_CLASSES = ["screw", "cable", "plate", "battery_module", "leaf_cell"]
OBJ_COLORS = {"screw": (200, 200, 60), "cable": (230, 90, 40), "plate": (150, 150, 170),
              "battery_module": (60, 160, 90), "leaf_cell": (90, 110, 210)}


def object_layout(n: int) -> tuple[list[str], np.ndarray, list[Geometry]]:
    names = [f"{OBJ_CLASSES[i % len(OBJ_CLASSES)]}_{i}" for i in range(n)]
    pos = np.array([[0.9 + 0.12 * (i % 4), -0.25 + 0.14 * (i // 4), 0.82] for i in range(n)], np.float64)
    geoms = []
    for nm in names:
        cls = nm.rsplit("_", 1)[0]
        if cls == "screw":
            geoms.append(Geometry("cylinder", (0.012, 0.03), color=OBJ_COLORS[cls]))
        else:
            geoms.append(Geometry("box", (0.1, 0.08, 0.04), color=OBJ_COLORS[cls]))
    return names, pos, geoms


def camera_frame(rng: np.random.Generator, cam_pos: np.ndarray, w: int = 160, h: int = 120) -> CameraFrame:
    rgb = (rng.integers(0, 40, (h, w, 3)) + 90).astype(np.uint8)
    seg = np.zeros((h, w), np.int32)
    depth = np.full((h, w), 0.8, np.float32)
    dets = []
    for k, (u0, v0, cls) in enumerate([(20, 20, "screw"), (90, 60, "battery_module")]):
        u1, v1 = u0 + 40, v0 + 30
        rgb[v0:v1, u0:u1] = OBJ_COLORS[cls]
        seg[v0:v1, u0:u1] = k + 1
        depth[v0:v1, u0:u1] = 0.75
        dets.append(Detection2D(label=cls, box_xyxy=(u0, v0, u1, v1), centroid_uv=((u0 + u1) / 2, (v0 + v1) / 2),
                                score=0.9 - 0.1 * k, world_point=(1.0 + 0.1 * k, 0.0, 0.82)))
    return CameraFrame(rgb=rgb, depth_m=depth, segmentation=seg, fx=140.0, fy=140.0, cx=w / 2, cy=h / 2,
                       position=cam_pos, quaternion_xyzw=(1.0, 0.0, 0.0, 0.0),  # looking straight down
                       detections=dets)


def write_episode(path: Path, *, ticks: int = 300, n_objects: int = 10, cameras_at: tuple[int, ...] = (0, 100, 200),
                  remove_at: dict[int, str] | None = None, flush_every: int = 200, recorder=Recorder, **recorder_kwargs) -> dict:
    """A synthetic episode. Returns what was logged, for the assertions."""
    rng = np.random.default_rng(0)
    bases = {"ur10_1": np.array([0.0, 0.0, 0.75]), "ur10_2": np.array([2.1, 0.0, 0.75])}
    phases = {"ur10_1": 0.0, "ur10_2": np.pi}
    names, obj_pos, obj_geoms = object_layout(n_objects)
    removed: set[str] = set()
    remove_at = remove_at or {}
    log: dict = {"link_pos": {r: [] for r in ROBOTS}, "status": [], "removed": {}}
    with recorder(path, recording_id="test-episode", robots=ROBOTS, cameras=CAMERAS,
                  flush_every=flush_every, **recorder_kwargs) as rec:
        rec.log_static_geometry("world/cell/table", [Geometry("box", (2.8, 1.4, 0.75), position=(1.05, 0, 0.375),
                                                              color=(120, 90, 60))])
        for robot in ROBOTS:
            for link, geoms in arm_geometry():
                rec.log_static_geometry(f"world/robots/{robot}/{link}", geoms)
        for nm, g in zip(names, obj_geoms):
            rec.log_static_geometry(f"world/objects/{nm}", [g])
        rec.log_annotation_context({i + 1: (c, OBJ_COLORS[c]) for i, c in enumerate(["screw", "battery_module"])})
        statuses = ["INVALID", "RUNNING", "SUCCESS"]
        for k in range(ticks):
            t = k * DT
            for robot in ROBOTS:
                _, centres, quats = arm_links(bases[robot], t, phases[robot])
                rec.log_link_poses(k, t, robot, centres, quats)
                log["link_pos"][robot].append(centres)
            if k in remove_at:
                removed.add(remove_at[k])
                log["removed"][remove_at[k]] = k
            live = [i for i, nm in enumerate(names) if nm not in removed]
            rec.log_object_poses(k, t, [names[i] for i in live], obj_pos[live], np.tile([0, 0, 0, 1.0], (len(live), 1)))
            rec.log_scalar(k, t, "min_separation_m", 0.5 + 0.2 * np.sin(t))
            if k % 50 == 0:
                for robot in ROBOTS:
                    node = f"{robot}/cycle/PlanMove"
                    old, new = statuses[(k // 50) % 3], statuses[(k // 50 + 1) % 3]
                    if k == 150 and robot == "ur10_2":
                        new = "FAILURE"
                    rec.log_status_change(k, t, node, old, new)
                    log["status"].append(f"{node}: {old} -> {new}")
                rec.log_event(k, t, f"tick {k}: reservation granted", "INFO")
            if k in cameras_at:
                for cam, robot in zip(CAMERAS, ROBOTS):
                    joints, _, _ = arm_links(bases[robot], t, phases[robot])
                    rec.log_camera(k, t, cam, camera_frame(rng, joints[-1]))
            if k == 10:
                pts = np.linspace([0.3, 0.0, 1.5], [1.0, 0.0, 1.0], 20)
                rec.log_path(k, t, "ur10_1", "planned", pts)
                rec.log_path(k, t, "ur10_1", "executed", pts + 0.01)
        log["recorder"] = rec
    return log


# ------------------------------------------------------------------------------------------------ helpers to read
def chunks(path: Path, content: str, **kw):
    return list(RrdReader(path).stream().filter(content=content, **kw))


def column(chs, name: str) -> list:
    out: list = []
    for ch in chs:
        rb = ch.to_record_batch()
        if name in rb.schema.names:
            out.extend(rb.column(name).to_pylist())
    return out


def ns(chs, timeline: str) -> np.ndarray:
    out = []
    for ch in chs:
        rb = ch.to_record_batch()
        if timeline in rb.schema.names:
            out.append(np.asarray(rb.column(timeline).cast(pa.int64()).to_numpy(zero_copy_only=False)))
    return np.concatenate(out) if out else np.zeros(0, np.int64)


@pytest.fixture(scope="module")
def episode(tmp_path_factory) -> tuple[Path, dict]:
    path = tmp_path_factory.mktemp("rec") / "episode.rrd"
    log = write_episode(path, remove_at={120: "screw_0"})
    return path, log


# ------------------------------------------------------------------------------------------------ tests
def test_file_is_complete_and_renamed(episode):
    path, log = episode
    assert path.exists() and path.stat().st_size > 0
    assert not path.with_name(path.name + ".part").exists()
    rec = log["recorder"]
    assert rec.closed
    rec.close()  # second close is a no-op
    (entry,) = RrdReader(path).recordings()
    assert entry.recording_id == "test-episode" and entry.application_id == "bt_disasm"


def test_link_transforms_on_sim_time(episode):
    path, log = episode
    for robot, links in ROBOTS.items():
        for link in links:
            chs = chunks(path, f"/world/robots/{robot}/{link}", has_timeline="sim_time")
            assert sum(ch.num_rows for ch in chs) == 300, (robot, link)
            assert len(column(chs, "Transform3D:translation")) == 300
            assert len(column(chs, "Transform3D:quaternion")) == 300
    # values and times of one link
    chs = chunks(path, "/world/robots/ur10_2/forearm_link", has_timeline="sim_time")
    ticks = ns(chs, "tick")
    order = np.argsort(ticks)
    np.testing.assert_array_equal(ticks[order], np.arange(300))
    np.testing.assert_allclose(ns(chs, "sim_time")[order], np.round(np.arange(300) * DT * 1e9), atol=1)
    got = np.array([row[0] for row in column(chs, "Transform3D:translation")])[order]
    want = np.array(log["link_pos"]["ur10_2"])[:, LINKS.index("forearm_link")]
    np.testing.assert_allclose(got, want, atol=1e-6)


def test_static_geometry_on_child_entities(episode):
    path, _ = episode
    geom = chunks(path, "/world/robots/ur10_1/upper_arm_link/geom", is_static=True)
    names = {n for ch in geom for n in ch.to_record_batch().schema.names}
    assert "Cylinders3D:radii" in names and "Ellipsoids3D:half_sizes" in names
    assert chunks(path, "/world/cell/table/geom", is_static=True)
    # no static data on the posed entity itself: it would shadow the timed transforms
    assert not chunks(path, "/world/robots/ur10_1/upper_arm_link", is_static=True)
    assert chunks(path, "/world", is_static=True)  # ViewCoordinates + AnnotationContext


def test_objects_appear_and_disappear(episode):
    path, log = episode
    chs = chunks(path, "/world/objects/screw_0", has_timeline="tick")
    ticks = ns([c for c in chs if "Transform3D:translation" in c.to_record_batch().schema.names], "tick")
    assert ticks.max() == log["removed"]["screw_0"] - 1 and len(ticks) == log["removed"]["screw_0"]
    clears = [c for c in chs if any("Clear" in n for n in c.to_record_batch().schema.names)]
    assert clears and ns(clears, "tick").tolist() == [log["removed"]["screw_0"]]
    # geometry of objects is timed (logged on appearance) so the clear can hide it
    assert chunks(path, "/world/objects/screw_0/geom", has_timeline="tick")
    other = chunks(path, "/world/objects/cable_1", has_timeline="sim_time")
    assert len(column(other, "Transform3D:translation")) == 300


def test_camera_images_and_detections(episode):
    path, _ = episode
    for cam in CAMERAS:
        base = f"/world/cameras/{cam}"
        assert len(column(chunks(path, f"{base}/image/rgb", has_timeline="sim_time"), "EncodedImage:blob")) == 3
        assert column(chunks(path, f"{base}/image/rgb"), "EncodedImage:media_type")[0] == ["image/jpeg"]
        assert len(column(chunks(path, f"{base}/image/depth"), "DepthImage:buffer")) == 3
        assert len(column(chunks(path, f"{base}/image/segmentation"), "SegmentationImage:buffer")) == 3
        assert len(column(chunks(path, f"{base}/image"), "Pinhole:image_from_camera")) == 3
        assert len(column(chunks(path, base), "Transform3D:translation")) == 3
        boxes = column(chunks(path, f"{base}/image/detections/boxes"), "Boxes2D:labels")
        assert boxes[0] == ["screw 0.90", "battery_module 0.80"]
        assert len(column(chunks(path, f"{base}/image/detections/centroids"), "Points2D:positions")[0]) == 2
        pts = column(chunks(path, f"/world/detections/{cam}"), "Points3D:positions")
        np.testing.assert_allclose(pts[0], [[1.0, 0.0, 0.82], [1.1, 0.0, 0.82]], atol=1e-6)


def test_status_changes_events_paths_scalars(episode):
    path, log = episode
    tl = chunks(path, "/log/tree", has_timeline="sim_time")
    texts, levels = column(tl, "TextLog:text"), column(tl, "TextLog:level")
    flat = [t[0] for t in texts]
    assert flat == log["status"]
    failure = [i for i, t in enumerate(flat) if t.endswith("-> FAILURE")]
    assert flat[failure[0]] == "ur10_2/cycle/PlanMove: INVALID -> FAILURE" and len(failure) == 1
    assert levels[failure[0]] == ["WARN"]
    assert {lv[0] for i, lv in enumerate(levels) if "FAILURE" not in flat[i]} == {"INFO"}
    states = column(chunks(path, "/tree/ur10_2/cycle/PlanMove"), "StateChange:state")
    assert [s[0] for s in states][:4] == ["RUNNING", "SUCCESS", "INVALID", "FAILURE"]
    ev = column(chunks(path, "/log/events"), "TextLog:text")
    assert len(ev) == 6 and ev[0] == ["tick 0: reservation granted"]
    planned = column(chunks(path, "/world/paths/ur10_1/planned"), "LineStrips3D:strips")
    assert len(planned) == 1 and len(planned[0][0]) == 20
    assert column(chunks(path, "/world/paths/ur10_1/executed"), "LineStrips3D:strips")
    sc = chunks(path, "/metrics/min_separation_m", has_timeline="sim_time")
    assert len(column(sc, "Scalars:scalars")) == 300


def test_blueprint_is_in_file(episode):
    path, _ = episode
    bps = RrdReader(path).blueprints()
    assert len(bps) == 1 and bps[0].application_id == "bt_disasm"
    bp_entities = {ch.entity_path for ch in RrdReader(path).stream(store=bps[0])}
    assert any(p.startswith("/view/") for p in bp_entities) or any("container" in p for p in bp_entities)


def test_make_blueprint_without_cameras():
    assert make_blueprint({"ur10_1": LINKS}, []) is not None


def test_logging_cost(tmp_path):
    """3000 ticks x 2 robots x 9 links + 24 objects, with close(): well under a second."""
    path = tmp_path / "cost.rrd"
    n, k = 3000, 24
    names = [f"obj_{i}" for i in range(k)]
    rng = np.random.default_rng(1)
    link_pos = rng.random((n, 9, 3))
    obj_pos = rng.random((n, k, 3))
    quats9 = np.tile([0, 0, 0, 1.0], (9, 1))
    quatsk = np.tile([0, 0, 0, 1.0], (k, 1))
    t0 = time.perf_counter()
    rec = Recorder(path, recording_id="cost", robots=ROBOTS, cameras=[])
    for i in range(n):
        t = i * DT
        rec.log_link_poses(i, t, "ur10_1", link_pos[i], quats9)
        rec.log_link_poses(i, t, "ur10_2", link_pos[i], quats9)
        rec.log_object_poses(i, t, names, obj_pos[i], quatsk)
    rec.close()
    elapsed = time.perf_counter() - t0
    print(f"\nlogging 3000 ticks x (2x9 links + 24 objects) incl. close: {elapsed * 1e3:.0f} ms, "
          f"{path.stat().st_size / 1e6:.1f} MB")
    assert elapsed < 1.0
    chs = chunks(path, "/world/objects/obj_7", has_timeline="tick")
    got = np.array([r[0] for r in column(chs, "Transform3D:translation")])[np.argsort(ns(chs, "tick"))]
    np.testing.assert_allclose(got, obj_pos[:, 7], atol=1e-6)


def test_closed_recorder_rejects_logging(tmp_path):
    rec = Recorder(tmp_path / "x.rrd", recording_id="x", robots={}, cameras=[])
    rec.close()
    with pytest.raises(RuntimeError):
        rec.log_event(0, 0.0, "late")


def test_exception_leaves_complete_file_with_error_event(tmp_path):
    path = tmp_path / "crash.rrd"
    with pytest.raises(ZeroDivisionError):
        with Recorder(path, recording_id="c", robots={}, cameras=[]) as rec:
            rec.log_event(3, 0.06, "about to fail")
            1 / 0
    texts = [t[0] for t in column(chunks(path, "/log/events"), "TextLog:text")]
    assert texts[0] == "about to fail" and texts[1].startswith("episode aborted: ZeroDivisionError")


def test_small_batches_keep_values(tmp_path):
    """Buffers are reused between flushes: every batch must keep its own values (no aliasing)."""
    path = tmp_path / "small.rrd"
    pos = np.arange(7 * 3, dtype=np.float64).reshape(7, 1, 3)
    with Recorder(path, recording_id="s", robots={"r": ["only"]}, cameras=[], flush_every=2) as rec:
        for i in range(7):
            rec.log_link_poses(i, i * DT, "r", pos[i], np.array([[0, 0, 0, 1.0]]))
            rec.log_scalar(i, i * DT, "a/b", float(i))
    chs = chunks(path, "/world/robots/r/only", has_timeline="tick")
    got = np.array([r[0] for r in column(chs, "Transform3D:translation")])[np.argsort(ns(chs, "tick"))]
    np.testing.assert_array_equal(got, pos[:, 0])
    sc = chunks(path, "/metrics/a/b", has_timeline="tick")
    assert sorted(v[0] for v in column(sc, "Scalars:scalars")) == list(range(7))


def test_wrong_shape_names_the_robot(tmp_path):
    with Recorder(tmp_path / "w.rrd", recording_id="w", robots=ROBOTS, cameras=[]) as rec:
        with pytest.raises(ValueError, match="ur10_1.*\\(9, 3\\)"):
            rec.log_link_poses(0, 0.0, "ur10_1", np.zeros((8, 3)), np.zeros((8, 4)))


def test_odd_names_are_escaped(tmp_path):
    path = tmp_path / "odd.rrd"
    with Recorder(path, recording_id="o", robots={}, cameras=["cam 1"]) as rec:
        rec.log_status_change(0, 0.0, "ur10_1/Pick Screw?", "INVALID", "RUNNING")
        rec.log_object_poses(0, 0.0, ["Screw 1"], np.zeros((1, 3)), np.array([[0, 0, 0, 1.0]]))
    assert column(chunks(path, "/tree/ur10_1/Pick\\ Screw\\?"), "StateChange:state") == [["RUNNING"]]
    assert column(chunks(path, "/world/objects/Screw\\ 1"), "Transform3D:translation")


def test_a_second_recorder_to_the_same_path_is_refused_while_the_first_writes(tmp_path):
    """Two runs on the default runs/latest.rrd at once: the second deleted the first's .part while it was being
    written, and the first ended with "the recording could not be closed". Now the second is refused before it
    starts (the run's option check says so too), the first keeps its file, and once it is closed the path is free.
    A .part nobody holds (an interrupted run's) is replaced as before."""
    from bt_disasm.executor import RunOptions
    from bt_disasm.validation.options import option_problems

    path = tmp_path / "same.rrd"
    first = Recorder(path, recording_id="a", robots={}, cameras=[])
    with pytest.raises(FileExistsError, match="another run is recording"):
        Recorder(path, recording_id="b", robots={}, cameras=[])
    assert any("another run is recording to it now" in m for m in option_problems(RunOptions(rrd=path)))
    assert not option_problems(RunOptions(rrd=tmp_path / "other.rrd"))
    first.close()
    assert path.exists() and not path.with_name("same.rrd.part").exists()
    assert not option_problems(RunOptions(rrd=path))
    path.with_name("same.rrd.part").write_bytes(b"left by an interrupted run")
    with Recorder(path, recording_id="c", robots={}, cameras=[]):
        pass
    (entry,) = RrdReader(path).recordings()
    assert entry.recording_id == "c"
