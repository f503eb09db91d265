"""What the arms took hold of, and when: the grips on each arm's timeline (what the viewer draws
parts from), kept by a run's recording as they were."""

from __future__ import annotations

import numpy as np

import almove

PROGRAM = """arm a = puma560;
arm b = puma560 at frame(nilrot, vector(1, 0, 0)*m);
frame part;
part <- a * trans(nilrot, vector(0, 0, 3)*cm);
affix part to a;
move a to a * trans(nilrot, vector(5, 0, 0)*cm) with duration = 1*seconds;
affix part to b;
pause 0.5*seconds;
unfix part from b;
"""


def test_affix_and_unfix_on_an_arm_are_grips_on_its_timeline():
    recording = almove.Session().run(PROGRAM).trajectories
    a, b = recording.timeline("a").grips, recording.timeline("b").grips
    assert [(g.t, g.part, g.pose is None) for g in a] == [(0.0, "part", False), (1.0, "part", True)]
    assert [(g.t, g.part, g.pose is None) for g in b] == [(1.0, "part", False), (1.5, "part", True)]
    assert np.allclose(a[0].pose[:3, 3], [0.0, 0.0, 0.03]) and np.allclose(a[0].pose[:3, :3], np.eye(3))


def test_a_recording_keeps_the_grips_it_had():
    session = almove.Session()
    first = session.run(PROGRAM).trajectories
    session.run("affix part to a;\n")
    assert len(first.timeline("a").grips) == 2
    assert len(session.run("pause 0.1*seconds;\n").trajectories.timeline("a").grips) == 3
