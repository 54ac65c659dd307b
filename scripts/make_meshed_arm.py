#!/usr/bin/env python3
"""Writes Marionette's bundled meshed robot: models/meshed_arm.urdf and the ROS-style package
models/meshed_arm/ (package.xml, meshes/*.stl, meshes/hand.obj + hand.mtl), from the kinematics
and the primitive shapes of models/panda_like.urdf.

Each primitive of a panda_like link becomes a smooth mesh in the link frame (cylinders with
rounded rims, boxes with rounded edges); a link's primitives of one material are joined into one
binary STL, named in the URDF by package://meshed_arm/meshes/LINK_MATERIAL.stl with that
<material>. The gripper (panda_hand, with its fingers) is one Wavefront OBJ with an MTL file giving
its two colours, so the bundled set shows both kinds of mesh file. Standard library only.

  scripts/make_meshed_arm.py [--segments N] [--out-dir DIR] [--name NAME]

--segments (default 32) is the number of facets around a cylinder; the benchmark writes a
114k-triangle version (--segments 92 --name meshed_arm_100k, 5.4 MB of meshes) into its build folder.
--name (default meshed_arm) names the robot, its URDF file and its package.
"""
import argparse
import math
import os
import struct
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
MODELS = os.path.join(HERE, "..", "models")


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    # R = Rz(y) Ry(p) Rx(r), rows
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def place(points, rotation, offset):
    return [tuple(sum(rotation[i][k] * p[k] for k in range(3)) + offset[i] for i in range(3)) for p in points]


def rounded_cylinder(radius, length, segments):
    """A cylinder along z centred on the origin, its rims rounded: (vertices, triangles)."""
    fillet = min(0.25 * radius, 0.3 * length)
    arc = max(3, segments // 8)
    profile = [(0.0, -length / 2)]
    for k in range(arc + 1):  # bottom rim
        a = -math.pi / 2 + (math.pi / 2) * k / arc
        profile.append((radius - fillet + fillet * math.cos(a), -length / 2 + fillet + fillet * math.sin(a)))
    for k in range(arc + 1):  # top rim
        a = (math.pi / 2) * k / arc
        profile.append((radius - fillet + fillet * math.cos(a), length / 2 - fillet + fillet * math.sin(a)))
    profile.append((0.0, length / 2))
    vertices, triangles = [], []
    for rho, z in profile:
        for s in range(segments):
            t = 2 * math.pi * s / segments
            vertices.append((rho * math.cos(t), rho * math.sin(t), z))
    for i in range(len(profile) - 1):
        for s in range(segments):
            a, b = i * segments + s, i * segments + (s + 1) % segments
            c, d = a + segments, b + segments
            if profile[i][0] > 0:
                triangles.append((a, b, d))
            if profile[i + 1][0] > 0:
                triangles.append((a, d, c))
    return vertices, triangles


def rounded_box(size, segments):
    """A box centred on the origin with rounded edges: a subdivided cube pushed out to the
    rounded surface (the inner box plus a sphere of the fillet radius)."""
    half = [s / 2 for s in size]
    fillet = 0.2 * min(size)
    inner = [h - fillet for h in half]
    n = max(4, segments // 4)
    vertices, triangles = [], []
    for axis in range(3):
        for sign in (-1, 1):
            u_axis, v_axis = (axis + 1) % 3, (axis + 2) % 3
            base = len(vertices)
            for i in range(n + 1):
                for j in range(n + 1):
                    p = [0.0, 0.0, 0.0]
                    p[axis] = sign * half[axis]
                    p[u_axis] = -half[u_axis] + size[u_axis] * i / n
                    p[v_axis] = -half[v_axis] + size[v_axis] * j / n
                    c = [max(-inner[k], min(inner[k], p[k])) for k in range(3)]
                    d = [p[k] - c[k] for k in range(3)]
                    length = math.sqrt(sum(x * x for x in d)) or 1.0
                    vertices.append(tuple(c[k] + fillet * d[k] / length for k in range(3)))
            for i in range(n):
                for j in range(n):
                    a = base + i * (n + 1) + j
                    b, c, d = a + n + 1, a + 1, a + n + 2
                    # counter-clockwise seen from outside
                    if sign > 0:
                        triangles += [(a, b, d), (a, d, c)]
                    else:
                        triangles += [(a, d, b), (a, c, d)]
    return vertices, triangles


def visual_mesh(visual, segments):
    origin = visual.find("origin")
    xyz = [float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()]
    rpy = [float(v) for v in (origin.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()]
    shape = visual.find("geometry")[0]
    if shape.tag == "cylinder":
        v, t = rounded_cylinder(float(shape.get("radius")), float(shape.get("length")), segments)
    elif shape.tag == "box":
        v, t = rounded_box([float(s) for s in shape.get("size").split()], segments)
    elif shape.tag == "sphere":
        v, t = rounded_cylinder(float(shape.get("radius")), 2 * float(shape.get("radius")), segments)
    else:
        raise ValueError("unexpected geometry " + shape.tag)
    return place(v, rpy_matrix(*rpy), xyz), t


def join(meshes):
    vertices, triangles = [], []
    for v, t in meshes:
        base = len(vertices)
        vertices += v
        triangles += [(a + base, b + base, c + base) for a, b, c in t]
    return vertices, triangles


def normal(a, b, c):
    u = [b[k] - a[k] for k in range(3)]
    w = [c[k] - a[k] for k in range(3)]
    n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
    length = math.sqrt(sum(x * x for x in n)) or 1.0
    return [x / length for x in n]


def write_stl(path, mesh, name):
    vertices, triangles = mesh
    with open(path, "wb") as f:
        f.write(("binary STL " + name).encode().ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        for a, b, c in triangles:
            p = [vertices[a], vertices[b], vertices[c]]
            f.write(struct.pack("<12fH", *normal(*p), *p[0], *p[1], *p[2], 0))


def write_obj(path, parts):
    """parts: [(material, (vertices, triangles))]"""
    stem = os.path.splitext(os.path.basename(path))[0]
    with open(path, "w") as f:
        f.write("# the meshed arm's gripper (scripts/make_meshed_arm.py)\nmtllib %s.mtl\n" % stem)
        base = 1
        for material, (vertices, triangles) in parts:
            f.write("o %s\nusemtl %s\n" % (material, material))
            for v in vertices:
                f.write("v %.6f %.6f %.6f\n" % v)
            for a, b, c in triangles:
                f.write("f %d %d %d\n" % (a + base, b + base, c + base))
            base += len(vertices)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--segments", type=int, default=32)
    ap.add_argument("--out-dir", default=MODELS)
    ap.add_argument("--name", default="meshed_arm")
    args = ap.parse_args()
    source = ET.parse(os.path.join(MODELS, "panda_like.urdf")).getroot()
    colours = {m.get("name"): m.find("color").get("rgba") for m in source.findall("material")}
    name = args.name
    package = os.path.join(args.out_dir, name)
    os.makedirs(os.path.join(package, "meshes"), exist_ok=True)
    with open(os.path.join(package, "package.xml"), "w") as f:
        f.write('<?xml version="1.0"?>\n<package format="3">\n  <name>' + name + '</name>\n'
                '  <version>1.0.0</version>\n  <description>Meshes of Marionette\'s bundled meshed '
                'arm (scripts/make_meshed_arm.py)</description>\n  <maintainer email="none@example.com">'
                'Marionette</maintainer>\n  <license>MIT</license>\n</package>\n')
    gripper = ("panda_hand",)
    hand_parts = []
    robot = ET.Element("robot", name=name)
    for material, rgba in colours.items():
        ET.SubElement(ET.SubElement(robot, "material", name=material), "color", rgba=rgba)
    for element in source:
        if element.tag == "link":
            link = ET.SubElement(robot, "link", name=element.get("name"))
            if element.find("inertial") is not None:
                link.append(element.find("inertial"))
            by_material = {}
            for visual in element.findall("visual"):
                material = visual.find("material").get("name")
                by_material.setdefault(material, []).append(visual_mesh(visual, args.segments))
            for material, meshes in by_material.items():
                mesh = join(meshes)
                if element.get("name") in gripper:
                    # the gripper's parts go into the OBJ, in the hand's frame at rest
                    hand_parts.append((element.get("name"), material, mesh))
                    continue
                file = "%s_%s.stl" % (element.get("name"), material)
                write_stl(os.path.join(package, "meshes", file), mesh, file)
                visual = ET.SubElement(link, "visual")
                geometry = ET.SubElement(visual, "geometry")
                ET.SubElement(geometry, "mesh", filename="package://" + name + "/meshes/" + file)
                ET.SubElement(visual, "material", name=material)
                collision = ET.SubElement(link, "collision")
                ET.SubElement(ET.SubElement(collision, "geometry"), "mesh",
                              filename="package://" + name + "/meshes/" + file)
        elif element.tag != "material":
            robot.append(element)
    write_gripper(robot, hand_parts, package, colours, name)
    ET.indent(robot)
    text = ET.tostring(robot, encoding="unicode")
    header = ('<?xml version="1.0"?>\n<!-- Marionette\'s bundled meshed robot, written by '
              'scripts/make_meshed_arm.py: the kinematics, limits and\n     inertials of '
              'panda_like.urdf, its links drawn with meshes from the package meshed_arm (binary '
              'STL,\n     the gripper one OBJ with its MTL colours). -->\n')
    with open(os.path.join(args.out_dir, name + ".urdf"), "w") as f:
        f.write(header + text + "\n")


def write_gripper(robot, parts, package, colours, name):
    """The hand and its fingers (panda_hand's primitives) as one OBJ whose MTL gives the two
    colours; the URDF names it by a path relative to its own folder."""
    by_material = {}
    for _, material, mesh in parts:
        by_material.setdefault(material, []).append(mesh)
    write_obj(os.path.join(package, "meshes", "hand.obj"),
              [(m, join(ms)) for m, ms in by_material.items()])
    with open(os.path.join(package, "meshes", "hand.mtl"), "w") as f:
        for material in by_material:
            r, g, b, _ = colours[material].split()
            f.write("newmtl %s\nKd %s %s %s\nKa 0 0 0\nKs 0.2 0.2 0.2\nNs 40\n\n" % (material, r, g, b))
    hand = next(l for l in robot.findall("link") if l.get("name") == "panda_hand")
    visual = ET.SubElement(hand, "visual")
    ET.SubElement(ET.SubElement(visual, "geometry"), "mesh", filename=name + "/meshes/hand.obj")


if __name__ == "__main__":
    main()
