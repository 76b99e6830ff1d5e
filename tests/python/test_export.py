"""The exported MJCF and URDF are the package's robot: loaded by MuJoCo and Pinocchio, their
mass, centre of gravity, M, H and G equal ``RobotModel``'s to 1e-9.

The MJCF is a free-plane model with coordinates p = (x, z, θ0, θw, θ1, θ2, θ3) (MuJoCo's order,
``MJCF_JOINTS``); rolling without slip on the level floor is the constant linear map p = J q,
x = R (θw + θ0), z = 0 (the axle at height R), so the rolling model's terms are M = Jᵀ M_free J,
H = Jᵀ C(p, J q̇) (J is constant: no J̇ q̇ term) and G = Jᵀ G_free. The URDF, loaded by Pinocchio
with an (x, z) root joint, has coordinates (x, z, θ0, θw, θ1, θ2, θ3) too.
"""

import subprocess
import sys

import numpy as np
import pytest

import twowheel as tw
from twowheel.export import MJCF_JOINTS, floor_polyline, to_mjcf, to_urdf

from conftest import import_or_skip

mujoco = import_or_skip("mujoco")
pin = import_or_skip("pinocchio")

PARAMS = {
    "paper": tw.RobotParams(),
    # Every inertia the model has, so a term dropped or misplaced in the export shows.
    "inertias": tw.RobotParams(
        body_mass=11.0,
        link_masses=(1.3, 0.7, 0.45),
        body_inertia=0.21,
        link_inertias=(0.011, 0.007, 0.003),
        wheel_inertia=0.25,
        rotor_inertias=(0.4, 0.03, 0.02, 0.01),
        gravity=9.80665,
    ),
}

TOLERANCE = 1e-9


def rolling_jacobian(radius, order=MJCF_JOINTS):
    """(7, 5): p = J q from q = (θw, θ0, θ1, θ2, θ3) to the free-plane coordinates named by
    ``order`` (MuJoCo's (x, z, θ0, θw, θ1, θ2, θ3) by default)."""
    j = np.zeros((7, 5))
    row = {name: i for i, name in enumerate(order)}
    j[row["x"], :2] = radius  # x = R (θw + θ0); z = 0
    for column, name in enumerate(("wheel", "theta0", "theta1", "theta2", "theta3")):
        j[row[name], column] = 1.0
    return j


def load_mjcf(params, floor=None):
    model = mujoco.MjModel.from_xml_string(to_mjcf(params, floor))
    return model, mujoco.MjData(model)


def full_mass_matrix(model, data):
    """The dense (nv, nv) joint-space inertia after mj_forward (armature included)."""
    m_free = np.zeros((model.nv, model.nv))
    if hasattr(data, "qM"):  # MuJoCo 3: mj_fullM(m, dst, d.qM)
        mujoco.mj_fullM(model, m_free, data.qM)
    else:  # MuJoCo 4: mj_fullM(m, d, dst)
        mujoco.mj_fullM(model, data, m_free)
    return m_free


def mujoco_terms(model, data, p, dp):
    """M_free (7, 7), C(p, dp) (7,), G_free (7,) and the whole robot's COG relative to the axle."""
    data.qpos[:], data.qvel[:] = p, 0.0
    mujoco.mj_forward(model, data)
    m_free = full_mass_matrix(model, data)
    gravity = data.qfrc_bias.copy()
    body = model.body("body").id
    cog = data.subtree_com[body] - data.xpos[body]
    data.qvel[:] = dp
    mujoco.mj_forward(model, data)
    return m_free, data.qfrc_bias - gravity, gravity, cog[[0, 2]]


@pytest.mark.parametrize("name", PARAMS)
def test_mjcf_loads_with_the_joints_names_and_the_robots_mass(name):
    params = PARAMS[name]
    model, _ = load_mjcf(params)
    names = tuple(model.joint(i).name for i in range(model.njnt))
    assert names == MJCF_JOINTS
    assert model.nq == model.nv == 7
    kinds = [model.jnt_type[i] for i in range(model.njnt)]
    assert kinds == [mujoco.mjtJoint.mjJNT_SLIDE] * 2 + [mujoco.mjtJoint.mjJNT_HINGE] * 5
    total = params.wheel_mass + params.body_mass + sum(params.link_masses)
    assert abs(sum(model.body_mass) - total) <= TOLERANCE
    assert abs(sum(model.body_mass) - tw.RobotModel(params).total_mass) <= TOLERANCE
    # The rotor inertias are the joints' armature, in the order wheel, arm 1..3.
    armature = {model.joint(i).name: model.dof_armature[model.jnt_dofadr[i]] for i in range(model.njnt)}
    assert [armature[j] for j in ("wheel", "theta1", "theta2", "theta3")] == list(params.rotor_inertias)
    assert armature["x"] == armature["z"] == armature["theta0"] == 0.0
    # The wheel collides as a sphere of radius R, and nothing else of the robot collides.
    colliding = [model.geom(i).name for i in range(model.ngeom)
                 if model.geom_contype[i] and model.geom_bodyid[i] != 0]
    assert colliding == ["wheel"]
    assert model.geom("wheel").size[0] == params.wheel_radius


@pytest.mark.parametrize("name", PARAMS)
def test_mjcf_rolling_model_equals_robot_model(name, rng):
    params = PARAMS[name]
    ours = tw.RobotModel(params)
    model, data = load_mjcf(params)
    j = rolling_jacobian(params.wheel_radius)
    worst = dict.fromkeys(("M", "H", "G", "cog"), 0.0)
    for _ in range(100):
        q, dq = rng.uniform(-np.pi, np.pi, 5), rng.uniform(-5.0, 5.0, 5)
        m_free, c_free, g_free, cog = mujoco_terms(model, data, j @ q, j @ dq)
        for key, expected, actual in (
            ("M", ours.mass_matrix(q), j.T @ m_free @ j),
            ("H", ours.coriolis_centrifugal(q, dq), j.T @ c_free),
            ("G", ours.gravity(q), j.T @ g_free),
            ("cog", ours.cog(q, include_wheel=True), cog),
        ):
            worst[key] = max(worst[key], float(np.max(np.abs(expected - actual))))
    assert max(worst.values()) <= TOLERANCE, worst


def test_mjcf_comparison_detects_an_absolute_wheel_angle(rng):
    # The tolerance discriminates: had the wheel hinge been absolute (a child of the axle, not
    # of the body), J would map θw + θ0 to it, and M with that J differs from RobotModel's.
    params = PARAMS["inertias"]
    model, data = load_mjcf(params)
    q = rng.uniform(-1, 1, 5)
    wrong = rolling_jacobian(params.wheel_radius)
    wrong[3, 1] = 1.0
    m_free = mujoco_terms(model, data, wrong @ q, np.zeros(7))[0]
    assert np.max(np.abs(wrong.T @ m_free @ wrong - tw.RobotModel(params).mass_matrix(q))) > 1e3 * TOLERANCE


def load_urdf(params):
    root = pin.JointModelComposite(2)
    root.addJoint(pin.JointModelPX())
    root.addJoint(pin.JointModelPZ())
    model = pin.buildModelFromXML(to_urdf(params), root)
    # URDF has no armature: the module's doc says to set it from the rotor inertias.
    armature = np.zeros(model.nv)
    for name, value in zip(("wheel", "theta1", "theta2", "theta3"), params.rotor_inertias):
        armature[model.joints[model.getJointId(name)].idx_v] = value
    model.armature = armature
    return model


def pinocchio_order(model):
    """The free-plane coordinates' names in Pinocchio's order: the root's (x, z), then its joints'."""
    order = [None] * model.nq
    order[0:2] = ["x", "z"]
    for joint_id in range(2, model.njoints):
        order[model.joints[joint_id].idx_q] = model.names[joint_id]
    return tuple(order)


@pytest.mark.parametrize("name", PARAMS)
def test_urdf_loaded_by_pinocchio_with_a_planar_root_equals_robot_model(name, rng):
    params = PARAMS[name]
    ours = tw.RobotModel(params)
    model = load_urdf(params)
    data = model.createData()
    assert sorted(model.names[i] for i in range(2, model.njoints)) == sorted(MJCF_JOINTS[2:])
    assert model.nq == model.nv == 7 and model.joints[1].nq == 2
    assert abs(pin.computeTotalMass(model) - ours.total_mass) <= TOLERANCE
    # Pinocchio's root at 0 is the axle at the URDF's origin; the rolling map's z = 0 keeps it there.
    j = rolling_jacobian(params.wheel_radius, pinocchio_order(model))
    model.gravity.linear = np.array([0.0, 0.0, -params.gravity])
    worst = dict.fromkeys(("M", "H", "G", "cog"), 0.0)
    for _ in range(100):
        q, dq = rng.uniform(-np.pi, np.pi, 5), rng.uniform(-5.0, 5.0, 5)
        p, dp = j @ q, j @ dq
        m_free = pin.crba(model, data, p)
        m_free = np.triu(m_free) + np.triu(m_free, 1).T
        g_free = pin.computeGeneralizedGravity(model, data, p)
        c_free = pin.rnea(model, data, p, dp, np.zeros(7)) - g_free
        cog = pin.centerOfMass(model, data, p) - np.array([p[0], 0.0, p[1]])  # root: the axle's (x, z)
        for key, expected, actual in (
            ("M", ours.mass_matrix(q), j.T @ m_free @ j),
            ("H", ours.coriolis_centrifugal(q, dq), j.T @ c_free),
            ("G", ours.gravity(q), j.T @ g_free),
            ("cog", ours.cog(q, include_wheel=True), cog[[0, 2]]),
        ):
            worst[key] = max(worst[key], float(np.max(np.abs(expected - actual))))
    assert max(worst.values()) <= TOLERANCE, worst


def test_exports_accept_plant_params_and_default_to_the_paper_robot():
    assert to_mjcf() == to_mjcf(tw.RobotParams())
    assert to_mjcf(tw.PlantParams.paper()) == to_mjcf(tw.PlantParams.paper().robot) != to_mjcf()
    assert to_urdf() == to_urdf(tw.RobotParams())
    assert tw.to_mjcf is to_mjcf and tw.to_urdf is to_urdf


@pytest.mark.parametrize("bad", [1.0, "paper", {"body_mass": 1.0}])
def test_exports_refuse_what_is_not_params(bad):
    with pytest.raises(TypeError, match="params must be a RobotParams"):
        to_mjcf(bad)
    with pytest.raises(TypeError, match="params must be a RobotParams"):
        to_urdf(bad)
    with pytest.raises(TypeError, match="floor must be a FloorProfile"):
        to_mjcf(None, floor=[{"kind": "step"}])


FLOORS = {
    "carpets": tw.FloorProfile().add_step(0.5, 0.01).add_step(0.9, -0.01).add_step(1.3, 0.02),
    "step down": tw.FloorProfile().add_step(0.4, -0.03).add_step(1.0, 0.05),
    "ramp and roughness": tw.FloorProfile().add_ramp(0.3, 0.5, 0.04).add_roughness(1.0, 0.6, 0.005, 0.05, 7),
}


def floor_height_by_ray(model, data, x):
    """The exported floor's height under x (m), by a ray cast straight down from 10 m."""
    geomid = np.zeros(1, dtype=np.int32)
    distance = mujoco.mj_ray(model, data, np.array([x, 0.0, 10.0]), np.array([0.0, 0.0, -1.0]),
                             None, 1, model.body("body").id, geomid)
    return 10.0 - distance


@pytest.mark.parametrize("name", FLOORS)
def test_mjcf_floor_has_the_profiles_heights(name):
    floor = FLOORS[name]
    model, data = load_mjcf(None, floor)
    data.qpos[MJCF_JOINTS.index("z")] = 100.0  # the robot out of the rays' way
    mujoco.mj_forward(model, data)
    xs = np.linspace(-1.0, floor.end + 1.0, 1201)
    xs = xs[np.min(np.abs(xs[:, None] - np.array([v[0] for v in floor_polyline(floor)])), axis=1) > 1e-6]
    ours = floor.height(xs)
    theirs = np.array([floor_height_by_ray(model, data, x) for x in xs])
    # Level pieces are boxes (double precision): 1e-9 m. Sloped pieces are meshes, whose
    # vertices MuJoCo stores in single precision about the mesh's centre: 2^-24 of coordinates
    # up to ~1 m, 6e-8 m, so 1e-7 m there (measured: 8.5e-9 m).
    vertices = floor_polyline(floor)
    sloped = np.zeros(xs.size, dtype=bool)
    for (xa, za), (xb, zb) in zip(vertices[:-1], vertices[1:]):
        if xb > xa and za != zb:
            sloped |= (xs > xa) & (xs < xb)
    np.testing.assert_allclose(theirs[~sloped], ours[~sloped], rtol=0, atol=1e-9)
    np.testing.assert_allclose(theirs[sloped], ours[sloped], rtol=0, atol=1e-7)
    assert sloped.any() == (name == "ramp and roughness")


def test_mjcf_refuses_a_bump_and_names_it():
    floor = tw.FloorProfile().add_step(0.5, 0.01).add_bump(1.0, 0.2, 0.01)
    with pytest.raises(ValueError, match=r"floor feature 1 \(bump at x = 1.0 m\) cannot be exported"):
        to_mjcf(None, floor)


@pytest.mark.parametrize("fmt", ["mjcf", "urdf"])
def test_cli_export_writes_a_file_that_loads(fmt, tmp_path):
    out = tmp_path / f"robot.{fmt}.xml"
    completed = subprocess.run([sys.executable, "-m", "twowheel.cli", "export", "--format", fmt, "--out", str(out)],
                               capture_output=True, text=True, timeout=120)
    assert completed.returncode == 0, completed.stderr
    if fmt == "mjcf":
        model = mujoco.MjModel.from_xml_path(str(out))
        assert tuple(model.joint(i).name for i in range(model.njnt)) == MJCF_JOINTS
        assert abs(sum(model.body_mass) - tw.RobotModel().total_mass) <= TOLERANCE
    else:
        model = pin.buildModelFromUrdf(str(out))
        assert abs(pin.computeTotalMass(model) - tw.RobotModel().total_mass) <= TOLERANCE


def test_cli_export_takes_a_scenarios_plant_and_floor(tmp_path):
    scenario = tmp_path / "steps.toml"
    scenario.write_text('[robot]\nbody_mass = 12.5\n\n[[floor]]\nkind = "step"\nstart = 0.5\nheight = 0.01\n')
    out = tmp_path / "robot.xml"
    completed = subprocess.run([sys.executable, "-m", "twowheel.cli", "export", "--format", "mjcf", "--out", str(out),
                                "--scenario", str(scenario)], capture_output=True, text=True, timeout=120)
    assert completed.returncode == 0, completed.stderr
    loaded = tw.load_scenario(scenario)
    assert out.read_text() == to_mjcf(loaded.plant, loaded.floor)
    assert loaded.plant.robot.body_mass == 12.5 and not loaded.floor.is_flat


def test_cli_export_refuses_a_bump_with_one_line(tmp_path):
    scenario = tmp_path / "bump.toml"
    scenario.write_text('[[floor]]\nkind = "bump"\nstart = 0.5\nwidth = 0.2\nheight = 0.01\n')
    out = tmp_path / "robot.xml"
    completed = subprocess.run([sys.executable, "-m", "twowheel.cli", "export", "--format", "mjcf", "--out", str(out),
                                "--scenario", str(scenario)], capture_output=True, text=True, timeout=120)
    assert completed.returncode == 2
    assert "twowheel export: error: floor feature 0 (bump" in completed.stderr
    assert not out.exists()
