"""The test scene of make_test_scene.py, animated over two frames at 30 fps: the cube moves 0.4 m sideways and the
sphere rises 0.2 m, linearly, while the floor, the wall, the sky and the camera stay put. For checking an imported
sequence against Cycles frame by frame.

    blender -b --factory-startup --python tools/blender/make_test_animation.py --python tools/blender/render_sos.py -- \\
        --out DIR --frame-start 1 --frame-end 2 ...
"""

import os

import bpy

exec(open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "make_test_scene.py")).read())

scene = bpy.context.scene
scene.render.fps, scene.render.fps_base = 30, 1.0
scene.frame_start, scene.frame_end = 1, 2


def move(name, delta):
    obj = bpy.data.objects[name]
    obj.keyframe_insert("location", frame=1)
    obj.location = tuple(a + b for a, b in zip(obj.location, delta))
    obj.keyframe_insert("location", frame=2)
    for curve in obj.animation_data.action.fcurves:
        for key in curve.keyframe_points:
            key.interpolation = "LINEAR"


move("Cube", (0.4, 0.0, 0.0))
move("Sphere", (0.0, 0.0, 0.2))
scene.frame_set(1)
