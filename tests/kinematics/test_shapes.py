"""The link shapes of the built-in arms (almove/kinematics/shapes.py): data the viewer draws and
collision checks will use, sized to the real arms, connected at every configuration, the
Stanford arm's boom at its whole travel, and hands whose fingers stand clear of the wrist."""

from __future__ import annotations

import numpy as np
import pytest

from almove.kinematics.builtin import BUILTIN_MODELS, build_model
from almove.kinematics.model import Kinematics, Paint, Segment, Shape
from almove.kinematics.shapes import STANFORD_BOOM, STANFORD_SLEEVE

INDUSTRIAL = ("puma560", "ur5", "panda", "stanford_arm")


def _axis_distance(p, a, b) -> float:
    """The distance from point p to the segment a-b."""
    ab = b - a
    s = 0.0 if ab @ ab < 1e-18 else float(np.clip((p - a) @ ab / (ab @ ab), 0.0, 1.0))
    return float(np.linalg.norm(p - (a + s * ab)))


def _segments_distance(a0, a1, b0, b1, samples: int = 41) -> float:
    """The distance between two segments (sampled finely enough for a touch test)."""
    return min(_axis_distance(a0 + s * (a1 - a0), b0, b1) for s in np.linspace(0.0, 1.0, samples))


def _placed(model, q) -> list[tuple[Segment, np.ndarray, np.ndarray]]:
    """Every solid of a model with its ends in the base frame at configuration q."""
    poses = [np.eye(4)] + Kinematics(model).joint_placements(q)
    out = []
    for s in model.geometry:
        pose = poses[s.joint]
        out.append((s, (pose @ [*s.start, 1.0])[:3], (pose @ [*s.end, 1.0])[:3]))
    return out


@pytest.mark.parametrize("name", BUILTIN_MODELS)
def test_every_solid_is_a_shape_on_a_body(name):
    model = build_model(name)
    assert model.geometry
    for s in model.geometry:
        assert isinstance(s.shape, Shape) and isinstance(s.paint, Paint)
        assert 0 <= s.joint <= model.dof and s.radius > 0


@pytest.mark.parametrize("name", INDUSTRIAL)
def test_the_industrial_arms_have_links_of_their_own_sizes(name):
    model = build_model(name)
    radii = {s.radius for s in model.geometry}
    assert len(radii) >= 4, radii  # not one radius for every link
    links = [s.radius for s in model.geometry if s.paint is Paint.LINK]
    assert 0.024 <= min(links) and max(links) <= 0.10
    base = [s for s in model.geometry if s.paint is Paint.BASE]
    assert base and all(s.joint == 0 for s in base)


def test_the_puma_stands_on_a_column():
    model = build_model("puma560")
    column = max((s for s in model.geometry if s.joint == 0), key=lambda s: s.end[2] - s.start[2])
    assert column.shape is Shape.CYLINDER and column.radius >= 0.08
    assert column.start[2] <= 0.05 and column.end[2] >= 0.45  # floor to the trunk: a real pedestal


@pytest.mark.parametrize("name", INDUSTRIAL)
def test_each_body_touches_the_one_it_hangs_on(name):
    """At random configurations within the limits, some solid of every body touches (within
    5 mm, each taken as the capsule around its axis) a solid of an earlier body: the drawn arm
    holds together."""
    model = build_model(name)
    rng = np.random.default_rng(15)
    for _ in range(12):
        q = rng.uniform(model.qmin, model.qmax)
        solids = _placed(model, q)
        for body in range(1, model.dof + 1):
            own = [x for x in solids if x[0].joint == body]
            earlier = [x for x in solids if x[0].joint < body]
            if not own:
                continue
            gap = min(_segments_distance(a0, a1, b0, b1) - sa.radius * (1.42 if sa.shape is Shape.BOX else 1.0)
                      - sb.radius * (1.42 if sb.shape is Shape.BOX else 1.0)
                      for sa, a0, a1 in own for sb, b0, b1 in earlier)
            assert gap < 0.005, (name, body, gap, q)


@pytest.mark.parametrize("q3", [0.3048, 0.8, 1.27])
def test_the_stanford_boom_reaches_the_wrist_and_stays_in_its_sleeve(q3):
    model = build_model("stanford_arm")
    q = np.array([0.3, 0.5, q3, 0.2, 0.4, 0.1])
    solids = _placed(model, q)
    boom = next(x for x in solids if x[0].joint == 3 and x[0].shape is Shape.BOX)
    sleeve = next(x for x in solids if x[0].joint == 2 and x[0].shape is Shape.BOX)
    wrist = Kinematics(model).joint_placements(q)[3][:3, 3]
    assert np.linalg.norm(boom[1] - wrist) < 0.06  # the boom ends at the wrist ...
    length = float(np.linalg.norm(sleeve[2] - sleeve[1]))
    along = [(p - sleeve[1]) @ (sleeve[2] - sleeve[1]) / length for p in (boom[1], boom[2])]
    assert min(along) < length - 0.02 and max(along) > length  # ... and back into its sleeve
    assert STANFORD_BOOM + STANFORD_SLEEVE[1] > 1.27


@pytest.mark.parametrize("name", INDUSTRIAL)
def test_the_fingertips_are_clear_of_the_wrist(name):
    """The hand's fingertips are outside every solid of the arm (the fingers once pointed back
    into the wrist), at the arm's home pose."""
    model = build_model(name)
    tool = Kinematics(model).tool_se3(model.home).homogeneous
    for side in (1.0, -1.0):
        tip = (tool @ [0.0, side * 0.01, model.hand_shape.tip - 0.005, 1.0])[:3]
        for s, a, b in _placed(model, model.home):
            assert _axis_distance(tip, a, b) > s.radius, (name, s)
