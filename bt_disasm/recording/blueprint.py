"""The layout an episode's .rrd opens on: the cell in 3D, what each camera saw, what the tree did, metrics."""

from __future__ import annotations

from typing import Sequence

import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from bt_disasm.activity import ACTIVITY_COLORS

__all__ = ["ACTIVITY_COLORS", "STATUS_COLORS", "make_blueprint"]

#: py_trees statuses in the state-timeline view (RGBA).
STATUS_COLORS: dict[str, int] = {
    "RUNNING": 0x3D8BFFFF,
    "SUCCESS": 0x3CC86EFF,
    "FAILURE": 0xF0503CFF,
    "INVALID": 0x7A7A7AFF,
}

def _camera_views(camera: str) -> rrb.Tabs:
    """RGB with segmentation and detections overlaid; depth in a second tab."""
    origin = f"world/cameras/{rr.escape_entity_path_part(camera)}/image"
    overlay = rrb.Spatial2DView(
        name=f"{camera}",
        origin=origin,
        contents=["$origin/rgb", "$origin/segmentation", "$origin/detections/**"],
        defaults=[rr.SegmentationImage.from_fields(opacity=0.35)],
    )
    depth = rrb.Spatial2DView(name=f"{camera} depth", origin=origin, contents=["$origin/depth"])
    return rrb.Tabs(overlay, depth, name=camera)


def make_blueprint(
    robots: dict[str, Sequence[str]] | Sequence[str],
    cameras: Sequence[str],
    *,
    eye_position: Sequence[float] | None = None,
    look_target: Sequence[float] | None = None,
    timeline: str = "sim_time",
) -> rrb.Blueprint:
    """A blueprint for an episode with these robots and cameras.

    Left: a large 3D view of ``world/**`` (robots, objects, camera frusta, paths, detections); below it the
    behaviour-tree state timeline, the tree log and the event log in tabs. Right: one 2D view per camera
    (RGB + segmentation + detections, depth in a tab) and the metrics plot. ``eye_position``/``look_target``
    set the initial 3D camera; without them the viewer frames the scene itself.
    """
    del robots  # the 3D view shows every robot under world/robots; kept for per-robot layouts
    cams = [rr.escape_entity_path_part(c) for c in cameras]
    eye = None
    if eye_position is not None:
        eye = rrb.EyeControls3D(
            position=list(eye_position),
            look_target=list(look_target) if look_target is not None else [0.0, 0.0, 0.0],
            eye_up=[0.0, 0.0, 1.0],
        )
    view3d = rrb.Spatial3DView(
        name="Cell",
        origin="world",
        # Depth (a point cloud) and segmentation (over the RGB on the image plane) clutter the 3D view; the 2D
        # views show them. Entity filters have no mid-path wildcard, hence one exclusion per camera.
        contents=["$origin/**"]
        + [f"- $origin/cameras/{cam}/image/{layer}" for cam in cams for layer in ("depth", "segmentation")],
        eye_controls=eye,
        line_grid=rrb.LineGrid3D(visible=True, spacing=0.25),
    )
    tree = _state_view("Behaviour tree", "tree", STATUS_COLORS)
    activity = _state_view("Activity", "activity", ACTIVITY_COLORS)
    tree_log = rrb.TextLogView(name="Tree log", origin="log/tree")
    events = rrb.TextLogView(name="Events", origin="log", contents=["$origin/**", "- $origin/tree", "- $origin/activity"])
    activity_log = rrb.TextLogView(name="Activity log", origin="log/activity")
    metrics = rrb.TimeSeriesView(name="Metrics", origin="metrics")

    left = rrb.Vertical(
        view3d,
        rrb.Tabs(activity, tree, tree_log, events, activity_log, active_tab=0),
        row_shares=[3, 2],
    )
    if len(cameras) > 2:
        # three or more cameras in one column left each image a thumbnail (five robots: 150 px wide); two columns
        rows = (len(cameras) + 1) // 2
        right = rrb.Vertical(rrb.Grid(*(_camera_views(c) for c in cameras), grid_columns=2), metrics, row_shares=[rows, 1])
    elif cameras:
        right = rrb.Vertical(*(_camera_views(c) for c in cameras), metrics)
    else:
        right = rrb.Vertical(metrics)
    layout = rrb.Horizontal(left, right, column_shares=[3, 2])
    return rrb.Blueprint(
        layout,
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(timeline=timeline, state="collapsed"),
        auto_views=False,
    )


def _state_view(name: str, origin: str, colors: dict) -> rrb.StateTimelineView:
    """A lane per entity whose state is one of ``colors``' keys, drawn in its colour."""
    return rrb.StateTimelineView(
        name=name,
        origin=origin,
        defaults=[rr.StateConfiguration(values=list(colors), labels=list(colors), colors=np.array(list(colors.values()), dtype=np.uint32))],
    )
