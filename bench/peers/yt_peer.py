"""yt's volume renderer on the peers' scene.

    yt_peer.py DIR... --samples N1,N2,... [--frames K] [--newdata N]

yt integrates each ray cell by cell with N sub-samples per cell it crosses (its
`num_samples`, 10 by default); for each N the image goes to DIR/yt_<N>.npy and one row
tool,setting,samples_per_ray,ms (best of K warm renders: yt keeps its bricks of vertex data
from render to render) to DIR/times_yt.csv. --newdata N adds a row yt-newdata: every frame
loads the array as a new data set and builds the scene again, as in situ.

How the scene is put into yt's terms (bench/peers/README.md has the reasoning):
  - data: a uniform grid of cell-centred values over the same box. yt renders vertex
    values (each the trilinear value of the cell centres at the vertex, i.e. the mean of
    the 8 cells around it) interpolated trilinearly inside each cell: its own convention,
    slightly smoother than heliograph's; left as yt does it.
  - transfer function: a ColorTransferFunction with grey opacity over [min, max]; yt's
    step is C <- dt E + (1 - dt A) C with E = colour * A, so A is the extinction per unit of
    yt's ray parameter (one unit = the camera's depth, width[2]): A = sigma * width[2] with
    sigma = -ln(1 - a) / ds0 the ramp's opacity per unit length; the colour is the colormap.
    Both on 4097 bins (linear between them). The value is not logged.
  - camera: plane-parallel lens, focus at the box centre, looking down -z with +y up. yt
    puts its n pixel rays at -w/2 + i w / (n - 1), the image's edges included, where
    heliograph (and VTK) put them at pixel centres, -W/2 + (i + 1/2) W / n: the width
    w = W (n - 1) / n gives the same rays. yt's image has no background, so it goes over it
    here as heliograph's compositor does: rgb + (1 - alpha) background.
"""
import sys

import numpy as np

import peer_common as pc

try:
    import yt
except ImportError:
    pc.fail("yt_peer", "python3-yt is not installed (apt-get install python3-yt)")

NBINS = 4097


def build(scene, field):
    yt.set_log_level(40)
    lo, hi = np.array(scene["lo"]), np.array(scene["hi"])
    data = {"value": (np.ascontiguousarray(field.transpose(2, 1, 0)).astype(np.float64), "")}  # [x, y, z]
    ds = yt.load_uniform_grid(data, data["value"][0].shape, bbox=np.stack([lo, hi], axis=1), length_unit=1.0)
    sc = yt.create_scene(ds, field=("stream", "value"), lens_type="plane-parallel")
    source = sc[0]
    source.set_log(False)
    depth = float(hi[2] - lo[2])
    vmin, vmax = scene["min"], scene["max"]
    tf = yt.ColorTransferFunction((vmin, vmax), nbins=NBINS, grey_opacity=True)
    t = pc.normalized(scene, tf.alpha.x)
    rgb = pc.colour(scene, t)
    for c, func in enumerate(tf.funcs[:3]):
        func.y[:] = rgb[:, c]
    tf.alpha.y[:] = pc.extinction(scene, t) * depth
    source.set_transfer_function(tf)
    cam = sc.camera
    cam.resolution = (scene["width"], scene["height"])
    cam.focus = ds.arr(scene["look_at"], "code_length")
    w, h = scene["width"], scene["height"]
    ortho_w = scene["ortho_height"] * w / h
    cam.set_width(ds.arr([ortho_w * (w - 1) / w, scene["ortho_height"] * (h - 1) / h, depth], "code_length"))
    cam.set_position(ds.arr(scene["eye"], "code_length"), north_vector=np.array(scene["up"], dtype=np.float64))
    return sc, source


def finish(scene, image):
    """yt's image [x, y] (premultiplied; its y index runs down the picture) over the background."""
    im = np.asarray(image, dtype=np.float64)
    rgb = im[:, :, :3] + (1.0 - im[:, :, 3:4]) * np.asarray(scene["background"])
    return pc.to8(rgb.transpose(1, 0, 2))


def run(dirname, a):
    scene, field = pc.load(dirname)
    sc, source = build(scene, field)
    times = pc.Times(dirname, "yt")
    n = scene["cells"]
    for s in a.samples:
        source.num_samples = s
        ms, image = pc.best_of(sc.render, a.frames)
        pc.save(dirname, f"yt_{s}", finish(scene, image))
        times.row("yt", s, n * s, ms)
    if a.newdata and scene["field"] != "constant":

        def new_frame():
            sc2, source2 = build(scene, field)
            source2.num_samples = a.newdata
            return sc2.render()

        ms, _ = pc.best_of(new_frame, a.frames)
        times.row("yt-newdata", a.newdata, n * a.newdata, ms)


def main():
    a = pc.arguments("yt", "1")
    for d in a.dirs:
        run(d, a)
    return 0


if __name__ == "__main__":
    sys.exit(main())
