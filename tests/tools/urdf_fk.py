#!/usr/bin/env python3
"""Forward kinematics of a URDF robot from the XML alone, as tf, KDL and Pinocchio (oMf) compute
it: world_from_child = world_from_parent * origin(xyz, rpy) * motion(axis, q), with
origin = [Rz(yaw) Ry(pitch) Rx(roll) | xyz], motion = rotation about the joint's axis by q
(revolute, continuous) or translation along it by q (prismatic), nothing for fixed joints. The
root link is the world frame. Standard library only: an independent reference for the tests.

  urdf_fk.py FILE.urdf '{"joint": q, ...}'   prints {"link": [16 numbers, column-major], ...}
"""
import json
import math
import sys
import xml.etree.ElementTree as ET


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def rpy_xyz(rpy, xyz):
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, xyz[0]],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr, xyz[1]],
            [-sp, cp * sr, cp * cr, xyz[2]],
            [0.0, 0.0, 0.0, 1.0]]


def axis_angle(u, angle):
    n = math.sqrt(sum(c * c for c in u))
    x, y, z = (c / n for c in u)
    c, s, t = math.cos(angle), math.sin(angle), 1 - math.cos(angle)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y, 0.0],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x, 0.0],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c, 0.0],
            [0.0, 0.0, 0.0, 1.0]]


def numbers(element, name, default):
    if element is None or element.get(name) is None:
        return default
    return [float(v) for v in element.get(name).split()]


def main():
    robot = ET.parse(sys.argv[1]).getroot()
    q = json.loads(sys.argv[2]) if len(sys.argv) > 2 else {}
    joints = {j.find("child").get("link"): j for j in robot.findall("joint")}
    world = {}

    def frame(link):
        if link in world:
            return world[link]
        j = joints.get(link)
        if j is None:
            m = [[1.0 if i == k else 0.0 for k in range(4)] for i in range(4)]
        else:
            o = j.find("origin")
            m = matmul(frame(j.find("parent").get("link")),
                       rpy_xyz(numbers(o, "rpy", [0, 0, 0]), numbers(o, "xyz", [0, 0, 0])))
            value = q.get(j.get("name"), 0.0)
            axis = numbers(j.find("axis"), "xyz", [1, 0, 0])
            if j.get("type") in ("revolute", "continuous"):
                m = matmul(m, axis_angle(axis, value))
            elif j.get("type") == "prismatic":
                n = math.sqrt(sum(c * c for c in axis))
                shift = [[1.0 if i == k else 0.0 for k in range(4)] for i in range(4)]
                for i in range(3):
                    shift[i][3] = axis[i] / n * value
                m = matmul(m, shift)
        world[link] = m
        return m

    out = {}
    for link in robot.findall("link"):
        m = frame(link.get("name"))
        out[link.get("name")] = [m[r][c] for c in range(4) for r in range(4)]
    print(json.dumps(out))


if __name__ == "__main__":
    main()
