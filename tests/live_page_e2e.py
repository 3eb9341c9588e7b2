#!/usr/bin/python3
"""helio-tap's live page in a real browser (tests/live_page_e2e.sh runs this; see it for why).

  live_page_e2e.py BIN_DIR ARTIFACT_DIR

Starts a one-rank helio-compositor with a tap, `helio-tap --http 127.0.0.1:0 --keep 4` and
headless Chromium driven over the DevTools protocol (on a pipe: no port, no websocket), then:
  1. runs a small 2D demo (two scenes, cycles 0..3) and waits for the page to show both
     scenes' images at cycle 3, with cycle, simulation time, age and timings under them;
  2. stops the compositor: the page must say so and keep showing the same frames;
  3. starts it again and runs a longer demo (cycles 0..7): the same page, not reloaded, must
     show cycle 7, and the plot must be drawn;
  4. screenshots the page and checks, in the PNG's own pixels, that each scene's box shows
     that scene's frame (mean colour as in the frame's PNG from the tap, not flat), and that
     the plot's composite-time line is there;
  5. opens a scene full size, steps back one frame (cycle 6, "of 4 kept") and screenshots it.
Screenshots go to ARTIFACT_DIR (grid.png, viewer.png), with the logs when something fails.
Everything started is stopped in `finally`; every wait has a deadline. Standard library only.
"""

import base64
import json
import os
import select
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import time
import urllib.request
import zlib

BIN, ARTIFACTS = sys.argv[1], sys.argv[2]
KEEP = 4
WINDOW = (1100, 820)
T_START = time.monotonic()
timings = []  # (what, seconds) for the summary line


class Failure(Exception):
    pass


def lap(what, since):
    timings.append((what, time.monotonic() - since))


def wait_for(what, probe, timeout):
    """probe() until it returns something true; its last value is in the failure message."""
    end = time.monotonic() + timeout
    last = None
    while True:
        last = probe()
        if last and not isinstance(last, Failure):
            return last
        if time.monotonic() > end:
            raise Failure("timed out after %g s waiting for %s; last seen: %s" % (timeout, what, last))
        time.sleep(0.1)


# ---- PNG reading (8-bit, not interlaced: what Chromium and the compositor write)

def read_png(data):
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise Failure("not a PNG")
    pos, idat, ihdr = 8, [], None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    w, h, depth, ctype, _, _, interlace = ihdr
    if depth != 8 or interlace != 0 or ctype not in (0, 2, 4, 6):
        raise Failure("unsupported PNG: depth %d, colour type %d, interlace %d" % (depth, ctype, interlace))
    ch = {0: 1, 2: 3, 4: 2, 6: 4}[ctype]
    raw = zlib.decompress(b"".join(idat))
    stride = w * ch
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(h):
        f = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        if f == 1:
            for x in range(ch, stride):
                line[x] = (line[x] + line[x - ch]) & 255
        elif f == 2:
            line = bytearray((a + b) & 255 for a, b in zip(line, prev))
        elif f == 3:
            for x in range(stride):
                line[x] = (line[x] + ((line[x - ch] if x >= ch else 0) + prev[x]) // 2) & 255
        elif f == 4:
            for x in range(stride):
                a = line[x - ch] if x >= ch else 0
                b = prev[x]
                c = prev[x - ch] if x >= ch else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, ch, rows


def rgb_at(img, x, y):
    w, h, ch, rows = img
    p = rows[y][x * ch:(x + 1) * ch]
    if ch <= 2:
        v = [p[0]] * 3
        a = p[1] if ch == 2 else 255
    else:
        v = list(p[:3])
        a = p[3] if ch == 4 else 255
    return [c * a / 255.0 for c in v]  # over black, as the page's image boxes are


def region_stats(img, x0, y0, x1, y1, step=2):
    """Mean colour and mean per-channel deviation of a rectangle (integer pixel bounds)."""
    px = [rgb_at(img, x, y) for y in range(y0, y1, step) for x in range(x0, x1, step)]
    if not px:
        raise Failure("empty region %s" % ((x0, y0, x1, y1),))
    mean = [sum(p[c] for p in px) / len(px) for c in range(3)]
    dev = sum(abs(p[c] - mean[c]) for p in px for c in range(3)) / (3 * len(px))
    return mean, dev


# ---- processes

class Processes:
    def __init__(self, work):
        self.work = work
        self.procs = {}

    def start(self, name, argv, env=None):
        log = open(os.path.join(self.work, name + ".log"), "wb")
        p = subprocess.Popen(argv, cwd=self.work, stdout=log, stderr=subprocess.STDOUT, env=env,
                             start_new_session=True)
        self.procs[name] = p
        return p

    def log(self, name):
        path = os.path.join(self.work, name + ".log")
        return open(path, errors="replace").read() if os.path.exists(path) else ""

    def stop(self, name, timeout=10):
        p = self.procs.pop(name, None)
        if p is None or p.poll() is not None:
            return p.returncode if p else None
        try:
            os.killpg(p.pid, signal.SIGTERM)
            return p.wait(timeout)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait(5)
            raise Failure("%s did not stop within %d s of SIGTERM" % (name, timeout))
        except ProcessLookupError:
            return p.wait(5)

    def stop_all(self):
        for name in list(self.procs):
            try:
                self.stop(name, 5)
            except Failure:
                pass


def free_tcp_port():
    """A loopback port nobody listens on now (the kernel's pick), for a server the test starts."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Compositor:
    """A one-rank helio-compositor group on ports kept across restarts, so a restart comes back
    at the same tap."""

    def __init__(self, procs):
        self.procs = procs
        self.port = free_tcp_port()
        self.tap = "tcp://127.0.0.1:%d" % free_tcp_port()
        self.contact = os.path.join(procs.work, "compositor.contact")
        self.runs = 0

    def start(self):
        if os.path.exists(self.contact):
            os.remove(self.contact)
        self.runs += 1
        self.procs.start("compositor%d" % self.runs, [
            "mpiexec", "-n", "1", "--oversubscribe", os.path.join(BIN, "helio-compositor"),
            "--listen", "tcp://127.0.0.1:%d" % self.port, "--tap", self.tap, "--contact", self.contact])
        name = "compositor%d" % self.runs
        p = self.procs.procs[name]

        def contact_written():
            if p.poll() is not None:  # it will never write it: say why, from its own log
                raise Failure("the compositor exited with %s before writing its contact file; its log:\n%s"
                              % (p.returncode, self.procs.log(name)))
            return os.path.exists(self.contact) and "pid" in open(self.contact).read()
        try:
            wait_for("the compositor's contact file", contact_written, 60)
        except Failure as e:
            if "exited" in str(e):
                raise
            raise Failure("%s; its log so far:\n%s" % (e, self.procs.log(name)))

    def stop(self):
        # SIGTERM to the root rank: it writes what is in flight and exits 0 (compositor/README.md).
        pid = int([l for l in open(self.contact) if l.startswith("pid")][0].split("=")[1])
        os.kill(pid, signal.SIGTERM)
        p = self.procs.procs["compositor%d" % self.runs]
        try:
            rc = p.wait(20)
        except subprocess.TimeoutExpired:
            raise Failure("the compositor did not stop within 20 s of SIGTERM")
        self.procs.procs.pop("compositor%d" % self.runs)
        if rc != 0:
            raise Failure("the compositor exited with %d after SIGTERM:\n%s" % (rc, self.procs.log("compositor%d" % self.runs)))


def run_demo(procs, compositor, toml, steps):
    env = dict(os.environ, HELIO_COMPOSITOR=compositor.contact)
    name = "demo_steps%d" % steps
    p = procs.start(name, ["mpiexec", "-n", "2", "--oversubscribe", os.path.join(BIN, "helio-demo"), toml,
                           "--steps", str(steps)], env=env)
    try:
        rc = p.wait(60)
    except subprocess.TimeoutExpired:
        raise Failure("helio-demo ran longer than 60 s:\n" + procs.log(name))
    procs.procs.pop(name)
    if rc != 0:
        raise Failure("helio-demo failed (%d):\n%s" % (rc, procs.log(name)))


DEMO_TOML = """
[simulation]
  name   = "live_page"
  engine = "srpic"
[grid]
  resolution = [96, 96]
  extent     = [[-20.0, 20.0], [-20.0, 20.0]]
  [grid.metric]
    metric = "minkowski"
[[particles.species]]
  label  = "e-"
  mass   = 1.0
  charge = -1.0
[[particles.species]]
  label  = "e+"
  mass   = 1.0
  charge = 1.0
[demo]
  problem = "islands"
  steps   = 3
  dt      = 2.0
  seed    = 1
[render]
  enable     = true
  interval   = 1
  width      = 192
  height     = 192
  time_label = true
  [[render.scene]]
    field    = "N"
    log      = true
    min      = 0.1
    max      = 10.0
    colormap = "viridis"
  [[render.scene]]
    field    = "Jz"
    min      = -1.5
    max      = 1.5
    colormap = "cool2warm"
"""


# ---- the browser, over the DevTools protocol on a pipe (--remote-debugging-pipe: fds 3 and 4)

class Browser:
    def __init__(self, work):
        chromium = shutil.which("chromium")
        if not chromium:
            raise Failure("chromium is not on PATH")
        to_child_r, to_child_w = os.pipe()
        from_child_r, from_child_w = os.pipe()

        def in_child():
            a, b = os.dup(to_child_r), os.dup(from_child_w)  # above 4, then into place
            os.dup2(a, 3)
            os.dup2(b, 4)
            os.set_inheritable(3, True)
            os.set_inheritable(4, True)

        log = open(os.path.join(work, "chromium.log"), "wb")
        self.proc = subprocess.Popen([
            chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
            "--disable-dev-shm-usage", "--disable-extensions", "--disable-sync", "--disable-component-update",
            "--disable-default-apps", "--no-first-run", "--no-default-browser-check", "--mute-audio",
            "--hide-scrollbars", "--force-device-scale-factor=1", "--remote-debugging-pipe",
            "--user-data-dir=" + os.path.join(work, "chromium-profile"),
            "--window-size=%d,%d" % WINDOW, "about:blank"],
            preexec_fn=in_child, close_fds=False, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        os.close(to_child_r)
        os.close(from_child_w)
        self.out = os.fdopen(to_child_w, "wb", buffering=0)
        self.inp = from_child_r
        self.buf = b""
        self.next_id = 0
        self.session = None
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]

    def call(self, method, params=None, timeout=30):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if self.session:
            msg["sessionId"] = self.session
        self.out.write(json.dumps(msg).encode() + b"\0")
        end = time.monotonic() + timeout
        while True:
            while b"\0" in self.buf:
                raw, self.buf = self.buf.split(b"\0", 1)
                reply = json.loads(raw)
                if reply.get("id") == self.next_id:
                    if "error" in reply:
                        raise Failure("DevTools %s: %s" % (method, reply["error"]))
                    return reply["result"]
            left = end - time.monotonic()
            if left <= 0 or not select.select([self.inp], [], [], left)[0]:
                raise Failure("Chromium did not answer %s within %d s" % (method, timeout))
            chunk = os.read(self.inp, 1 << 20)
            if not chunk:
                raise Failure("Chromium closed the DevTools pipe (exited?)")
            self.buf += chunk

    def eval(self, expression):
        r = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True})
        if "exceptionDetails" in r:
            raise Failure("page script failed: %s" % r["exceptionDetails"])
        return r["result"].get("value")

    def screenshot(self, path):
        data = base64.b64decode(self.call("Page.captureScreenshot", {"format": "png"})["data"])
        with open(path, "wb") as f:
            f.write(data)
        return data

    def close(self):
        try:
            self.call("Browser.close", timeout=5)
        except Exception:
            pass
        try:
            self.proc.wait(5)
        except subprocess.TimeoutExpired:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait(5)


PAGE_PROBE = """JSON.stringify({
  marker: window.__liveTestMarker || null,
  link: document.getElementById('status').dataset.link,
  status: document.getElementById('status').textContent,
  counts: document.getElementById('counts').textContent,
  plot: (() => { const r = document.getElementById('plot').getBoundingClientRect();
                 return [r.left, r.top, r.width, r.height]; })(),
  scenes: [...document.querySelectorAll('figure.scene')].map((f) => {
    const img = f.querySelector('img');
    const r = img.getBoundingClientRect();
    return { prefix: f.dataset.prefix, cycle: f.dataset.cycle === undefined ? null : Number(f.dataset.cycle),
             frame: Number(f.dataset.frame || 0), loaded: img.complete && img.naturalWidth > 0,
             natural: [img.naturalWidth, img.naturalHeight], rect: [r.left, r.top, r.width, r.height],
             caption: f.querySelector('figcaption').textContent };
  }),
})"""

VIEWER_PROBE = """JSON.stringify((() => {
  const v = document.getElementById('viewer');
  const img = document.getElementById('v-img');
  const r = img.getBoundingClientRect();
  return { open: !v.hidden, cycle: v.dataset.cycle === undefined ? null : Number(v.dataset.cycle),
           frame: Number(v.dataset.frame || 0), shown: Number(img.dataset.frame || 0),
           loaded: img.complete && img.naturalWidth > 0, rect: [r.left, r.top, r.width, r.height],
           position: document.getElementById('v-position').textContent,
           info: document.getElementById('v-info').textContent };
})())"""


def probe(browser, script=PAGE_PROBE):
    return json.loads(browser.eval(script))


def scenes_at(browser, cycle, count):
    def check():
        p = probe(browser)
        s = p["scenes"]
        if len(s) == count and all(x["loaded"] and x["cycle"] == cycle for x in s):
            return p
        return Failure(json.dumps([(x["prefix"], x["cycle"], x["loaded"]) for x in s]) + " " + p["status"])
    return check


def http_get(url):
    with urllib.request.urlopen(url, timeout=10) as r:
        return r.read()


def check_screenshot(shot, page, frames_by_id, base_url, plot=True):
    """Each scene's box in the screenshot shows its frame; the plot shows the composite line."""
    img = read_png(shot)
    for s in page["scenes"]:
        x, y, w, h = (int(round(v)) for v in s["rect"])
        if w < 50 or h < 50 or x + w > img[0] or y + h > img[1]:
            raise Failure("scene %s's image box %s is not on the %dx%d screenshot" % (s["prefix"], s["rect"], img[0], img[1]))
        mean, dev = region_stats(img, x + 2, y + 2, x + w - 2, y + h - 2)
        frame = read_png(http_get(base_url + frames_by_id[s["frame"]]["url"].lstrip("/")))
        want, want_dev = region_stats(frame, 0, 0, frame[0], frame[1])
        diff = max(abs(a - b) for a, b in zip(mean, want))
        print("  %s: screenshot box mean rgb %s dev %.1f; frame PNG mean %s dev %.1f" % (
            s["prefix"], [round(v) for v in mean], dev, [round(v) for v in want], want_dev))
        if dev < 5:
            raise Failure("scene %s's box is flat in the screenshot (deviation %.1f): no image shown" % (s["prefix"], dev))
        if diff > 12:
            raise Failure("scene %s's box does not look like its frame: mean %s vs %s" % (s["prefix"], mean, want))
    if not plot:
        return
    x, y, w, h = (int(round(v)) for v in page["plot"])
    blue = 0
    for yy in range(y, y + h):
        for xx in range(x, x + w, 1):
            r, g, b = rgb_at(img, xx, yy)
            blue += abs(r - 0x4e) < 30 and abs(g - 0xa1) < 30 and abs(b - 0xff) < 30
    print("  plot: %d pixels of the composite line's colour" % blue)
    if blue < 20:
        raise Failure("the timing plot shows no composite-time line (%d pixels of its colour)" % blue)


def main():
    os.makedirs(ARTIFACTS, exist_ok=True)
    for old in os.listdir(ARTIFACTS):  # an earlier run's screenshots and logs
        if old.endswith((".png", ".log")):
            os.remove(os.path.join(ARTIFACTS, old))
    work = tempfile.mkdtemp(prefix="helio-live-page-")
    procs = Processes(work)
    browser = None
    ok = False
    try:
        toml = os.path.join(work, "live_page.toml")
        with open(toml, "w") as f:
            f.write(DEMO_TOML)
        compositor = Compositor(procs)
        t = time.monotonic()
        compositor.start()
        lap("compositor start", t)

        tap = procs.start("tap", [os.path.join(BIN, "helio-tap"), compositor.tap, "--http", "127.0.0.1:0",
                                  "--keep", str(KEEP), "--keep-mib", "16"])
        line = wait_for("helio-tap's page address", lambda: [l for l in procs.log("tap").splitlines() if "page on http" in l], 15)[0]
        base_url = line.split("page on ")[1].split(" ")[0]
        print("page: " + line)

        t = time.monotonic()
        browser = Browser(work)
        browser.call("Page.enable")
        browser.call("Page.navigate", {"url": base_url})
        wait_for("the page to load", lambda: browser.eval("document.readyState") == "complete", 20)
        wait_for("the page's event stream", lambda: probe(browser)["link"] in ("connected", "quiet"), 20)
        browser.eval("window.__liveTestMarker = 'loaded once'")
        lap("browser start + page load", t)

        # 1. The first run: both scenes appear at its last cycle, with their details.
        t = time.monotonic()
        run_demo(procs, compositor, toml, 3)
        first = wait_for("both scenes at cycle 3", scenes_at(browser, 3, 2), 30)
        lap("demo 1 + frames on the page", t)
        known = {f["id"]: f for sc in json.loads(http_get(base_url + "state.json"))["scenes"] for f in sc["frames"]}
        for s in first["scenes"]:
            c = s["caption"]
            f = known[s["frame"]]  # the tap's own record of the frame shown
            size = "%d\u00d7%d" % (f["width"], f["height"])
            for part in ("cycle 3", "t = 6", "received", "ago", "composite", "encode", size):
                if part not in c:
                    raise Failure("scene %s's caption lacks %r: %r" % (s["prefix"], part, c))
        if [s["prefix"] for s in first["scenes"]] != ["N_", "Jz_"]:
            raise Failure("scenes not in the simulation's order: %s" % [s["prefix"] for s in first["scenes"]])
        print("first run: " + "; ".join("%s cycle %d (%s)" % (s["prefix"], s["cycle"], s["caption"]) for s in first["scenes"]))

        # 2. The compositor stops: the page says so and keeps the frames.
        t = time.monotonic()
        compositor.stop()
        stopped = wait_for("the page to say the compositor stopped",
                           lambda: (lambda p: p if p["link"] == "disconnected" else Failure(p["status"]))(probe(browser)), 15)
        lap("compositor stop noticed", t)
        if "stopped" not in stopped["status"]:
            raise Failure("the status does not say the compositor stopped: %r" % stopped["status"])
        if [(s["cycle"], s["loaded"]) for s in stopped["scenes"]] != [(3, True), (3, True)]:
            raise Failure("frames not kept after the compositor stopped: %s" % stopped["scenes"])
        print("stopped: " + stopped["status"])

        # 3. It comes back; a longer run updates the same page, not reloaded.
        t = time.monotonic()
        compositor.start()
        wait_for("the page to see the compositor back",
                 lambda: (lambda p: p if p["link"] in ("connected", "quiet") else Failure(p["status"]))(probe(browser)), 20)
        lap("compositor restart noticed", t)
        t = time.monotonic()
        run_demo(procs, compositor, toml, 7)
        lap("demo 2", t)
        t = time.monotonic()
        second = wait_for("both scenes at cycle 7", scenes_at(browser, 7, 2), 30)
        lap("demo 2's last frames on the page", t)
        if second["marker"] != "loaded once":
            raise Failure("the page was reloaded (its marker is gone)")
        if any(b["frame"] <= a["frame"] for a, b in zip(first["scenes"], second["scenes"])):
            raise Failure("frame ids did not advance: %s -> %s" % (first["scenes"], second["scenes"]))
        print("second run: " + "; ".join("%s cycle %d" % (s["prefix"], s["cycle"]) for s in second["scenes"]))

        state = json.loads(http_get(base_url + "state.json"))
        frames_by_id = {f["id"]: f for sc in state["scenes"] for f in sc["frames"]}
        for sc in state["scenes"]:
            if len(sc["frames"]) > KEEP:
                raise Failure("helio-tap keeps %d frames of %s, more than --keep %d" % (len(sc["frames"]), sc["prefix"], KEEP))

        # 4. The screenshot shows the frames and the plot.
        time.sleep(0.3)  # one more plot redraw after the last frame
        page = probe(browser)
        shot = browser.screenshot(os.path.join(ARTIFACTS, "grid.png"))
        print("screenshot: " + os.path.join(ARTIFACTS, "grid.png"))
        check_screenshot(shot, page, frames_by_id, base_url)

        # 4b. A plain `chromium --headless --screenshot URL`, as people point it at the page:
        # it must finish (the page's load ends although its event stream stays open) and show
        # the frames where the driven browser shows them; and /latest/PREFIX.png serves each
        # scene's newest frame for scripts.
        t = time.monotonic()
        plain = os.path.join(ARTIFACTS, "plain_screenshot.png")
        if os.path.exists(plain):
            os.remove(plain)
        try:
            subprocess.run([shutil.which("chromium"), "--headless", "--no-sandbox", "--disable-gpu",
                            "--disable-dev-shm-usage", "--hide-scrollbars", "--force-device-scale-factor=1",
                            "--user-data-dir=" + os.path.join(work, "plain-profile"), "--window-size=%d,%d" % WINDOW,
                            "--screenshot=" + plain, base_url],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=60, check=False,
                           start_new_session=True)
        except subprocess.TimeoutExpired:
            raise Failure("chromium --headless --screenshot did not finish in 60 s: the page never ends loading")
        if not os.path.exists(plain):
            raise Failure("chromium --headless --screenshot wrote no file")
        lap("plain headless screenshot", t)
        print("plain screenshot: " + plain)
        check_screenshot(open(plain, "rb").read(), page, frames_by_id, base_url, plot=False)
        for sc in state["scenes"]:
            newest = sc["frames"][-1]  # kept in cycle order: the last is the newest, whatever came last
            if http_get(base_url + "latest/" + sc["prefix"] + ".png") != http_get(base_url + newest["url"].lstrip("/")):
                raise Failure("/latest/%s.png is not the scene's newest frame" % sc["prefix"])
        print("/latest/<prefix>.png: the newest frame of " + ", ".join(sc["prefix"] for sc in state["scenes"]))

        # 5. Full size, one step back through the kept frames.
        browser.eval("document.querySelector('figure.scene').click()")
        v = wait_for("the viewer at the latest frame",
                     lambda: (lambda p: p if p["open"] and p["cycle"] == 7 and p["loaded"] else Failure(p))(probe(browser, VIEWER_PROBE)), 10)
        browser.eval("document.getElementById('v-older').click()")
        v = wait_for("the viewer one frame back",
                     lambda: (lambda p: p if p["cycle"] == 6 and p["loaded"] and p["shown"] == p["frame"] else Failure(p))(probe(browser, VIEWER_PROBE)), 10)
        if "of %d kept" % KEEP not in v["position"] or "stepped back" not in v["position"]:
            raise Failure("the viewer does not say where it is in the kept frames: %r" % v["position"])
        vshot = read_png(browser.screenshot(os.path.join(ARTIFACTS, "viewer.png")))
        x, y, w, h = (int(round(c)) for c in v["rect"])
        if w < 300:
            raise Failure("the full-size view is only %d px wide" % w)
        mean, dev = region_stats(vshot, x + 2, y + 2, x + w - 2, y + h - 2, step=4)
        if dev < 5:
            raise Failure("the full-size view is flat in its screenshot")
        print("viewer: %s; %s" % (v["position"], v["info"]))
        browser.eval("document.getElementById('v-close').click()")

        # helio-tap stops cleanly with the page still open.
        t = time.monotonic()
        rc = procs.stop("tap", 10)
        lap("helio-tap stop", t)
        if rc != 0:
            raise Failure("helio-tap exited with %s on SIGTERM" % rc)
        if "disconnected from" not in procs.log("tap"):
            raise Failure("helio-tap did not log the compositor going away")
        compositor.stop()
        ok = True
    except Failure as e:
        print("live_page_e2e: FAILED: %s" % e)
    finally:
        if browser:
            browser.close()
        procs.stop_all()
        if not ok:
            for name in os.listdir(work):
                if name.endswith(".log"):
                    shutil.copy(os.path.join(work, name), ARTIFACTS)
            print("logs copied to " + ARTIFACTS)
        shutil.rmtree(work, ignore_errors=True)
    timings.append(("total", time.monotonic() - T_START))
    print("timings: " + ", ".join("%s %.1f s" % t for t in timings))
    print("live_page_e2e: ok" if ok else "live_page_e2e: FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
