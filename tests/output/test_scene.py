"""The viewer's scene as numbers (almove/output/scene.py): the one mapping of station vectors
into meshcat's y-up camera frame, a camera above and in front that frames what is drawn, the
floor under the arms, parts carried and left behind, via points and targets, the hands."""

from __future__ import annotations

import math

import numpy as np
import pytest

import almove
from almove.output import scene as sc
from almove.output.viewer import tube

MOVE = "move barm to barm * trans(nilrot, vector(0, 0, 5)*cm) with duration = 0.5*seconds;\n"


def scene_of(source: str) -> tuple[sc.Scene, almove.Session, almove.Result]:
    session = almove.Session()
    result = session.run(source, filename="test.al")
    return sc.scene_of(session.arms, result.trajectories, session.carried), session, result


def picture(view: sc.View, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Where points land in a pinhole picture of the view: (horizontal, vertical), each as a
    fraction of the half-width at aspect 1 and of the half-height (-1 to 1 is in the frame)."""
    back = (view.eye - view.target) / np.linalg.norm(view.eye - view.target)
    right = np.cross(-back, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, -back)
    rel = points - view.eye
    depth = rel @ -back
    half = math.tan(math.radians(sc.FOV) / 2)
    return (rel @ right) / depth / half, (rel @ up) / depth / half


def test_station_vectors_in_meshcats_camera_frame():
    """meshcat's camera frame (/Cameras/default/rotated) is the station's turned +90 degrees
    about x: a vector mapped into it and turned back is itself; the station's up is its y."""
    turn = np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])  # rotation about x by +90 degrees
    for v in np.random.default_rng(3).normal(size=(20, 3)):
        assert np.allclose(turn @ sc.station_to_camera(v), v)
    assert np.allclose(sc.station_to_camera([0, 0, 1]), [0, 1, 0])
    assert np.allclose(sc.station_to_camera([0, 1, 0]), [0, 0, -1])  # not (0, 0, 1): the old camera's fault


@pytest.mark.parametrize("box", [((0, 0, 0), (0.5, 0.3, 1.2)), ((2.0, 1.5, 0.8), (2.6, 2.4, 1.9)),
                                 ((-1, -1, 0), (1, 1, 0.1))])
def test_the_view_looks_down_at_the_middle_and_fills_the_height(box):
    low, high = np.array(box[0], float), np.array(box[1], float)
    corners = np.array([[x, y, z] for x in (low[0], high[0]) for y in (low[1], high[1]) for z in (low[2], high[2])])
    view = sc.frame_view(corners, np.array([1.0, 0.0]))
    assert view.eye[2] > view.target[2] and view.eye[2] > high[2]  # above, looking down
    margin = 0.25 * (high - low).max()  # the target moves to centre the picture, never far
    assert np.all(view.target >= low - margin) and np.all(view.target <= high + margin)
    h, v = picture(view, corners)
    assert abs(v.max() + v.min()) < 1e-6 and abs(h.max() + h.min()) < 1e-6  # centred in the picture
    assert v.max() == pytest.approx(sc.FILL, abs=1e-6) or h.max() == pytest.approx(sc.WIDTH_FILL * sc.ASPECT, abs=1e-6)
    assert v.max() <= sc.FILL + 1e-6 and h.max() <= sc.WIDTH_FILL * sc.ASPECT + 1e-6


@pytest.mark.parametrize("model", ["puma560", "ur5", "panda", "stanford_arm", "planar2r"])
def test_every_arm_is_seen_from_above_on_a_floor_its_size(model):
    scene, _, _ = scene_of(f"arm barm = {model};\n" + MOVE)
    assert scene.floor.z == 0.0
    assert scene.view.eye[2] > 0.3
    assert 1.0 <= scene.floor.size <= 4.0 and scene.floor.step == 0.1  # not meshcat's 20 x 20 m
    assert not scene.station_axes  # the arm stands on the origin: no triad through its base
    outline = np.concatenate([sc._shape_points(a, np.arange(len(scene.times))) for a in scene.arms])
    _, v = picture(scene.view, outline)
    assert v.max() - v.min() >= 2 * 0.4  # the arm itself fills at least 40% of the height


def test_an_arm_away_from_the_origin_is_framed_on_its_own_floor():
    scene, _, _ = scene_of("arm barm = puma560 at frame(nilrot, vector(2, 1.5, 0.8)*m);\n" + MOVE)
    assert scene.floor.z == pytest.approx(0.8)
    assert np.linalg.norm(np.array(scene.floor.centre) - [2.1, 1.4]) < 0.5
    assert np.linalg.norm(scene.view.target - [2.2, 1.4, 1.3]) < 0.5  # the arm's middle, not the origin
    assert scene.view.eye[2] > 1.5
    assert not scene.station_axes  # the origin is below this floor


def test_the_station_triad_stands_at_the_origin_when_no_arm_is_on_it():
    scene, _, _ = scene_of("arm barm = puma560 at frame(nilrot, vector(0.6, 0, 0)*m);\n" + MOVE)
    assert scene.station_axes


def test_a_part_is_carried_then_left_where_it_was_put_down():
    source = """frame part;
part <- barm * trans(nilrot, vector(0, 0, 2)*cm);
pause 0.5*seconds;
affix part to barm;
move barm to barm * trans(nilrot, vector(10, 0, 0)*cm) with duration = 1*seconds;
unfix part from barm;
move barm to barm * trans(nilrot, vector(0, 10, 0)*cm) with duration = 1*seconds;
print(pos(part));
"""
    scene, session, result = scene_of(source)
    (part,) = scene.parts
    assert part.name == "part" and session.carried == {}
    put_down = np.array([float(v) for v in result.output.split("[")[1].split("]")[0].split(",")])
    assert np.allclose(part.poses[-1][:3, 3], put_down, atol=1e-6)  # where it was left, at the end
    arm = scene.arms[0]
    carried = (scene.times > 0.6) & (scene.times < 1.5)
    rel = np.linalg.inv(arm.tool[0]) @ part.poses[0]
    assert np.allclose(rel[:3, 3], [0, 0, 0.02], atol=1e-9)  # waiting where it is taken, before
    for f in np.flatnonzero(carried):
        assert np.allclose(part.poses[f], arm.tool[f] @ rel, atol=1e-9)
    assert np.allclose(part.poses[-1], part.poses[np.searchsorted(scene.times, 1.6)])  # still, after


def test_a_part_carried_at_the_end_follows_the_tool():
    scene, session, _ = scene_of("frame bolt;\nbolt <- barm;\naffix bolt to barm;\n" + MOVE)
    assert list(session.carried) == ["barm"]
    (part,) = scene.parts
    assert np.allclose(part.poses, scene.arms[0].tool)


def test_via_points_and_targets():
    scene, _, result = scene_of("move barm to barm * trans(nilrot, vector(10, 0, 0)*cm) via "
                                "barm * trans(nilrot, vector(5, 5, 0)*cm) with duration = 2*seconds;\n")
    arm = scene.arms[0]
    assert arm.vias.shape == (1, 3) and arm.targets.shape == (1, 4, 4)
    assert np.allclose(arm.targets[0][:3, 3], result.trajectories["barm"].tool[-1], atol=1e-9)
    start = result.trajectories["barm"].tool[0]
    assert np.linalg.norm(arm.vias[0] - start) == pytest.approx(math.hypot(0.05, 0.05), abs=1e-3)
    assert len(arm.path) == len(result.trajectories["barm"].t)


@pytest.mark.parametrize("opening", [0.0, 0.03, 0.08])
def test_the_fingers_open_ahead_of_the_tool(opening):
    scene, _, _ = scene_of("arm barm = ur5;\n")
    arm = scene.arms[0]
    palm, left, right = sc.hand_boxes(np.eye(4), opening, arm.hand, arm.hand_max)
    assert palm is not None and palm[0][2, 3] < 0  # the UR5's palm on its flange, behind the tool point
    gap = left[0][1, 3] - right[0][1, 3] - arm.hand.finger_thickness
    assert gap == pytest.approx(opening)  # their inner faces the opening apart
    assert left[0][2, 3] + left[1][2] / 2 == pytest.approx(arm.hand.tip) and arm.hand.tip > 0


def test_the_animation_frames_and_a_still_run():
    scene, _, _ = scene_of(MOVE)
    assert scene.times[0] == 0.0 and scene.times[-1] == pytest.approx(0.5)
    assert np.allclose(np.diff(scene.times), 1 / sc.FPS, atol=1e-9)
    still, _, _ = scene_of("arm barm = ur5;\n")
    assert len(still.times) == 1 and len(still.arms[0].path) <= 1


def test_the_tool_path_is_a_tube():
    line = np.array([[0, 0, 0], [0.1, 0, 0], [0.2, 0.1, 0], [0.2, 0.1, 0.0005]], float)
    vertices, faces = tube(line, 0.003, sides=8)
    assert vertices.shape == (3 * 8, 3) and faces.shape == (2 * 2 * 8, 3)  # the last point, too near, skipped
    assert np.allclose(np.linalg.norm(vertices[:8] - line[0], axis=1), 0.003)
    assert faces.max() < len(vertices)
    assert tube(line[:1], 0.003)[1].shape == (0, 3)
