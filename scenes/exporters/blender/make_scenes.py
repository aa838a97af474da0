"""Writes this folder's scenes with Blender's bundled POV-Ray exporter (Debian: blender, whose
render_povray add-on is the one Blender ships), as a user would export them:

    blender -b --factory-startup --python scenes/exporters/blender/make_scenes.py

Blender's factory scene is the default cube, a camera and a point light. The exporter turns
radiosity on by default; povtrace does not draw radiosity yet, so the scenes here turn it off the
way a user does (scene.pov.radio_enable), except default_cube_radiosity, which keeps the default.
"""

import math
from pathlib import Path

import addon_utils
import bpy

addon_utils.enable("render_povray", default_set=True)
from render_povray import render  # noqa: E402  (the add-on is importable once enabled)

HERE = Path(__file__).resolve().parent
scene = bpy.context.scene
scene.render.engine = 'POVRAY_RENDER'
scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 320, 240, 100


def write(name, radiosity=False):
    scene.pov.radio_enable = radiosity
    render.write_pov(str(HERE / (name + '.pov')), scene)


def material(name, color, specular=0.5, roughness=0.5, metallic=0.0, mirror=0.0):
    m = bpy.data.materials.new(name)
    m.diffuse_color = (*color, 1.0)
    m.specular_intensity = specular
    m.roughness = roughness
    m.metallic = metallic
    if mirror > 0:
        m.pov_raytrace_mirror.use = True
        m.pov_raytrace_mirror.reflect_factor = mirror
        m.pov.mirror_color = (mirror, mirror, mirror)
    return m


write('default_cube_radiosity', radiosity=True)
write('default_cube')

# Primitives with materials on a ground plane, smooth and flat shading, one mirror.
bpy.data.objects['Cube'].data.materials.append(material('Red', (0.8, 0.1, 0.1)))
bpy.data.objects['Cube'].location = (0, 0, 1)
bpy.ops.mesh.primitive_plane_add(size=12, location=(0, 0, 0))
bpy.context.object.data.materials.append(material('Ground', (0.6, 0.6, 0.55), specular=0.1))
bpy.ops.mesh.primitive_uv_sphere_add(radius=1, location=(2.6, 0, 1))
bpy.ops.object.shade_smooth()
bpy.context.object.data.materials.append(material('Blue', (0.1, 0.2, 0.8), specular=0.8, roughness=0.2))
bpy.ops.mesh.primitive_cylinder_add(radius=0.7, depth=2, location=(-2.6, 0, 1))
bpy.context.object.data.materials.append(material('Green', (0.1, 0.7, 0.2)))
bpy.ops.mesh.primitive_cone_add(radius1=0.9, depth=2, location=(0, 2.6, 1))
bpy.context.object.data.materials.append(material('Gold', (0.9, 0.7, 0.2), metallic=1.0, roughness=0.3))
bpy.ops.mesh.primitive_torus_add(location=(0, -2.6, 0.3))
bpy.ops.object.shade_smooth()
bpy.context.object.data.materials.append(material('Mirror', (0.9, 0.9, 0.9), mirror=0.6))
bpy.ops.mesh.primitive_ico_sphere_add(radius=0.6, subdivisions=2, location=(2.2, 2.2, 0.6))
bpy.context.object.data.materials.append(material('Violet', (0.5, 0.1, 0.7)))
camera = bpy.data.objects['Camera']
camera.location = (9.0, -9.0, 6.5)
camera.rotation_euler = (math.radians(63), 0, math.radians(45))
write('primitives_with_materials')

# The same seen through an orthographic camera, lit by a sun instead of the point light.
camera.data.type = 'ORTHO'
camera.data.ortho_scale = 10
bpy.data.objects['Light'].data.type = 'SUN'
write('primitives_orthographic_sun')
