#!/usr/bin/env python3
"""Write the two hands that dexplan ships for its `urdf_hand` robot plugin.

Makes, under this script's folder (or under OUTDIR when given):

  four_finger_hand/four_finger_hand.urdf    16 DoF: index, middle, ring and an opposable thumb, 4 joints each
  four_finger_hand/meshes/*.stl             its visual meshes
  three_finger_hand/three_finger_hand.urdf  9 DoF: three fingers 120 degrees apart around a round palm, palm down
  three_finger_hand/meshes/*.stl            its visual meshes

Run it from anywhere, after changing a dimension below:

  python3 configs/robots/make_hands.py            # rewrites the committed files
  python3 configs/robots/make_hands.py OUTDIR     # writes the same tree under OUTDIR

Both hands are dexplan's own. Collision geometry is primitives (boxes, cylinders, spheres); visual geometry is the
same shapes made rounder (rounded boxes, capsules, spheres, a rounded disc), written as small closed binary STL
files whose triangles wind counter-clockwise seen from outside. Only the Python 3 standard library is used, and the
output is the same byte for byte on every run. configs/robots/check_hands.py checks it (ctest
hands.generated_and_valid). Units are metres and radians, as URDF wants.
"""

import math
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


# ---------------------------------------------------------------------------------------------------------------
# Numbers as text: fixed precision, no "-0", no trailing zeros, so the output is stable and readable.

def num(value):
    text = "%.9f" % value
    text = text.rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def nums(*values):
    return " ".join(num(v) for v in values)


# ---------------------------------------------------------------------------------------------------------------
# Meshes. A mesh is a list of vertices (x, y, z) and of triangles (i, j, k) indexing them, wound counter-clockwise
# seen from outside. Every shape is built on a welded vertex grid, so each edge is shared by exactly two triangles.

class Mesh:
    def __init__(self):
        self.vertices = []
        self.triangles = []
        self._index = {}

    def vertex(self, key, position):
        """The index of the vertex named `key`, adding it at `position` the first time."""
        if key not in self._index:
            self._index[key] = len(self.vertices)
            self.vertices.append(position)
        return self._index[key]

    def quad(self, a, b, c, d):
        """Two triangles for the quad a-b-c-d (counter-clockwise seen from outside)."""
        self.triangles.append((a, b, c))
        self.triangles.append((a, c, d))


def rounded_box(size, radius, steps=2):
    """A box of full extents `size` whose edges and corners are rounded with `radius`.

    Built on a grid over the box's surface whose lines, near each edge, sit where `steps` equal angles over 45
    degrees land; each grid point is then moved onto the rounded surface (the point of the inner box, shrunk by
    `radius`, nearest to it, plus `radius` towards it). The flat part of each face is one quad."""
    half = [s / 2.0 for s in size]
    inner = [h - radius for h in half]
    assert radius > 0 and all(i >= 0 for i in inner)
    coords = []
    for h, i in zip(half, inner):
        band = [i + radius * math.tan(math.pi / 4 * k / steps) for k in range(steps + 1)]
        band[-1] = h
        axis = sorted(set([-b for b in band] + band))
        coords.append(axis)

    def position(index):
        p = [coords[a][index[a]] for a in range(3)]
        q = [max(-inner[a], min(inner[a], p[a])) for a in range(3)]
        d = [p[a] - q[a] for a in range(3)]
        length = math.sqrt(sum(c * c for c in d))
        return tuple(q[a] + radius * d[a] / length for a in range(3))

    mesh = Mesh()
    for axis in range(3):
        u, v = (axis + 1) % 3, (axis + 2) % 3         # u x v = +axis
        for side in (0, len(coords[axis]) - 1):
            for i in range(len(coords[u]) - 1):
                for j in range(len(coords[v]) - 1):
                    corners = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        index = [0, 0, 0]
                        index[axis], index[u], index[v] = side, i + di, j + dj
                        corners.append(mesh.vertex(tuple(index), position(index)))
                    if side == 0:                      # the face looks along -axis: reverse the winding
                        corners.reverse()
                    mesh.quad(*corners)
    return mesh


def lathe(profile, segments):
    """The surface swept by turning `profile` about the z axis.

    `profile` is a list of (rho, z) from the bottom pole (rho 0) to the top pole (rho 0), z not decreasing."""
    assert profile[0][0] == 0 and profile[-1][0] == 0
    mesh = Mesh()
    bottom = mesh.vertex("bottom", (0.0, 0.0, profile[0][1]))
    top = mesh.vertex("top", (0.0, 0.0, profile[-1][1]))
    rings = profile[1:-1]
    angles = [2 * math.pi * j / segments for j in range(segments)]

    def ring(i, j):
        rho, z = rings[i]
        a = angles[j % segments]
        return mesh.vertex((i, j % segments), (rho * math.cos(a), rho * math.sin(a), z))

    for j in range(segments):
        mesh.triangles.append((bottom, ring(0, j + 1), ring(0, j)))
        for i in range(len(rings) - 1):
            mesh.quad(ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j))
        mesh.triangles.append((top, ring(len(rings) - 1, j), ring(len(rings) - 1, j + 1)))
    return mesh


def arc(rho0, z0, radius, start, stop, steps):
    """Points on the circle of `radius` about (rho0, z0), at angles from `start` to `stop` (from the +rho axis)."""
    return [(rho0 + radius * math.cos(start + (stop - start) * k / steps),
             z0 + radius * math.sin(start + (stop - start) * k / steps)) for k in range(steps + 1)]


def capsule(radius, length, segments=16, cap_steps=4):
    """A cylinder of `radius` along z from -length/2 to +length/2, with a half sphere on each end."""
    h = length / 2.0
    bottom = arc(0.0, -h, radius, -math.pi / 2, 0.0, cap_steps)
    top = arc(0.0, h, radius, 0.0, math.pi / 2, cap_steps)
    profile = [(0.0, -h - radius)] + bottom[1:] + top[:-1] + [(0.0, h + radius)]
    return lathe(profile, segments)


def sphere(radius, segments=16, steps=8):
    profile = arc(0.0, 0.0, radius, -math.pi / 2, math.pi / 2, steps)
    profile[0], profile[-1] = (0.0, -radius), (0.0, radius)
    return lathe(profile, segments)


def rounded_disc(radius, height, edge, segments=24, edge_steps=3):
    """A disc of `radius` and `height` about z, centred on the origin, its rim rounded with `edge`."""
    h = height / 2.0
    rim = (arc(radius - edge, -h + edge, edge, -math.pi / 2, 0.0, edge_steps)
           + arc(radius - edge, h - edge, edge, 0.0, math.pi / 2, edge_steps))
    return lathe([(0.0, -h)] + rim + [(0.0, h)], segments)


def stl_bytes(mesh, title):
    """The mesh as binary STL: an 80-byte header, the triangle count, then per triangle its unit normal, its three
    corners (little-endian float32) and a zero attribute word."""
    header = ("binary STL, dexplan configs/robots/make_hands.py: " + title).encode("ascii")[:80]
    out = [header.ljust(80, b" "), struct.pack("<I", len(mesh.triangles))]
    for tri in mesh.triangles:
        a, b, c = (mesh.vertices[i] for i in tri)
        u = [b[k] - a[k] for k in range(3)]
        v = [c[k] - a[k] for k in range(3)]
        n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        length = math.sqrt(sum(x * x for x in n))
        n = [x / length for x in n]
        out.append(struct.pack("<12fH", *n, *a, *b, *c, 0))
    return b"".join(out)


# ---------------------------------------------------------------------------------------------------------------
# URDF text. Each link and each joint is one block with a comment; collision and visual share their origin.

class Urdf:
    def __init__(self, name, comment):
        self.name = name
        self.lines = ['<?xml version="1.0"?>', "<!--"] + ["  " + line if line else "" for line in comment] + \
                     ["-->", '<robot name="%s">' % name, ""]
        self.meshes = {}                                # mesh name -> Mesh

    def comment(self, text):
        assert "--" not in text, text                  # not allowed inside an XML comment
        self.lines += ["  <!-- ===== %s ===== -->" % text]

    def material(self, name, rgba):
        self.lines += ['  <material name="%s"><color rgba="%s"/></material>' % (name, nums(*rgba))]

    def blank(self):
        self.lines.append("")

    def link(self, name, comment, collision, origin, mesh_name, mesh, material):
        """`collision` is the primitive's XML; the visual is meshes/<mesh_name>.stl at the same origin."""
        if mesh_name in self.meshes:                    # links sharing a mesh must share its shape
            assert stl_bytes(self.meshes[mesh_name], "") == stl_bytes(mesh, ""), mesh_name
        self.meshes[mesh_name] = mesh
        xyz, rpy = origin
        origin_xml = '<origin xyz="%s" rpy="%s"/>' % (nums(*xyz), nums(*rpy))
        self.lines += [
            "  <!-- %s -->" % comment,
            '  <link name="%s">' % name,
            "    <visual>",
            "      " + origin_xml,
            '      <geometry><mesh filename="meshes/%s.stl"/></geometry>' % mesh_name,
            '      <material name="%s"/>' % material,
            "    </visual>",
            "    <collision>",
            "      " + origin_xml,
            "      <geometry>%s</geometry>" % collision,
            "    </collision>",
            "  </link>",
        ]

    def joint(self, name, comment, kind, parent, child, xyz, rpy=(0, 0, 0), axis=None, limit=None):
        self.lines += [
            "  <!-- %s -->" % comment,
            '  <joint name="%s" type="%s">' % (name, kind),
            '    <parent link="%s"/>' % parent,
            '    <child link="%s"/>' % child,
            '    <origin xyz="%s" rpy="%s"/>' % (nums(*xyz), nums(*rpy)),
        ]
        if axis is not None:
            self.lines.append('    <axis xyz="%s"/>' % nums(*axis))
        if limit is not None:
            lower, upper, effort, velocity = limit
            self.lines.append('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>'
                              % (num(lower), num(upper), num(effort), num(velocity)))
        self.lines.append("  </joint>")

    def text(self):
        return "\n".join(self.lines + ["</robot>", ""])


def box(size):
    return '<box size="%s"/>' % nums(*size)


def cylinder(radius, length):
    return '<cylinder radius="%s" length="%s"/>' % (num(radius), num(length))


def sphere_xml(radius):
    return '<sphere radius="%s"/>' % num(radius)


def add_chain(urdf, prefix, parent, xyz, rpy, joints, lengths, radius, tip_radius, effort, velocity, mesh_prefix,
              describe):
    """One finger: `joints[i]` is (axis, lower, upper, what it does) of joint i; link i (length `lengths[i]`, along
    its +z) follows joint i, and the fingertip sphere sits at the end of the last link.

    Link 0 (the knuckle) is a box; the others are cylinders of `radius`, drawn as capsules."""
    urdf.comment(describe)
    for i, ((axis, lower, upper, what), length) in enumerate(zip(joints, lengths)):
        link = "%s_link_%d" % (prefix, i)
        urdf.joint("%s_joint_%d" % (prefix, i), "%s joint %d: %s" % (prefix, i, what), "revolute",
                   parent, link, xyz if i == 0 else (0, 0, lengths[i - 1]), rpy if i == 0 else (0, 0, 0),
                   axis, (lower, upper, effort, velocity))
        origin = ((0, 0, length / 2.0), (0, 0, 0))
        if i == 0:
            size = (2 * radius, 2 * radius, length)
            urdf.link(link, "%s knuckle, %s m along its z" % (prefix, num(length)), box(size), origin,
                      "%s_link_0" % mesh_prefix, rounded_box(size, radius / 2.0), "link")
        else:
            urdf.link(link, "%s phalanx %d, %s m from joint %d to joint %d" % (prefix, i, num(length), i, i + 1)
                      if i + 1 < len(lengths) else
                      "%s distal phalanx, %s m from joint %d to the fingertip's centre" % (prefix, num(length), i),
                      cylinder(radius, length), origin, "%s_link_%d" % (mesh_prefix, i), capsule(radius, length),
                      "link")
        parent = link
    tip = "%s_tip" % prefix
    urdf.joint("%s_tip_joint" % prefix, "%s fingertip: fixed at the end of the distal phalanx" % prefix, "fixed",
               parent, tip, (0, 0, lengths[-1]))
    urdf.link(tip, "%s fingertip: a sphere of radius %s m about the link's origin" % (prefix, num(tip_radius)),
              sphere_xml(tip_radius), ((0, 0, 0), (0, 0, 0)), "fingertip", sphere(tip_radius), "tip")
    urdf.blank()


# ---------------------------------------------------------------------------------------------------------------
# The four-finger hand. Dimensions are close to the published ones of the Wonik Allegro Hand (palm about 0.1 m
# wide, fingers about 0.045 m apart, finger phalanges of about 54, 38 and 44 mm including the distal part, about
# 19 mm wide, joint ranges of about +-0.5 rad abduction and -0.2..1.6 rad flexion); the shapes are our own.

FOUR_PALM = (0.03, 0.1, 0.1)              # x thick, y wide, z tall; from the wrist (z 0) to the knuckles (z 0.1)
FOUR_FINGER_Y = {"index": 0.045, "middle": 0.0, "ring": -0.045}
FOUR_FINGER_LENGTHS = (0.016, 0.054, 0.038, 0.044)   # knuckle, proximal, middle, distal (to the tip's centre)
FOUR_THUMB_XYZ = (0.025, 0.02, 0.03)      # thumb's rotation joint: in front of the palm, on the index side, low
FOUR_THUMB_LENGTHS = (0.02, 0.05, 0.044, 0.04)
FOUR_LINK_RADIUS = 0.0095
FOUR_TIP_RADIUS = 0.012
FOUR_EFFORT, FOUR_VELOCITY = 0.7, 6.0     # N m, rad/s
FLEX = (-0.2, 1.6)
ABDUCT = (-0.5, 0.5)
THUMB_ROTATE = (0.3, 1.5)


def four_finger_hand():
    u = Urdf("four_finger_hand", [
        "dexplan's four-finger hand: 16 revolute joints, written by configs/robots/make_hands.py (do not edit;",
        "change the script and run it). Dimensions are like a common research hand (the Allegro Hand's published",
        "ones); see configs/robots/README.md.",
        "",
        "Base frame (the root link, palm): origin at the middle of the wrist edge of the palm; +z along the fingers",
        "(wrist to knuckles), +x out of the palm's face (the fingers flex towards +x), +y towards the index finger",
        "and the thumb. Fingers: joint 0 abduction (about the palm's normal x), joints 1-3 flexion (about y, positive",
        "closes towards the palm's face). Thumb: joint 0 turns it from lying along +y (0 rad) to pointing out of",
        "the palm's face (pi/2), about -z; joints 1-3 flex it towards the fingers.",
        "Every link extends along its own +z. Collision geometry: primitives; visual: meshes/*.stl (rounder).",
    ])
    u.material("palm", (0.25, 0.27, 0.3, 1))
    u.material("link", (0.55, 0.58, 0.62, 1))
    u.material("tip", (0.92, 0.92, 0.88, 1))
    u.blank()
    palm = FOUR_PALM
    u.link("palm", "palm: %s x %s x %s m (thick x wide x tall), the wrist at z 0, the knuckles at z %s"
           % (num(palm[0]), num(palm[1]), num(palm[2]), num(palm[2])),
           box(palm), ((0, 0, palm[2] / 2), (0, 0, 0)), "palm", rounded_box(palm, 0.008), "palm")
    u.blank()
    for name, y in FOUR_FINGER_Y.items():
        joints = [((1, 0, 0),) + ABDUCT + ("abduction, about the palm's normal",)] + \
                 [((0, 1, 0),) + FLEX + ("flexion, positive closes towards the palm's face",)] * 3
        add_chain(u, name, "palm", (0, y, palm[2]), (0, 0, 0), joints, FOUR_FINGER_LENGTHS, FOUR_LINK_RADIUS,
                  FOUR_TIP_RADIUS, FOUR_EFFORT, FOUR_VELOCITY, "finger",
                  "%s finger: on the knuckle edge at y %s m" % (name, num(y)))
    # The thumb's joint 0 frame: its z (along the thumb) along the palm's +y, its x along the palm's +z, its y along
    # the palm's +x; turning about its -x (the palm's -z) swings the thumb from +y round to +x, in front of the palm.
    joints = [((-1, 0, 0),) + THUMB_ROTATE + ("rotation, about the palm's -z: opposes the thumb to the fingers",)] + \
             [((0, 1, 0),) + FLEX + ("flexion, positive bends the thumb towards the fingers",)] * 3
    add_chain(u, "thumb", "palm", FOUR_THUMB_XYZ, (0, -math.pi / 2, -math.pi / 2), joints, FOUR_THUMB_LENGTHS,
              FOUR_LINK_RADIUS, FOUR_TIP_RADIUS, FOUR_EFFORT, FOUR_VELOCITY, "thumb",
              "thumb: in front of the palm's face, on the index side, near the wrist")
    return u


# ---------------------------------------------------------------------------------------------------------------
# The three-finger gripper, mounted palm down above a table. Its base frame's +z points up; the fingers hang down
# along -z from the palm's underside and close inwards, towards the palm's axis.

THREE_PALM_RADIUS, THREE_PALM_HEIGHT = 0.06, 0.03    # the palm: a disc below the base frame (z from -0.03 to 0)
THREE_MOUNT_RADIUS = 0.045                           # fingers' joint 0 on the palm's underside, 120 degrees apart
THREE_LENGTHS = (0.02, 0.07, 0.055)                  # knuckle, proximal, distal (to the tip's centre)
THREE_LINK_RADIUS = 0.008
THREE_TIP_RADIUS = 0.01
THREE_EFFORT, THREE_VELOCITY = 2.0, 6.0
THREE_SPREAD = (-0.5, 0.5)
THREE_FLEX_1 = (-0.8, 1.0)
THREE_FLEX_2 = (-0.6, 1.2)


def three_finger_hand():
    u = Urdf("three_finger_hand", [
        "dexplan's three-finger gripper: 9 revolute joints, written by configs/robots/make_hands.py (do not edit;",
        "change the script and run it); see configs/robots/README.md.",
        "",
        "Mounted palm down above a table. Base frame (the root link, palm): origin at the centre of the palm's top",
        "face, +z up; the palm is a disc below it, and the fingers hang from its underside along -z, at 0, 120 and",
        "240 degrees about z (finger_0 on +x). Per finger, in its own frame (z down along the finger, x towards the",
        "palm's axis): joint 0 swings the finger sideways (about x), joints 1 and 2 flex it (about y, positive",
        "closes inwards). Every link extends along its own +z. Collision geometry: primitives; visual:",
        "meshes/*.stl (rounder).",
    ])
    u.material("palm", (0.25, 0.27, 0.3, 1))
    u.material("link", (0.55, 0.58, 0.62, 1))
    u.material("tip", (0.92, 0.92, 0.88, 1))
    u.blank()
    u.link("palm", "palm: a disc of radius %s m, %s m high, below the base frame"
           % (num(THREE_PALM_RADIUS), num(THREE_PALM_HEIGHT)),
           cylinder(THREE_PALM_RADIUS, THREE_PALM_HEIGHT), ((0, 0, -THREE_PALM_HEIGHT / 2), (0, 0, 0)), "palm",
           rounded_disc(THREE_PALM_RADIUS, THREE_PALM_HEIGHT, 0.01), "palm")
    u.blank()
    for k in range(3):
        degrees = 120 * k
        a = math.radians(degrees)
        xyz = (THREE_MOUNT_RADIUS * math.cos(a), THREE_MOUNT_RADIUS * math.sin(a), -THREE_PALM_HEIGHT)
        # roll pi turns z down; yaw a + pi turns x towards the palm's axis (kept within -pi..pi).
        yaw = math.atan2(math.sin(a + math.pi), math.cos(a + math.pi)) if degrees else math.pi
        joints = [((1, 0, 0),) + THREE_SPREAD + ("sideways swing, about the finger's inward x",),
                  ((0, 1, 0),) + THREE_FLEX_1 + ("flexion, positive closes inwards",),
                  ((0, 1, 0),) + THREE_FLEX_2 + ("flexion, positive closes inwards",)]
        add_chain(u, "finger_%d" % k, "palm", xyz, (math.pi, 0, yaw), joints, THREE_LENGTHS, THREE_LINK_RADIUS,
                  THREE_TIP_RADIUS, THREE_EFFORT, THREE_VELOCITY, "finger",
                  "finger_%d: at %d degrees about z, %s m from the palm's axis"
                  % (k, degrees, num(THREE_MOUNT_RADIUS)))
    return u


# ---------------------------------------------------------------------------------------------------------------

def hands():
    """Each hand's folder name and URDF writer."""
    return [("four_finger_hand", four_finger_hand()), ("three_finger_hand", three_finger_hand())]


def write(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)


def main(argv):
    if len(argv) > 2 or (len(argv) == 2 and argv[1].startswith("-")):
        sys.stderr.write("usage: make_hands.py [OUTDIR]\n")
        return 2
    out = os.path.abspath(argv[1]) if len(argv) == 2 else HERE
    for folder, urdf in hands():
        write(os.path.join(out, folder, folder + ".urdf"), urdf.text().encode("ascii"))
        for name in sorted(urdf.meshes):
            write(os.path.join(out, folder, "meshes", name + ".stl"), stl_bytes(urdf.meshes[name], folder + "/" + name))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
