"""Serial arms from URDF files, read with ROS's urdf_parser_py: each moving joint (revolute,
continuous or prismatic) becomes a `Link` of the "urdf" convention (its placement in the parent
link's frame and its axis), carrying the inertia of its child link and of every link fixed to it
(fixed joints merged: masses added, centres of mass averaged, inertia tensors moved to the common
centre by the parallel-axis theorem). What the chain's root carries does not move and is dropped.

URDF's conventions (ROS REP 103, the URDF XML specification): a joint's origin places the joint's
frame in the parent link's frame, translation xyz then the fixed-axis rotation roll, pitch, yaw
about x, y, z (R = Rz(yaw) Ry(pitch) Rx(roll)); the child link's frame is the joint's frame moved
by the joint; the axis defaults to (1, 0, 0); an inertial's origin places the centre-of-mass
frame in which the inertia tensor is written. Limits, dynamics tags, transmissions and meshes are
not read (friction and motors are arm_system's and Link's)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import sympy as sp

from .arms import Link, SerialArm
from .system import SystemDefinitionError

MOVING = {"revolute": "revolute", "continuous": "revolute", "prismatic": "prismatic"}


def _frame(pose) -> np.ndarray:
    """The 4 x 4 transform of a URDF origin (xyz, rpy); the identity where it is absent."""
    T = np.eye(4)
    if pose is None:
        return T
    r, p, y = pose.rpy or (0.0, 0.0, 0.0)
    cr, sr, cp, sp_, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    T[:3, :3] = [
        [cy * cp, cy * sp_ * sr - sy * cr, cy * sp_ * cr + sy * sr],
        [sy * cp, sy * sp_ * sr + cy * cr, sy * sp_ * cr - cy * sr],
        [-sp_, cp * sr, cp * cr],
    ]
    T[:3, 3] = pose.xyz or (0.0, 0.0, 0.0)
    return T


def _body(link, T: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    """(mass, centre of mass, inertia about it) of a URDF link, in the frame where the link's
    frame is T."""
    inertial = link.inertial
    if inertial is None or not inertial.mass:
        return 0.0, np.zeros(3), np.zeros((3, 3))
    C = T @ _frame(inertial.origin)
    i = inertial.inertia
    I = np.array([[i.ixx, i.ixy, i.ixz], [i.ixy, i.iyy, i.iyz], [i.ixz, i.iyz, i.izz]], dtype=float)
    return float(inertial.mass), C[:3, 3], C[:3, :3] @ I @ C[:3, :3].T


def _merged(bodies) -> tuple[float, np.ndarray, np.ndarray]:
    """One rigid body from several in one frame: total mass, common centre, inertia about it."""
    mass = sum(m for m, _, _ in bodies)
    if mass == 0:
        return 0.0, np.zeros(3), np.zeros((3, 3))
    com = sum(m * c for m, c, _ in bodies) / mass
    inertia = sum(I + m * ((d @ d) * np.eye(3) - np.outer(d, d)) for m, c, I in bodies for d in [c - com])
    return mass, com, (inertia + inertia.T) / 2  # symmetric to the bit: R I R^T is, to rounding


def _exact(x: float):
    """A number for sympy: an integer exactly (0, 1, -1 keep the expressions short), else a Float."""
    return sp.Integer(int(round(x))) if abs(x - round(x)) < 1e-15 else sp.Float(float(x))


def _matrix(a: np.ndarray) -> sp.Matrix:
    return sp.Matrix(a.shape[0], a.shape[1] if a.ndim > 1 else 1, [_exact(x) for x in np.ravel(a)])


def _read(source):
    from urdf_parser_py.urdf import URDF

    text = Path(source).read_text() if isinstance(source, Path) or not str(source).lstrip().startswith("<") else source
    try:
        return URDF.from_xml_string(text)
    except Exception as exc:  # the parser's own errors are of many kinds; its message names the tag
        raise SystemDefinitionError(f"cannot read the URDF {source if len(str(source)) < 200 else ''}: {exc}") from None


def urdf_arm(source, *, tip: str | None = None, gravity=(0, 0, 0), motors: dict | None = None, q=None, dq=None):
    """The serial arm of a URDF file (a path, or the XML text) from its root link to `tip` (a link
    name; needed only where the tree branches at a moving joint), with `gravity` in the root's
    frame and optional motors per joint name, {joint: (rotor inertia, gear ratio)}. Its joints,
    in order, are `arm.joint_names`. The numbers are the file's: an integral value exact (so a zero
    drops out of the expressions), any other a float."""
    robot = _read(source)
    joints = {j.name: j for j in robot.joints}
    children = robot.child_map  # link -> [(joint name, child link)]
    links = robot.link_map
    if tip is not None and tip not in links:
        raise SystemDefinitionError(f"tip `{tip}` is not a link of the URDF (links: {', '.join(links)})")
    motors = dict(motors or {})

    def group(link: str, T: np.ndarray, bodies: list, exits: list):
        """The links rigidly fixed to `link` (their bodies, in the frame where `link` is T) and
        the moving joints that leave them (with their parent's frame)."""
        bodies.append(_body(links[link], T))
        for name, child in children.get(link, []):
            joint = joints[name]
            if joint.type == "fixed":
                group(child, T @ _frame(joint.origin), bodies, exits)
            elif joint.type in MOVING:
                exits.append((joint, T))
            else:
                raise SystemDefinitionError(
                    f"joint `{name}` is {joint.type}; a serial arm's joints are revolute, continuous, prismatic or fixed"
                )

    def leads_to_tip(link: str) -> bool:
        return link == tip or any(leads_to_tip(child) for _, child in children.get(link, []))

    chain, names, link = [], [], robot.get_root()
    while True:
        bodies: list = []
        exits: list = []
        group(link, np.eye(4), bodies, exits)
        if chain:  # the link this joint moves, with what is fixed to it (the root's group is still)
            mass, com, inertia = _merged(bodies)
            chain[-1] = replace(chain[-1], mass=_exact(mass), com=tuple(map(_exact, com)), inertia=_matrix(inertia))
        if tip is not None:
            exits = [(j, T) for j, T in exits if leads_to_tip(j.child)]
        if not exits:
            break
        if len(exits) > 1:
            raise SystemDefinitionError(
                f"link `{link}` has {len(exits)} moving joints ({', '.join(j.name for j, _ in exits)}): "
                "not a serial chain; name the `tip` link of the arm"
            )
        joint, T_parent = exits[0]
        axis = np.array(joint.axis if joint.axis is not None else (1.0, 0.0, 0.0), dtype=float)
        if not np.linalg.norm(axis) > 0:
            raise SystemDefinitionError(f"joint `{joint.name}` has a zero axis")
        rotor, ratio = motors.pop(joint.name, (0, 1))
        chain.append(
            Link(
                joint=MOVING[joint.type],
                origin=_matrix(T_parent @ _frame(joint.origin)),
                axis=tuple(map(_exact, axis / np.linalg.norm(axis))),
                motor_inertia=rotor,
                gear_ratio=ratio,
            )
        )
        names.append(joint.name)
        link = joint.child
    if not chain:
        raise SystemDefinitionError("the URDF has no moving joint (revolute, continuous or prismatic)")
    if motors:
        raise SystemDefinitionError(
            f"motors given for joints not on the arm: {', '.join(motors)} (joints: {', '.join(names)})"
        )
    return SerialArm(chain, "urdf", gravity, q, dq, joint_names=names)
