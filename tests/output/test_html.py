"""`almove run --html`: one self-contained page, opened in a real headless browser (Debian's
chromium, WebGL through SwiftShader), shows the robot: its screenshot differs from that of an
empty scene where the arm stands; the camera is above the floor and the arm fills at least 35%
of the picture's height, for every built-in arm and for an arm placed away from the origin."""

from __future__ import annotations

import re
import shutil
import signal
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
PROGRAM = """
arm p = planar2r(l1 = 0.5*m, l2 = 0.4*m);
move p to joints(60*deg, -30*deg) with duration = 2*seconds;
"""
EMPTY = 'print("nothing moves");\n'


def html_of(tmp_path: Path, source: str, name: str) -> tuple[subprocess.CompletedProcess, Path]:
    """`almove run NAME.al --html NAME.html` on ``source``: the finished process and the page."""
    program, page = tmp_path / f"{name}.al", tmp_path / f"{name}.html"
    program.write_text(source)
    result = subprocess.run([sys.executable, "-m", "almove", "run", str(program), "--html", str(page)],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    return result, page


@pytest.fixture(scope="module")
def pages(tmp_path_factory) -> dict[str, tuple[subprocess.CompletedProcess, Path]]:
    """The page of PROGRAM ("arm") and of EMPTY ("empty"), each made once for the tests that
    read them (which share an xdist worker: PAGES)."""
    tmp_path = tmp_path_factory.mktemp("pages")
    return {"arm": html_of(tmp_path, PROGRAM, "arm"), "empty": html_of(tmp_path, EMPTY, "empty")}


PAGES = pytest.mark.xdist_group("test_html: pages")


@PAGES
def test_the_page_is_self_contained(pages):
    page = pages["arm"][1].read_text()
    assert "MeshCat.Viewer" in page
    assert "<script src=" not in page and "http://" not in page.split("<script>")[0]
    assert page.count("fetch(\"data:application/octet-binary;base64,") > 5  # objects, paths, animation


@PAGES
def test_stdout_is_only_what_the_program_prints(pages):
    assert pages["empty"][0].stdout == "nothing moves\n"


def chromium(page: Path, *args: str, budget: int = 4000) -> subprocess.CompletedProcess:
    """Chromium opens the page and runs it for ``budget`` ms of virtual time (each of them is
    rendered in software: a second takes seconds)."""
    return subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--enable-unsafe-swiftshader",
                           "--use-angle=swiftshader", "--no-first-run", "--disable-background-networking",
                           "--disable-component-update", "--disable-sync",
                           f"--user-data-dir={page.parent / 'profile'}", "--window-size=640,480",
                           f"--virtual-time-budget={budget}", *args, page.as_uri()],
                          capture_output=True, text=True, timeout=120, check=True)


def picture(png: Path) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(png).convert("RGB"), dtype=float)


def screenshot(page: Path, out: Path, budget: int = 4000) -> np.ndarray:
    chromium(page, f"--screenshot={out}", budget=budget)
    return picture(out)


@PAGES
@pytest.mark.skipif(CHROMIUM is None, reason="needs Debian's chromium (.ci/run installs it)")
def test_a_real_browser_draws_the_robot(tmp_path, pages):
    robot = screenshot(pages["arm"][1], tmp_path / "arm.png", budget=2000)  # as the camera test's pages
    empty = screenshot(pages["empty"][1], tmp_path / "empty.png", budget=2000)
    assert robot.shape == empty.shape == (480, 640, 3)
    differs = np.abs(robot - empty).max(axis=2) > 40
    # The arm (orange links, dark joints) covers a visible part of the picture.
    assert differs.mean() > 0.005, differs.mean()
    orange = (robot[..., 0] > 150) & (robot[..., 1] > 60) & (robot[..., 1] < 160) & (robot[..., 2] < 90)
    assert orange.sum() > 100, orange.sum()


#: Counts the commands meshcat has handled. The page fetches each of its COMMANDS on its own and
#: handles them as the fetches complete, in any order: the camera's may come after the
#: animation's, so the probe waits for all of them. Put before the page's first fetch.
COUNTER = """var handled = 0, COMMANDS = {commands};
viewer.handle_command_bytearray = ((handle) => (bytes) => {{ handle(bytes); handled += 1; }})(
  viewer.handle_command_bytearray.bind(viewer));
"""
# Once meshcat has handled every command (COUNTER) and the camera has been still for half a
# second: the camera's position in the station (the frame of meshcat's /meshcat/almove, where
# the scene is) written into the page, and the controls hidden so that the screenshot is the 3D
# view alone.
PROBE = """<script>
let last = "", steady = 0;
function probe() {
  const station = viewer.scene_tree.find(["meshcat", "almove"]).object;
  // (matrixWorld is otherwise brought up to date only by a render, which may not have come yet)
  viewer.scene.updateMatrixWorld(true);
  viewer.camera.updateMatrixWorld(true);
  const eye = station.worldToLocal(viewer.camera.getWorldPosition(viewer.camera.position.clone()));
  const reading = eye.toArray().join(" ");
  steady = reading == last ? steady + 1 : 0;
  last = reading;
  if (handled < COMMANDS || steady < 5) {
    setTimeout(probe, 100);  // meshcat's commands still being read
    return;
  }
  const out = document.createElement("pre");
  out.id = "probe";
  out.style.display = "none";
  out.textContent = "camera " + reading;
  document.body.appendChild(out);
  viewer.gui.domElement.style.display = "none";
}
setTimeout(probe, 100);
</script>
"""
MOVE = "move barm to barm * trans(nilrot, vector(0, 0, 5)*cm) with duration = 0.5*seconds;\n"
#: name: (program, the floor's height [m])
# In the browser: the tallest arm at the station, and one placed off it on a raised floor (each
# takes a browser's start; tests/output/test_scene.py frames every arm in numbers).
FRAMED = {"puma560": ("arm barm = puma560;\n" + MOVE, 0.0),
          "placed": ("arm barm = puma560 at frame(nilrot, vector(2, 1.5, 0.8)*m);\n" + MOVE, 0.8)}


def robot_rows(image: np.ndarray) -> float:
    """The share of the picture's rows that show the first arm: its own colour (orange) or the
    greys of its joints, pedestal and hand (the sky, the floor's grid and the markers are blue,
    steel blue, red, green or white)."""
    r, g, b = image[..., 0], image[..., 1], image[..., 2]
    orange = (r > 100) & (r - b > 60) & (g > 0.25 * r) & (g < 0.8 * r)
    grey = (np.ptp(image, axis=2) < 14) & (image.mean(axis=2) > 12) & (image.mean(axis=2) < 215)
    rows = np.flatnonzero((orange | grey).sum(axis=1) >= 2)
    return (rows[-1] - rows[0] + 1) / image.shape[0] if len(rows) else 0.0


@pytest.mark.skipif(CHROMIUM is None, reason="needs Debian's chromium (.ci/run installs it)")
@pytest.mark.parametrize("name", FRAMED)
def test_the_camera_looks_down_on_the_arm_and_the_arm_fills_the_picture(tmp_path, name):
    source, floor = FRAMED[name]
    _, page = html_of(tmp_path, source, name)
    text = page.read_text()
    first, end = text.index('fetch("data:'), text.rindex("</body>")
    counter = COUNTER.format(commands=text.count('fetch("data:'))
    page.write_text(text[:first] + counter + text[first:end] + PROBE + text[end:])
    png = tmp_path / f"{name}.png"
    # one run of the page: its DOM and its picture, both at the end of the same 2 s
    dom = chromium(page, "--dump-dom", f"--screenshot={png}", budget=2000).stdout
    eye = re.search(r'<pre id="probe"[^>]*>camera ([^ <]+) ([^ <]+) ([^ <]+)<', dom)
    assert eye is not None, "the page did not load its scene"
    assert float(eye.group(3)) > floor + 0.3, eye.groups()  # above the floor, looking down
    share = robot_rows(picture(png))
    assert share >= 0.35, share


def test_view_serves_the_viewer_on_loopback_and_prints_its_url(tmp_path):
    import urllib.request

    program = tmp_path / "p.al"
    program.write_text(PROGRAM)
    process = subprocess.Popen([sys.executable, "-m", "almove", "run", str(program), "--quiet", "--view"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    watchdog = threading.Timer(120.0, process.kill)  # a viewer that never announces itself ends the wait
    watchdog.start()
    try:
        line = process.stdout.readline()
        assert line.startswith("viewer: http://127.0.0.1:"), line
        url = line.split(" ", 1)[1].strip()
        with urllib.request.urlopen(url, timeout=30) as response:
            assert response.status == 200
            assert b"main.min.js" in response.read()  # meshcat's viewer page
    finally:
        watchdog.cancel()
        process.send_signal(signal.SIGINT)  # as Ctrl-C: the viewer's server is stopped too
        try:
            # 0 once the run is shown and served, 130 if Ctrl-C came while it still ran; never a traceback
            assert process.wait(timeout=60) in (0, 130)
            assert "Traceback" not in process.stderr.read()
        finally:
            if process.poll() is None:
                process.kill()
                process.wait()


def test_repl_view_announces_the_viewer_and_stays_in_step():
    script = "arm a = onelink;\nmove a to joints(45*deg);\n:where\n"
    result = subprocess.run([sys.executable, "-m", "almove", "repl", "--view"], input=script,
                            capture_output=True, text=True, timeout=120)
    lines = result.stdout.splitlines()
    assert lines[0].startswith("viewer: http://127.0.0.1:")
    assert "a: joints(0.785398163 rad)" in lines
    assert result.returncode == 0, result.stderr
