"""The meshcat scene of a run: every arm drawn from its model's link geometry, the motion as an
animation, the tool paths as lines, the camera framing it all.

``--html FILE`` writes the scene as one self-contained HTML file (meshcat's viewer scripts
inlined, no network needed); meshcat's own server, started on 127.0.0.1 for the purpose, turns
the scene into that file.
"""

from __future__ import annotations

import signal
import threading

import numpy as np

ARM_COLOURS = (0xE07A1F, 0x2F6FB5, 0x3C9D4E, 0xB53A6F)
PATH_COLOUR = 0xD62728
FPS = 30


def _segment_transform(start: np.ndarray, end: np.ndarray) -> np.ndarray:
    """The pose of a meshcat cylinder (its axis along y, centred) that spans start -> end."""
    direction = end - start
    length = float(np.linalg.norm(direction))
    y = direction / length
    helper = np.array([1.0, 0.0, 0.0]) if abs(y[0]) < 0.9 else np.array([0.0, 0.0, 1.0])
    x = np.cross(y, helper)
    x /= np.linalg.norm(x)
    z = np.cross(x, y)
    out = np.eye(4)
    out[:3, 0], out[:3, 1], out[:3, 2] = x, y, z
    out[:3, 3] = (start + end) / 2.0
    return out


def _pose(frame) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3], out[:3, 3] = frame.rot, frame.pos
    return out


HAND_COLOUR = 0x444444
PART_COLOUR = 0x2CA02C


def _hand_poses(tool: np.ndarray, opening: float) -> tuple[np.ndarray, np.ndarray]:
    """The two fingers of a hand at the tool frame, ``opening`` [m] apart along its y axis."""
    left, right = np.eye(4), np.eye(4)
    left[1, 3], right[1, 3] = opening / 2 + 0.006, -opening / 2 - 0.006
    left[2, 3] = right[2, 3] = -0.02
    return tool @ left, tool @ right


def draw(vis, arms: dict, trajectories: dict, parts: dict | None = None) -> None:
    """Objects, tool paths, hands, carried parts, animation and camera of a run, sent to a
    meshcat Visualizer. ``parts`` maps an arm's name to the (name, pose on the tool) of the parts
    it carries at the end of the run."""
    import meshcat.animation as animation
    import meshcat.geometry as g
    import meshcat.transformations as tf

    points = [np.zeros(3)]
    anim = animation.Animation(default_framerate=FPS)
    for index, (name, arm) in enumerate(arms.items()):
        colour = ARM_COLOURS[index % len(ARM_COLOURS)]
        material = g.MeshLambertMaterial(color=colour)
        root = vis["almove"][name]
        base = _pose(arm.base)
        root["j0"].set_transform(base)
        root["j0"]["base"].set_object(g.Cylinder(0.02, 0.12), g.MeshLambertMaterial(color=0x555555))
        root["j0"]["base"].set_transform(tf.rotation_matrix(np.pi / 2, [1, 0, 0]))
        for k, segment in enumerate(arm.model.geometry):
            start, end = np.array(segment.start), np.array(segment.end)
            if np.linalg.norm(end - start) < 1e-9:
                continue
            node = root[f"j{segment.joint}"][f"link{k}"]
            node.set_object(g.Cylinder(float(np.linalg.norm(end - start)), segment.radius), material)
            node.set_transform(_segment_transform(start, end))
        for j in range(1, arm.model.dof + 1):
            root[f"j{j}"]["joint"].set_object(g.Sphere(0.045), g.MeshLambertMaterial(color=0x333333))
        for finger in ("left", "right"):
            root["hand"][finger].set_object(g.Box([0.012, 0.012, 0.04]), g.MeshLambertMaterial(color=HAND_COLOUR))
        carried = (parts or {}).get(name, [])
        for part, _ in carried:
            root["parts"][part].set_object(g.Box([0.04, 0.04, 0.04]), g.MeshLambertMaterial(color=PART_COLOUR))

        def place(at, q, opening):
            """The arm, its hand and what it carries at configuration q."""
            placements = arm.kin.joint_placements(q)
            for j, placement in enumerate(placements, start=1):
                at[f"j{j}"].set_transform(base @ placement)
            tool = base @ arm.kin.tool_se3(q).homogeneous
            left, right = _hand_poses(tool, opening)
            at["hand"]["left"].set_transform(left)
            at["hand"]["right"].set_transform(right)
            for part, rel in carried:
                at["parts"][part].set_transform(tool @ rel)
            return placements

        trajectory = trajectories.get(name)
        if trajectory is None or len(trajectory.t) == 0:
            place(root, arm.q, arm.hand)
            continue
        path = trajectory.tool
        points.extend(path)
        if len(path) > 1:
            root["path"].set_object(g.Line(g.PointsGeometry(path.T.astype(np.float32)),
                                           g.LineBasicMaterial(color=PATH_COLOUR, linewidth=2)))
        frames = max(1, int(np.ceil(trajectory.t[-1] * FPS)))
        for frame in range(frames + 1):
            t = min(frame / FPS, float(trajectory.t[-1]))
            i = min(int(np.searchsorted(trajectory.t, t)), len(trajectory.t) - 1)
            with anim.at_frame(vis, frame) as at:
                placements = place(at["almove"][name], trajectory.q[i], float(trajectory.hand[i]))
            points.extend((base @ p)[:3, 3] for p in placements)
        # The first frame's pose also stands when the animation is not playing.
        place(root, trajectory.q[0], float(trajectory.hand[0]))
    _frame_camera(vis, np.array(points))
    vis.set_animation(anim, play=True, repetitions=1)


def _frame_camera(vis, points: np.ndarray) -> None:
    """Aim the camera at the middle of everything drawn, from above and in front, far enough
    to see it all. The camera rig is moved to that middle; in the frame meshcat places the
    camera in, a station offset (x, y, z) is (x, -z, y)."""
    import meshcat.transformations as tf

    low, high = points.min(axis=0), points.max(axis=0)
    centre = (low + high) / 2.0
    radius = max(float(np.linalg.norm(high - low)) / 2.0, 0.3)
    vis["/Cameras/default"].set_transform(tf.translation_matrix(centre))
    x, y, z = 2.0 * radius * np.array([1.0, -1.0, 1.6])
    vis["/Cameras/default/rotated/<object>"].set_property("position", [x, -z, y])


def open_viewer():
    """meshcat's Visualizer with its server on 127.0.0.1 (quietly: almove prints the URL)."""
    import contextlib
    import io

    import meshcat

    with contextlib.redirect_stdout(io.StringIO()):  # meshcat announces its server's URL
        return meshcat.Visualizer()


def close_viewer(vis) -> None:
    """Stop the viewer's server and drop what was still to be sent to it (a message cut off by
    Ctrl-C would otherwise hold the process at exit)."""
    process = getattr(vis.window, "server_proc", None)
    if process is not None:
        process.kill()
        process.wait()
    socket = getattr(vis.window, "zmq_socket", None)
    if socket is not None:
        socket.close(linger=0)


def redraw(vis, arms: dict, trajectories: dict, parts: dict | None = None) -> None:
    """The scene anew: what the last input did (the REPL's --view)."""
    vis["almove"].delete()
    draw(vis, arms, trajectories, parts)


def static_html(arms: dict, trajectories: dict, parts: dict | None = None) -> str:
    """The scene as one self-contained HTML page."""
    vis = open_viewer()
    try:
        draw(vis, arms, trajectories, parts)
        return vis.static_html()
    finally:
        close_viewer(vis)


_interrupted = threading.Event()


def watch_interrupts() -> None:
    """From now on Ctrl-C (SIGINT) and SIGTERM end the viewer: besides raising
    KeyboardInterrupt where the program is, they are remembered, so that serve() stops even if
    the exception landed in code that swallowed it."""
    def interrupted(signum, frame):
        _interrupted.set()
        raise KeyboardInterrupt

    _interrupted.clear()
    signal.signal(signal.SIGINT, interrupted)
    signal.signal(signal.SIGTERM, interrupted)  # a terminated viewer stops its server too


def serve(vis, arms: dict, trajectories: dict, parts: dict | None = None) -> None:
    """``--view``: draw the run in the live viewer ``vis`` (opened, and its URL printed, before
    the run started, and watch_interrupts() called), play it in real time, and serve until
    interrupted."""
    try:
        if not _interrupted.is_set():
            draw(vis, arms, trajectories, parts)
        while not _interrupted.wait(0.25):
            pass
    except KeyboardInterrupt:
        pass
    finally:
        close_viewer(vis)
