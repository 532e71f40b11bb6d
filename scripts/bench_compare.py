#!/usr/bin/python3
"""Voxscope against VTK 9.1 on the same machine, in the same run, doing the same work.

For every dataset and mode it times `voxscope bench`, VTK's vtkGPUVolumeRayCastMapper and VTK's
vtkFixedPointVolumeRayCastMapper (the CPU ray caster) with the same volume, camera orbit, image
size, sample step, transfer function and Phong parameters, prints one Markdown table of the
median ms per frame, writes it as JSON, and saves a side-by-side picture of each renderer's
first frame (voxscope | VTK GPU | VTK CPU) so a person can see that the work is the same.

Run it with Debian's /usr/bin/python3 (python3-vtk9; no pip packages). It re-runs itself under
xvfb-run so that VTK renders offscreen on Mesa llvmpipe, the same OpenGL as voxscope's headless
context on a machine without a GPU. `make bench-compare` is the usual way in.

How the two worlds are matched (contracts sections 1-2, src/core/scene/camera.cpp,
src/core/cpu/cpu_ray_marcher.cpp):
- Voxscope's local space is the volume centred at the origin with its longest physical side 1.
  VTK gets the volume in physical units (spacing as in the file), centred the same way with voxel
  i's centre at (i + 0.5) * spacing - size / 2, and every camera length is scaled by the longest
  physical side L: the same scene, L times larger. Voxel (0,0,0) sits at the (-x,-y,-z) corner in
  both (vtkImageReader2 with FileLowerLeft on keeps the file's x, y, z order).
- Camera: position = L * distance * (sin az cos el, sin el, cos az cos el), focal point the
  centre, view-up +Y, vertical view angle = fov; the clipping range holds the whole volume.
- Step: SampleDistance = step * smallest spacing; opacity is per one voxel of the smallest
  spacing, which is VTK's ScalarOpacityUnitDistance = smallest spacing.
- Transfer function: one ParaView preset; its x range maps onto the value domain, [0, 255] for
  8-bit data and [min, max] of the volume for 16-bit data. VTK's colour and opacity functions are
  built from the same file's points. MIP classifies the maximum through the same function.
- Phong: voxscope bench does not expose the Phong parameters; its defaults are VTK's
  vtkVolumeProperty defaults (ambient 0.1, diffuse 0.7, specular 0.2, power 10), set explicitly
  here, with one white headlight and two-sided lighting.
"""

import argparse
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATASETS = ["foot", "bonsai", "cthead16", "pancreas16"]
# Mode name -> (voxscope --mode, voxscope --shading).
MODES = {"mip": ("mip", "off"), "dvr": ("dvr", "off"), "dvr-shaded": ("dvr", "on")}
RENDERERS = ["voxscope", "voxscope-cpu", "vtk-gpu", "vtk-cpu"]
LABELS = {"voxscope": "voxscope", "voxscope-cpu": "voxscope fast CPU",
          "vtk-gpu": "VTK GPU ray cast", "vtk-cpu": "VTK FixedPoint CPU"}
# voxscope's renderers: name -> extra voxscope flags.
VOXSCOPE_RENDERERS = {"voxscope": [], "voxscope-cpu": ["--renderer", "cpu"]}
# -noreset: an X server resets when its last client leaves, and refuses connections meanwhile.
XVFB_ARGS = "-screen 0 1024x768x24 -noreset"


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--voxscope", default=os.path.join(REPO, "build", "voxscope"))
    p.add_argument("--data", default=os.path.join(REPO, "..", "shared", "data"))
    p.add_argument("--out", default=os.path.join(REPO, "build", "bench-compare"))
    p.add_argument("--tf", default=os.path.join(REPO, "bench", "compare", "ramp25.json"),
                   help="ParaView preset used by every renderer")
    p.add_argument("--datasets", default=",".join(DATASETS),
                   help="comma-separated names of ../shared/data/NAME.raw")
    p.add_argument("--modes", default=",".join(MODES), help="from " + ",".join(MODES))
    p.add_argument("--frames", type=int, default=5, help="timed frames after one warm-up")
    p.add_argument("--gpu-shaded-frames", type=int, default=0,
                   help="timed frames for VTK GPU in dvr-shaded (~2 s each); 0: --frames")
    p.add_argument("--size", default="512x512")
    p.add_argument("--step", type=float, default=0.5, help="sample distance in voxels")
    p.add_argument("--azimuth", type=float, default=30.0)
    p.add_argument("--elevation", type=float, default=20.0)
    p.add_argument("--distance", type=float, default=3.2, help="in longest sides")
    p.add_argument("--fov", type=float, default=30.0)
    p.add_argument("--voxscope-args", default="",
                   help="extra flags for voxscope bench and render, e.g. '--pipeline compute'")
    p.add_argument("--renderers", default=",".join(RENDERERS), help="a subset of " +
                   ",".join(RENDERERS))
    args = p.parse_args()
    args.datasets = [d for d in args.datasets.split(",") if d]
    args.modes = [m for m in args.modes.split(",") if m]
    args.renderers = [r for r in args.renderers.split(",") if r]
    for m in args.modes:
        if m not in MODES:
            p.error(f"--modes: unknown mode '{m}', expected one of {', '.join(MODES)}")
    for r in args.renderers:
        if r not in RENDERERS:
            p.error(f"--renderers: unknown renderer '{r}', expected one of {', '.join(RENDERERS)}")
    args.width, args.height = (int(v) for v in args.size.split("x"))
    return args


def rerun_under_xvfb():
    """VTK needs an X display; Xvfb's gives it Mesa llvmpipe whatever GPU the machine has."""
    if os.environ.get("VOXSCOPE_BENCH_COMPARE_XVFB") == "1":
        return
    if not shutil.which("xvfb-run"):
        sys.exit("bench_compare: xvfb-run is missing (Debian package xvfb)")
    env = dict(os.environ, VOXSCOPE_BENCH_COMPARE_XVFB="1")
    # -a alone starts at display 99 and races other xvfb-runs (test suites) for it: a shared
    # display dies with its owner. Start the search somewhere unlikely instead.
    display = str(200 + os.getpid() % 700)
    command = ["xvfb-run", "-a", "-n", display, "-s", XVFB_ARGS, sys.executable,
               os.path.abspath(__file__)]
    sys.exit(subprocess.call(command + sys.argv[1:], env=env))


# ---------------------------------------------------------------------------------------------
# Volumes and the transfer function


def read_raw_header(path):
    """The assignment's raw layout (contracts section 3): 'X Y Z', 'sx sy sz', then voxels."""
    with open(path, "rb") as f:
        line1, line2 = f.readline(), f.readline()
        header_size = f.tell()
    dims = [int(v) for v in line1.split()]
    spacing = [float(v) for v in line2.split()]
    payload = os.path.getsize(path) - header_size
    voxels = dims[0] * dims[1] * dims[2]
    if payload not in (voxels, 2 * voxels):
        sys.exit(f"bench_compare: {path}: expected {voxels} or {2 * voxels} bytes of voxels, "
                 f"found {payload}")
    return dims, spacing, header_size, 8 if payload == voxels else 16


def load_volume(vtk, path):
    """The volume as vtkImageData in physical units, centred at the origin like voxscope's box."""
    dims, spacing, header_size, bits = read_raw_header(path)
    reader = vtk.vtkImageReader2()
    reader.SetFileName(path)
    reader.SetHeaderSize(header_size)
    reader.SetFileDimensionality(3)
    reader.SetDataExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1)
    reader.SetDataSpacing(*spacing)
    # Voxel i's centre at (i + 0.5) * spacing - size / 2: the box [-size / 2, size / 2] holds
    # whole voxels, as in voxscope (VTK's own bounds stop at the outer voxel centres).
    reader.SetDataOrigin(*[-0.5 * n * s + 0.5 * s for n, s in zip(dims, spacing)])
    if bits == 8:
        reader.SetDataScalarTypeToUnsignedChar()
    else:
        reader.SetDataScalarTypeToUnsignedShort()
        reader.SetDataByteOrderToLittleEndian()
    reader.SetFileLowerLeft(True)  # otherwise VTK flips y: row 0 of the file must stay at y = 0
    reader.Update()
    image = reader.GetOutput()
    low, high = (0.0, 255.0) if bits == 8 else image.GetScalarRange()  # contracts section 2
    if high <= low:
        high = low + 1.0
    return {"image": image, "dims": dims, "spacing": spacing, "bits": bits,
            "domain": (low, high), "longest": max(n * s for n, s in zip(dims, spacing))}


def read_preset(path):
    """The first preset of a ParaView preset file: (rgb points, opacity points), x in 0..1."""
    with open(path) as f:
        preset = json.load(f)
    if isinstance(preset, list):
        preset = preset[0]
    rgb = [preset["RGBPoints"][i:i + 4] for i in range(0, len(preset["RGBPoints"]), 4)]
    if "Points" in preset:
        alpha = [preset["Points"][i:i + 4] for i in range(0, len(preset["Points"]), 4)]
    else:
        alpha = [[rgb[0][0], 0.0, 0.5, 0.0], [rgb[-1][0], 1.0, 0.5, 0.0]]  # the default ramp
    # Voxscope maps the x range of the points onto its 256 entries (contracts section 2).
    xs = [p[0] for p in rgb + alpha]
    x0, x1 = min(xs), max(xs)
    rgb = [[(p[0] - x0) / (x1 - x0)] + p[1:] for p in rgb]
    alpha = [[(p[0] - x0) / (x1 - x0)] + p[1:] for p in alpha]
    return rgb, alpha


def vtk_transfer_functions(vtk, preset, domain):
    rgb, alpha = preset
    low, high = domain
    colour = vtk.vtkColorTransferFunction()
    colour.SetColorSpaceToRGB()
    for x, r, g, b in rgb:
        colour.AddRGBPoint(low + x * (high - low), r, g, b)
    opacity = vtk.vtkPiecewiseFunction()
    for x, a, midpoint, sharpness in alpha:
        opacity.AddPoint(low + x * (high - low), a, midpoint, sharpness)
    return colour, opacity


# ---------------------------------------------------------------------------------------------
# Voxscope


def voxscope_options(args, mode, file):
    vox_mode, shading = MODES[mode]
    return ([file, "--tf", args.tf, "--mode", vox_mode, "--shading", shading,
             "--step", str(args.step), "--size", args.size, "--azimuth", str(args.azimuth),
             "--elevation", str(args.elevation), "--distance", str(args.distance),
             "--fov", str(args.fov), "--projection", "perspective", "--jitter", "off",
             "--background", "0,0,0"] + args.voxscope_args.split())


def run_voxscope(args, mode, file, png, renderer="voxscope"):
    options = voxscope_options(args, mode, file) + VOXSCOPE_RENDERERS[renderer]
    subprocess.run([args.voxscope, "render"] + options + ["-o", png], check=True)
    out = subprocess.run([args.voxscope, "bench"] + options + ["--frames", str(args.frames)],
                         check=True, capture_output=True, text=True).stdout
    result = json.loads(out.strip().splitlines()[-1])
    return {"ms": result["ms_per_frame"], "frames": result["frames"],
            "first_frame_ms": result["first_frame_ms"], "gl_renderer": result["gl_renderer"],
            "timing": "voxscope bench: draw + glFinish per frame"}


# ---------------------------------------------------------------------------------------------
# VTK


def set_camera(camera, args, volume, azimuth):
    longest = volume["longest"]
    az, el = math.radians(azimuth), math.radians(args.elevation)
    d = args.distance * longest
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetPosition(d * math.sin(az) * math.cos(el), d * math.sin(el),
                       d * math.cos(az) * math.cos(el))
    camera.SetViewUp(0.0, 1.0, 0.0)
    camera.SetViewAngle(args.fov)  # vertical, as voxscope's fov
    # Everything within one longest side of the centre (the box's half-diagonal is < 0.87).
    camera.SetClippingRange(max(d - longest, 0.01 * longest), d + longest)


def make_window(vtk, args):
    """The one offscreen render window of the whole run, so one X connection: with a window
    per cell, opening a new connection once in a few runs failed ("bad X server connection",
    and VTK aborts) while other programs used Xvfb on the machine. The cause was not pinned
    down; one connection and Xvfb's -noreset avoid both suspects (a server reset between
    cells, and anything that upsets new connections)."""
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(True)
    window.SetMultiSamples(0)
    window.SetSize(args.width, args.height)
    return window


def run_vtk(vtk, window, args, volume, preset, mode, which, png):
    """Times one VTK mapper in window; saves the warm-up frame (azimuth = frame 0's) as png.
    Each cell gets its own renderer, mapper and property, removed again at the end."""
    vox_mode, shading = MODES[mode]
    min_spacing = min(volume["spacing"])
    frames = args.frames
    if which == "vtk-gpu" and mode == "dvr-shaded" and args.gpu_shaded_frames > 0:
        frames = args.gpu_shaded_frames

    if which == "vtk-gpu":
        mapper = vtk.vtkGPUVolumeRayCastMapper()
        mapper.SetUseJittering(False)
    else:
        mapper = vtk.vtkFixedPointVolumeRayCastMapper()
        mapper.SetNumberOfThreads(os.cpu_count() or 1)
        mapper.SetMinimumImageSampleDistance(1.0)
        mapper.SetMaximumImageSampleDistance(1.0)
        # Used instead of SampleDistance when VTK thinks the render is interactive.
        mapper.SetInteractiveSampleDistance(args.step * min_spacing)
    mapper.SetInputData(volume["image"])
    mapper.SetAutoAdjustSampleDistances(False)
    mapper.SetLockSampleDistanceToInputSpacing(False)
    mapper.SetImageSampleDistance(1.0)
    mapper.SetSampleDistance(args.step * min_spacing)
    if vox_mode == "mip":
        mapper.SetBlendModeToMaximumIntensity()
    else:
        mapper.SetBlendModeToComposite()

    colour, opacity = vtk_transfer_functions(vtk, preset, volume["domain"])
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(min_spacing)  # opacity per voxel of the smallest spacing
    prop.SetInterpolationTypeToLinear()
    prop.SetShade(shading == "on")
    prop.SetAmbient(0.1)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(0.2)
    prop.SetSpecularPower(10.0)
    actor = vtk.vtkVolume()
    actor.SetMapper(mapper)
    actor.SetProperty(prop)

    renderer = vtk.vtkRenderer()
    renderer.SetBackground(0.0, 0.0, 0.0)
    renderer.AddVolume(actor)
    renderer.SetAutomaticLightCreation(False)
    light = vtk.vtkLight()
    light.SetLightTypeToHeadlight()  # white, intensity 1, at the camera
    renderer.AddLight(light)
    renderer.SetTwoSidedLighting(True)
    camera = vtk.vtkCamera()
    renderer.SetActiveCamera(camera)
    window.AddRenderer(renderer)

    def frame(azimuth):
        set_camera(camera, args, volume, azimuth)
        start = time.perf_counter()
        window.Render()
        window.WaitForCompletion()  # glFinish: the frame is done, not just queued
        return (time.perf_counter() - start) * 1000.0

    first_ms = frame(args.azimuth)  # warm-up: shaders, textures, VTK's normals and tables
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(png)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    times = [frame(args.azimuth + 360.0 * f / frames) for f in range(frames)]

    gl_renderer = ""
    for line in window.ReportCapabilities().splitlines():
        if "OpenGL renderer string" in line:
            gl_renderer = line.split(":", 1)[1].strip()
    renderer.RemoveVolume(actor)  # releases the mapper's textures and shaders
    window.RemoveRenderer(renderer)
    return {"ms": summary(times), "frames": frames, "first_frame_ms": first_ms,
            "gl_renderer": gl_renderer,
            "timing": "vtkRenderWindow.Render() + WaitForCompletion() (glFinish) per frame"}


def summary(times):
    return {"median": statistics.median(times), "mean": statistics.fmean(times),
            "min": min(times), "max": max(times)}


# ---------------------------------------------------------------------------------------------
# The side-by-side picture


def label_strip(vtk, text, width, height=28):
    """A black strip `height` pixels high with white text, as RGB image data."""
    tprop = vtk.vtkTextProperty()
    tprop.SetFontSize(16)
    tprop.SetColor(1.0, 1.0, 1.0)
    tprop.SetBackgroundColor(0.0, 0.0, 0.0)
    tprop.SetBackgroundOpacity(1.0)
    text_image = vtk.vtkImageData()
    size = [0, 0]
    renderer = vtk.vtkTextRenderer()
    renderer.SetScaleToPowerOfTwo(False)
    renderer.RenderString(tprop, text, text_image, size, 72)
    rgb = vtk.vtkImageExtractComponents()
    rgb.SetInputData(text_image)
    rgb.SetComponents(0, 1, 2)
    rgb.Update()
    rgb_image = rgb.GetOutput()
    pad = vtk.vtkImageConstantPad()
    pad.SetInputData(rgb_image)
    pad.SetConstant(0)
    x0, _, y0, _, _, _ = rgb_image.GetExtent()
    pad.SetOutputWholeExtent(x0 - 6, x0 - 6 + width - 1, y0 - 6, y0 - 6 + height - 1, 0, 0)
    pad.Update()
    return normalized(vtk, pad.GetOutput())


def normalized(vtk, image):
    """The image with its extent starting at (0, 0, 0), so that vtkImageAppend lines it up."""
    change = vtk.vtkImageChangeInformation()
    change.SetInputData(image)
    change.SetOutputExtentStart(0, 0, 0)
    change.SetOutputOrigin(0.0, 0.0, 0.0)
    change.SetOutputSpacing(1.0, 1.0, 1.0)
    change.Update()
    return change.GetOutput()


def read_rgb_png(vtk, path):
    reader = vtk.vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    if image.GetNumberOfScalarComponents() == 3:
        return normalized(vtk, image)
    rgb = vtk.vtkImageExtractComponents()
    rgb.SetInputData(image)
    rgb.SetComponents(0, 1, 2)
    rgb.Update()
    return normalized(vtk, rgb.GetOutput())


def mean_rgb(vtk, image):
    """The mean of an RGB image's values, 0..255 (one channel at a time: vtkImageAccumulate
    counts a 3-component image's voxels three times)."""
    total = 0.0
    for channel in range(3):
        extract = vtk.vtkImageExtractComponents()
        extract.SetInputData(image)
        extract.SetComponents(channel)
        accumulate = vtk.vtkImageAccumulate()
        accumulate.SetInputConnection(extract.GetOutputPort())
        accumulate.SetComponentExtent(0, 255, 0, 0, 0, 0)
        accumulate.Update()
        total += accumulate.GetMean()[0]
    return total / 3.0


def compare_pictures(vtk, reference_png, png):
    """Mean brightness of png and its mean absolute difference from the reference (voxscope's),
    in 0..255 per channel: a number beside the side-by-side picture for how alike they are."""
    def as_float(path):
        cast = vtk.vtkImageCast()
        cast.SetInputData(read_rgb_png(vtk, path))
        cast.SetOutputScalarTypeToFloat()
        cast.Update()
        return cast.GetOutput()
    picture = as_float(png)
    difference = vtk.vtkImageMathematics()
    difference.SetOperationToSubtract()
    difference.SetInput1Data(as_float(reference_png))
    difference.SetInput2Data(picture)
    absolute = vtk.vtkImageMathematics()
    absolute.SetOperationToAbsoluteValue()
    absolute.SetInputConnection(difference.GetOutputPort())
    absolute.Update()
    brightness = mean_rgb(vtk, picture)
    mean_difference = mean_rgb(vtk, absolute.GetOutput())
    reference = mean_rgb(vtk, as_float(reference_png))
    return {"mean_brightness": brightness, "mean_abs_difference": mean_difference,
            # the difference as a fraction of voxscope's mean brightness: the black background
            # would make the plain mean difference look small
            "relative_difference": mean_difference / reference if reference > 0 else 0.0}


def side_by_side(vtk, panels, width, height, path):
    """panels: [(label, png or None)], left to right, each with its label above."""
    row = vtk.vtkImageAppend()
    row.SetAppendAxis(0)
    for label, png in panels:
        if png and os.path.exists(png):
            picture = read_rgb_png(vtk, png)
        else:  # a renderer that was not run: a black square
            picture = vtk.vtkImageData()
            picture.SetDimensions(width, height, 1)
            picture.AllocateScalars(vtk.VTK_UNSIGNED_CHAR, 3)
            picture.GetPointData().GetScalars().Fill(0)
        column = vtk.vtkImageAppend()
        column.SetAppendAxis(1)  # VTK's y grows upwards: the label goes on top
        column.AddInputData(picture)
        column.AddInputData(label_strip(vtk, label, width))
        column.Update()
        row.AddInputData(normalized(vtk, column.GetOutput()))
    row.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(row.GetOutput())
    writer.Write()


# ---------------------------------------------------------------------------------------------


def cpu_seconds():
    """(CPU seconds the whole machine was busy, CPU seconds of this process and its finished
    children): their difference over a cell is what other programs took from the benchmark."""
    with open("/proc/stat") as f:
        fields = [int(v) for v in f.readline().split()[1:]]
    busy = sum(fields[:8]) - fields[3] - fields[4]  # all but idle and iowait
    own = os.times()
    return (busy / os.sysconf("SC_CLK_TCK"),
            own.user + own.system + own.children_user + own.children_system)


def fmt(ms):
    return "-" if ms is None else f"{ms:.1f}"


def main():
    args = parse_args()
    rerun_under_xvfb()
    import vtk  # after the re-run: only the run under Xvfb needs it

    os.makedirs(args.out, exist_ok=True)
    if not os.access(args.voxscope, os.X_OK):
        sys.exit(f"bench_compare: {args.voxscope}: expected the voxscope executable (make build)")
    for dataset in args.datasets:
        if not os.path.exists(os.path.join(args.data, dataset + ".raw")):
            sys.exit(f"bench_compare: {os.path.join(args.data, dataset + '.raw')}: no such file")
    preset = read_preset(args.tf)
    # The folder is this script's: an earlier run's pictures must not pass for this run's.
    frames_dir = os.path.join(args.out, "frames")
    shutil.rmtree(frames_dir, ignore_errors=True)
    for name in os.listdir(args.out):
        if name.endswith(".png") or name == "results.json":
            os.remove(os.path.join(args.out, name))
    os.makedirs(frames_dir)
    rows = []
    window = None
    for dataset in args.datasets:
        file = os.path.join(args.data, dataset + ".raw")
        volume = None
        for mode in args.modes:
            row = {"dataset": dataset, "mode": mode}
            start_wall, (start_busy, start_own) = time.perf_counter(), cpu_seconds()
            pngs = {}
            for renderer in args.renderers:
                png = os.path.join(frames_dir, f"{dataset}_{mode}_{renderer}.png")
                print(f"bench_compare: {dataset} {mode} {renderer} ...", file=sys.stderr,
                      flush=True)
                if renderer in VOXSCOPE_RENDERERS:
                    row[renderer] = run_voxscope(args, mode, file, png, renderer)
                else:
                    if volume is None:
                        volume = load_volume(vtk, file)
                    if window is None:
                        window = make_window(vtk, args)
                    row[renderer] = run_vtk(vtk, window, args, volume, preset, mode, renderer,
                                            png)
                pngs[renderer] = png
                print(f"bench_compare:   median {row[renderer]['ms']['median']:.1f} ms",
                      file=sys.stderr, flush=True)
            for r in pngs:
                if "voxscope" in pngs and r not in VOXSCOPE_RENDERERS:
                    row[r]["picture"] = compare_pictures(vtk, pngs["voxscope"], pngs[r])
                    print(f"bench_compare:   {r} picture: " + ", ".join(
                        f"{k} {v:.2f}" for k, v in row[r]["picture"].items()), file=sys.stderr)
                    if row[r]["picture"]["relative_difference"] > 0.3:
                        print(f"bench_compare: WARNING: {r}'s picture of {dataset} {mode} is "
                              f"far from voxscope's: look at the side-by-side image",
                              file=sys.stderr)
            # Timings are only as good as the machine is quiet: keep beside them the share of
            # the CPUs that other programs used during the cell.
            busy, own = cpu_seconds()
            row["other_programs_cpu_share"] = max(0.0, (busy - start_busy) - (own - start_own)) / (
                (time.perf_counter() - start_wall) * (os.cpu_count() or 1))
            medians = {r: row[r]["ms"]["median"] for r in args.renderers if r in row}
            vtk_best = [medians[r] for r in ("vtk-gpu", "vtk-cpu") if r in medians]
            row["ratio_voxscope_over_best_vtk"] = (
                medians["voxscope"] / min(vtk_best) if "voxscope" in medians and vtk_best
                else None)
            side_by_side(vtk, [(f"{LABELS[r]}  {dataset} {mode}  "
                                f"{medians[r]:.0f} ms" if r in medians else LABELS[r],
                                pngs.get(r)) for r in RENDERERS],
                         args.width, args.height,
                         os.path.join(args.out, f"{dataset}_{mode}.png"))
            row["ratio_voxscope_cpu_over_vtk_cpu"] = (
                medians["voxscope-cpu"] / medians["vtk-cpu"]
                if "voxscope-cpu" in medians and "vtk-cpu" in medians else None)
            rows.append(row)
        volume = None  # free the volume before the next one is read

    def median_of(row, renderer):
        return row[renderer]["ms"]["median"] if renderer in row else None

    def ratio_text(ratio):
        return "-" if ratio is None else f"{ratio:.2f}"

    lines = ["| dataset | mode | voxscope ms | voxscope fast CPU ms | VTK GPU ms | VTK CPU ms | "
             "ratio voxscope/best VTK | ratio fast CPU/VTK CPU |",
             "|---|---|---|---|---|---|---|---|"]
    for row in rows:
        lines.append(f"| {row['dataset']} | {row['mode']} | {fmt(median_of(row, 'voxscope'))} | "
                     f"{fmt(median_of(row, 'voxscope-cpu'))} | "
                     f"{fmt(median_of(row, 'vtk-gpu'))} | {fmt(median_of(row, 'vtk-cpu'))} | "
                     f"{ratio_text(row['ratio_voxscope_over_best_vtk'])} | "
                     f"{ratio_text(row['ratio_voxscope_cpu_over_vtk_cpu'])} |")
    table = "\n".join(lines)
    print(table)
    noisy = [f"{row['dataset']} {row['mode']} ({100 * row['other_programs_cpu_share']:.0f}%)"
             for row in rows if row["other_programs_cpu_share"] > 0.1]
    if noisy:
        print("\nOther programs used over 10% of the CPUs during: " + ", ".join(noisy) +
              ": those timings are not to be trusted; run again on a quiet machine.")
    gl = {r: row[r]["gl_renderer"] for row in rows for r in args.renderers if r in row}
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump({"settings": {"size": args.size, "step_voxels": args.step,
                                "azimuth": args.azimuth, "elevation": args.elevation,
                                "distance": args.distance, "fov": args.fov,
                                "projection": "perspective", "frames": args.frames,
                                "tf": os.path.relpath(args.tf, REPO),
                                "voxscope_args": args.voxscope_args,
                                "phong": {"ambient": 0.1, "diffuse": 0.7, "specular": 0.2,
                                          "power": 10.0},
                                "vtk_version": vtk.vtkVersion.GetVTKVersion()},
                   "gl_renderer": gl, "rows": rows, "table": table}, f, indent=1)
    print(f"\nms per frame are medians; pictures and results.json in {args.out}")


if __name__ == "__main__":
    main()
