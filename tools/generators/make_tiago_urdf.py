#!/usr/bin/env python3
"""Writes models/tiago_dual.urdf: the project's own TIAGo++ description.

Every joint origin, axis and limit is a published number (PAL tiago_dual_robot as summarised in
shared/facts/tiago_dual.md, configuration PMB2 base, wrist-2010, Schunk F/T, PAL parallel gripper).
No upstream file or mesh is used: collision shapes are primitives fitted to the upstream hulls.

Collision convention (documented in the URDF header and the README): URDF has no capsule, so a
<collision> whose name ends in "_capsule" and whose geometry is a cylinder is compiled into MuJoCo as a
capsule of the same radius whose segment is the cylinder's axis (length = cylinder length). Moving
links use only capsules (MuJoCo 2.2.2's box-box distance is wrong); boxes and cylinders appear only on
the base and torso, which never face an environment box within the query margin.

Masses are the project's approximations (no upstream inertials are used): they only matter for the
execution physics, where position servos dominate.

Run:  python3 tools/generators/make_tiago_urdf.py > models/tiago_dual.urdf
"""
import math

PI = math.pi
H = PI / 2

# Right-arm enclosing capsules (radius, end A, end B) in each link frame (facts §6.3).
RIGHT_CAPSULES = {
    1: (0.0623, (0.1244, -0.0426, -0.0306), (0.0095, 0.0020, 0.0045)),
    2: (0.0613, (0.0446, 0.0010, -0.0019), (-0.0009, 0.0, 0.0140)),
    3: (0.0685, (-0.0208, 0.0036, -0.2239), (0.0, -0.0002, -0.0385)),
    4: (0.0685, (0.0005, 0.0002, 0.0228), (-0.1428, 0.0200, 0.0271)),
    5: (0.0662, (0.0001, -0.0001, 0.0218), (0.0048, -0.0010, 0.1325)),
    6: (0.0420, (-0.0027, 0.0, 0.0), (0.0132, 0.0001, 0.0001)),
}
# Mesh scale factors that mirror a right-arm link into the left arm, r = -1 (facts §6.1).
LEFT_SCALE = {1: (1, -1, -1), 2: (1, 1, -1), 3: (1, 1, -1), 4: (-1, -1, -1), 5: (-1, -1, -1), 6: (-1, 1, 1)}

# Arm joints: origin xyz, rpy, limits (facts §2 right, §3 left); axis z for all.
ARM_JOINTS = {
    "right": [
        ((0.02556, -0.19, -0.171), (0, 0, -H)),
        ((0.125, -0.0195, -0.031), (-H, 0, 0)),
        ((0.0895, 0, -0.0015), (-H, 0, H)),
        ((-0.02, -0.027, -0.222), (-H, -H, 0)),
        ((-0.162, 0.02, 0.027), (H, -H, -H)),
        ((0, 0, 0.15), (0, -H, -H)),
        ((0, 0, 0), (H, 0, H)),
    ],
    "left": [
        ((0.02556, 0.19, -0.171), (PI, 0, H)),
        ((0.125, -0.0195, 0.031), (H, 0, 0)),
        ((0.0895, 0, -0.0015), (-H, PI, -H)),
        ((-0.02, -0.027, 0.222), (H, -H, 0)),
        ((0.162, -0.02, -0.027), (H, -H, -H)),
        ((0, 0, -0.15), (0, -H, -H)),
        ((0, 0, 0), (H, 0, H)),
    ],
}
ARM_TOOL = {"right": ((0, 0, 0.046), (H, -H, PI)), "left": ((0, 0, -0.046), (H, H, PI))}
ARM_LIMITS = [(-1.178097, 1.570796), (-1.178097, 1.570796), (-0.785398, 3.926991), (-0.392699, 2.356194),
              (-2.094395, 2.094395), (-1.413717, 1.413717), (-2.094395, 2.094395)]
ARM_VEL = [1.95, 1.95, 2.35, 2.35, 1.95, 1.76, 1.76]
ARM_EFFORT = [43, 43, 26, 26, 3, 6.6, 6.6]
ARM_MASS = [1.56, 1.80, 2.00, 1.40, 1.66, 0.37, 0.25]


def f(v):
    return " ".join(f"{x:.9g}" for x in v)


def origin(xyz, rpy=(0, 0, 0)):
    return f'<origin xyz="{f(xyz)}" rpy="{f(rpy)}"/>'


def inertial(mass, radius):
    """A solid sphere's inertia: a plausible, positive-definite stand-in for the upstream inertials."""
    i = 0.4 * mass * radius * radius
    return (f'<inertial><mass value="{mass:g}"/><origin xyz="0 0 0"/>'
            f'<inertia ixx="{i:.6g}" iyy="{i:.6g}" izz="{i:.6g}" ixy="0" ixz="0" iyz="0"/></inertial>')


def capsule(name, radius, a, b):
    """A capsule from a to b, written as a cylinder whose z axis is the segment (see module docstring)."""
    d = [b[i] - a[i] for i in range(3)]
    length = math.sqrt(sum(x * x for x in d))
    mid = [(a[i] + b[i]) / 2 for i in range(3)]
    u = [x / length for x in d] if length > 1e-9 else [0, 0, 1]
    # rpy rotating +z onto u: pitch about y then yaw about z (roll unused: a capsule is symmetric).
    pitch = math.acos(max(-1.0, min(1.0, u[2])))
    yaw = math.atan2(u[1], u[0])
    return (f'<collision name="{name}_capsule">{origin(mid, (0, pitch, yaw))}'
            f'<geometry><cylinder radius="{radius:g}" length="{max(length, 1e-4):.6g}"/></geometry></collision>')


def box(name, size, center):
    return (f'<collision name="{name}">{origin(center)}<geometry><box size="{f(size)}"/></geometry></collision>')


def link(name, body="", mass=None, radius=0.05):
    inner = (inertial(mass, radius) if mass else "") + body
    return f'  <link name="{name}">{inner}</link>'


def joint(name, jtype, parent, child, xyz, rpy, axis=None, limit=None):
    s = f'  <joint name="{name}" type="{jtype}"><parent link="{parent}"/><child link="{child}"/>{origin(xyz, rpy)}'
    if axis:
        s += f'<axis xyz="{f(axis)}"/>'
    if limit:
        lo, hi, vel, eff = limit
        s += f'<limit lower="{lo:.9g}" upper="{hi:.9g}" velocity="{vel:g}" effort="{eff:g}"/>'
    return s + "</joint>"


def arm(side):
    out = []
    parent = "torso_lift_link"
    for k in range(1, 8):
        lname = f"arm_{side}_{k}_link"
        xyz, rpy = ARM_JOINTS[side][k - 1]
        lo, hi = ARM_LIMITS[k - 1]
        out.append(joint(f"arm_{side}_{k}_joint", "revolute", parent, lname, xyz, rpy, (0, 0, 1),
                         (lo, hi, ARM_VEL[k - 1], ARM_EFFORT[k - 1])))
        geom = ""
        if k in RIGHT_CAPSULES:
            r, a, b = RIGHT_CAPSULES[k]
            if side == "left":
                s = LEFT_SCALE[k]
                a = tuple(a[i] * s[i] for i in range(3))
                b = tuple(b[i] * s[i] for i in range(3))
            geom = capsule(f"arm_{side}_{k}", r, a, b)
        out.append(link(lname, geom, ARM_MASS[k - 1], 0.06))
        parent = lname
    out.extend(wrist_and_gripper(side))
    return out


def wrist_and_gripper(side):
    s = side
    out = []
    xyz, rpy = ARM_TOOL[side]
    out.append(joint(f"arm_{s}_tool_joint", "fixed", f"arm_{s}_7_link", f"arm_{s}_tool_link", xyz, rpy))
    # The F/T sensor and its plate as one capsule along the approach axis (+x of the tool link).
    out.append(link(f"arm_{s}_tool_link", capsule(f"wrist_{s}_ft", 0.025, (0, 0, 0), (0.0255, 0, 0))))
    out.append(joint(f"wrist_{s}_ft_joint", "fixed", f"arm_{s}_tool_link", f"wrist_{s}_ft_link",
                     (0.00785, 0, 0), (H, 0, H)))
    out.append(link(f"wrist_{s}_ft_link"))
    out.append(joint(f"wrist_{s}_tool_joint", "fixed", f"wrist_{s}_ft_link", f"wrist_{s}_ft_tool_link",
                     (0, 0, 0.012725), (-H, -H, 0)))
    out.append(link(f"wrist_{s}_ft_tool_link"))
    g = f"gripper_{s}_link"
    out.append(joint(f"gripper_{s}_joint", "fixed", f"wrist_{s}_ft_tool_link", g, (0.01, 0, 0), (H, H, -H)))
    # Palm: two capsules along x stacked in z cover the 0.1033 x 0.078 x 0.1163 hull box at z -0.0399.
    palm = (capsule(f"gripper_{s}_palm_low", 0.039, (-0.0126, 0, -0.059), (0.0126, 0, -0.059)) +
            capsule(f"gripper_{s}_palm_high", 0.039, (-0.0126, 0, -0.0208), (0.0126, 0, -0.0208)))
    out.append(link(g, palm, 0.60, 0.05))
    out.append(joint(f"gripper_{s}_tool_joint", "fixed", f"wrist_{s}_ft_tool_link", f"gripper_{s}_tool_link",
                     (0.01, 0, 0), (H, H, -H)))
    out.append(link(f"gripper_{s}_tool_link"))
    for finger, sign in (("right", 1), ("left", -1)):
        fl = f"gripper_{s}_{finger}_finger_link"
        out.append(joint(f"gripper_{s}_{finger}_finger_joint", "prismatic", g, fl, (0, 0, 0), (0, 0, 0),
                         (sign, 0, 0), (0.0, 0.045, 0.05, 16)))
        # Each 0.01 x 0.05 x 0.11 finger box as five touching capsules (r 5 mm, centres 1 cm apart) along
        # its length: the inner surface stays at x = +-q and the pad is solid over its width +-0.025, so an
        # object centred on the pad is squeezed and an obstacle cannot slip between rods (MuJoCo 2.2.2's
        # box-box distance is wrong, so no box). a and b are the pad's edges.
        x = 0.005 * sign
        pads = "".join(capsule(f"{fl[:-5]}_{tag}", 0.005, (x, y, -0.215), (x, y, -0.115))
                       for tag, y in (("a", 0.02), ("c", 0.01), ("d", 0.0), ("e", -0.01), ("b", -0.02)))
        out.append(link(fl, pads, 0.10, 0.03))
    out.append(joint(f"gripper_{s}_grasping_frame_joint", "fixed", g, f"gripper_{s}_grasping_frame",
                     (0, 0, -0.12), (-1.5708, 1.5708, 0)))
    out.append(link(f"gripper_{s}_grasping_frame"))
    return out


def body():
    out = [link("base_footprint")]
    out.append(joint("base_footprint_joint", "fixed", "base_footprint", "base_link", (0, 0, 0.0985), (0, 0, 0)))
    base = ('<collision name="base_hull">' + origin((0, 0, 0.0645)) +
            '<geometry><cylinder radius="0.27" length="0.274"/></geometry></collision>')
    out.append(link("base_link", base))
    out.append(joint("torso_fixed_joint", "fixed", "base_link", "torso_fixed_link", (-0.062, 0, 0.193), (0, 0, 0)))
    out.append(link("torso_fixed_link", box("torso_plate", (0.41, 0.265, 0.085), (0.08, 0, 0.034))))
    out.append(joint("torso_fixed_column_joint", "fixed", "base_link", "torso_fixed_column_link",
                     (-0.062, 0, 0.195), (0, 0, 0)))
    out.append(link("torso_fixed_column_link", box("torso_column", (0.232, 0.26, 0.45), (0, 0, 0.275))))
    out.append(joint("torso_lift_joint", "prismatic", "torso_fixed_link", "torso_lift_link", (0, 0, 0.597),
                     (0, 0, 0), (0, 0, 1), (0.0, 0.35, 0.07, 2000)))
    torso = (box("torso_top", (0.28, 0.336, 0.226), (-0.023, 0, -0.113)) +
             box("torso_lower", (0.232, 0.252, 0.357), (0.001, 0, -0.2885)) +
             box("torso_shoulder_right", (0.1097, 0.1113, 0.095), (0.02315, -0.17565, -0.2373)) +
             box("torso_shoulder_left", (0.1097, 0.1113, 0.095), (0.02315, 0.18435, -0.2373)) +
             box("torso_neck", (0.16, 0.131, 0.1217), (0.1595, 0, -0.06085)))
    out.append(link("torso_lift_link", torso, 8.0, 0.15))
    out.append(joint("head_1_joint", "revolute", "torso_lift_link", "head_1_link", (0.182, 0, 0), (0, 0, 0),
                     (0, 0, 1), (-1.308997, 1.308997, 3.0, 5.197)))
    out.append(link("head_1_link", capsule("head_1", 0.0873, (-0.0063, 0, 0.0645), (0.0109, 0, 0.0985)),
                    0.62, 0.08))
    out.append(joint("head_2_joint", "revolute", "head_1_link", "head_2_link", (0.005, 0, 0.098), (H, 0, 0),
                     (0, 0, 1), (-1.047198, 0.785398, 3.0, 2.77)))
    out.append(link("head_2_link", capsule("head_2", 0.1134, (0.0227, 0.0549, -0.1142), (0.0105, 0.0662, 0.0799)),
                    0.66, 0.08))
    return out


def main():
    print('<?xml version="1.0"?>')
    print("<!-- The project's own TIAGo++ (PMB2, wrist-2010, Schunk F/T, PAL gripper), written by")
    print("     tools/generators/make_tiago_urdf.py from published kinematic numbers; no upstream file or mesh.")
    print("     Collision convention: a <collision> named *_capsule with a cylinder is a capsule whose")
    print("     segment is the cylinder axis (URDF has no capsule primitive). -->")
    print('<robot name="tiago_dual">')
    for line in body() + arm("right") + arm("left"):
        print(line)
    print("</robot>")


if __name__ == "__main__":
    main()
