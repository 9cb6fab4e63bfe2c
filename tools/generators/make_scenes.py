#!/usr/bin/env python3
"""Generate the five SceneReplica benchmark tabletop scenes as MJCF (scenes/scene_<id>.xml).

The YCB objects are approximated by boxes and cylinders with real sizes and the Calli et al. 2015 masses
(shared facts: scenereplica.md §5, §5.1). Positions are the §4.2 reconstructed grasp-contact points, used as the
centre of the object's xy footprint (axis-aligned box around all its parts); exact SceneReplica poses are not
public. Each object rests with its lowest point exactly on the table surface z = 0.75.

Conventions the C++ side relies on
  * a body directly under <worldbody> with a <freejoint> is an object; body and joint are named by the YCB id,
    its geoms "<id>/<part>"; the static table body is "table" (geoms table/top, table/column, table/base);
  * objects appear in SceneReplica's `nearest_first` order; no floor, lights, options or <compiler> settings.

Yaw convention. Each stable pose first rotates the object so that its footprint's long axis is world x; yaw then
turns it about world z (so "yaw" = direction of the long axis, mod 180° for symmetric shapes).
§4.2 closing-axis hints (top-down grasps) fix it: the closing axis is the narrow graspable width, perpendicular
to the long axis, so yaw = median(hints) - 90° (boxes, bottles, banana, clamp, scissors, marker alike).

Stable poses. §4.3 gives drill / cracker / bleach. For the other objects the brief's default (boxes on their largest
face, cans upright) is kept unless §4.2's "z above table" of top-down grasps shows it is impossible: a grasp
contact cannot lie above the object's top. Then the lowest stable pose consistent with the z value is used:

  object (scenes)        z contact | default pose top | chosen pose (top)
  004_sugar_box (10,25)  0.081/0.075 | flat 0.045 | on long side (0.092)
  008_pudding_box (33)   0.087       | flat 0.038 | on long side (0.090)
  009_gelatin_box (148)  0.070       | flat 0.030 | on long side (0.074)
  010_potted_meat (25,148) 0.080/0.070 | (a can) upright 0.084 | upright (0.084)
  006_mustard (33)       0.067, 5 top-down hints | upright 0.191 | lying flat (0.058)
  005_tomato_soup (10,33) 0.039/0.043 | upright 0.102 | upright kept (mostly side grasps possible; a lying
                                                       cylinder would roll)

Scene table (x, y = footprint centre after nudges; yaw in degrees; reasons in SCENES and in the XML comments)
  scene 10 : 024_bowl (0.517,-0.209, 0, upright) | 004_sugar_box (0.442,0.258, 13, long side)
             035_power_drill (0.524,0.104, 60.5, side) | 011_banana (0.730,-0.030, 154, flat)
             005_tomato_soup_can (0.685,0.164, 0, upright)
  scene 25 : 052_extra_large_clamp (0.516,0.051, 37.5, flat) | 004_sugar_box (0.448,-0.190, 29.5, long side)
             011_banana (0.651,-0.045, 128, flat) | 010_potted_meat_can (0.682,0.104, 68, upright)
             021_bleach_cleanser (0.654,-0.209, 108, lying)
  scene 27 : 011_banana (0.474,0.033, 85.5, flat) | 052_extra_large_clamp (0.460,0.214, 111.5, flat)
             025_mug (0.470,-0.161, 90, upright) | 024_bowl (0.606,-0.082, 0, upright)
             003_cracker_box (0.635,-0.274, 33, on small face)
  scene 33 : 021_bleach_cleanser (0.484,0.170, 0, upright) | 005_tomato_soup_can (0.489,-0.033, 0, upright)
             008_pudding_box (0.582,0.063, 52, long side) | 006_mustard_bottle (0.617,0.257, 147, lying)
             007_tuna_fish_can (0.625,-0.044, 0, upright)
  scene 148: 010_potted_meat_can (0.477,0.260, 114, upright) | 011_banana (0.462,0.096, 106, flat)
             037_scissors (0.661,-0.024, 47, flat) | 009_gelatin_box (0.580,0.066, 25, long side)
             040_large_marker (0.629,0.197, 59, lying flat)
Nudges away from the §4.2 points (<= 2.5 cm, within the points' 2-8 cm uncertainty) keep every pair of objects
>= 5 mm apart (xy bounding boxes of their parts) and every part over the table top; the generator checks both.

MuJoCo 2.2.2 choices (all verified by tests/scenes_test.cc with 1 s of physics):
  * cylinders (cans, mug, bowl, chuck, nozzle) need <option><flag multiccd="enable"/></option> in the model
    that includes the scene, or the single libccd contact with the box table lets them rock and drift;
  * the tuna can is two stacked half cylinders and the marker a capsule (see OBJECTS);
  * positions / quaternions are written with 9 digits (see fmt()).

Usage: python3 tools/generators/make_scenes.py [output_dir]   (default: <repo>/scenes; also writes README.md there)
"""
import math
import os
import sys

# ----------------------------------------------------------------------------------------------------------------
# Table (shared facts §2, project placement): 0.913 x 0.913 top at x = 0.80, surface z = 0.75.
TABLE_X, TABLE_HALF, SURFACE_Z = 0.80, 0.4565, 0.75
TOP_THICK, COLUMN_HALF, BASE_HALF, BASE_THICK = 0.04, 0.021, 0.28, 0.04
TABLE_RGBA = "0.55 0.38 0.22 1"
CLEARANCE = 0.005   # minimum xy gap between parts of different objects

# ----------------------------------------------------------------------------------------------------------------
# Small rotation helpers (quaternions are w x y z, like MJCF).

def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


def qaxis(axis, deg):
    h = math.radians(deg) / 2
    n = math.sqrt(sum(c * c for c in axis))
    return (math.cos(h),) + tuple(math.sin(h) * c / n for c in axis)


def qmat(q):
    w, x, y, z = q
    return ((1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)),
            (2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)),
            (2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)))


def rot(R, v):
    return tuple(sum(R[i][j] * v[j] for j in range(3)) for i in range(3))


IDENT = (1.0, 0.0, 0.0, 0.0)
ALONG_X = qaxis((0, 1, 0), 90)   # turns a cylinder's z axis onto +x

# ----------------------------------------------------------------------------------------------------------------
# Parts. Sizes are FULL extents (converted to MuJoCo half sizes on output); pos/quat in the object frame.

def box(name, lx, ly, lz, pos, quat=IDENT):
    return dict(name=name, type="box", half=(lx / 2, ly / 2, lz / 2), pos=pos, quat=quat)


def cyl(name, r, length, pos, quat=IDENT):
    return dict(name=name, type="cylinder", r=r, hh=length / 2, pos=pos, quat=quat)


def capsule(name, r, length, pos, quat=IDENT):
    """Capsule of overall length `length` (hemispherical caps included)."""
    return dict(name=name, type="capsule", r=r, hh=length / 2 - r, pos=pos, quat=quat)


def volume(p):
    if p["type"] == "box":
        hx, hy, hz = p["half"]
        return 8 * hx * hy * hz
    cap = 4.0 / 3.0 * math.pi * p["r"] ** 3 if p["type"] == "capsule" else 0.0
    return math.pi * p["r"] ** 2 * 2 * p["hh"] + cap


def half_extent(p, R):
    """World-axis half extents of part p whose world rotation is R (exact for boxes and cylinders)."""
    if p["type"] == "box":
        return tuple(sum(abs(R[i][j]) * p["half"][j] for j in range(3)) for i in range(3))
    a = tuple(R[i][2] for i in range(3))   # cylinder / capsule axis
    if p["type"] == "capsule":
        return tuple(p["hh"] * abs(a[i]) + p["r"] for i in range(3))
    return tuple(p["hh"] * abs(a[i]) + p["r"] * math.sqrt(max(0.0, 1 - a[i] ** 2)) for i in range(3))


def aabb(p, body_pos, body_q):
    """World AABB (lo, hi) of part p for an object at body_pos / body_q."""
    R = qmat(qmul(body_q, p["quat"]))
    c = tuple(b + o for b, o in zip(body_pos, rot(qmat(body_q), p["pos"])))
    e = half_extent(p, R)
    return tuple(c[i] - e[i] for i in range(3)), tuple(c[i] + e[i] for i in range(3))


# ----------------------------------------------------------------------------------------------------------------
# Object library (facts §5 sizes and masses, §5.1 composites). Object frames: z up in the object's "standing"
# orientation, x = longest horizontal dimension. POSES map a pose name to the rotation applied before yaw; each
# leaves the footprint's long axis on world x.

def _drill():
    # Frame D of §5.1 (origin bottom centre of the battery, +z along the handle, +x toward the chuck).
    # The motor housing is shifted 2.5 mm in -y so it is flush with the battery's -y face: lying on that side
    # the drill rests on battery + motor (the real drill tilts ~1°), instead of toppling over the thin battery.
    return [box("battery", 0.106, 0.057, 0.035, (0.0, 0.0, 0.0175)),
            box("handle", 0.048, 0.035, 0.100, (-0.023, 0.0, 0.085)),
            box("motor", 0.156, 0.052, 0.052, (0.002, -0.0025, 0.161)),
            cyl("chuck", 0.020, 0.028, (0.094, -0.0025, 0.161), ALONG_X)]


def _mug():
    # Body as a solid cylinder (interior ignored); handle box radially 0.039-0.070 on +x, z 0.013-0.075.
    return [cyl("body", 0.0405, 0.081, (0, 0, 0.0405)),
            box("handle", 0.031, 0.018, 0.062, (0.0545, 0, 0.044))]


BOWL_WALL_SEGMENTS = 24


def _bowl():
    # Thin-walled shell (facts: rim Ø 0.161, height 0.055, wall 3-5 mm): a base disc and a flared ring of
    # BOWL_WALL_SEGMENTS flat wall boxes, 4 mm thick, leaning outward from r 0.045 at the base to the rim's
    # centre line r 0.0785 at z 0.055. One finger can go inside the rim: the grasp a parallel gripper gets on a
    # bowl (a solid envelope's 0.161 width exceeds any opening). Each box is as wide as the rim's arc per segment,
    # so the ring is closed at the top and overlaps slightly lower down.
    r_base, r_rim, z_base, z_rim, wall = 0.045, 0.0785, 0.003, 0.055, 0.004
    lean = math.degrees(math.atan2(r_rim - r_base, z_rim - z_base))
    length = math.hypot(r_rim - r_base, z_rim - z_base)
    width = 2 * math.pi * r_rim / BOWL_WALL_SEGMENTS
    r_mid, z_mid = 0.5 * (r_base + r_rim), 0.5 * (z_base + z_rim)
    parts = [cyl("base", r_base + 0.004, 0.006, (0, 0, 0.003))]
    for k in range(BOWL_WALL_SEGMENTS):
        az = 360.0 * k / BOWL_WALL_SEGMENTS
        c, s = math.cos(math.radians(az)), math.sin(math.radians(az))
        # box x = tangential, y = radial (the thin axis), z = up the slope, leaning outward by `lean`
        q = qmul(qaxis((0, 0, 1), az - 90.0), qaxis((1, 0, 0), -lean))
        parts.append(box("wall_%02d" % k, width, wall, length, (r_mid * c, r_mid * s, z_mid), q))
    return parts


def _banana():
    # A 3-box arc lying flat, concave side +y; bottoms flush so it rests on all three boxes.
    t = 24.0
    c, s = math.cos(math.radians(t)), math.sin(math.radians(t))
    ex, ey = 0.032 + 0.0325 * c, 0.0325 * s
    return [box("middle", 0.080, 0.042, 0.037, (0, 0, 0.0185)),
            box("end_a", 0.065, 0.035, 0.032, (ex, ey, 0.016), qaxis((0, 0, 1), t)),
            box("end_b", 0.065, 0.035, 0.032, (-ex, ey, 0.016), qaxis((0, 0, 1), -t))]


def _clamp():
    # X shape lying flat: pivot block at the origin, handles diverging toward -x at ±32°, jaws converging to the
    # tip at +x at ±20°. Bottoms flush.
    parts = [box("pivot", 0.040, 0.093, 0.036, (0, 0, 0.018))]
    for side, tag in ((1, "a"), (-1, "b")):
        a = math.radians(32)
        parts.append(box("handle_" + tag, 0.095, 0.038, 0.028,
                         (-0.010 - 0.0475 * math.cos(a), side * (0.015 + 0.0475 * math.sin(a)), 0.014),
                         qaxis((0, 0, 1), -side * 32)))
    for side, tag in ((1, "a"), (-1, "b")):
        a = math.radians(20)
        parts.append(box("jaw_" + tag, 0.090, 0.033, 0.027,
                         (0.010 + 0.045 * math.cos(a), side * (0.030 - 0.045 * math.sin(a)), 0.0135),
                         qaxis((0, 0, 1), -side * 20)))
    return parts


def _scissors():
    # Handle-loop block plus one blade box (mean width of the 0.022 -> 0.005 taper, 8 mm thick); bottoms flush.
    return [box("handle", 0.080, 0.088, 0.015, (-0.059, 0, 0.0075)),
            box("blade", 0.120, 0.016, 0.008, (0.038, 0, 0.004))]


def _mustard():
    # Coaxial stack from the base (x = 0.096 width, y = 0.058 thickness).
    return [box("body", 0.096, 0.058, 0.140, (0, 0, 0.070)),
            box("shoulder", 0.067, 0.057, 0.020, (0, 0, 0.150)),
            box("cap", 0.041, 0.040, 0.020, (0, 0, 0.170)),
            cyl("nozzle", 0.010, 0.011, (0, 0, 0.1855))]


def _bleach():
    # Tapering body as two boxes, then neck/handle block (+0.01 toward the spout side), cap and spout on the
    # neck's axis. The upper parts are flush with the lower body's -y (back) face, so the bottle lies flat on it.
    def back(w):  # centre y that puts a part of y-width w flush with the back face at y = -0.034
        return -0.034 + w / 2
    return [box("body_low", 0.099, 0.068, 0.100, (0, 0, 0.050)),
            box("body_high", 0.090, 0.056, 0.080, (0, back(0.056), 0.140)),
            box("neck", 0.074, 0.053, 0.040, (0.010, back(0.053), 0.200)),
            box("cap", 0.055, 0.046, 0.020, (0.010, back(0.046), 0.230)),
            box("spout", 0.030, 0.030, 0.010, (0.010, back(0.030), 0.245))]


def _box(lx, ly, lz):
    return [box("box", lx, ly, lz, (0, 0, 0))]


# Pose rotations (applied before yaw).
LONG_SIDE = qaxis((1, 0, 0), 90)                          # box: local z (thinnest) becomes horizontal y
SMALL_FACE = qmul(qaxis((1, 0, 0), 90), qaxis((0, 0, 1), 90))  # box: local x (longest) up, local y along x
LYING_AXIS_X = qmul(qaxis((1, 0, 0), 90), qaxis((0, 1, 0), 90))  # bottle: its z axis along x, its y up
DRILL_SIDE = qaxis((1, 0, 0), 90)                         # frame D: y up (rests on its -y face), z to -y

OBJECTS = {
    # id: (mass kg, rgba, parts, {pose name: rotation})
    "003_cracker_box": (0.411, "0.80 0.15 0.12 1", _box(0.214, 0.164, 0.072),
                        {"flat": IDENT, "small_face": SMALL_FACE}),
    "004_sugar_box": (0.514, "0.93 0.86 0.45 1", _box(0.176, 0.092, 0.045),
                      {"flat": IDENT, "long_side": LONG_SIDE}),
    "005_tomato_soup_can": (0.349, "0.75 0.10 0.10 1", [cyl("can", 0.0338, 0.1018, (0, 0, 0))],
                            {"upright": IDENT}),
    "006_mustard_bottle": (0.603, "0.98 0.80 0.05 1", _mustard(),
                           {"upright": IDENT, "lying": LYING_AXIS_X}),
    # Two stacked halves, not one cylinder: MuJoCo 2.2.2's libccd contact of this squat cylinder (h/d 0.39) on
    # the box top flips it after a 1° tilt even with multiccd; the halves (same outer shape) settle correctly.
    "007_tuna_fish_can": (0.171, "0.55 0.60 0.65 1", [cyl("lower", 0.0428, 0.01675, (0, 0, -0.008375)),
                                                      cyl("upper", 0.0428, 0.01675, (0, 0, 0.008375))],
                          {"upright": IDENT}),
    "008_pudding_box": (0.187, "0.45 0.25 0.15 1", _box(0.113, 0.090, 0.038),
                        {"flat": IDENT, "long_side": LONG_SIDE}),
    "009_gelatin_box": (0.097, "0.85 0.35 0.50 1", _box(0.090, 0.074, 0.030),
                        {"flat": IDENT, "long_side": LONG_SIDE}),
    # Upright potted-meat can: 0.102 x 0.057 lid/base, 0.084 tall (local z).
    "010_potted_meat_can": (0.370, "0.20 0.35 0.70 1", _box(0.102, 0.057, 0.084), {"upright": IDENT}),
    "011_banana": (0.066, "0.95 0.85 0.20 1", _banana(), {"flat": IDENT}),
    "021_bleach_cleanser": (1.131, "0.92 0.92 0.95 1", _bleach(),
                            {"upright": IDENT, "lying": LYING_AXIS_X}),
    "024_bowl": (0.147, "0.85 0.20 0.20 1", _bowl(), {"upright": IDENT}),
    "025_mug": (0.118, "0.70 0.15 0.15 1", _mug(), {"upright": IDENT}),
    "035_power_drill": (0.895, "0.10 0.55 0.55 1", _drill(), {"side": DRILL_SIDE}),
    "037_scissors": (0.082, "0.15 0.35 0.80 1", _scissors(), {"flat": IDENT}),
    # A capsule, not a cylinder: a lying cylinder gets one libccd contact with the table and rolls away
    # (MuJoCo 2.2.2); capsule-box contacts are native (a 2-point line) and capsule distances are exact.
    "040_large_marker": (0.0158, "0.10 0.10 0.10 1", [capsule("marker", 0.0100, 0.121, (0, 0, 0), ALONG_X)],
                         {"flat": IDENT}),
    "052_extra_large_clamp": (0.202, "0.95 0.55 0.10 1", _clamp(), {"flat": IDENT}),
}

# ----------------------------------------------------------------------------------------------------------------
# Scenes: objects in `nearest_first` order (facts §4.1) with (x, y) = §4.2 point (+ nudge), yaw (deg), pose, reason.

def _o(oid, x, y, yaw, pose, why, nudge=(0.0, 0.0)):
    return dict(id=oid, x=x + nudge[0], y=y + nudge[1], yaw=yaw, pose=pose, why=why, nudge=nudge, ref=(x, y))


SCENES = {
    10: [
        _o("024_bowl", 0.517, -0.209, 0.0, "upright", "rotationally symmetric: yaw 0"),
        _o("004_sugar_box", 0.427, 0.243, 13.0, "long_side",
           "hints 102-104: closing across the 0.045 width -> long axis 103-90; long side: z 0.081 > flat top 0.045",
           nudge=(0.015, 0.015)),  # x: front end would overhang the table edge; y: clear of the drill
        _o("035_power_drill", 0.524, 0.104, 60.5, "side",
           "hints cluster at 57/64 and 139/141 (handle vs motor grasps, 90° apart): chuck axis = 60.5"),
        _o("011_banana", 0.705, -0.030, 154.0, "flat", "hints 21-68, median 64: long axis = 64+90",
           nudge=(0.025, 0.0)),  # clear of the drill
        _o("005_tomato_soup_can", 0.685, 0.164, 0.0, "upright", "cylinder: yaw carries no information"),
    ],
    25: [
        _o("052_extra_large_clamp", 0.516, 0.026, 37.5, "flat", "hints 126/129: long axis = 127.5-90",
           nudge=(0.0, 0.025)),  # clear of the banana
        _o("004_sugar_box", 0.448, -0.190, 29.5, "long_side",
           "hints 119/120: closing across the 0.045 width -> long axis 119.5-90; long side: z 0.075 > 0.045"),
        _o("011_banana", 0.646, -0.045, 128.0, "flat",
           "hints 38 and 143 disagree; first taken: long axis = 38+90", nudge=(0.005, 0.0)),  # clear of the bleach
        _o("010_potted_meat_can", 0.682, 0.104, 68.0, "upright",
           "hints 156/160: closing across the 0.057 width -> long axis 158-90"),
        _o("021_bleach_cleanser", 0.654, -0.209, 108.0, "lying",
           "§4.3 lying; hints 16-29, median 18: bottle axis = 18+90 (closing across the bottle)"),
    ],
    27: [
        _o("011_banana", 0.474, 0.033, 85.5, "flat",
           "hints 161-176 and 25/26 wrap around 0: circular median 175.5 -> long axis 85.5"),
        _o("052_extra_large_clamp", 0.475, 0.214, 111.5, "flat", "hints 21/22: long axis = 21.5+90",
           nudge=(-0.015, 0.0)),  # clear of the banana
        _o("025_mug", 0.470, -0.161, 90.0, "upright",
           "rim hints 153/155 say nothing about the handle; handle toward +y (yaw 90) so it faces the open table"),
        _o("024_bowl", 0.606, -0.082, 0.0, "upright", "rotationally symmetric: yaw 0"),
        _o("003_cracker_box", 0.635, -0.274, 33.0, "small_face",
           "§4.3 standing on its small face; hints 116-125, median 123: closing across 0.072 -> long axis 33"),
    ],
    33: [
        _o("021_bleach_cleanser", 0.484, 0.170, 0.0, "upright",
           "§4.3 upright; no hint: yaw 0 puts the 0.068 width across y, graspable from the front"),
        _o("005_tomato_soup_can", 0.489, -0.033, 0.0, "upright", "cylinder: yaw carries no information"),
        _o("008_pudding_box", 0.582, 0.063, 52.0, "long_side",
           "hints 121-143, median 142: closing across 0.038 -> long axis 52; long side: z 0.087 > flat top 0.038"),
        _o("006_mustard_bottle", 0.602, 0.257, 147.0, "lying",
           "hints 55-59 (top-down, z 0.067 << 0.191): lying; closing across the bottle -> axis 57+90 = 147, "
           "cap toward the robot (the reverse, -33, overlaps the bleach)", nudge=(0.015, 0.0)),  # clear of the bleach
        _o("007_tuna_fish_can", 0.625, -0.029, 0.0, "upright", "cylinder: yaw carries no information",
           nudge=(0.0, -0.015)),  # clear of the pudding box
    ],
    148: [
        _o("010_potted_meat_can", 0.477, 0.260, 114.0, "upright",
           "hints 16-26, median 24: closing across the 0.057 width -> long axis 24-90 = -66 = 114"),
        _o("011_banana", 0.462, 0.096, 106.0, "flat", "hint 16: long axis = 16+90"),
        _o("037_scissors", 0.661, -0.024, 47.0, "flat", "hints 109-148, median 137: long axis = 137+90 = 47"),
        _o("009_gelatin_box", 0.580, 0.066, 25.0, "long_side",
           "hints 102-118, median 115: closing across 0.030 -> long axis 25; long side: z 0.070 > flat top 0.030"),
        _o("040_large_marker", 0.629, 0.197, 59.0, "flat",
           "hints 132-158, median 149: long axis = 149+90 = 59 (facts: marker axis = hint+90)"),
    ],
}

# ----------------------------------------------------------------------------------------------------------------
# Placement and checks.

def place(entry):
    """Body pos/quat so that the footprint centre is (x, y) and the lowest point touches the surface."""
    mass, rgba, parts, poses = OBJECTS[entry["id"]]
    q = qmul(qaxis((0, 0, 1), entry["yaw"]), poses[entry["pose"]])
    boxes = [aabb(p, (0, 0, 0), q) for p in parts]
    lo = [min(b[0][i] for b in boxes) for i in range(3)]
    hi = [max(b[1][i] for b in boxes) for i in range(3)]
    pos = (entry["x"] - (lo[0] + hi[0]) / 2, entry["y"] - (lo[1] + hi[1]) / 2, SURFACE_Z - lo[2])
    return pos, q


def part_boxes(entry):
    pos, q = place(entry)
    return [aabb(p, pos, q) for p in OBJECTS[entry["id"]][2]]


def xy_gap(a, b):
    """Separation of two xy AABBs (negative when they overlap in both x and y)."""
    gx = max(a[0][0] - b[1][0], b[0][0] - a[1][0])
    gy = max(a[0][1] - b[1][1], b[0][1] - a[1][1])
    return max(gx, gy)


def check_scene(sid, entries):
    errors = []
    lim = TABLE_HALF
    for e in entries:
        for lo, hi in part_boxes(e):
            if lo[0] < TABLE_X - lim or hi[0] > TABLE_X + lim or lo[1] < -lim or hi[1] > lim:
                errors.append("scene %d: %s off the table top" % (sid, e["id"]))
    for i, a in enumerate(entries):
        for b in entries[i + 1:]:
            gap = min(xy_gap(pa, pb) for pa in part_boxes(a) for pb in part_boxes(b))
            if gap < CLEARANCE:
                errors.append("scene %d: %s / %s gap %.4f < %.3f" % (sid, a["id"], b["id"], gap, CLEARANCE))
    return errors


# ----------------------------------------------------------------------------------------------------------------
# MJCF output.

def fmt(v):
    # 9 digits: a quaternion rounded to 6 digits tilts a standing box by ~1e-6 rad, enough for MuJoCo 2.2.2's
    # box-box collider to start it on a 2-point edge contact and topple it (seen with the cracker box).
    return " ".join("%.9g" % c for c in v)


def part_masses(oid):
    mass, _, parts, _ = OBJECTS[oid]
    total = sum(volume(p) for p in parts)
    return [mass * volume(p) / total for p in parts]


def geom_xml(oid, p, m, rgba):
    size = p["half"] if p["type"] == "box" else (p["r"], p["hh"])
    quat = "" if p["quat"] == IDENT else ' quat="%s"' % fmt(p["quat"])
    return ('      <geom name="%s/%s" type="%s" size="%s" pos="%s"%s mass="%.7g" rgba="%s"/>'
            % (oid, p["name"], p["type"], fmt(size), fmt(p["pos"]), quat, m, rgba))


def object_xml(e):
    oid = e["id"]
    mass, rgba, parts, _ = OBJECTS[oid]
    pos, q = place(e)
    note = "§4.2 point (%.3f, %.3f)" % e["ref"]
    if e["nudge"] != (0.0, 0.0):
        note += ", nudged by (%+.3f, %+.3f)" % e["nudge"]
    lines = ["    <!-- %s: %s, mass %g kg; footprint centre (%.3f, %.3f) = %s;" % (oid, e["pose"], mass, e["x"], e["y"],
                                                                           note),
             "         yaw %g deg: %s -->" % (e["yaw"], e["why"].replace("--", "-")),
             '    <body name="%s" pos="%s" quat="%s">' % (oid, fmt(pos), fmt(q)),
             '      <freejoint name="%s"/>' % oid]
    lines += [geom_xml(oid, p, m, rgba) for p, m in zip(parts, part_masses(oid))]
    lines.append("    </body>")
    return lines


def table_xml():
    col_h = SURFACE_Z - TOP_THICK - BASE_THICK
    return ['    <!-- Table (SceneReplica cafe_table at x = 0.80): 0.913 x 0.913 top, surface z = 0.75. Static. -->',
            '    <body name="table" pos="%g 0 0">' % TABLE_X,
            '      <geom name="table/top" type="box" size="%g %g %g" pos="0 0 %g" rgba="%s"/>'
            % (TABLE_HALF, TABLE_HALF, TOP_THICK / 2, SURFACE_Z - TOP_THICK / 2, TABLE_RGBA),
            '      <geom name="table/column" type="box" size="%g %g %g" pos="0 0 %g" rgba="%s"/>'
            % (COLUMN_HALF, COLUMN_HALF, col_h / 2, BASE_THICK + col_h / 2, TABLE_RGBA),
            '      <geom name="table/base" type="box" size="%g %g %g" pos="0 0 %g" rgba="%s"/>'
            % (BASE_HALF, BASE_HALF, BASE_THICK / 2, BASE_THICK / 2, TABLE_RGBA),
            '      <!-- For planning the table is a solid block under its top, as in SceneReplica\'s MoveIt scene',
            '           (a 1 m tall box): nothing may pass under the 4 cm top, and collision normals of the',
            '           front face point back toward the robot. Group 3: not drawn. -->',
            '      <geom name="table/planning_block" type="box" size="%g %g %g" pos="0 0 %g" group="3" rgba="%s"/>'
            % (TABLE_HALF, TABLE_HALF, (SURFACE_Z - TOP_THICK) / 2, (SURFACE_Z - TOP_THICK) / 2, TABLE_RGBA),
            '    </body>']


def scene_xml(sid, entries):
    lines = ['<!-- Generated by tools/generators/make_scenes.py: do not edit by hand. SceneReplica benchmark scene %d,' % sid,
             '     objects in nearest_first order, YCB objects as box/cylinder primitives (real sizes and masses).',
             '     Angles are quaternions (w x y z). Sources: SceneReplica (MIT), YCB (CC BY 4.0). -->',
             '<mujoco model="scene_%d">' % sid, '  <worldbody>']
    lines += table_xml()
    for e in entries:
        lines += object_xml(e)
    lines += ['  </worldbody>', '</mujoco>', '']
    return "\n".join(lines)


POSE_TEXT = {"flat": "lying flat", "upright": "upright", "long_side": "on its long side", "lying": "lying flat",
             "small_face": "standing on its small face", "side": "lying on its side"}


def readme_md():
    lines = ["# Benchmark tabletop scenes", "",
             "Generated by `tools/generators/make_scenes.py` (edit the generator, not the XML). SceneReplica scenes 10, 25, 27,",
             "33 and 148 with the YCB objects as box / cylinder / capsule primitives (real sizes, Calli et al. masses).",
             "Objects are free bodies named by YCB id, listed in `nearest_first` order; geoms are `<id>/<part>`.",
             "Your own scene files follow the same conventions (a body `table` with a box top, objects free-jointed",
             "top-level bodies named by their id, jointless top-level bodies static fixtures, geoms `<id>/<part>`):",
             "`switchopt scenes --scene-file F` checks one, and `--scene-file` runs it (main README, \"Your own scene",
             "and grasps\").",
             "Table `table`: 0.913 x 0.913 top centred at x = 0.80, surface z = 0.75. x, y = centre of the object's",
             "footprint (the reconstructed grasp point of shared facts §4.2, nudged where noted); every object rests",
             "with its lowest point on z = 0.75. Yaw = direction of the footprint's long axis about +z (degrees).",
             "Stable poses: §4.3 for drill, cracker box and bleach; otherwise boxes flat and cans upright, except",
             "where §4.2's top-down grasp height lies above that pose's top (sugar, pudding and gelatin boxes stand",
             "on their long side, the mustard bottle lies flat; see the generator's docstring).",
             "",
             "**The model including a scene must enable `<option><flag multiccd=\"enable\"/></option>`**: otherwise",
             "MuJoCo 2.2.2 gives a cylinder on the box table a single libccd contact and the cans, mug and bowl rock",
             "and drift. The tuna can is two stacked half cylinders and the marker a capsule for the same reason.", ""]
    for sid, entries in SCENES.items():
        lines += ["## scene_%d" % sid, "", "| object | x | y | yaw | stable pose | why |", "|---|---|---|---|---|---|"]
        for e in entries:
            why = e["why"]
            if e["nudge"] != (0.0, 0.0):
                why += "; nudged (%+.3f, %+.3f) from the §4.2 point for clearance / table edge" % e["nudge"]
            lines.append("| %s | %.3f | %.3f | %g | %s | %s |" % (e["id"], e["x"], e["y"], e["yaw"],
                                                                POSE_TEXT[e["pose"]], why))
        lines.append("")
    return "\n".join(lines)


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                                   "..", "..", "scenes")
    errors = [err for sid, entries in SCENES.items() for err in check_scene(sid, entries)]
    if errors:
        sys.exit("\n".join(errors))
    os.makedirs(out_dir, exist_ok=True)
    for sid, entries in SCENES.items():
        path = os.path.join(out_dir, "scene_%d.xml" % sid)
        with open(path, "w") as f:
            f.write(scene_xml(sid, entries))
        print("wrote", os.path.normpath(path))
    path = os.path.join(out_dir, "README.md")
    with open(path, "w") as f:
        f.write(readme_md())
    print("wrote", os.path.normpath(path))


if __name__ == "__main__":
    main()
