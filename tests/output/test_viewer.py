"""What the viewer sends meshcat (almove/output/viewer.py), recorded by a stand-in visualizer:
the camera's eye and orbit target, meshcat's own grid and triad hidden, the animation looping,
every arm's solids, hand, tool path and markers in its colour, the parts; and the --html page
opening its controls."""

from __future__ import annotations

import math

import numpy as np
import pytest
from meshcat.path import Path

import almove
from almove.kinematics.model import Paint
from almove.output import viewer
from almove.output.scene import FOV, scene_of, station_to_camera


class Recorder:
    """Stands in for meshcat.Visualizer: every command, by the path it was sent to."""

    def __init__(self, log: dict | None = None, path: Path | None = None):
        self.log = {} if log is None else log
        self.path = Path(("meshcat",)) if path is None else path

    def __getitem__(self, path: str) -> Recorder:
        return Recorder(self.log, self.path.append(path))

    def _at(self) -> dict:
        return self.log.setdefault(self.path.lower(), {})

    def set_object(self, geometry, material=None):
        self._at()["object"] = (geometry, material)

    def set_transform(self, matrix=np.eye(4)):
        self._at()["transform"] = np.asarray(matrix)

    def set_property(self, key, value):
        self._at()[key] = value

    def set_animation(self, animation, play=True, repetitions=1):
        self.log["animation"] = (animation, play, repetitions)


SOURCE = """arm a = ur5;
arm b = panda at frame(nilrot, vector(1, 0, 0)*m);
frame bolt;
bolt <- b;
affix bolt to b;
move a to a * trans(nilrot, vector(5, 0, 5)*cm) via a * trans(nilrot, vector(0, 5, 0)*cm) with duration = 1*seconds;
unfix bolt from b;
"""


@pytest.fixture(scope="module")
def drawn():
    session = almove.Session()
    result = session.run(SOURCE)
    log = Recorder()
    viewer.draw(log, session.arms, result.trajectories, session.carried)
    return log.log, scene_of(session.arms, result.trajectories, session.carried)


def test_the_camera_has_its_eye_and_its_orbit_target(drawn):
    log, scene = drawn
    view = scene.view
    # the scene moved so that the target is at meshcat's origin, about which the camera orbits
    assert np.allclose(log["/meshcat/almove"]["transform"][:3, 3], -view.target)
    assert np.allclose(log["/Cameras/default"]["transform"], np.eye(4))
    camera = log["/Cameras/default/rotated/<object>"]
    assert np.allclose(camera["position"], station_to_camera(view.eye - view.target))
    assert camera["position"][1] > 0  # above the target: y is up in the camera's frame
    assert camera["fov"] == FOV


def test_meshcats_own_grid_and_triad_give_way_to_the_floor(drawn):
    log, scene = drawn
    assert log["/Grid"]["visible"] is False and log["/Axes"]["visible"] is False
    floor = log["/meshcat/almove/floor"]["object"][0]
    assert floor.geometry.position.shape[1] == len(scene.floor.lines())
    assert np.allclose(floor.geometry.position[2], scene.floor.z)


def test_the_animation_loops_with_a_rest_at_its_end(drawn):
    log, scene = drawn
    animation, play, repetitions = log["animation"]
    assert play and repetitions == math.inf
    clip = animation.clips[Path(("meshcat", "almove", "arms", "a", "j2"))]
    frames = clip.tracks["position"].frames
    assert frames[-1] - frames[-2] == round(viewer.HOLD * viewer.FPS)
    assert len(frames) == len(scene.times) + 1
    assert Path(("meshcat", "almove", "parts", "bolt")) in animation.clips


def test_every_arm_in_its_colour(drawn):
    log, scene = drawn
    for a in scene.arms:
        colour = viewer.ARM_COLOURS[a.index]
        solids = [k for k in log if k.startswith(f"/meshcat/almove/arms/{a.name}/j") and "object" in log[k]]
        assert len(solids) >= len(a.geometry)
        links = {log[k]["object"][1].color for k in solids}
        assert colour in links and viewer.PAINT_COLOURS[Paint.JOINT] in links
        assert {"palm", "left", "right"} <= {k.rsplit("/", 1)[1] for k in log if f"/{a.name}/hand/" in k}
    path = log["/meshcat/almove/arms/a/path"]["object"]
    assert path[1].color == viewer.ARM_COLOURS[0] and len(path[0].faces) > 0  # a tube, not a 1-pixel line
    assert "object" in log["/meshcat/almove/arms/a/vias/v0"] and "object" in log["/meshcat/almove/arms/a/targets/t0"]
    assert "object" in log["/meshcat/almove/arms/a/targets/axes"]
    assert "/meshcat/almove/arms/b/path" not in log  # b did not move


def test_a_part_let_go_is_still_drawn(drawn):
    log, scene = drawn
    assert "object" in log["/meshcat/almove/parts/bolt/box"]
    (part,) = scene.parts
    assert np.allclose(part.poses[-1], scene.arms[1].tool[0])


def test_the_page_opens_with_its_controls_open(tmp_path):
    session = almove.Session()
    result = session.run("arm a = onelink;\nmove a to joints(45*deg) with duration = 1*seconds;\n")
    page = viewer.static_html(session.arms, result.trajectories, session.carried)
    assert viewer.CONTROLS_OPEN in page and page.index(viewer.CONTROLS_OPEN) < page.rindex("</body>")
    assert "viewer.gui.open();" in viewer.CONTROLS_OPEN
