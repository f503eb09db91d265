"""The meshcat scene of a run: every arm drawn from its model's link shapes, its hand and the
parts it carries, the motion as an animation that loops, each arm's tool path with its via
points and targets, the floor, and a camera that frames it all (the numbers come from
:mod:`almove.output.scene`).

``--html FILE`` writes the scene as one self-contained HTML file (meshcat's viewer scripts
inlined, no network needed); meshcat's own server, started on 127.0.0.1 for the purpose, turns
the scene into that file.
"""

from __future__ import annotations

import math
import signal
import threading

import numpy as np

from ..kinematics.model import Paint, Segment, Shape
from .scene import FOV, FPS, HOLD, STATION_AXES, ArmScene, Scene, View, hand_boxes, scene_of, station_to_camera

ARM_COLOURS = (0xE07A1F, 0x2F6FB5, 0x3C9D4E, 0xB53A6F)
PAINT_COLOURS = {Paint.JOINT: 0x3A3A3A, Paint.BASE: 0x8C8C8C}
HAND_COLOUR = 0x4A4A4A
PART_COLOUR = 0x2CA02C
FLOOR_COLOUR = 0xA4B8CC  # a light steel blue: the arms are the only grey in the picture
PART_AXES = 0.08  # [m] the arms of a part's triad
TARGET_AXES = 0.05  # [m] the arms of a target's triad
PATH_RADIUS = 0.003  # [m] the tool path's tube
VIA_RADIUS, TARGET_RADIUS = 0.008, 0.011  # [m] the markers


def _along(start: np.ndarray, end: np.ndarray) -> np.ndarray:
    """The pose of a meshcat cylinder or box (its axis along y, centred) that spans start -> end."""
    direction = end - start
    length = float(np.linalg.norm(direction))
    y = direction / length if length > 1e-12 else np.array([0.0, 1.0, 0.0])
    helper = np.array([1.0, 0.0, 0.0]) if abs(y[0]) < 0.9 else np.array([0.0, 0.0, 1.0])
    x = np.cross(y, helper)
    x /= np.linalg.norm(x)
    z = np.cross(x, y)
    out = np.eye(4)
    out[:3, 0], out[:3, 1], out[:3, 2] = x, y, z
    out[:3, 3] = (start + end) / 2.0
    return out


def _translation(p) -> np.ndarray:
    out = np.eye(4)
    out[:3, 3] = p
    return out


def _draw_solid(node, s: Segment, colour: int) -> None:
    """One solid of an arm on the node of its body."""
    import meshcat.geometry as g

    material = g.MeshLambertMaterial(color=PAINT_COLOURS.get(s.paint, colour))
    start, end = np.array(s.start), np.array(s.end)
    length = float(np.linalg.norm(end - start))
    match s.shape:
        case Shape.CAPSULE:
            if length > 1e-9:
                node["body"].set_object(g.Cylinder(length, s.radius), material)
                node["body"].set_transform(_along(start, end))
            for name, at in (("start", start), ("end", end)):
                node[name].set_object(g.Sphere(s.radius), material)
                node[name].set_transform(_translation(at))
        case Shape.CYLINDER:
            node.set_object(g.Cylinder(max(length, 1e-4), s.radius), material)
            node.set_transform(_along(start, end))
        case Shape.BOX:
            node.set_object(g.Box([2 * s.radius, max(length, 1e-4), 2 * s.radius]), material)
            node.set_transform(_along(start, end))


def _triads(poses: np.ndarray, size: float):
    """meshcat line segments drawing the x (red), y (green) and z (blue) axes of each pose."""
    import meshcat.geometry as g

    points, colours = [], []
    for pose in poses:
        for k, colour in enumerate(((0.85, 0.1, 0.1), (0.1, 0.65, 0.1), (0.1, 0.25, 0.9))):
            points += [pose[:3, 3], pose[:3, 3] + size * pose[:3, k]]
            colours += [colour, colour]
    return g.LineSegments(g.PointsGeometry(np.array(points, dtype=np.float32).T,
                                           color=np.array(colours, dtype=np.float32).T),
                          g.LineBasicMaterial(vertexColors=True))


def tube(points: np.ndarray, radius: float, sides: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """A tube of ``radius`` [m] along a polyline (N x 3): its vertices (N*sides x 3) and
    triangles (faces x 3); points closer than a radius to the last kept one are skipped."""
    kept = [points[0]]
    for p in points[1:]:
        if np.linalg.norm(p - kept[-1]) >= radius:
            kept.append(p)
    line = np.array(kept)
    if len(line) < 2:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=int)
    tangents = np.gradient(line, axis=0)
    tangents /= np.maximum(np.linalg.norm(tangents, axis=1, keepdims=True), 1e-12)
    normal = np.cross(tangents[0], [0.0, 0.0, 1.0] if abs(tangents[0][2]) < 0.9 else [1.0, 0.0, 0.0])
    angles = np.linspace(0.0, 2 * np.pi, sides, endpoint=False)
    rings = []
    for t in tangents:  # a normal carried along the path (no twist where the path turns)
        normal = normal - (normal @ t) * t
        normal /= max(np.linalg.norm(normal), 1e-12)
        binormal = np.cross(t, normal)
        rings.append(np.cos(angles)[:, None] * normal + np.sin(angles)[:, None] * binormal)
    vertices = (line[:, None, :] + radius * np.array(rings)).reshape(-1, 3)
    i, k = np.meshgrid(np.arange(len(line) - 1), np.arange(sides), indexing="ij")
    a, b = i * sides + k, i * sides + (k + 1) % sides
    faces = np.concatenate([np.stack([a, b, a + sides], -1), np.stack([b, b + sides, a + sides], -1)]).reshape(-1, 3)
    return vertices, faces


def _draw_arm(vis, a: ArmScene) -> None:
    """The still parts of an arm: its solids, hand, tool path, via points and targets."""
    import meshcat.geometry as g

    colour = ARM_COLOURS[a.index % len(ARM_COLOURS)]
    root = vis["almove"]["arms"][a.name]
    for k, s in enumerate(a.geometry):
        _draw_solid(root[f"j{s.joint}"][f"s{k}"], s, colour)
    hand = g.MeshLambertMaterial(color=HAND_COLOUR)
    for name, box in zip(("palm", "left", "right"), hand_boxes(a.tool[0], float(a.opening[0]), a.hand, a.hand_max)):
        if box is not None:
            root["hand"][name].set_object(g.Box(box[1].tolist()), hand)
    material = g.MeshLambertMaterial(color=colour)
    if len(a.path) > 1:
        vertices, faces = tube(a.path, PATH_RADIUS)
        if len(faces):
            root["path"].set_object(g.TriangularMeshGeometry(vertices, faces), material)
    for k, p in enumerate(a.vias):
        root["vias"][f"v{k}"].set_object(g.Sphere(VIA_RADIUS), g.MeshLambertMaterial(color=0xFFFFFF))
        root["vias"][f"v{k}"].set_transform(_translation(p))
    for k, pose in enumerate(a.targets):
        root["targets"][f"t{k}"].set_object(g.Sphere(TARGET_RADIUS), material)
        root["targets"][f"t{k}"].set_transform(_translation(pose[:3, 3]))
    if len(a.targets):
        root["targets"]["axes"].set_object(_triads(a.targets, TARGET_AXES))


def _place(at, scene: Scene, f: int) -> None:
    """Everything that moves, at frame f (``at``: the visualizer, or an animation frame of it)."""
    for a in scene.arms:
        root = at["almove"]["arms"][a.name]
        for j in range(len(a.bodies[f])):
            root[f"j{j}"].set_transform(a.bodies[f, j])
        for name, box in zip(("palm", "left", "right"), hand_boxes(a.tool[f], float(a.opening[f]), a.hand, a.hand_max)):
            if box is not None:
                root["hand"][name].set_transform(box[0])
    for p in scene.parts:
        at["almove"]["parts"][p.name].set_transform(p.poses[f])


def _draw_floor(vis, scene: Scene) -> None:
    import meshcat.geometry as g

    vis["/Grid"].set_property("visible", False)  # meshcat's own: 20 x 20 m at z = 0
    vis["/Axes"].set_property("visible", False)  # ... and a 0.5 m triad at the origin
    lines = scene.floor.lines().astype(np.float32)
    vis["almove"]["floor"].set_object(g.LineSegments(g.PointsGeometry(lines.T),
                                                     g.LineBasicMaterial(color=FLOOR_COLOUR)))
    if scene.station_axes:
        vis["almove"]["station"].set_object(_triads(np.eye(4)[None], STATION_AXES))


def set_camera(vis, view: View) -> None:
    """The camera at ``view.eye`` looking at ``view.target``, about which it orbits. meshcat's
    orbit controls turn about the origin of its world and place the camera in a y-up frame, so
    the scene (everything under ``almove``) is moved to put the target there, and the camera
    is placed at the eye's offset from the target in that frame."""
    vis["almove"].set_transform(_translation(-np.asarray(view.target, dtype=float)))
    vis["/Cameras/default"].set_transform(np.eye(4))
    vis["/Cameras/default/rotated/<object>"].set_property("fov", FOV)
    vis["/Cameras/default/rotated/<object>"].set_property("position",
                                                          station_to_camera(view.eye - view.target).tolist())


def draw(vis, arms: dict, trajectories: dict, parts: dict | None = None) -> None:
    """Arms, hands, parts, tool paths, the floor, the animation and the camera of a run, sent
    to a meshcat Visualizer. ``trajectories`` is the run's (a Recording also gives the motions'
    via points and targets and what the arms took hold of); ``parts`` maps an arm's name to the
    (name, pose on the tool) of the parts it carries at the end of the run."""
    import meshcat.animation as animation
    import meshcat.geometry as g

    scene = scene_of(arms, trajectories, parts)
    _draw_floor(vis, scene)
    for a in scene.arms:
        _draw_arm(vis, a)
    for p in scene.parts:
        node = vis["almove"]["parts"][p.name]
        node["box"].set_object(g.Box([p.size] * 3), g.MeshLambertMaterial(color=PART_COLOUR))
        # ... and faintly through whatever hides it (a part held at a wrist centre)
        node["ghost"].set_object(g.Box([p.size] * 3), g.MeshBasicMaterial(color=PART_COLOUR, opacity=0.45,
                                                                          depthTest=False))
        node["axes"].set_object(_triads(np.eye(4)[None], PART_AXES))
    # The first frame's pose also stands when the animation is not playing.
    _place(vis, scene, 0)
    set_camera(vis, scene.view)
    anim = animation.Animation(default_framerate=FPS)  # (none for a still run: the last one stops)
    if len(scene.times) > 1:
        last = len(scene.times) - 1
        for f in range(last + 1):
            with anim.at_frame(vis, f) as at:
                _place(at, scene, f)
        with anim.at_frame(vis, last + round(HOLD * FPS)) as at:  # a rest before it plays again
            _place(at, scene, last)
    vis.set_animation(anim, play=True, repetitions=math.inf)


#: Run in the --html page once it is built: the controls open on the animation's (play, pause,
#: time), not on meshcat's scene tree.
CONTROLS_OPEN = """<script>
viewer.gui.open();
viewer.gui.__folders["Scene"].close();
viewer.animator.folder.open();
</script>
"""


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
        page = vis.static_html()
    finally:
        close_viewer(vis)
    end = page.rindex("</body>")
    return page[:end] + CONTROLS_OPEN + page[end:]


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
