#!/usr/bin/env python3
"""An independent glTF 2.0 reader for the asset tests: pygltflib for the document, numpy for the
buffers and the maths; nothing of Marionette. Prints one JSON object.

  gltf_read.py joints FILE        the first skin's joints: their world positions (glTF's own
                                  frame, y-up) at every key time of the first animation, from the
                                  node hierarchy with each channel's key values at that time
  gltf_read.py skin FILE SECONDS  the first skinned mesh's vertex positions at SECONDS of the
                                  first animation (LINEAR: lerp, quaternion slerp; STEP), skinned
                                  as the glTF spec says: sum_j w_j * world_j * inverseBind_j * p
"""
import base64
import json
import os
import sys
import urllib.parse

import numpy as np
import pygltflib

COMPONENTS = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def load(path):
    g = pygltflib.GLTF2().load(path)
    blob = g.binary_blob()
    buffers = []
    for b in g.buffers:
        if b.uri is None:
            buffers.append(blob)
        elif b.uri.startswith("data:"):
            buffers.append(base64.b64decode(b.uri.split(",", 1)[1]))
        else:
            with open(os.path.join(os.path.dirname(path), urllib.parse.unquote(b.uri)), "rb") as f:
                buffers.append(f.read())
    return g, buffers


def accessor(g, buffers, index):
    a = g.accessors[index]
    view = g.bufferViews[a.bufferView]
    dtype = np.dtype(COMPONENTS[a.componentType])
    width = WIDTH[a.type]
    stride = view.byteStride or dtype.itemsize * width
    start = (view.byteOffset or 0) + (a.byteOffset or 0)
    data = buffers[view.buffer]
    out = np.empty((a.count, width), dtype=np.float64)
    for i in range(a.count):
        out[i] = np.frombuffer(data, dtype=dtype, count=width, offset=start + i * stride)
    if a.normalized and dtype.kind in "ui":
        out /= np.iinfo(dtype).max
    return out


def quat_matrix(q):
    x, y, z, w = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def node_local(node, t, r, s):
    if node.matrix:
        return np.array(node.matrix, dtype=np.float64).reshape(4, 4).T
    m = np.eye(4)
    m[:3, :3] = quat_matrix(np.array(r)) @ np.diag(s)
    m[:3, 3] = t
    return m


def slerp(a, b, s):
    d = np.dot(a, b)
    if d < 0:
        b, d = -b, -d
    if d > 0.9995:
        q = a + s * (b - a)
        return q / np.linalg.norm(q)
    theta = np.arccos(min(d, 1.0))
    return (np.sin((1 - s) * theta) * a + np.sin(s * theta) * b) / np.sin(theta)


def sample(times, values, interpolation, path, t):
    if t <= times[0]:
        return values[0]
    if t >= times[-1]:
        return values[-1]
    k = int(np.searchsorted(times, t, side="right")) - 1
    if interpolation == "STEP" or times[k] == t:
        return values[k]
    s = (t - times[k]) / (times[k + 1] - times[k])
    if path == "rotation":
        return slerp(values[k], values[k + 1], s)
    return values[k] + s * (values[k + 1] - values[k])


def world_matrices(g, buffers, t):
    """Every node's world matrix with the first animation at time t (None: the rest pose)."""
    trs = []
    for n in g.nodes:
        trs.append([np.array(n.translation or [0, 0, 0], float), np.array(n.rotation or [0, 0, 0, 1], float),
                    np.array(n.scale or [1, 1, 1], float)])
    if t is not None and g.animations:
        anim = g.animations[0]
        for ch in anim.channels:
            sm = anim.samplers[ch.sampler]
            times = accessor(g, buffers, sm.input)[:, 0]
            values = accessor(g, buffers, sm.output)
            which = {"translation": 0, "rotation": 1, "scale": 2}.get(ch.target.path)
            if which is not None:
                trs[ch.target.node][which] = sample(times, values, sm.interpolation, ch.target.path, t)
    parent = {}
    for i, n in enumerate(g.nodes):
        for c in n.children or []:
            parent[c] = i
    world = [None] * len(g.nodes)

    def get(i):
        if world[i] is None:
            local = node_local(g.nodes[i], *trs[i])
            world[i] = local if i not in parent else get(parent[i]) @ local
        return world[i]
    return [get(i) for i in range(len(g.nodes))]


def key_times(g, buffers):
    times = set()
    if g.animations:
        for sm in g.animations[0].samplers:
            times.update(accessor(g, buffers, sm.input)[:, 0].tolist())
    return sorted(times)


def joints(path):
    g, buffers = load(path)
    skin = g.skins[0]
    out = {"joints": [g.nodes[j].name for j in skin.joints], "times": [], "positions": []}
    for t in key_times(g, buffers) or [None]:
        world = world_matrices(g, buffers, t)
        out["times"].append(t)
        out["positions"].append([world[j][:3, 3].tolist() for j in skin.joints])
    print(json.dumps(out))


def skin(path, seconds):
    g, buffers = load(path)
    node = next(n for n in g.nodes if n.skin is not None and n.mesh is not None)
    sk = g.skins[node.skin]
    world = world_matrices(g, buffers, seconds)
    inverse_bind = accessor(g, buffers, sk.inverseBindMatrices).reshape(-1, 4, 4).transpose(0, 2, 1)
    joint_matrices = [world[j] @ inverse_bind[k] for k, j in enumerate(sk.joints)]
    positions = []
    for prim in g.meshes[node.mesh].primitives:
        p = accessor(g, buffers, prim.attributes.POSITION)
        js = accessor(g, buffers, prim.attributes.JOINTS_0).astype(int)
        ws = accessor(g, buffers, prim.attributes.WEIGHTS_0)
        for i in range(len(p)):
            m = sum(ws[i][k] * joint_matrices[js[i][k]] for k in range(4))
            positions.append((m @ np.append(p[i], 1.0))[:3].tolist())
    print(json.dumps({"time": seconds, "positions": positions}))


if __name__ == "__main__":
    if sys.argv[1] == "joints":
        joints(sys.argv[2])
    else:
        skin(sys.argv[2], float(sys.argv[3]))
