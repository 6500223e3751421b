"""Generate the UR10 + VG10-like vacuum tool + eye-in-hand RGB-D camera URDF from the published DH table.

Why generated: the URDF must agree with the analytic IK solver (ur-analytic-ik works in the DH base frame),
so building every joint origin straight from the DH parameters keeps the two in step by construction, and
a test checks it. Run ``python -m bt_disasm.sim.urdf`` to rewrite ``assets/urdf/ur10_vg10.urdf``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

# UR10 (CB3) DH parameters, shared/REFERENCE.md
DH_D = (0.1273, 0.0, 0.0, 0.163941, 0.1157, 0.0922)
DH_A = (0.0, -0.612, -0.5723, 0.0, 0.0, 0.0)
DH_ALPHA = (math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0)

JOINT_NAMES = (
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
)
LINK_NAMES = (
    "base_link",
    "shoulder_link",
    "upper_arm_link",
    "forearm_link",
    "wrist_1_link",
    "wrist_2_link",
    "wrist_3_link",
)
# UR10 manual: +-360 deg; base/shoulder 120 deg/s, elbow and wrists 180 deg/s.
JOINT_LIMIT = 2 * math.pi
JOINT_VMAX = (2.094, 2.094, math.pi, math.pi, math.pi, math.pi)
JOINT_EFFORT = (330.0, 330.0, 150.0, 56.0, 56.0, 56.0)
LINK_MASS = (4.0, 7.778, 12.93, 3.87, 1.96, 1.96, 0.202)

TOOL_LENGTH = 0.09  # VG10 suction plane about 0.09 m beyond the flange
CUP_RADIUS = 0.022
CAMERA_OFFSET = (0.085, 0.0, 0.035)  # camera origin in the flange frame, beside the tool
CAMERA_TILT = math.radians(15.0)  # optical axis tilted from the tool axis towards flange +x (away from the cup)


@dataclass(frozen=True)
class Shape:
    """One collision/visual primitive in a link frame."""

    kind: str  # box | cylinder
    size: tuple[float, ...]  # box: full extents; cylinder: (radius, length along local z)
    xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rgba: tuple[float, float, float, float] = (0.75, 0.78, 0.82, 1.0)


GREY = (0.75, 0.78, 0.82, 1.0)
BLUE = (0.20, 0.45, 0.80, 1.0)
DARK = (0.15, 0.15, 0.15, 1.0)

# Geometry in each link frame. The link frame of joint i has its z along joint i's axis; the next joint sits
# at (a_i, 0, d_i) in it. Tubes follow the real arm's lateral offsets along the parallel joint 2-4 axes.
LINK_SHAPES: dict[str, tuple[Shape, ...]] = {
    "base_link": (Shape("capsule", (0.08, 0.001), (0, 0, 0.045), rgba=DARK),),
    "shoulder_link": (Shape("capsule", (0.075, 0.001), (0, 0, 0.092), rgba=BLUE),),
    "upper_arm_link": (
        Shape("capsule", (0.075, 0.040), (0, 0, 0.13), rgba=BLUE),  # shoulder housing around joint 2
        Shape("capsule", (0.058, 0.354), (-0.306, 0, 0.176), (0, math.pi / 2, 0), rgba=GREY),
        Shape("capsule", (0.06, 0.040), (-0.612, 0, 0.125), rgba=BLUE),  # elbow housing
    ),
    "forearm_link": (
        Shape("capsule", (0.046, 0.368), (-0.29, 0, 0.05), (0, math.pi / 2, 0), rgba=GREY),
        Shape("capsule", (0.045, 0.030), (-0.5723, 0, 0.08), rgba=BLUE),  # wrist 1 housing
    ),
    "wrist_1_link": (Shape("capsule", (0.045, 0.010), (0, 0, 0.17), rgba=BLUE),),
    "wrist_2_link": (Shape("capsule", (0.045, 0.010), (0, 0, 0.085), rgba=BLUE),),
    "wrist_3_link": (Shape("capsule", (0.045, 0.001), (0, 0, 0.07), rgba=DARK),),
    "tool_body": (
        Shape("cylinder", (0.040, 0.06), (0, 0, 0.03), rgba=DARK),
        Shape("cylinder", (CUP_RADIUS, 0.03), (0, 0, 0.075), rgba=(0.9, 0.5, 0.1, 1.0)),
    ),
    "camera_link": (Shape("box", (0.05, 0.10, 0.035), (0, 0, 0.0), rgba=(0.1, 0.1, 0.1, 1.0)),),
}


def _fmt(v: tuple[float, ...]) -> str:
    return " ".join(f"{x:.9g}" for x in v)


def _geometry(shape: Shape) -> str:
    if shape.kind == "box":
        return f'<box size="{_fmt(shape.size)}"/>'
    if shape.kind == "cylinder":
        return f'<cylinder radius="{shape.size[0]:.9g}" length="{shape.size[1]:.9g}"/>'
    if shape.kind == "capsule":  # length of the straight part; Bullet's capsule tests are analytic and fast
        return f'<capsule radius="{shape.size[0]:.9g}" length="{shape.size[1]:.9g}"/>'
    raise ValueError(shape.kind)


def _link(name: str, mass: float) -> str:
    parts = [f'  <link name="{name}">']
    parts.append(
        f'    <inertial><mass value="{mass:.6g}"/><origin xyz="0 0 0"/>'
        '<inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>'
    )
    for s in LINK_SHAPES.get(name, ()):
        origin = f'<origin xyz="{_fmt(s.xyz)}" rpy="{_fmt(s.rpy)}"/>'
        parts.append(
            f"    <visual>{origin}<geometry>{_geometry(s)}</geometry>"
            f'<material name="{name}_{s.kind}"><color rgba="{_fmt(s.rgba)}"/></material></visual>'
        )
        parts.append(f"    <collision>{origin}<geometry>{_geometry(s)}</geometry></collision>")
    parts.append("  </link>")
    return "\n".join(parts)


def _joint(name: str, kind: str, parent: str, child: str, xyz, rpy, i: int | None = None) -> str:
    s = f'  <joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
    s += f'<origin xyz="{_fmt(xyz)}" rpy="{_fmt(rpy)}"/>'
    if kind == "revolute":
        assert i is not None
        s += '<axis xyz="0 0 1"/>'
        s += (
            f'<limit lower="{-JOINT_LIMIT:.9g}" upper="{JOINT_LIMIT:.9g}" '
            f'effort="{JOINT_EFFORT[i]:.6g}" velocity="{JOINT_VMAX[i]:.6g}"/>'
        )
    return s + "</joint>"


def generate_urdf() -> str:
    """The URDF text. Joint i's origin in link i-1 is Trans(a, 0, d) * Rx(alpha) of DH row i-1."""
    out = ['<?xml version="1.0"?>', '<robot name="ur10_vg10">']
    for i, link in enumerate(LINK_NAMES):
        out.append(_link(link, LINK_MASS[i]))
    for i, joint in enumerate(JOINT_NAMES):
        if i == 0:
            xyz, rpy = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
        else:
            xyz, rpy = (DH_A[i - 1], 0.0, DH_D[i - 1]), (DH_ALPHA[i - 1], 0.0, 0.0)
        out.append(_joint(joint, "revolute", LINK_NAMES[i], LINK_NAMES[i + 1], xyz, rpy, i))
    # DH frame 6 is the flange: Trans(0, 0, d6) from wrist 3.
    out.append(_link("flange", 0.0))
    out.append(_joint("flange_joint", "fixed", "wrist_3_link", "flange", (0, 0, DH_D[5]), (0, 0, 0)))
    out.append(_link("tool_body", 0.3))
    out.append(_joint("tool_body_joint", "fixed", "flange", "tool_body", (0, 0, 0), (0, 0, 0)))
    out.append(_link("tool_link", 0.0))
    out.append(_joint("tool_joint", "fixed", "flange", "tool_link", (0, 0, TOOL_LENGTH), (0, 0, 0)))
    # Optical frame (OpenCV): z forward (the flange z tilted towards +x), x right, y down (flange y).
    out.append(_link("camera_link", 0.2))
    out.append(_joint("camera_joint", "fixed", "flange", "camera_link", CAMERA_OFFSET, (0, CAMERA_TILT, 0)))
    out.append("</robot>")
    return "\n".join(out) + "\n"


def write_urdf(path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(generate_urdf())
    return path


if __name__ == "__main__":  # pragma: no cover
    from bt_disasm.resources import asset_path

    print(write_urdf(asset_path("urdf/ur10_vg10.urdf")))
