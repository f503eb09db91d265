"""`almove run --html`: one self-contained page, opened in a real headless browser (Debian's
chromium, WebGL through SwiftShader), shows the robot: its screenshot differs from that of an
empty scene where the arm stands."""

from __future__ import annotations

import shutil
import signal
import subprocess
import sys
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


def screenshot(page: Path, out: Path) -> np.ndarray:
    from PIL import Image

    subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--enable-unsafe-swiftshader",
                    "--use-angle=swiftshader", "--no-first-run", "--disable-background-networking",
                    "--disable-component-update", "--disable-sync", f"--user-data-dir={out.parent / 'profile'}",
                    "--window-size=640,480", "--virtual-time-budget=4000", f"--screenshot={out}",
                    page.as_uri()], capture_output=True, timeout=120, check=True)
    return np.asarray(Image.open(out).convert("RGB"), dtype=float)


@PAGES
@pytest.mark.skipif(CHROMIUM is None, reason="needs Debian's chromium (.ci/run installs it)")
def test_a_real_browser_draws_the_robot(tmp_path, pages):
    robot = screenshot(pages["arm"][1], tmp_path / "arm.png")
    empty = screenshot(pages["empty"][1], tmp_path / "empty.png")
    assert robot.shape == empty.shape == (480, 640, 3)
    differs = np.abs(robot - empty).max(axis=2) > 40
    # The arm (orange links, dark joints) covers a visible part of the picture.
    assert differs.mean() > 0.005, differs.mean()
    orange = (robot[..., 0] > 150) & (robot[..., 1] > 60) & (robot[..., 1] < 160) & (robot[..., 2] < 90)
    assert orange.sum() > 100, orange.sum()


def test_view_serves_the_viewer_on_loopback_and_prints_its_url(tmp_path):
    import urllib.request

    program = tmp_path / "p.al"
    program.write_text(PROGRAM)
    process = subprocess.Popen([sys.executable, "-m", "almove", "run", str(program), "--quiet", "--view"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = process.stdout.readline()
        assert line.startswith("viewer: http://127.0.0.1:"), line
        url = line.split(" ", 1)[1].strip()
        with urllib.request.urlopen(url, timeout=30) as response:
            assert response.status == 200
            assert b"main.min.js" in response.read()  # meshcat's viewer page
    finally:
        process.send_signal(signal.SIGINT)  # as Ctrl-C: the viewer's server is stopped too
        # 0 once the run is shown and served, 130 if Ctrl-C came while it still ran; never a traceback
        assert process.wait(timeout=30) in (0, 130)
        assert "Traceback" not in process.stderr.read()


def test_repl_view_announces_the_viewer_and_stays_in_step():
    script = "arm a = onelink;\nmove a to joints(45*deg);\n:where\n"
    result = subprocess.run([sys.executable, "-m", "almove", "repl", "--view"], input=script,
                            capture_output=True, text=True, timeout=120)
    lines = result.stdout.splitlines()
    assert lines[0].startswith("viewer: http://127.0.0.1:")
    assert "a: joints(0.785398163 rad)" in lines
    assert result.returncode == 0, result.stderr
