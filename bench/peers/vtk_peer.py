"""VTK's CPU ray caster (vtkFixedPointVolumeRayCastMapper) on the peers' scene.

    vtk_peer.py DIR... --samples S1,S2,... [--frames K] [--newdata S]   (under xvfb-run without X)

For each S the sample distance is (box diagonal) / S, as heliograph's `samples` = S gives,
and one row tool,setting,samples_per_ray,ms per S (best of K warm renders: the data
unchanged, VTK's best case) goes to DIR/times_vtk.csv. --newdata S adds a row vtk-newdata:
the data marked modified before every render, as in situ, where each frame brings a new
field (VTK then redoes its scalar conversion and space-leaping tables). Two images per S:
  DIR/vtk_<S>.npy      the render window, what a VTK user gets;
  DIR/vtkraw_<S>.npy   the mapper's own 15-bit ray-cast image, put over the background here
                       the way the window does it, before VTK's display step: that step
                       draws the image as a texture whose n texels are spread over n pixels
                       with texture coordinates spanning only n - 1 of them (linear filter),
                       which smears the image by up to half a pixel towards its edges.

How the scene is put into VTK's terms (bench/peers/README.md has the reasoning):
  - data: VTK samples point data and its volume ends at the outermost points. The cell
    centres become the points, and one layer copied from the faces is added around them
    (nodes at -h/2 and N + h/2), so trilinear interpolation is heliograph's clamped
    cell-centred one; cropping to the domain box then ends every ray on the box faces.
  - colour: a vtkColorTransferFunction with the colormap's own table entries as nodes
    (linear RGB between them: exact), over the value range [min, max] (clamped beyond).
  - opacity: a vtkPiecewiseFunction with the ramp's points, and ScalarOpacityUnitDistance
    = ds0, so VTK's per-sample correction 1 - (1 - a)^(d / ds0) is heliograph's.
  - no shading, linear interpolation, no automatic sample-distance changes, one ray per
    pixel (ImageSampleDistance 1), the background colour behind the volume.
"""
import ctypes
import sys

import numpy as np

import peer_common as pc

try:
    import vtk
    from vtk.util import numpy_support
except ImportError:
    pc.fail("vtk_peer", "python3-vtk9 is not installed (apt-get install python3-vtk9)")


def build(scene, field, match_faces=True):
    """The render window and mapper. match_faces=False hands VTK the cell centres as they are
    (no copied layer, no cropping), to show what that convention costs."""
    n = scene["cells"]
    lo, hi = np.array(scene["lo"]), np.array(scene["hi"])
    h = (hi - lo) / n
    pad = 1 if match_faces else 0
    padded = np.pad(field, pad, mode="edge")  # [z, y, x]: x fastest, as VTK stores points
    img = vtk.vtkImageData()
    img.SetDimensions(n + 2 * pad, n + 2 * pad, n + 2 * pad)
    img.SetOrigin(*(lo + (0.5 - pad) * h))
    img.SetSpacing(*h)
    arr = numpy_support.numpy_to_vtk(padded.ravel(), deep=1, array_type=vtk.VTK_FLOAT)
    arr.SetName("value")
    img.GetPointData().SetScalars(arr)

    ctf = vtk.vtkColorTransferFunction()
    table = np.asarray(scene["colormap"])
    vmin, vmax = scene["min"], scene["max"]
    for i, (r, g, b) in enumerate(table):
        ctf.AddRGBPoint(vmin + (vmax - vmin) * i / (len(table) - 1), r, g, b)
    ctf.ClampingOn()
    otf = vtk.vtkPiecewiseFunction()
    for t, a in scene["ramp"]:
        otf.AddPoint(vmin + (vmax - vmin) * t, a)
    otf.ClampingOn()

    prop = vtk.vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(scene["ds0"])
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()

    mapper = vtk.vtkFixedPointVolumeRayCastMapper()
    mapper.SetInputData(img)
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetLockSampleDistanceToInputSpacing(0)
    mapper.SetImageSampleDistance(1.0)
    if match_faces:
        mapper.SetCropping(1)
        mapper.SetCroppingRegionPlanes(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2])
        mapper.SetCroppingRegionFlagsToSubVolume()
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)

    ren = vtk.vtkRenderer()
    ren.AddVolume(volume)
    ren.SetBackground(*scene["background"])
    cam = ren.GetActiveCamera()
    cam.ParallelProjectionOn()
    cam.SetPosition(*scene["eye"])
    cam.SetFocalPoint(*scene["look_at"])
    cam.SetViewUp(*scene["up"])
    cam.SetParallelScale(0.5 * scene["ortho_height"])
    depth = np.linalg.norm(np.array(scene["eye"]) - np.array(scene["look_at"]))
    cam.SetClippingRange(0.01, depth + 2.0 * np.linalg.norm(hi - lo))
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetMultiSamples(0)
    win.AddRenderer(ren)
    win.SetSize(scene["width"], scene["height"])
    return win, mapper


def grab(win):
    w2i = vtk.vtkWindowToImageFilter()
    w2i.SetInput(win)
    w2i.SetInputBufferTypeToRGB()
    w2i.ReadFrontBufferOff()
    w2i.Update()
    out = w2i.GetOutput()
    w, h, _ = out.GetDimensions()
    rgb = numpy_support.vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]
    return rgb[::-1]  # VTK's row 0 is the bottom one


def grab_raw(win, mapper, scene):
    """The RayCastImage: premultiplied 15-bit RGBA, row 0 at the bottom, placed at its origin
    in the viewport; its ray for local pixel (x, y) goes through viewport pixel centre
    (x + ox + 1/2, y + oy + 1/2)."""
    rc = mapper.GetRayCastImage()
    mem, use, org = rc.GetImageMemorySize(), rc.GetImageInUseSize(), rc.GetImageOrigin()
    address = int(rc.GetImage()[1:].split("_")[0], 16)  # VTK hands the pointer over as "_<hex>_p_void"
    buf = np.ctypeslib.as_array((ctypes.c_ushort * (mem[0] * mem[1] * 4)).from_address(address))
    rgba = buf.reshape(mem[1], mem[0], 4)[: use[1], : use[0]].astype(np.float64) / 32767.0
    w, h = scene["width"], scene["height"]
    full = np.zeros((h, w, 4))
    full[org[1] : org[1] + use[1], org[0] : org[0] + use[0]] = rgba[: h - org[1], : w - org[0]]
    rgb = full[:, :, :3] + (1.0 - full[:, :, 3:4]) * np.asarray(scene["background"])
    return pc.to8(rgb[::-1])


def run(dirname, a):
    scene, field = pc.load(dirname)
    win, mapper = build(scene, field)
    times = pc.Times(dirname, "vtk")
    diag = np.linalg.norm(np.array(scene["hi"]) - np.array(scene["lo"]))
    depth = scene["hi"][2] - scene["lo"][2]
    for s in a.samples:
        mapper.SetSampleDistance(diag / s)
        ms, _ = pc.best_of(win.Render, a.frames)
        pc.save(dirname, f"vtk_{s}", grab(win))
        pc.save(dirname, f"vtkraw_{s}", grab_raw(win, mapper, scene))
        times.row("vtk", s, depth * s / diag, ms)
    if a.newdata and scene["field"] != "constant":
        mapper.SetSampleDistance(diag / a.newdata)
        scalars = mapper.GetInput().GetPointData().GetScalars()

        def new_frame():
            scalars.Modified()
            win.Render()

        ms, _ = pc.best_of(new_frame, a.frames)
        times.row("vtk-newdata", a.newdata, depth * a.newdata / diag, ms)
    return win


def main():
    a = pc.arguments("vtk", "400")
    # Windows are kept open to the end: closing one closes the X connection the next needs.
    windows = [run(d, a) for d in a.dirs]
    del windows
    return 0


if __name__ == "__main__":
    sys.exit(main())
