"""The robot as MJCF (MuJoCo) and URDF, for other simulators and for cross-checks.

Both files describe the same rigid bodies as ``RobotModel`` (docs/conventions.md, "Mass model"):
the body's mass m0 a point at l0 along the body from the axle, each arm link's mass a point at
its tip, the wheel's mass at the axle with its spin inertia I_w, the optional rotational
inertias of the body and links about Y (the axis of every joint), SI units throughout. The
joints carry the package's names and signs: ``theta0`` the body from the vertical (positive
tilts +Z towards +X, a rotation about +Y), ``wheel`` the wheel **relative to the body** (its
absolute angle is wheel + theta0), ``theta1``..``theta3`` each link relative to the previous one.

MJCF (:func:`to_mjcf`): the body carries two slide joints ``x`` and ``z`` (world X and Z,
the axle's displacement from (0, R)), then the hinge ``theta0`` about the axle: a free-plane
model with 7 coordinates in MuJoCo's order (x, z, theta0, wheel, theta1, theta2, theta3). The
floor is a contact, not a constraint, so rolling without slip is what friction makes of it.
The wheel collides as a sphere of radius R: every floor shape is a prism along Y, so its
section in the robot's plane (y = 0) is the disc of the planar model and its contact point is
the disc's. The rotor inertias (``RobotParams.rotor_inertias``: wheel, arm 1-3, kg·m²) are the
joints' ``armature``, which adds them to the diagonal of M exactly as ``RobotModel`` does.

URDF (:func:`to_urdf`): URDF has no chain of planar base joints, and its ``planar`` joint is
not this robot's plane; the root link ``axle`` is the axle's frame (massless, not rotating with
the body), so the file alone is a robot on a fixed axle. A loader adds the base: in Pinocchio
``pin.buildModelFromXML(text, pin.JointModelComposite([pin.JointModelPX(),
pin.JointModelPZ()]))`` gives the MJCF's free-plane model, a free-flyer root the spatial one.
URDF has no armature either: the rotor inertias are written in a comment; set
``model.armature`` in Pinocchio at the joints' ``idx_v`` (found by name: Pinocchio orders the
joints depth first, theta0, theta1..3, wheel) to use them.

What cannot be exported: a floor's bumps (concave and convex arcs have no exact MJCF
primitive; :func:`to_mjcf` raises ``ValueError`` naming the feature), the joints' friction and
the motors (``ActuatorParams``: the files have no actuators; drive the joints with
``qfrc_applied`` / generalized forces). Steps, ramps and roughness are exact: every straight
piece of the profile becomes a box (level) or a convex prism mesh (sloped) reaching down to a
level plane, so the floor's section is the profile.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ._core import FloorProfile, PlantParams, RobotParams

#: MuJoCo's order of the free-plane model's coordinates (qpos and qvel alike).
MJCF_JOINTS = ("x", "z", "theta0", "wheel", "theta1", "theta2", "theta3")

#: Half the floor's extent along Y, m: the wheel's sphere touches it at y = 0 only.
FLOOR_HALF_WIDTH = 0.5
#: How far the exported floor reaches beyond the profile's features on both sides, m
#: (FloorProfile.kMaxExtent: no feature lies beyond 1 km).
FLOOR_REACH = 1.0e3

#: The contact parameters written into the MJCF, MuJoCo's defaults made explicit: solref
#: (time constant s, damping ratio), solimp (d0, dwidth, width m, midpoint, power), friction
#: (sliding, torsional m, rolling m). tests and twowheel.mujoco_check change them on the loaded
#: model, and say which they use.
DEFAULT_SOLREF = (0.02, 1.0)
DEFAULT_SOLIMP = (0.9, 0.95, 0.001, 0.5, 2.0)
DEFAULT_FRICTION = (1.0, 0.005, 0.0001)


def _robot_params(params: Any) -> RobotParams:
    if params is None:
        return RobotParams()
    if isinstance(params, PlantParams):
        return params.robot
    if isinstance(params, RobotParams):
        return params
    raise TypeError(f"params must be a RobotParams, a PlantParams or None, got {type(params).__name__}")


def _num(value: float) -> str:
    """A float written so that it reads back bitwise (repr is the shortest round trip)."""
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"cannot export a non-finite number, got {value!r}")
    return repr(value)


def _vec(*values: float) -> str:
    return " ".join(_num(v) for v in values)


#: The inertia a point mass is given in the MJCF, kg·m² about each axis: MuJoCo refuses a
#: moving body with an inertia below mjMINVAL = 1e-15. It changes M by at most 4e-12 kg·m²
#: (four point masses), far below the 1e-9 the exports are tested to; the URDF keeps exact zeros.
MJCF_POINT_MASS_INERTIA = 1e-12


def _spin_inertia(spin: float, floor: float = 0.0) -> tuple[float, float, float]:
    """Principal inertias (Ixx, Iyy, Izz) kg·m² with Iyy = ``spin`` (at least ``floor``).

    Only Iyy enters a planar motion about Y; Ixx = Izz = spin / 2 (a thin disc's ratio) satisfy
    MuJoCo's triangle inequality. A point mass (spin 0) gets ``floor`` about each axis.
    """
    if spin <= floor:
        return (floor, floor, floor)
    return (0.5 * spin, spin, 0.5 * spin)


def floor_polyline(floor: FloorProfile) -> list[tuple[float, float]]:
    """The profile's vertices (x, z), m, left to right, from the level floor at z = 0.

    A step gives two vertices at one x (its vertical face). Raises ``ValueError`` for a bump,
    which is made of arcs and has no exact polyline.
    """
    if not isinstance(floor, FloorProfile):
        raise TypeError(f"floor must be a FloorProfile or None, got {type(floor).__name__}")
    vertices: list[tuple[float, float]] = []
    level = 0.0
    for index, feature in enumerate(floor.features):
        kind, start = feature["kind"], float(feature["start"])
        if kind == "step":
            vertices += [(start, level), (start, level + feature["height"])]
            level += feature["height"]
        elif kind == "ramp":
            vertices += [(start, level), (start + feature["length"], level + feature["rise"])]
            level += feature["rise"]
        elif kind == "roughness":
            length = float(feature["length"])
            cells = max(1, int(np.ceil(length / feature["cell"] - 1e-9)))
            inner = start + np.arange(1, cells) * (length / cells)
            # The heights the seeded generator drew, read back from the profile itself: a
            # vertex between two straight pieces has one height.
            heights = floor.height(inner) if inner.size else np.empty(0)
            vertices += [(start, level), *zip(inner.tolist(), heights.tolist()), (start + length, level)]
        else:
            raise ValueError(
                f"floor feature {index} ({kind} at x = {start} m) cannot be exported to MJCF: "
                "its arcs have no exact MuJoCo primitive (steps, ramps and roughness can be)")
    merged: list[tuple[float, float]] = []
    for vertex in vertices:
        if not merged or abs(merged[-1][0] - vertex[0]) > 1e-12 or abs(merged[-1][1] - vertex[1]) > 1e-12:
            merged.append(vertex)
    return merged


def _floor_xml(floor: FloorProfile | None) -> tuple[list[str], list[str]]:
    """(asset lines, worldbody lines) of the floor: a plane, and boxes and prisms above it."""
    contact = 'contype="1" conaffinity="1" condim="3" group="0"'
    vertices = [] if floor is None else floor_polyline(floor)
    if not vertices:
        return [], [f'    <geom name="floor" type="plane" size="0 0 1" {contact} rgba="0.8 0.8 0.8 1"/>']
    heights = [z for _, z in vertices]
    base = min(0.0, *heights)
    chain = [(vertices[0][0] - FLOOR_REACH, 0.0), *vertices, (vertices[-1][0] + FLOOR_REACH, vertices[-1][1])]
    assets: list[str] = []
    geoms = [f'    <geom name="floor" type="plane" size="0 0 1" pos="0 0 {_num(base)}" {contact} '
             'rgba="0.8 0.8 0.8 1"/>']
    w = FLOOR_HALF_WIDTH
    for i, ((xa, za), (xb, zb)) in enumerate(zip(chain[:-1], chain[1:])):
        if xb - xa <= 1e-12:
            continue  # a step's vertical face: the sides of its neighbours' solids
        if za == zb:
            if za <= base:
                continue  # the plane is this piece
            half = (0.5 * (xb - xa), w, 0.5 * (za - base))
            geoms.append(f'    <geom name="floor_piece_{i}" type="box" size="{_vec(*half)}" '
                         f'pos="{_vec(0.5 * (xa + xb), 0.0, 0.5 * (za + base))}" {contact} rgba="0.6 0.5 0.4 1"/>')
        else:
            # A sloped piece: the prism between it and the plane, convex, exact.
            section = ((xa, za), (xb, zb), (xb, base), (xa, base))
            points = [(x, y, z) for y in (-w, w) for x, z in section]
            assets.append(f'    <mesh name="floor_piece_{i}" vertex="{_vec(*np.ravel(points))}"/>')
            geoms.append(f'    <geom name="floor_piece_{i}" type="mesh" mesh="floor_piece_{i}" {contact} '
                         'rgba="0.6 0.5 0.4 1"/>')
    return assets, geoms


def to_mjcf(params: RobotParams | PlantParams | None = None, floor: FloorProfile | None = None) -> str:
    """The robot and its floor as an MJCF document (MuJoCo's XML), a str.

    Parameters
    ----------
    params : RobotParams or PlantParams, optional
        The robot (a PlantParams' ``robot``); the paper's Table 6 by default.
    floor : FloorProfile, optional
        The floor: a level plane at z = 0 by default; a profile's steps, ramps and roughness as
        boxes and prisms (a bump raises ValueError: see the module's doc).

    Returns
    -------
    str
        An MJCF model: 7 coordinates (``MJCF_JOINTS``), timestep 1e-3 s, RK4, the contact
        parameters ``DEFAULT_SOLREF``, ``DEFAULT_SOLIMP``, ``DEFAULT_FRICTION``. At qpos = 0 the
        axle is at (0, R) with the wheel resting on the level floor.
    """
    p = _robot_params(params)
    r = p.wheel_radius
    rotor = p.rotor_inertias  # wheel, arm 1..3
    assets, floor_geoms = _floor_xml(floor)
    contact = (f'solref="{_vec(*DEFAULT_SOLREF)}" solimp="{_vec(*DEFAULT_SOLIMP)}" '
               f'friction="{_vec(*DEFAULT_FRICTION)}"')
    lines = [
        '<mujoco model="twowheel">',
        '  <!-- Written by twowheel.to_mjcf: the planar robot of docs/conventions.md, SI units.',
        '       Point masses at the link tips; rotor inertias as armature; the wheel a sphere of radius R. -->',
        '  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>',
        f'  <option timestep="0.001" integrator="RK4" gravity="0 0 {_num(-p.gravity)}"/>',
        '  <default>',
        '    <geom contype="0" conaffinity="0"/>',
        '    <joint damping="0" frictionloss="0" limited="false"/>',
        '  </default>',
    ]
    if assets:
        lines += ['  <asset>', *assets, '  </asset>']
    lines += ['  <worldbody>', *floor_geoms]
    lines += [
        f'    <body name="body" pos="0 0 {_num(r)}">',
        '      <joint name="x" type="slide" axis="1 0 0"/>',
        '      <joint name="z" type="slide" axis="0 0 1"/>',
        '      <joint name="theta0" type="hinge" axis="0 1 0"/>',
        f'      <inertial pos="0 0 {_num(p.body_length)}" mass="{_num(p.body_mass)}" '
        f'diaginertia="{_vec(*_spin_inertia(p.body_inertia, MJCF_POINT_MASS_INERTIA))}"/>',
        f'      <geom name="body" type="capsule" fromto="0 0 0 0 0 {_num(p.body_length)}" size="0.02" rgba="0.3 0.4 0.8 1"/>',
        '      <body name="wheel">',
        f'        <joint name="wheel" type="hinge" axis="0 1 0" armature="{_num(rotor[0])}"/>',
        f'        <inertial pos="0 0 0" mass="{_num(p.wheel_mass)}" diaginertia="{_vec(*_spin_inertia(p.wheel_inertia, MJCF_POINT_MASS_INERTIA))}"/>',
        f'        <geom name="wheel" type="sphere" size="{_num(r)}" contype="1" conaffinity="1" condim="3" '
        f'{contact} rgba="0.2 0.2 0.2 0.6"/>',
        '      </body>',
    ]
    indent = "      "
    offset = p.body_length
    for i in range(3):
        length, mass = p.link_lengths[i], p.link_masses[i]
        lines += [
            f'{indent}<body name="link{i + 1}" pos="0 0 {_num(offset)}">',
            f'{indent}  <joint name="theta{i + 1}" type="hinge" axis="0 1 0" armature="{_num(rotor[i + 1])}"/>',
            f'{indent}  <inertial pos="0 0 {_num(length)}" mass="{_num(mass)}" '
            f'diaginertia="{_vec(*_spin_inertia(p.link_inertias[i], MJCF_POINT_MASS_INERTIA))}"/>',
            f'{indent}  <geom name="link{i + 1}" type="capsule" fromto="0 0 0 0 0 {_num(length)}" size="0.015" '
            'rgba="0.8 0.4 0.3 1"/>',
        ]
        indent += "  "
        offset = length
    for _ in range(3):
        indent = indent[:-2]
        lines.append(f"{indent}</body>")
    lines += ['    </body>', '  </worldbody>', '</mujoco>', '']
    return "\n".join(lines)


def _urdf_link(name: str, mass: float, z: float, spin: float) -> list[str]:
    ixx, iyy, izz = _spin_inertia(spin)
    return [
        f'  <link name="{name}">',
        '    <inertial>',
        f'      <origin xyz="0 0 {_num(z)}" rpy="0 0 0"/>',
        f'      <mass value="{_num(mass)}"/>',
        f'      <inertia ixx="{_num(ixx)}" ixy="0" ixz="0" iyy="{_num(iyy)}" iyz="0" izz="{_num(izz)}"/>',
        '    </inertial>',
        '  </link>',
    ]


def _urdf_joint(name: str, kind: str, parent: str, child: str, z: float) -> list[str]:
    limit = '    <limit lower="-1e9" upper="1e9" effort="1e9" velocity="1e9"/>' if kind == "revolute" else None
    lines = [
        f'  <joint name="{name}" type="{kind}">',
        f'    <parent link="{parent}"/>',
        f'    <child link="{child}"/>',
        f'    <origin xyz="0 0 {_num(z)}" rpy="0 0 0"/>',
        '    <axis xyz="0 1 0"/>',
    ]
    if limit:
        lines.append(limit)
    return lines + ['  </joint>']


def to_urdf(params: RobotParams | PlantParams | None = None) -> str:
    """The robot as a URDF document, a str.

    Parameters
    ----------
    params : RobotParams or PlantParams, optional
        The robot; the paper's Table 6 by default.

    Returns
    -------
    str
        A URDF whose root link ``axle`` is the axle's frame (massless; see the module's doc for
        the base a loader must add), joints ``theta0`` (axle to body), ``wheel`` (body to
        wheel) and ``theta1``..``theta3``, all ``revolute`` with limits ±1e9 rad: unbounded in
        effect, one coordinate each (a ``continuous`` joint is two, cos and sin, in Pinocchio).
        No floor (URDF has none) and no armature: the rotor inertias are in a comment.
    """
    p = _robot_params(params)
    rotor = p.rotor_inertias
    lines = [
        '<?xml version="1.0"?>',
        '<!-- Written by twowheel.to_urdf: the planar robot of docs/conventions.md, SI units.',
        '     Root link "axle": add the planar base (x, z) or a free-flyer when loading.',
        '     Rotor inertias (armature, kg m^2; URDF has no field for them): '
        f'wheel {_num(rotor[0])}, theta1 {_num(rotor[1])}, theta2 {_num(rotor[2])}, theta3 {_num(rotor[3])}. -->',
        '<robot name="twowheel">',
        '  <link name="axle"/>',
        *_urdf_link("body", p.body_mass, p.body_length, p.body_inertia),
        *_urdf_joint("theta0", "revolute", "axle", "body", 0.0),
        *_urdf_link("wheel", p.wheel_mass, 0.0, p.wheel_inertia),
        *_urdf_joint("wheel", "revolute", "body", "wheel", 0.0),
    ]
    parent, offset = "body", p.body_length
    for i in range(3):
        name = f"link{i + 1}"
        lines += _urdf_link(name, p.link_masses[i], p.link_lengths[i], p.link_inertias[i])
        lines += _urdf_joint(f"theta{i + 1}", "revolute", parent, name, offset)
        parent, offset = name, p.link_lengths[i]
    lines += ['</robot>', '']
    return "\n".join(lines)
