"""What the viewer shows of a run, as numbers (no meshcat here): every arm's bodies, hand and
tool path frame by frame, the via points and targets of its motions, the parts arms carried,
the floor, and the camera that frames it all.

Coordinates are the station's (z up) throughout; :func:`station_to_camera` is the one place
where they meet meshcat's camera frame (y up).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ..kinematics.model import HandShape, Segment, Shape

FPS = 30  # animation frames per second
HOLD = 1.0  # [s] the animation rests at its end before it plays again
FOV = 40.0  # [deg] the camera's vertical field of view (meshcat's 75 distorts a near arm)
FILL = 0.55  # how much of the frame's height the scene fills
ASPECT = 4.0 / 3.0  # the narrowest window the scene is framed for (width / height)
WIDTH_FILL = 0.75  # at most this much of its width (meshcat's controls take the top right)
ELEVATION = 25.0  # [deg] the camera looks down on the scene at this angle
AZIMUTH = 35.0  # [deg] ... from this far round (about z) from straight in front of the arms
STATION_AXES = 0.15  # [m] the station's triad at its origin (drawn where no arm stands)


def station_to_camera(v) -> np.ndarray:
    """A station vector (z up) in the frame of meshcat's camera (``/Cameras/default/rotated``,
    y up: meshcat turns it by +90 degrees about x): (x, y, z) -> (x, z, -y)."""
    x, y, z = np.asarray(v, dtype=float)
    return np.array([x, z, -y])


@dataclass(frozen=True)
class View:
    """The camera: it looks from ``eye`` at ``target`` (the orbit controls' centre) [m]."""

    target: np.ndarray
    eye: np.ndarray


def frame_view(points: np.ndarray, front: np.ndarray) -> View:
    """A camera above and in front of ``points`` (N x 3 [m]), looking at their middle as the
    camera sees it (the target is moved until they reach as far above it in the picture as below,
    and as far left as right), as far away as it must be for them to fill FILL of the frame's
    height and at most WIDTH_FILL of its width in a window ASPECT wide. ``front`` is the horizontal
    direction the arms face."""
    ahead = math.atan2(front[1], front[0])
    # AZIMUTH to one side or the other: the side nearer the station's (+x, -y) quarter, where
    # the built-in arms have their shoulder offsets
    heading = max((ahead + math.radians(AZIMUTH), ahead - math.radians(AZIMUTH)),
                  key=lambda a: math.cos(a) - math.sin(a))
    up_angle = math.radians(ELEVATION)
    back = np.array([math.cos(up_angle) * math.cos(heading), math.cos(up_angle) * math.sin(heading),
                     math.sin(up_angle)])  # from the target towards the eye
    right = np.cross(-back, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, -back)
    half = math.tan(math.radians(FOV) / 2.0)
    target = (points.min(axis=0) + points.max(axis=0)) / 2.0
    for _ in range(6):
        rel = points - target
        near = rel @ back  # how much nearer the eye than the target each point is
        distance = max(float(np.max(near + np.abs(rel @ up) / (FILL * half))),
                       float(np.max(near + np.abs(rel @ right) / (WIDTH_FILL * half * ASPECT))), 0.3)
        depth = distance - near
        v, h = (rel @ up) / depth, (rel @ right) / depth  # where each point is in the picture
        target = target + distance * ((v.max() + v.min()) / 2.0 * up + (h.max() + h.min()) / 2.0 * right)
    return View(target, target + distance * back)


@dataclass(frozen=True)
class Floor:
    """The grid on the floor: a square ``size`` [m] across, centred at ``centre`` (x, y), at
    height ``z``, lines ``step`` apart on the station's multiples of ``step``."""

    z: float
    centre: tuple[float, float]
    size: float
    step: float

    def lines(self) -> np.ndarray:
        """The grid's lines as pairs of points (2L x 3)."""
        half = self.size / 2.0
        cx, cy = self.centre
        out = []
        for k in np.arange(-half, half + 1e-9, self.step):
            out += [(cx + k, cy - half, self.z), (cx + k, cy + half, self.z),
                    (cx - half, cy + k, self.z), (cx + half, cy + k, self.z)]
        return np.array(out)


@dataclass(frozen=True, eq=False)
class ArmScene:
    """One arm, frame by frame: ``bodies`` (F x (dof + 1) x 4 x 4) the pose of each body in the
    station (0: the base); ``tool`` (F x 4 x 4); ``opening`` (F,) the hand's [m]. ``path`` (N x 3)
    the tool's path over the whole run, ``vias`` (V x 3) the tool at its motions' via points,
    ``targets`` (T x 4 x 4) the tool frame at the end of each motion [m]."""

    name: str
    index: int  # the arm's place in the order the arms came to exist
    geometry: tuple[Segment, ...]
    hand: HandShape
    hand_max: float
    bodies: np.ndarray
    tool: np.ndarray
    opening: np.ndarray
    path: np.ndarray
    vias: np.ndarray
    targets: np.ndarray


PART_SIZES = (0.02, 0.06)  # [m] the smallest and largest cube a part is drawn as


@dataclass(frozen=True, eq=False)
class PartScene:
    """A frame an arm carried during the run: its pose in the station at every frame (F x 4 x 4),
    drawn as a cube ``size`` [m] across (the hand's opening when it was first taken, within
    PART_SIZES)."""

    name: str
    poses: np.ndarray
    size: float


@dataclass(frozen=True, eq=False)
class Scene:
    times: np.ndarray  # (F,) [s] program time of each animation frame, FPS apart
    arms: tuple[ArmScene, ...]
    parts: tuple[PartScene, ...]
    floor: Floor
    station_axes: bool  # the station's triad at the origin (only where it is clear of the arms)
    view: View


def _pose(frame) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3], out[:3, 3] = frame.rot, frame.pos
    return out


def _interpolated(t: np.ndarray, times: np.ndarray, values: np.ndarray) -> np.ndarray:
    """values (N x ...) sampled at t, linearly at ``times`` (clipped to the samples)."""
    flat = values.reshape(len(values), -1)
    out = np.column_stack([np.interp(times, t, flat[:, k]) for k in range(flat.shape[1])])
    return out.reshape((len(times),) + values.shape[1:])


def hand_boxes(tool: np.ndarray, opening: float, hand: HandShape, hand_max: float):
    """The hand at a tool pose (4 x 4, station) opened ``opening`` [m]: (pose, size) of its palm
    (None if it has none), its left finger and its right finger, each a box (size x, y, z [m])."""
    t = hand.finger_thickness
    finger = np.array([hand.finger_width, t, hand.finger_length])
    z = hand.tip - hand.finger_length / 2.0
    boxes = []
    if hand.palm_depth > 0:
        width = hand.palm_width or hand_max + 2 * t
        palm = np.eye(4)
        palm[2, 3] = hand.tip - hand.finger_length - hand.palm_depth / 2.0
        boxes.append((tool @ palm, np.array([max(hand.finger_width, 0.04), width, hand.palm_depth])))
    else:
        boxes.append(None)
    for side in (1.0, -1.0):
        pose = np.eye(4)
        pose[1, 3], pose[2, 3] = side * (opening / 2.0 + t / 2.0), z
        boxes.append((tool @ pose, finger))
    return boxes


def _timeline(trajectories, name: str):
    timeline = getattr(trajectories, "timeline", None)
    return timeline(name) if timeline is not None else None


def _arm_scene(index: int, name: str, arm, trajectory, timeline, times: np.ndarray) -> ArmScene:
    base = _pose(arm.base)
    model, kin = arm.model, arm.kin
    if trajectory is None or len(trajectory.t) == 0:
        qs = np.tile(arm.q, (len(times), 1))
        opening = np.full(len(times), float(arm.hand))
        path = np.zeros((0, 3))
    else:
        qs = _interpolated(trajectory.t, times, trajectory.q)
        opening = np.interp(times, trajectory.t, trajectory.hand)
        path = np.asarray(trajectory.tool, dtype=float)
    bodies = np.empty((len(times), model.dof + 1, 4, 4))
    tool = np.empty((len(times), 4, 4))
    bodies[:, 0] = base
    for f, q in enumerate(qs):
        bodies[f, 1:] = base @ np.array(kin.joint_placements(q))
        tool[f] = base @ kin.tool_se3(q).homogeneous
    vias, targets = [], []
    for motion in (timeline.motions if timeline is not None else ()):
        for segment in motion.segments[:-1]:
            q = segment.via if segment.via is not None else segment.q1
            vias.append((base @ kin.tool_se3(q).homogeneous)[:3, 3])
        targets.append(base @ kin.tool_se3(motion.end).homogeneous)
    return ArmScene(name, index, model.geometry, model.hand_shape, model.hand_max, bodies, tool, opening, path,
                    np.array(vias).reshape(-1, 3), np.array(targets).reshape(-1, 4, 4))


def _tool_at(arm, trajectory, t: float) -> np.ndarray:
    """The tool's pose in the station at program time t."""
    q = arm.q if trajectory is None or len(trajectory.t) == 0 else _interpolated(
        trajectory.t, np.array([t]), trajectory.q)[0]
    return _pose(arm.base) @ arm.kin.tool_se3(q).homogeneous


def _part_scenes(arms: Mapping, trajectories, carried: Mapping, arm_scenes: dict[str, ArmScene],
                 times: np.ndarray) -> list[PartScene]:
    """Every frame an arm took hold of during the run (its timeline's grips), and those
    ``carried`` lists (per arm, (name, 4x4 pose on the tool)) at the end: carried, each follows
    its arm's tool; let go, it stays where it was left; before it is first taken it waits where
    it is taken."""
    events: dict[str, list] = {}
    for name in arms:
        timeline = _timeline(trajectories, name)
        for grip in (timeline.grips if timeline is not None else ()):
            events.setdefault(grip.part, []).append((grip.t, grip.pose is not None, name, grip.pose))
    for name, held in carried.items():
        for part, pose in held:
            if part not in events and name in arms:
                events[part] = [(-math.inf, True, name, np.asarray(pose, dtype=float))]
    out = []
    for part, changes in events.items():
        changes.sort(key=lambda e: (e[0], e[1]))  # at one time, letting go comes first
        first = next((c for c in changes if c[1]), None)
        if first is None:
            continue

        def tool_at(arm_name: str, t: float) -> np.ndarray:
            return _tool_at(arms[arm_name], trajectories.get(arm_name), max(t, 0.0))

        taker = arm_scenes[first[2]]
        size = float(np.clip(np.interp(max(first[0], 0.0), times, taker.opening), *PART_SIZES))

        poses = np.empty((len(times), 4, 4))
        waiting = tool_at(first[2], first[0]) @ first[3]
        holder, rel, left, k = None, None, None, 0
        for f, t in enumerate(times):
            while k < len(changes) and changes[k][0] <= t + 1e-9:
                when, takes, arm_name, pose = changes[k]
                if takes:
                    holder, rel = arm_name, pose
                elif holder == arm_name:
                    left, holder = tool_at(holder, when) @ rel, None
                k += 1
            if holder is not None:
                poses[f] = arm_scenes[holder].tool[f] @ rel
            else:
                poses[f] = left if left is not None else waiting
        out.append(PartScene(part, poses, size))
    return out


def _front(arm_scenes) -> np.ndarray:
    """The horizontal direction the arms work in: from their bases towards the middle of their
    tools' paths (the station's x axis where that is not clear)."""
    reach = np.zeros(2)
    for a in arm_scenes:
        work = a.path if len(a.path) else a.tool[:, :3, 3]
        reach += work.mean(axis=0)[:2] - a.bodies[0, 0, :2, 3]
    return reach / np.linalg.norm(reach) if np.linalg.norm(reach) > 0.05 else np.array([1.0, 0.0])


def _shape_points(a: ArmScene, frames: np.ndarray) -> np.ndarray:
    """Points on the outline of every solid of an arm at some frames: its ends pushed out by
    its radius across its axis (and along it, for a capsule's round ends)."""
    out = [np.zeros((0, 3))]
    for s in a.geometry:
        start, end = np.array(s.start), np.array(s.end)
        axis = end - start
        if np.linalg.norm(axis) < 1e-9 or s.shape is Shape.CAPSULE:
            push = np.vstack([np.eye(3), -np.eye(3)])
        else:
            axis /= np.linalg.norm(axis)
            across = np.cross(axis, [1.0, 0.0, 0.0] if abs(axis[0]) < 0.9 else [0.0, 0.0, 1.0])
            across /= np.linalg.norm(across)
            other = np.cross(axis, across)
            push = np.vstack([across, -across, other, -other]) * (math.sqrt(2.0) if s.shape is Shape.BOX else 1.0)
        local = np.concatenate([start + s.radius * push, end + s.radius * push])
        local = np.column_stack([local, np.ones(len(local))]).T
        out.append((a.bodies[frames, s.joint] @ local)[:, :3, :].transpose(0, 2, 1).reshape(-1, 3))
    return np.concatenate(out)


def _floor(arm_scenes, points: np.ndarray) -> Floor:
    """Under the lowest base (or at 0 without arms), across what is drawn with a margin, and
    across the station's origin too where the floor is at its height and the origin near."""
    z = min((float(a.bodies[0, 0, 2, 3]) for a in arm_scenes), default=0.0)
    low, high = points[:, :2].min(axis=0), points[:, :2].max(axis=0)
    if abs(z) < 1e-9 and np.all(low - 0.5 <= 0.0) and np.all(high + 0.5 >= 0.0):
        low, high = np.minimum(low, 0.0), np.maximum(high, 0.0)
    span = float(max(high - low)) + 0.5
    step = 0.1 if span <= 3.0 else 0.25 if span <= 8.0 else 0.5
    size = step * 2 * math.ceil(span / (2 * step))
    centre = tuple(float(step * round(c / step)) for c in (low + high) / 2.0)
    return Floor(z, centre, size, step)


def _footprint(geometry: tuple[Segment, ...]) -> float:
    """How far [m] an arm's foot (the solids of its base and first body) reaches out from the
    base's z axis."""
    return max((s.radius + max(math.hypot(p[0], p[1]) for p in (s.start, s.end)) for s in geometry if s.joint <= 1),
               default=0.1)


def _station_axes_clear(arm_scenes, floor: Floor) -> bool:
    """Is the station's origin on the floor, on the grid and clear of every arm's foot?"""
    if abs(floor.z) > 1e-9 or max(abs(c) for c in floor.centre) > floor.size / 2.0:
        return False
    return all(np.linalg.norm(a.bodies[0, 0, :2, 3]) > _footprint(a.geometry) + STATION_AXES for a in arm_scenes)


def scene_of(arms: Mapping, trajectories: Mapping, carried: Mapping | None = None) -> Scene:
    """The scene of a run: ``arms`` by name (the session's), their ``trajectories`` (a run's
    Recording, whose timelines also give the motions and grips, or plain trajectories), the
    parts ``carried`` at the end (per arm, (name, 4x4 pose on the tool))."""
    ends = [float(tr.t[-1]) for tr in trajectories.values() if len(tr.t)]
    duration = max(ends, default=0.0)
    frames = int(math.ceil(duration * FPS - 1e-9))
    times = np.minimum(np.arange(frames + 1) / FPS, duration)
    arm_scenes = tuple(_arm_scene(i, name, arm, trajectories.get(name), _timeline(trajectories, name), times)
                       for i, (name, arm) in enumerate(arms.items()))
    parts = tuple(_part_scenes(arms, trajectories, carried or {}, {a.name: a for a in arm_scenes}, times))
    some = np.unique(np.linspace(0, len(times) - 1, min(len(times), 120)).astype(int))
    points = [np.zeros((0, 3))]
    for a in arm_scenes:
        points += [_shape_points(a, some), a.path, a.vias, a.targets[:, :3, 3], a.bodies[0, :1, :3, 3]]
    points += [p.poses[some, :3, 3] for p in parts]
    cloud = np.concatenate(points)
    if len(cloud) == 0:
        cloud = np.array([[-0.5, -0.5, 0.0], [0.5, 0.5, 0.5]])
    floor = _floor(arm_scenes, cloud)
    return Scene(times, arm_scenes, parts, floor, _station_axes_clear(arm_scenes, floor),
                 frame_view(cloud, _front(arm_scenes)))
