# Renders a GLB headless in Blender, front view, orthographic, so it can be set beside EasyToy's
# own view of the same model (docs/painting.md). Usage:
#   blender -b -P scripts/blender_render.py -- MODEL.glb OUT.png [ortho_scale_m]
import math
import sys

import numpy

import bpy
from mathutils import Vector

# Debian 12's Blender 3.4 glTF importer still uses numpy.bool, which Debian's numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

argv = sys.argv[sys.argv.index("--") + 1:]
model, out = argv[0], argv[1]
scale = float(argv[2]) if len(argv) > 2 else 0.3

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=model)
scene = bpy.context.scene
# glTF is y-up, Blender z-up: the importer turns +y into +z, EasyToy's front (+z) into -y.
cam_data = bpy.data.cameras.new("front")
cam_data.type = "ORTHO"
cam_data.ortho_scale = scale
cam = bpy.data.objects.new("front", cam_data)
scene.collection.objects.link(cam)
cam.location = Vector((0, -2.0, 0))
cam.rotation_euler = (math.pi / 2, 0, 0)
scene.camera = cam
sun = bpy.data.lights.new("key", type="SUN")
sun.energy = 3.0
key = bpy.data.objects.new("key", sun)
key.rotation_euler = (math.radians(55), math.radians(-25), math.radians(-20))
scene.collection.objects.link(key)
world = bpy.data.worlds.new("world")
world.color = (0.87, 0.89, 0.92)
scene.world = world
scene.render.engine = "BLENDER_WORKBENCH"
scene.display.shading.light = "STUDIO"
scene.display.shading.color_type = "TEXTURE"
scene.render.resolution_x = 800
scene.render.resolution_y = 800
scene.render.filepath = out
bpy.ops.render.render(write_still=True)
