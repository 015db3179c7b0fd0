"""Build a small Blender scene for checking sosvr against Cycles: a few textured objects all around a camera, a floor,
and a sky at infinity. Every surface is emissive (no lights, no bounces), so Cycles' colour is exact up to
anti-aliasing: what differs between its views and sosvr's is geometry and resampling, not path-tracing noise.

    blender -b --factory-startup --python tools/blender/make_test_scene.py [--python tools/blender/render_sos.py] -- ...

Blender coordinates (z up); the camera sits at (0, 0, 1.6) facing +y, which is our -z.
"""

import math

import bpy


def clear_scene():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)


def emissive(name, build_color):
    """A material whose colour is emitted as is: build_color(nodes, links) returns the colour output socket."""
    material = bpy.data.materials.new(name)
    material.use_nodes = True
    nodes, links = material.node_tree.nodes, material.node_tree.links
    nodes.clear()
    emission = nodes.new("ShaderNodeEmission")
    output = nodes.new("ShaderNodeOutputMaterial")
    links.new(build_color(nodes, links), emission.inputs["Color"])
    links.new(emission.outputs["Emission"], output.inputs["Surface"])
    return material


def checker(color1, color2, scale):
    def build(nodes, links):
        coordinates = nodes.new("ShaderNodeTexCoord")
        texture = nodes.new("ShaderNodeTexChecker")
        texture.inputs["Scale"].default_value = scale
        texture.inputs["Color1"].default_value = (*color1, 1.0)
        texture.inputs["Color2"].default_value = (*color2, 1.0)
        links.new(coordinates.outputs["Object"], texture.inputs["Vector"])
        return texture.outputs["Color"]
    return build


def gradient(color1, color2):
    def build(nodes, links):
        coordinates = nodes.new("ShaderNodeTexCoord")
        separate = nodes.new("ShaderNodeSeparateXYZ")
        ramp = nodes.new("ShaderNodeValToRGB")
        ramp.color_ramp.elements[0].color = (*color1, 1.0)
        ramp.color_ramp.elements[1].color = (*color2, 1.0)
        ramp.color_ramp.elements[0].position, ramp.color_ramp.elements[1].position = -1.0, 1.0
        links.new(coordinates.outputs["Object"], separate.inputs["Vector"])
        links.new(separate.outputs["Z"], ramp.inputs["Fac"])
        return ramp.outputs["Color"]
    return build


def add(mesh_op, material, **kwargs):
    mesh_op(**kwargs)
    obj = bpy.context.active_object
    obj.data.materials.append(material)
    return obj


def build():
    clear_scene()
    scene = bpy.context.scene
    add(bpy.ops.mesh.primitive_plane_add, emissive("floor", checker((0.05, 0.05, 0.06), (0.6, 0.55, 0.45), 2.0)),
        size=12.0, location=(0.0, 0.0, 0.0))
    add(bpy.ops.mesh.primitive_cube_add, emissive("cube", checker((0.8, 0.1, 0.1), (0.9, 0.8, 0.2), 4.0)),
        size=0.8, location=(0.3, 2.2, 1.2), rotation=(0.0, 0.0, math.radians(30)))
    add(bpy.ops.mesh.primitive_uv_sphere_add, emissive("sphere", checker((0.1, 0.3, 0.9), (0.9, 0.9, 0.9), 6.0)),
        radius=0.45, segments=64, ring_count=32, location=(-1.6, 0.9, 1.5))
    add(bpy.ops.mesh.primitive_cylinder_add, emissive("pillar", gradient((0.1, 0.6, 0.2), (0.9, 0.9, 0.5))),
        radius=0.25, depth=2.4, vertices=64, location=(1.8, -1.2, 1.2))
    add(bpy.ops.mesh.primitive_cube_add, emissive("wall", checker((0.3, 0.3, 0.35), (0.75, 0.75, 0.8), 3.0)),
        size=1.0, location=(0.0, -4.5, 1.5), scale=(3.0, 0.1, 1.5))
    add(bpy.ops.mesh.primitive_torus_add, emissive("ring", checker((0.9, 0.4, 0.0), (0.2, 0.0, 0.3), 5.0)),
        major_radius=0.4, minor_radius=0.1, location=(-1.2, -1.6, 0.9), rotation=(math.radians(70), 0.0, 0.0))

    # The sky: a vertical gradient emitted by the world, seen wherever a ray leaves the scene (depth infinity).
    world = bpy.data.worlds.new("sky")
    world.use_nodes = True
    nodes, links = world.node_tree.nodes, world.node_tree.links
    nodes.clear()
    coordinates = nodes.new("ShaderNodeTexCoord")
    separate = nodes.new("ShaderNodeSeparateXYZ")
    ramp = nodes.new("ShaderNodeValToRGB")
    ramp.color_ramp.elements[0].color = (0.55, 0.7, 0.9, 1.0)
    ramp.color_ramp.elements[1].color = (0.1, 0.25, 0.65, 1.0)
    background = nodes.new("ShaderNodeBackground")
    output = nodes.new("ShaderNodeOutputWorld")
    links.new(coordinates.outputs["Generated"], separate.inputs["Vector"])
    links.new(separate.outputs["Z"], ramp.inputs["Fac"])
    links.new(ramp.outputs["Color"], background.inputs["Color"])
    links.new(background.outputs["Background"], output.inputs["Surface"])
    world.cycles.sampling_method = "NONE"  # nothing is lit: no importance map to build per render
    scene.world = world

    camera_data = bpy.data.cameras.new("camera")
    camera = bpy.data.objects.new("camera", camera_data)
    scene.collection.objects.link(camera)
    camera.location = (0.0, 0.0, 1.6)
    camera.rotation_euler = (math.pi / 2, 0.0, 0.0)
    scene.camera = camera
    scene.view_settings.view_transform = "Standard"


build()
