# Reads a BVH file with Blender's own importer and prints where Blender puts every bone, so a
# `marionette export-bvh` file can be checked against Marionette's forward kinematics. Not part of
# CI (Blender is large); run by hand:
#
#   blender --background --factory-startup --python scripts/blender_check_bvh.py -- FILE.bvh SCALE
#
# SCALE is Blender's "Scale" import option (0.01 for the centimetres export-bvh writes by default).
# Blender's importer is used with its defaults otherwise (forward -Z, up Y: the same y-up -> z-up
# turn as Marionette's importer, so positions compare directly). Output, one JSON object per line:
#   {"frame": i, "bone": NAME, "head": [x, y, z], "tail": [x, y, z]}
# in Blender world coordinates (metres), i = 0 for the file's first frame.
import builtins
import json
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
path, scale = args[0], float(args[1])

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.preferences.addon_enable(module="io_anim_bvh")
# Debian's Blender 3.4 runs on Python 3.11, where the importer's open(path, 'rU') is an error
# ("invalid mode: 'rU'"; 'U' was removed in 3.11). Give the importer an open() that drops the 'U',
# which changes nothing else about how it reads the file.
import io_anim_bvh.import_bvh as importer  # noqa: E402

importer.open = lambda file, mode="r", *a, **k: builtins.open(file, mode.replace("U", ""), *a, **k)
bpy.ops.import_anim.bvh(filepath=path, global_scale=scale, frame_start=1, use_fps_scale=False,
                        update_scene_duration=True)
armature = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
scene = bpy.context.scene
print("BLENDER-BVH bones", len(armature.pose.bones), "frames", scene.frame_start, scene.frame_end)
for frame in range(scene.frame_start, scene.frame_end + 1):
    scene.frame_set(frame)
    for bone in armature.pose.bones:
        head = armature.matrix_world @ bone.head
        tail = armature.matrix_world @ bone.tail
        print("BLENDER-BVH " + json.dumps({"frame": frame - scene.frame_start, "bone": bone.name,
                                           "head": list(head), "tail": list(tail)}))
