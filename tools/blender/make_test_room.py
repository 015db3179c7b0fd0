"""Build a box room around a camera that is off the world origin and turned 30 degrees, for checking the geometry of
an SOS rendered by render_sos.py: every pixel's point must lie on a wall. The box is given in our SOS frame (y up,
forward -z, centred on the camera), so a test knows the answer without reading Blender's conventions from here.

    blender -b --factory-startup --python tools/blender/make_test_room.py --python tools/blender/render_sos.py -- ...
"""

import math

import bpy
from mathutils import Matrix, Vector

ROOM_MIN = (-2.1, -1.3, -2.5)  # our x, y, z (meters, relative to the camera)
ROOM_MAX = (1.7, 1.1, 1.9)
CAMERA_LOCATION = (0.7, -0.4, 1.3)  # Blender world
HEADING_DEG = 30.0


def build():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    scene = bpy.context.scene
    heading = math.radians(HEADING_DEG)
    ours_to_blender = Matrix.Rotation(heading, 3, "Z") @ Matrix.Rotation(math.pi / 2, 3, "X")
    centre = Vector([(a + b) / 2 for a, b in zip(ROOM_MIN, ROOM_MAX)])
    size = [b - a for a, b in zip(ROOM_MIN, ROOM_MAX)]
    bpy.ops.mesh.primitive_cube_add(size=1.0)
    room = bpy.context.active_object
    # The unit cube scaled in our frame, then carried into Blender's.
    room.matrix_world = (Matrix.Translation(Vector(CAMERA_LOCATION) + ours_to_blender @ centre)
                         @ ours_to_blender.to_4x4() @ Matrix.Diagonal((*size, 1.0)))
    material = bpy.data.materials.new("walls")
    material.use_nodes = True
    nodes, links = material.node_tree.nodes, material.node_tree.links
    nodes.clear()
    coordinates = nodes.new("ShaderNodeTexCoord")
    texture = nodes.new("ShaderNodeTexChecker")
    texture.inputs["Scale"].default_value = 6.0
    emission = nodes.new("ShaderNodeEmission")
    output = nodes.new("ShaderNodeOutputMaterial")
    links.new(coordinates.outputs["Generated"], texture.inputs["Vector"])
    links.new(texture.outputs["Color"], emission.inputs["Color"])
    links.new(emission.outputs["Emission"], output.inputs["Surface"])
    room.data.materials.append(material)

    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(camera)
    camera.location = CAMERA_LOCATION
    camera.rotation_euler = (math.pi / 2, 0.0, heading)
    scene.camera = camera


build()
