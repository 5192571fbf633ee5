#!/usr/bin/env python3
"""Check the hands in configs/robots/ (ctest hands.generated_and_valid; standard library only).

For each hand that make_hands.py writes:
  - regenerate everything into a temporary folder and compare it byte for byte with the committed files (and no
    committed file is left over in the hand's folder that the script no longer writes);
  - parse the URDF with xml.etree: one robot, links and joints with unique names, a tree (one root, every joint's
    parent and child exist, no link with two parents, every link reached from the root), every revolute joint
    with <limit lower upper effort velocity>, lower < upper, effort and velocity > 0, a unit axis;
  - every visual mesh exists and is a valid closed binary STL: the triangle count matches the file's size, every
    edge is shared by exactly two triangles wound the opposite way (consistent winding), no triangle is
    degenerate, the stored normals agree with the winding, and the enclosed volume is positive (outward-facing);
  - every fingertip link (named *_tip) has one sphere collision;
  - forward kinematics of each fingertip at the midpoints of the joint limits, printed in the base frame.

Run: python3 configs/robots/check_hands.py. Exits 1 with a message on stderr at the first failure.
"""

import math
import os
import struct
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
HANDS = ("four_finger_hand", "three_finger_hand")
MAX_TRIANGLES = 500


class Failure(Exception):
    pass


def fail(message):
    raise Failure(message)


def files_under(root):
    found = []
    for folder, _, names in os.walk(root):
        for name in names:
            found.append(os.path.relpath(os.path.join(folder, name), root))
    return sorted(found)


def check_generated(generated):
    for hand in HANDS:
        fresh, committed = os.path.join(generated, hand), os.path.join(HERE, hand)
        if not os.path.isdir(fresh):
            fail("make_hands.py no longer writes %s/" % hand)
        if not os.path.isdir(committed):
            fail("%s/ is not committed: run python3 configs/robots/make_hands.py" % hand)
        made, have = files_under(fresh), files_under(committed)
        for path in sorted(set(made) - set(have)):
            fail("%s/%s is missing: run python3 configs/robots/make_hands.py and commit it" % (hand, path))
        for path in sorted(set(have) - set(made)):
            fail("%s/%s is not written by make_hands.py: remove it or generate it" % (hand, path))
        for path in made:
            with open(os.path.join(fresh, path), "rb") as a, open(os.path.join(committed, path), "rb") as b:
                if a.read() != b.read():
                    fail("%s/%s differs from what make_hands.py writes: run it and commit the result"
                         % (hand, path))


# ---------------------------------------------------------------------------------------------------------------
# STL

def check_stl(path):
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 84:
        fail("%s: %d bytes, shorter than a binary STL header" % (path, len(data)))
    if data[:5] == b"solid":
        fail("%s: the header starts with 'solid', as an ASCII STL does" % path)
    (count,) = struct.unpack_from("<I", data, 80)
    if len(data) != 84 + 50 * count:
        fail("%s: the header says %d triangles, so %d bytes, but the file has %d"
             % (path, count, 84 + 50 * count, len(data)))
    if count == 0 or count > MAX_TRIANGLES:
        fail("%s: %d triangles (expected 1..%d)" % (path, count, MAX_TRIANGLES))
    directed = {}
    volume = 0.0
    for t in range(count):
        values = struct.unpack_from("<12fH", data, 84 + 50 * t)
        normal, corners = values[0:3], [values[3:6], values[6:9], values[9:12]]
        if not all(math.isfinite(v) for v in values[:12]):
            fail("%s: triangle %d has a value that is not finite" % (path, t))
        a, b, c = corners
        u = [b[k] - a[k] for k in range(3)]
        v = [c[k] - a[k] for k in range(3)]
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        length = math.sqrt(sum(x * x for x in n))
        if length < 1e-14:
            fail("%s: triangle %d is degenerate" % (path, t))
        if sum(n[k] * normal[k] for k in range(3)) / length < 0.99:
            fail("%s: triangle %d's stored normal disagrees with its winding" % (path, t))
        volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                   + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0
        for p, q in ((a, b), (b, c), (c, a)):
            directed[(p, q)] = directed.get((p, q), 0) + 1
    for (p, q), n in directed.items():
        if n != 1:
            fail("%s: the edge %s-%s is used %d times in the same direction (winding not consistent)"
                 % (path, p, q, n))
        if (q, p) not in directed:
            fail("%s: the edge %s-%s belongs to one triangle only (the mesh is not closed)" % (path, p, q))
    if volume <= 0:
        fail("%s: encloses a volume of %g, so its triangles face inwards" % (path, volume))
    return count, volume


# ---------------------------------------------------------------------------------------------------------------
# URDF and kinematics

def floats(text, n, what):
    try:
        values = [float(v) for v in (text or "").split()]
    except ValueError:
        values = []
    if len(values) != n or not all(math.isfinite(v) for v in values):
        fail("%s: expected %d numbers, got %r" % (what, n, text))
    return values


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def transform(xyz, rpy):
    """Rz(yaw) Ry(pitch) Rx(roll) and the translation, as URDF's <origin> means."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, xyz[0]],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr, xyz[1]],
            [-sp, cp * sr, cp * cr, xyz[2]],
            [0, 0, 0, 1]]


def rotation(axis, angle):
    x, y, z = axis
    c, s, t = math.cos(angle), math.sin(angle), 1 - math.cos(angle)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y, 0],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x, 0],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c, 0],
            [0, 0, 0, 1]]


def origin_of(element, what):
    origin = element.find("origin")
    if origin is None:
        return transform((0, 0, 0), (0, 0, 0))
    return transform(floats(origin.get("xyz", "0 0 0"), 3, what + " origin xyz"),
                     floats(origin.get("rpy", "0 0 0"), 3, what + " origin rpy"))


def check_hand(hand):
    urdf_path = os.path.join(HERE, hand, hand + ".urdf")
    try:
        root = ET.parse(urdf_path).getroot()
    except ET.ParseError as e:
        fail("%s: not well-formed XML: %s" % (urdf_path, e))
    if root.tag != "robot":
        fail("%s: the root element is <%s>, not <robot>" % (urdf_path, root.tag))

    links = {}
    for link in root.findall("link"):
        name = link.get("name")
        if not name or name in links:
            fail("%s: a link without a name, or the link %r twice" % (urdf_path, name))
        links[name] = link
    joints = {}
    parent_of = {}                                     # child link -> joint
    children = {}                                      # parent link -> joints
    for joint in root.findall("joint"):
        name = joint.get("name")
        what = "%s: joint %r" % (urdf_path, name)
        if not name or name in joints:
            fail("%s: a joint without a name, or the joint %r twice" % (urdf_path, name))
        joints[name] = joint
        kind = joint.get("type")
        if kind not in ("revolute", "fixed"):
            fail("%s has type %r: these hands use revolute and fixed joints only" % (what, kind))
        parent, child = joint.find("parent"), joint.find("child")
        if parent is None or child is None:
            fail("%s has no <parent> or no <child>" % what)
        parent, child = parent.get("link"), child.get("link")
        for end in (parent, child):
            if end not in links:
                fail("%s names the link %r, which does not exist" % (what, end))
        if child in parent_of:
            fail("%s: the link %r has two parents (joints %r and %r)" % (what, child, parent_of[child], name))
        parent_of[child] = name
        children.setdefault(parent, []).append(name)
        if kind == "revolute":
            if joint.find("axis") is None:
                fail("%s is revolute but has no <axis>" % what)
            axis = floats(joint.find("axis").get("xyz"), 3, what + " axis")
            if abs(math.sqrt(sum(a * a for a in axis)) - 1) > 1e-9:
                fail("%s: the axis %s is not a unit vector" % (what, axis))
            limit = joint.find("limit")
            if limit is None:
                fail("%s is revolute but has no <limit>" % what)
            values = {}
            for key in ("lower", "upper", "effort", "velocity"):
                if limit.get(key) is None:
                    fail("%s: <limit> has no %s" % (what, key))
                values[key] = floats(limit.get(key), 1, "%s limit %s" % (what, key))[0]
            if not values["lower"] < values["upper"]:
                fail("%s: lower limit %g is not below upper limit %g" % (what, values["lower"], values["upper"]))
            if values["effort"] <= 0 or values["velocity"] <= 0:
                fail("%s: effort and velocity must be positive" % what)
    roots = [name for name in links if name not in parent_of]
    if len(roots) != 1:
        fail("%s: %d root links (%s), expected one" % (urdf_path, len(roots), ", ".join(roots)))

    # Walk the tree from the root: forward kinematics at the limits' midpoints.
    pose = {roots[0]: transform((0, 0, 0), (0, 0, 0))}
    order = [roots[0]]
    for link in order:
        for name in children.get(link, []):
            joint = joints[name]
            child = joint.find("child").get("link")
            t = matmul(pose[link], origin_of(joint, "%s: joint %r" % (urdf_path, name)))
            if joint.get("type") == "revolute":
                limit = joint.find("limit")
                middle = (float(limit.get("lower")) + float(limit.get("upper"))) / 2
                t = matmul(t, rotation(floats(joint.find("axis").get("xyz"), 3, "axis"), middle))
            pose[child] = t
            order.append(child)
    if len(order) != len(links):
        fail("%s: links not reached from the root %r: %s"
             % (urdf_path, roots[0], ", ".join(sorted(set(links) - set(order)))))

    meshes = {}
    for name, link in links.items():
        for visual in link.findall("visual"):
            mesh = visual.find("geometry/mesh")
            if mesh is None:
                continue
            filename = mesh.get("filename") or ""
            path = os.path.normpath(os.path.join(os.path.dirname(urdf_path), filename))
            if not os.path.isfile(path):
                fail("%s: link %r's visual mesh %r does not exist" % (urdf_path, name, filename))
            if path not in meshes:
                meshes[path] = check_stl(path)

    tips = sorted(name for name in links if name.endswith("_tip"))
    if not tips:
        fail("%s: no fingertip links (named *_tip)" % urdf_path)
    revolute = sum(1 for j in joints.values() if j.get("type") == "revolute")
    print("%s: %d links, %d revolute joints, %d meshes (%d triangles in all); fingertips at the limits' midpoints"
          " (base frame, m):" % (hand, len(links), revolute, len(meshes), sum(c for c, _ in meshes.values())))
    for tip in tips:
        spheres = links[tip].findall("collision/geometry/sphere")
        if len(spheres) != 1:
            fail("%s: fingertip link %r has %d sphere collisions, expected one" % (urdf_path, tip, len(spheres)))
        radius = floats(spheres[0].get("radius"), 1, "%s: %r sphere radius" % (urdf_path, tip))[0]
        if radius <= 0:
            fail("%s: fingertip link %r has sphere radius %g" % (urdf_path, tip, radius))
        t = pose[tip]
        x, y, z = (0.0 if abs(t[k][3]) < 5e-5 else t[k][3] for k in range(3))   # no "-0.0000"
        print("  %-14s [% .4f, % .4f, % .4f]  radius %g" % (tip, x, y, z, radius))
    return revolute


def main():
    try:
        with tempfile.TemporaryDirectory(prefix="dexplan_hands_") as out:
            run = subprocess.run([sys.executable, os.path.join(HERE, "make_hands.py"), out],
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
            if run.returncode != 0:
                fail("make_hands.py failed (exit %d):\n%s" % (run.returncode, run.stdout))
            check_generated(out)
        expected = {"four_finger_hand": 16, "three_finger_hand": 9}
        for hand in HANDS:
            dof = check_hand(hand)
            if dof != expected[hand]:
                fail("%s has %d revolute joints, expected %d" % (hand, dof, expected[hand]))
    except Failure as e:
        sys.stderr.write("check_hands.py: FAILED: %s\n" % e)
        return 1
    print("check_hands.py: both hands are generated and valid")
    return 0


if __name__ == "__main__":
    sys.exit(main())
