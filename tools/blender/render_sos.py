"""Render a Stacked OmniStereo capture of the open Blender scene with Cycles, and optionally perspective ground truth.

    blender -b scene.blend --python tools/blender/render_sos.py -- --out DIR [options]

The SOS is centred at the scene's active camera location, levelled, facing the camera's horizontal heading (our -z).
Writes into DIR (replaced only when every render succeeded):
  blender_sos.json        what was rendered: rho, lambda, radius profile, the files, the views (read by
                          `sosvr import-blender DIR --out SOSDIR`)
  {top,bottom}_{L,R}.exr  four equirectangular panoramas (OpenEXR multilayer, float: Combined + Depth)
  {top,bottom}_{L,R}_depth.exr   the same cameras' Z pass at one sample per pixel centre (unfiltered depth)
  views/<name>.exr, views/<name>_depth.exr   perspective views at the eye poses of --views (our convention)

With --frame-start A --frame-end B it renders the animation's frames A to B instead, each as above into
frames/00000/, frames/00001/, ... (its views at the same eye poses, the truth of that frame), and writes
blender_sequence.json (the frame rate, the frames' folders), which `sosvr import-blender` turns into an SOS
image sequence with ground truth per frame. The rig stays where the camera is at frame A: the scene moves, not the
capture.

Blender is Z-up: our (x, y, z) is Blender's (x, -z, y) before the heading; its equirect then matches DESIGN.md's.
Tested with Debian's Blender 3.4 (panorama settings under `camera.data.cycles`).
"""

import argparse
import csv
import json
import math
import os
import shutil
import sys
import time

import bpy
from mathutils import Matrix, Quaternion, Vector

PANORAMAS = (("top", 1, "L"), ("top", 1, "R"), ("bottom", -1, "L"), ("bottom", -1, "R"))
BACKGROUND_DEPTH = 1.0e10  # what Cycles writes where a ray hits nothing


def fail(message):
    print(f"render_sos.py: {message}", file=sys.stderr)
    sys.exit(1)


def parse_size(text):
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        fail(f"size '{text}' is not WxH")
    if w <= 0 or h <= 0 or w > 65536 or h > 65536:
        fail(f"size '{text}' must be positive and at most 65536")
    return w, h


def parse_floats(text, count, what):
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        values = []
    if len(values) != count or not all(math.isfinite(v) for v in values):
        fail(f"{what} '{text}' needs {count} comma-separated numbers")
    return values


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="render_sos.py", description=__doc__.split("\n")[0])
    p.add_argument("--out", required=True, help="output folder (replaced only when complete)")
    p.add_argument("--size", default="2048x1024", help="panorama size WxH (w = 2h)")
    p.add_argument("--samples", type=int, default=64, help="Cycles samples per pixel for colour")
    p.add_argument("--filter-width", type=float, default=1.5, help="colour pixel filter width in pixels (Blender's default)")
    p.add_argument("--radius", type=float, default=0.20, help="SOS radius rho in meters (interocular distance is 2 rho)")
    p.add_argument("--half-height", type=float, default=0.10, help="SOS half height lambda in meters")
    p.add_argument("--pole-merge", default="", metavar="FROM,TO", help="merge the eyes between these elevations (degrees)")
    p.add_argument("--views", default="", help="CSV of eye poses (name,t,px,py,pz,qx,qy,qz,qw): also render perspective views")
    p.add_argument("--view-size", default="256x256", help="perspective view size WxH")
    p.add_argument("--view-fov", default="-45,45,45,-45", help="perspective field of view L,R,U,D in degrees")
    p.add_argument("--seed", type=int, default=1, help="Cycles sampling seed")
    p.add_argument("--frame-start", type=int, help="render the animation from this frame (with --frame-end)")
    p.add_argument("--frame-end", type=int, help="render the animation up to this frame, included")
    a = p.parse_args(argv)
    if (a.frame_start is None) != (a.frame_end is None):
        fail("--frame-start and --frame-end go together")
    if a.frame_start is not None and not (a.frame_start <= a.frame_end and a.frame_end - a.frame_start < 100000):
        fail(f"--frame-end {a.frame_end} must be at or after --frame-start {a.frame_start} (at most 100000 frames)")
    a.width, a.height = parse_size(a.size)
    a.view_width, a.view_height = parse_size(a.view_size)
    a.fov_deg = parse_floats(a.view_fov, 4, "--view-fov")
    left, right, up, down = a.fov_deg
    if not (-90 < left < right < 90 and -90 < down < up < 90):
        fail(f"--view-fov '{a.view_fov}' needs -90 < L < R < 90 and -90 < D < U < 90")
    if a.samples < 1:
        fail("--samples must be at least 1")
    if not (a.filter_width > 0):
        fail("--filter-width must be positive")
    if not (a.radius >= 0 and a.half_height >= 0 and math.isfinite(a.radius) and math.isfinite(a.half_height)):
        fail("--radius and --half-height must be finite and >= 0")
    a.pole_merge_deg = parse_floats(a.pole_merge, 2, "--pole-merge") if a.pole_merge else None
    if a.pole_merge_deg and not (0 <= a.pole_merge_deg[0] < a.pole_merge_deg[1] <= 90):
        fail(f"--pole-merge '{a.pole_merge}' needs 0 <= FROM < TO <= 90")
    return a


def read_views(path):
    """Eye poses in our convention; names default to view_0000, view_0001, ..."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(line for line in f if line.strip() and not line.startswith("#")))
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if not rows:
        fail(f"{path}: empty (no header line)")
    header = [c.strip() for c in rows[0]]
    needed = ["px", "py", "pz", "qx", "qy", "qz", "qw"]
    for column in needed:
        if column not in header:
            fail(f"{path}:1: header lacks column {column}")
    views = []
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            fail(f"{path}:{line}: {len(row)} fields, the header has {len(header)}")
        fields = dict(zip(header, (v.strip() for v in row)))
        try:
            values = [float(fields[c]) for c in needed]
        except ValueError:
            fail(f"{path}:{line}: a pose field is not a number")
        if not all(math.isfinite(v) for v in values):
            fail(f"{path}:{line}: a pose field is not finite")
        q = values[3:]
        norm = math.sqrt(sum(v * v for v in q))
        if abs(norm - 1.0) > 1e-3:
            fail(f"{path}:{line}: quaternion norm {norm:.6f} is not 1")
        name = fields.get("name") or f"view_{len(views):04d}"
        if "/" in name or "\\" in name or name.startswith("."):
            fail(f"{path}:{line}: view name '{name}' is not a plain file name")
        views.append({"name": name, "position": values[:3], "orientation_xyzw": [v / norm for v in q]})
    if not views:
        fail(f"{path}: no poses")
    return views


class SosFrame:
    """Maps our world frame (y up, looking along -z) to Blender's world: a rotation about x by 90 degrees (our -z is
    Blender's +y), then the camera's heading about Blender's z, then the camera's location."""

    def __init__(self, camera):
        self.centre = camera.matrix_world.translation.copy()
        forward = camera.matrix_world.to_3x3() @ Vector((0.0, 0.0, -1.0))
        self.heading = math.atan2(-forward.x, forward.y) if math.hypot(forward.x, forward.y) > 1e-9 else 0.0
        self.rotation = Matrix.Rotation(self.heading, 3, "Z") @ Matrix.Rotation(math.pi / 2, 3, "X")

    def camera_matrix(self, position, orientation_xyzw):
        # A Blender camera looks down its local -z with +y up, as our eye does: its rotation is ours, re-expressed.
        x, y, z, w = orientation_xyzw
        rotation = self.rotation @ Quaternion((w, x, y, z)).to_matrix()
        m = rotation.to_4x4()
        m.translation = self.centre + self.rotation @ Vector(position)
        return m


def configure_cycles(scene, args):
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.use_adaptive_sampling = False  # the same samples everywhere: repeatable
    scene.cycles.seed = args.seed
    scene.cycles.use_denoising = False  # Debian's Blender is built without OpenImageDenoise
    scene.render.resolution_percentage = 100
    scene.render.pixel_aspect_x = scene.render.pixel_aspect_y = 1.0
    scene.render.film_transparent = False
    scene.render.use_border = False
    # Persistent data would sync the scene once for all renders, but Cycles 3.4 then keeps stale camera data: a
    # perspective view after the panoramas came out rolled by a quarter degree (tests/blender found it).
    scene.render.use_persistent_data = False
    settings = scene.render.image_settings
    settings.file_format = "OPEN_EXR_MULTILAYER"
    settings.color_depth = "32"
    settings.exr_codec = "ZIP"
    # Only the active view layer renders: its name prefixes the EXR channels ("ViewLayer.Depth.Z").
    scene.render.use_single_layer = True
    bpy.context.view_layer.use_pass_z = True


def set_quality(scene, args, depth_only):
    """Colour: the user's samples and filter. Depth: one sample at the pixel centre, because Cycles averages its Z
    pass over samples, which at a silhouette gives a distance that lies on neither surface. The depth render needs no
    lighting, so the world's importance map (seconds per render for a large HDRI) is skipped."""
    world = scene.world.cycles if scene.world else None
    if depth_only:
        scene.cycles.samples = 1
        scene.cycles.filter_width = 0.01
        scene.cycles.max_bounces = 0
        if world:
            set_quality.world_sampling = world.sampling_method
            world.sampling_method = "NONE"
    else:
        scene.cycles.samples = args.samples
        scene.cycles.filter_width = args.filter_width
        scene.cycles.max_bounces = set_quality.max_bounces
        if world and set_quality.world_sampling:
            world.sampling_method = set_quality.world_sampling


def render_to(scene, path):
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)


def make_sos_camera(scene, args):
    data = bpy.data.cameras.new("sos_camera")
    data.type = "PANO"
    data.cycles.panorama_type = "EQUIRECTANGULAR"
    data.cycles.latitude_min, data.cycles.latitude_max = -math.pi / 2, math.pi / 2
    data.cycles.longitude_min, data.cycles.longitude_max = -math.pi, math.pi
    data.clip_start, data.clip_end = 1e-4, 1e9
    data.stereo.convergence_mode = "PARALLEL"
    data.stereo.interocular_distance = 2.0 * args.radius
    data.stereo.use_spherical_stereo = True
    data.stereo.use_pole_merge = args.pole_merge_deg is not None
    if args.pole_merge_deg:
        data.stereo.pole_merge_angle_from = math.radians(args.pole_merge_deg[0])
        data.stereo.pole_merge_angle_to = math.radians(args.pole_merge_deg[1])
    camera = bpy.data.objects.new("sos_camera", data)
    scene.collection.objects.link(camera)
    return camera


def make_view_camera(scene, args):
    """A perspective camera with the asymmetric field of view L, R, U, D (see Blender's camera viewplane: with the
    sensor fitted horizontally, shifts are fractions of the image width, and the pixel aspect sets the vertical
    extent), and the pixel aspect (x, y) its renders need."""
    left, right, up, down = (math.tan(math.radians(v)) for v in args.fov_deg)
    width_tan, height_tan = right - left, up - down
    data = bpy.data.cameras.new("view_camera")
    data.type = "PERSP"
    data.sensor_fit = "HORIZONTAL"
    data.lens = 50.0
    data.sensor_width = data.lens * width_tan
    data.shift_x = 0.5 * (right + left) / width_tan
    data.shift_y = 0.5 * (up + down) / width_tan
    data.clip_start, data.clip_end = 1e-4, 1e9
    # Vertical extent = width_tan * (H / W) * (pixel_aspect_y / pixel_aspect_x): set the aspect that gives height_tan.
    ycor = height_tan * args.view_width / (width_tan * args.view_height)
    camera = bpy.data.objects.new("view_camera", data)
    scene.collection.objects.link(camera)
    return camera, ((1.0, ycor) if ycor >= 1.0 else (1.0 / ycor, 1.0))


def fps_text(scene):
    """The scene's frame rate as sos.json writes it: "30" or a rational such as "30000/1001" (fps / fps_base)."""
    base = scene.render.fps_base
    if abs(base - 1.0) < 1e-9:
        return str(scene.render.fps)
    numerator, denominator = round(scene.render.fps * 1000), round(base * 1000)
    divisor = math.gcd(numerator, denominator)
    return f"{numerator // divisor}/{denominator // divisor}"


def render_frame(scene, args, frame, cameras, views, folder):
    """The four panoramas and the views of the scene as it is now into `folder`; returns its blender_sos.json."""
    sos_camera, (view_camera, view_aspect) = cameras[0], cameras[1] or (None, None)
    # The four panoramas: Blender's stereo pair around a ring centre at +-lambda; _L is e = -1, _R is e = +1.
    scene.render.use_multiview = True
    scene.render.views_format = "STEREO_3D"
    scene.render.image_settings.views_format = "INDIVIDUAL"
    scene.render.resolution_x, scene.render.resolution_y = args.width, args.height
    scene.render.pixel_aspect_x = scene.render.pixel_aspect_y = 1.0
    scene.camera = sos_camera
    panoramas = {}
    for plane, sign, _ in PANORAMAS[::2]:
        sos_camera.matrix_world = frame.camera_matrix((0.0, sign * args.half_height, 0.0), (0.0, 0.0, 0.0, 1.0))
        for depth_only, suffix in ((False, ""), (True, "_depth")):
            set_quality(scene, args, depth_only)
            render_to(scene, os.path.join(folder, f"{plane}{suffix}.exr"))
    for plane, _, eye in PANORAMAS:
        side = "left" if eye == "L" else "right"
        panoramas[f"{plane}_{side}"] = {"color": f"{plane}_{eye}.exr", "depth": f"{plane}_depth_{eye}.exr"}
        for key in ("color", "depth"):
            if not os.path.exists(os.path.join(folder, panoramas[f"{plane}_{side}"][key])):
                fail(f"Blender did not write {panoramas[f'{plane}_{side}'][key]} (multiview file naming changed?)")

    manifest = {
        "format": "blender_sos",
        "version": 1,
        "blender": bpy.app.version_string,
        "blend_file": bpy.data.filepath,
        "radius": args.radius,
        "half_height": args.half_height,
        "radius_profile": "pole_merge" if args.pole_merge_deg else "constant",
        "depth": "distance_from_ring_centre",  # Cycles' panoramic Z: |P - C|, background 1e10
        "background_depth": BACKGROUND_DEPTH,
        "size": [args.width, args.height],
        "view_layer": bpy.context.view_layer.name,
        "samples": args.samples,
        "filter_width": args.filter_width,
        "centre_blender": list(frame.centre),
        "heading_rad": frame.heading,
        "panoramas": panoramas,
    }
    if args.pole_merge_deg:
        manifest["pole_merge_deg"] = args.pole_merge_deg

    if views:
        scene.render.use_multiview = False
        scene.render.resolution_x, scene.render.resolution_y = args.view_width, args.view_height
        scene.render.pixel_aspect_x, scene.render.pixel_aspect_y = view_aspect
        scene.camera = view_camera
        os.makedirs(os.path.join(folder, "views"))
        rendered = []
        for view in views:
            view_camera.matrix_world = frame.camera_matrix(view["position"], view["orientation_xyzw"])
            for depth_only, suffix in ((False, ""), (True, "_depth")):
                set_quality(scene, args, depth_only)
                render_to(scene, os.path.join(folder, "views", view["name"] + suffix + ".exr"))
            rendered.append(dict(view, color=f"views/{view['name']}.exr", depth=f"views/{view['name']}_depth.exr"))
        manifest["views"] = {
            "width": args.view_width,
            "height": args.view_height,
            "fov_deg": args.fov_deg,
            "depth": "camera_z",  # Cycles' perspective Z: distance along the view axis, background 1e10
            "poses": rendered,
        }
    return manifest


def write_json(path, document):
    with open(path, "w") as f:
        json.dump(document, f, indent=2)
        f.write("\n")


def main():
    args = parse_args()
    scene = bpy.context.scene
    if scene.camera is None:
        fail("the scene has no active camera (its location is the SOS centre)")
    views = read_views(args.views) if args.views else []
    if args.frame_start is not None:
        scene.frame_set(args.frame_start)
    bpy.context.view_layer.update()  # matrix_world follows a script's location/rotation only after an update
    frame = SosFrame(scene.camera)  # fixed for a sequence: the rig does not follow an animated camera
    out = os.path.abspath(args.out)
    staging = out + ".partial"
    shutil.rmtree(staging, ignore_errors=True)
    os.makedirs(staging)
    configure_cycles(scene, args)
    set_quality.max_bounces, set_quality.world_sampling = scene.cycles.max_bounces, None  # the scene's own settings
    started = time.monotonic()
    cameras = (make_sos_camera(scene, args), make_view_camera(scene, args) if views else None)

    if args.frame_start is None:
        write_json(os.path.join(staging, "blender_sos.json"), render_frame(scene, args, frame, cameras, views, staging))
        what = "4 panoramas"
    else:
        folders = []
        numbers = range(args.frame_start, args.frame_end + 1)
        for index, number in enumerate(numbers):
            scene.frame_set(number)
            folders.append(f"frames/{index:05d}")
            folder = os.path.join(staging, folders[-1])
            os.makedirs(folder)
            manifest = render_frame(scene, args, frame, cameras, views, folder)
            manifest["frame"] = number
            write_json(os.path.join(folder, "blender_sos.json"), manifest)
            print(f"render_sos.py: frame {number} ({index + 1} of {len(numbers)}) in {time.monotonic() - started:.1f} s", flush=True)
        write_json(os.path.join(staging, "blender_sequence.json"), {
            "format": "blender_sos_sequence",
            "version": 1,
            "blender": bpy.app.version_string,
            "blend_file": bpy.data.filepath,
            "fps": fps_text(scene),
            "frame_start": args.frame_start,
            "frame_end": args.frame_end,
            "frames": folders,
        })
        what = f"{len(folders)} frames of 4 panoramas"
    shutil.rmtree(out, ignore_errors=True)
    os.replace(staging, out)
    total = time.monotonic() - started
    print(f"render_sos.py: wrote {out}: {what} {args.width}x{args.height} ({args.samples} samples), {len(views)} views "
          f"{args.view_width}x{args.view_height} per frame, in {total:.1f} s")

main()
