"""
Compiled core of twowheel; import from the twowheel package instead.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['AccelerationController', 'ActuatorParams', 'ArmCogController', 'ArmCogGains', 'BalanceController', 'BalanceGains', 'CancelToken', 'CentrePath', 'CentrePathPoint', 'ComplianceParams', 'CompliantContact', 'CompliantWheelController', 'ConstantWheelForce', 'ContactForces', 'ContactParams', 'ContactState', 'Controller', 'DisturbanceObserver', 'Environment', 'FloorBump', 'FloorProfile', 'FloorRamp', 'FloorReaction', 'FloorRoughness', 'FloorStep', 'FreeFloor', 'JointFriction', 'LinearizedPlant', 'LqrController', 'LqrControllerConfig', 'Measurement', 'MotionGains', 'MotionProfile', 'MotionReference', 'PaperController', 'PaperControllerConfig', 'PlantParams', 'PseudoDifferentiator', 'ReactionTorqueObserver', 'ReferenceSpringDamperContact', 'RobotModel', 'RobotParams', 'RunCancelled', 'SensorFault', 'SensorModel', 'SensorNoise', 'SimulationError', 'SimulationLog', 'SimulationOptions', 'SpringDamperContact', 'SpringDamperObstacle', 'WheelGains', 'WorkspaceObserver', 'euler_step', 'free_plane_terms', 'integrate', 'quantize_angle', 'reduced_pendulum_model', 'rk4_step', 'rolling_constraint_jacobian', 'virtual_pendulum', 'weighted_pseudo_inverse']
class SimulationError(RuntimeError):
    """
    A run produced a non-finite or otherwise unusable value; the message names the step, the time and the signal.
    """
class RunCancelled(RuntimeError):
    """
    A run stopped before its end because its CancelToken was set; nothing of it is returned.
    """
class RobotParams:
    """
    Physical parameters of the planar two-wheel mobile manipulator (SI units).
    
    Defaults are the paper's Table 6, a uniform-disk wheel (``wheel_inertia = ½ m_w R²``) and every
    other inertia zero: the paper's point masses at the link tips. The body mass sits at
    ``body_length`` from the wheel axle, where the shoulder joint is; the mass of arm link ``i``
    sits at the tip of link ``i``.
    
    Every field is validated when set: masses, lengths and the radius must be finite and > 0,
    gravity and the inertias finite and >= 0; otherwise ``ValueError`` names the field and the
    value. Array fields are returned as tuples (assign a whole new sequence to change them).
    
    Parameters
    ----------
    wheel_mass : float
        m_w, kg. The lumped wheel(s); translates with the axle.
    body_mass : float
        m0, kg. Point mass at ``body_length`` from the axle.
    link_masses : array_like, shape (3,)
        m1..m3, kg, at the link tips.
    wheel_radius : float
        R, m.
    body_length : float
        l0, m, axle to body mass and shoulder joint.
    link_lengths : array_like, shape (3,)
        l1..l3, m.
    gravity : float
        g, m/s², magnitude of gravity along -Z.
    wheel_inertia : float or None
        I_w, kg·m², about the axle. None (default) means a uniform disk, ½ m_w R², computed from
        the ``wheel_mass`` and ``wheel_radius`` given here.
    body_inertia : float
        I0, kg·m², of the body about its mass point.
    link_inertias : array_like, shape (3,)
        I1..I3, kg·m², about the link tips.
    rotor_inertias : array_like, shape (4,)
        Reflected rotor inertia J·N², kg·m², of the wheel motor and the three arm motors, added to
        the diagonal of M at (θw, θ1, θ2, θ3) ("armature" in Pinocchio and MuJoCo).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('wheel_mass', 'body_mass', 'link_masses', 'wheel_radius', 'body_length', 'link_lengths', 'gravity', 'wheel_inertia', 'body_inertia', 'link_inertias', 'rotor_inertias')
    _required: typing.ClassVar[tuple] = tuple()
    @staticmethod
    def paper() -> RobotParams:
        """
        The paper's Table 6 (the defaults).
        """
    def __copy__(self) -> RobotParams:
        ...
    def __deepcopy__(self, memo: dict) -> RobotParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of wheel_mass, body_mass, link_masses, wheel_radius, body_length, link_lengths, gravity, wheel_inertia, body_inertia, link_inertias, rotor_inertias.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: RobotParams | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> RobotParams:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    @property
    def body_inertia(self) -> typing.Any:
        """
        I0, kg·m².
        """
    @body_inertia.setter
    def body_inertia(self, arg0: typing.Any) -> None:
        ...
    @property
    def body_length(self) -> typing.Any:
        """
        l0, m.
        """
    @body_length.setter
    def body_length(self, arg0: typing.Any) -> None:
        ...
    @property
    def body_mass(self) -> typing.Any:
        """
        m0, kg.
        """
    @body_mass.setter
    def body_mass(self, arg0: typing.Any) -> None:
        ...
    @property
    def gravity(self) -> typing.Any:
        """
        g, m/s².
        """
    @gravity.setter
    def gravity(self, arg0: typing.Any) -> None:
        ...
    @property
    def link_inertias(self) -> typing.Any:
        """
        (I1, I2, I3), kg·m².
        """
    @link_inertias.setter
    def link_inertias(self, arg0: typing.Any) -> None:
        ...
    @property
    def link_lengths(self) -> typing.Any:
        """
        (l1, l2, l3), m.
        """
    @link_lengths.setter
    def link_lengths(self, arg0: typing.Any) -> None:
        ...
    @property
    def link_masses(self) -> typing.Any:
        """
        (m1, m2, m3), kg.
        """
    @link_masses.setter
    def link_masses(self, arg0: typing.Any) -> None:
        ...
    @property
    def rotor_inertias(self) -> typing.Any:
        """
        Reflected rotor inertias of the wheel and arm motors (4,), kg·m².
        """
    @rotor_inertias.setter
    def rotor_inertias(self, arg0: typing.Any) -> None:
        ...
    @property
    def total_mass(self) -> float:
        """
        Sum of all masses, kg.
        """
    @property
    def wheel_inertia(self) -> typing.Any:
        """
        I_w about the axle, kg·m².
        """
    @wheel_inertia.setter
    def wheel_inertia(self, arg0: typing.Any) -> None:
        ...
    @property
    def wheel_mass(self) -> typing.Any:
        """
        m_w, kg.
        """
    @wheel_mass.setter
    def wheel_mass(self, arg0: typing.Any) -> None:
        ...
    @property
    def wheel_radius(self) -> typing.Any:
        """
        R, m.
        """
    @wheel_radius.setter
    def wheel_radius(self, arg0: typing.Any) -> None:
        ...
class CentrePathPoint:
    """
    The wheel centre's path at one wheel angle φ = θw + θ0: ``position`` c (m), ``tangent`` dc/dφ
    (m/rad, length R while rolling) and ``curvature`` d²c/dφ² (m/rad²). A new point is all zeros:
    a zero tangent holds the axle still (the wheel spins in place, as on a test stand); use
    :meth:`flat` or :meth:`CentrePath.at` for a rolling wheel.
    """
    @staticmethod
    def flat(radius: typing.SupportsFloat | typing.SupportsIndex, wheel_angle: typing.SupportsFloat | typing.SupportsIndex) -> CentrePathPoint:
        """
        The level floor's point: c = (R φ, R), dc/dφ = (R, 0), d²c/dφ² = 0.
        
        Parameters
        ----------
        radius : float
            R, m.
        wheel_angle : float
            φ = θw + θ0, rad.
        """
    def __init__(self) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def curvature(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        (2,) m/rad².
        """
    @curvature.setter
    def curvature(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "(2,)"]) -> None:
        ...
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        (2,) (x, z), m.
        """
    @position.setter
    def position(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "(2,)"]) -> None:
        ...
    @property
    def tangent(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        (2,) m/rad.
        """
    @tangent.setter
    def tangent(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "(2,)"]) -> None:
        ...
class FloorReaction:
    """
    The floor's reaction on the wheel: ``force`` (x, z) in N, its ``normal`` and ``tangential``
    parts (N, along the path's normal and tangent) and its ``axle_torque`` (N·m, positive as φ).
    """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    @property
    def axle_torque(self) -> float:
        """
        N·m.
        """
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        (2,) N.
        """
    @property
    def normal(self) -> float:
        """
        N.
        """
    @property
    def tangential(self) -> float:
        """
        N.
        """
class RobotModel:
    """
    Closed-form Lagrangian dynamics ``tau = M(q) ddq + H(q, dq) + G(q)`` of the robot rolling without
    slip (paper eq. (1)-(4)): on the flat floor by default, on a floor profile through the overloads
    that take the axle's ``CentrePathPoint`` (``CentrePath.at``).
    
    Coordinates ``q = (θw, θ0, θ1, θ2, θ3)``, rad: θw the wheel angle relative to the body (the
    motor's encoder), θ0 the passive body angle from the vertical, θ1..θ3 the arm joints each
    relative to the previous link. Angles are positive clockwise as the paper draws them (a positive
    angle tilts a link from +Z towards +X); the axle travels ``x = R (θw + θ0)``. Generalized forces
    ``tau = (τw, 0, τ1, τ2, τ3)``, N·m: the body joint is passive.
    
    The model is immutable and thread-safe. Every method accepts any array-like of the right
    length: a wrong length raises ``ValueError`` ("q must have 5 elements, got 4"), a NaN or
    infinity ``ValueError``, a non-numeric object ``TypeError``. Arrays returned are new float64
    arrays owned by the caller.
    
    Parameters
    ----------
    params : RobotParams, optional
        Physical parameters; the paper's Table 6 by default.
    """
    def __getstate__(self) -> tuple[RobotParams]:
        ...
    def __init__(self, params: RobotParams | None = None) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def arm_cog(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        COG of the three arm masses relative to the shoulder, in world axes: the virtual second
        pendulum (its length is l_d, its angle from the vertical θ_d).
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad.
        
        Returns
        -------
        numpy.ndarray, shape (2,)
            (x, z), m.
        """
    def arm_cog_jacobian(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2, 5)"]:
        """
        Jacobian of :meth:`arm_cog` with respect to q.
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad.
        
        Returns
        -------
        numpy.ndarray, shape (2, 5)
            m/rad.
        """
    def cog(self, q: numpy.typing.ArrayLike, include_wheel: bool = False) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        Centre of gravity relative to the wheel axle (paper eq. (5)-(6), corrected).
        
        ``Σ m_i p_i / Σ m_i`` over the body and the three arm masses, the masses the wheel carries
        (the paper's denominator); the printed equations shift the mass indices and drop the
        cumulative link sums.
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad.
        include_wheel : bool, optional
            Also average in the wheel's mass (at the axle): the whole robot's COG.
        
        Returns
        -------
        numpy.ndarray, shape (2,)
            (x, z), m.
        """
    def cog_jacobian(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2, 5)"]:
        """
        Jacobian of :meth:`cog` (include_wheel=False) with respect to q.
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad.
        
        Returns
        -------
        numpy.ndarray, shape (2, 5)
            m/rad.
        """
    @typing.overload
    def coriolis_centrifugal(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5,)"]:
        """
        Coriolis and centrifugal generalized forces H(q, dq).
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad.
        dq : array_like, shape (5,)
            rad/s.
        
        Returns
        -------
        numpy.ndarray, shape (5,)
            N·m. Quadratic in ``dq``.
        """
    @typing.overload
    def coriolis_centrifugal(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, path: CentrePathPoint) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5,)"]:
        """
        H(q, dq) on `path`, (5,) N·m.
        """
    def dynamics_terms(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5, 5)"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5,)"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5,)"]]:
        """
        M, H and G evaluated together.
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad.
        dq : array_like, shape (5,)
            rad/s.
        
        Returns
        -------
        tuple of numpy.ndarray
            ``(M (5, 5) kg·m², H (5,) N·m, G (5,) N·m)``.
        """
    def floor_reaction(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, ddq: numpy.typing.ArrayLike, wheel_force: typing.SupportsFloat | typing.SupportsIndex, path: CentrePathPoint) -> FloorReaction:
        """
        The floor's reaction on the wheel for a motion: a FloorReaction.
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad.
        dq : array_like, shape (5,)
            rad/s.
        ddq : array_like, shape (5,)
            rad/s².
        wheel_force : float
            The environment's horizontal force on the axle, N (+X).
        path : CentrePathPoint
            The centre path at φ = q[0] + q[1].
        """
    @typing.overload
    def forward_dynamics(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike, wheel_force: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5,)"]:
        """
        Accelerations ``ddq = M⁻¹ (tau + J_wᵀ F - H - G)``.
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad.
        dq : array_like, shape (5,)
            rad/s.
        tau : array_like, shape (5,)
            Generalized forces, N·m. ``tau[1]`` is an external torque on the passive body joint, zero
            on the real robot.
        wheel_force : float, optional
            Horizontal external force on the wheel centre, N, positive along +X; it enters as the
            generalized force ``wheel_force * wheel_jacobian()``.
        
        Returns
        -------
        numpy.ndarray, shape (5,)
            rad/s².
        """
    @typing.overload
    def forward_dynamics(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike, wheel_force: typing.SupportsFloat | typing.SupportsIndex, path: CentrePathPoint) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5,)"]:
        """
        ddq on `path`, (5,) rad/s².
        """
    @typing.overload
    def gravity(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5,)"]:
        """
        Gravity generalized forces G(q), the gradient of the potential energy.
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad.
        
        Returns
        -------
        numpy.ndarray, shape (5,)
            N·m. ``G[0] = 0`` (gravity does no work on the relative wheel angle on a flat floor);
            ``G[1] = -g Σm x_cog``: gravity tips the upright body further.
        """
    @typing.overload
    def gravity(self, q: numpy.typing.ArrayLike, path: CentrePathPoint) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5,)"]:
        """
        G(q) on `path`, (5,) N·m; G[0] = g m c'_z.
        """
    def impact_momentum_map(self, q: numpy.typing.ArrayLike, tangent_before: numpy.typing.ArrayLike, tangent_after: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5, 5)"]:
        """
        The momentum map N (5, 5) of a plastic impact: the velocity after solves
        ``M(q, after) dq⁺ = N dq⁻``.
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad.
        tangent_before : array_like, shape (2,)
            dc/dφ before the kink, m/rad.
        tangent_after : array_like, shape (2,)
            dc/dφ after it, m/rad.
        """
    def interactive_torque(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, ddq: numpy.typing.ArrayLike, joint: typing.SupportsInt | typing.SupportsIndex, nominal_inertia: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Interactive torque on one joint, for a :class:`ReactionTorqueObserver`.
        
        ``[M q̈ + H + G]_joint − nominal_inertia · q̈_joint``: coupling, Coriolis/centrifugal and
        gravity torques plus the nominal-inertia error term.
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad.
        dq : array_like, shape (5,)
            rad/s.
        ddq : array_like, shape (5,)
            rad/s², estimated accelerations.
        joint : int
            Index into q, 0..4 (0: the wheel).
        nominal_inertia : float
            Mn of that joint's observer, kg·m².
        
        Returns
        -------
        float
            N·m.
        """
    def inverse_dynamics(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, ddq: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5,)"]:
        """
        Generalized forces ``tau = M ddq + H + G`` that produce ``ddq`` with no external force.
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad.
        dq : array_like, shape (5,)
            rad/s.
        ddq : array_like, shape (5,)
            rad/s².
        
        Returns
        -------
        numpy.ndarray, shape (5,)
            N·m (``tau[1]`` is nonzero unless ``ddq`` is one the passive joint allows).
        """
    @typing.overload
    def kinetic_energy(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> float:
        """
        Kinetic energy ``½ dqᵀ M(q) dq``, J.
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad.
        dq : array_like, shape (5,)
            rad/s.
        """
    @typing.overload
    def kinetic_energy(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, path: CentrePathPoint) -> float:
        """
        J.
        """
    def linearize(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike | None = None, joint_damping: numpy.typing.ArrayLike | None = None) -> LinearizedPlant:
        """
        The continuous-time (A, B) of the plant with the motor torques as inputs, about the
        equilibrium (q, dq) on the level floor, derived analytically (docs/controller.md, "The LQR
        baseline"). The plant is this model's rigid bodies with its rotor inertias; friction is not in
        the model: ``joint_damping`` adds its viscous part (``twowheel.linearize(scenario)`` takes it
        from the scenario's actuators); the Coulomb part is left out (not linear).
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad: an equilibrium, the carried masses' COG above the axle (``upright_equilibrium``).
        dq : array_like, shape (5,), optional
            rad/s; only the wheel's rate may be nonzero (rolling at a constant rate). Default zero.
        joint_damping : array_like, shape (4,), optional
            Viscous friction at the wheel's and the arm motors' joints, N·m·s/rad, >= 0. Default zero.
        
        Returns
        -------
        LinearizedPlant
        
        Raises
        ------
        ValueError
            A q that is not an equilibrium (naming q and the body row's torque residual, N·m, and the
            upright θ0), a nonzero rate other than the wheel's (naming dq), a negative damping.
        """
    @typing.overload
    def mass_matrix(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5, 5)"]:
        """
        Inertia matrix M(q).
        
        Parameters
        ----------
        q : array_like, shape (5,)
            Generalized coordinates, rad.
        
        Returns
        -------
        numpy.ndarray, shape (5, 5)
            Symmetric positive definite, kg·m² (the wheel column mixes in kg·m via R).
        """
    @typing.overload
    def mass_matrix(self, q: numpy.typing.ArrayLike, path: CentrePathPoint) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5, 5)"]:
        """
        M(q) with the axle on `path`, (5, 5).
        """
    @typing.overload
    def mass_positions(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5, 2)"]:
        """
        World positions of the wheel centre and the four point masses.
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad.
        
        Returns
        -------
        numpy.ndarray, shape (5, 2)
            Rows: wheel centre, body mass, link 1, 2 and 3 tips; columns (x, z), m. The floor is
            z = 0 and the axle starts at x = 0 when ``θw + θ0 = 0``.
        """
    @typing.overload
    def mass_positions(self, q: numpy.typing.ArrayLike, path: CentrePathPoint) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5, 2)"]:
        """
        (5, 2) m, the axle at path.position.
        """
    @typing.overload
    def potential_energy(self, q: numpy.typing.ArrayLike) -> float:
        """
        Potential energy ``g Σ m_i z_i``, J, with heights measured from the floor.
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad.
        """
    @typing.overload
    def potential_energy(self, q: numpy.typing.ArrayLike, path: CentrePathPoint) -> float:
        """
        J, the axle at path.position.
        """
    def upright_equilibrium(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5,)"]:
        """
        q with θ0 set so that the carried masses' COG is straight above the axle: the upright
        equilibrium of q's arm posture, (5,) rad.
        
        Parameters
        ----------
        q : array_like, shape (5,)
            rad; its θ0 is replaced.
        """
    def wheel_jacobian(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5,)"]:
        """
        Jacobian of the wheel centre's horizontal position, ``R * (1, 1, 0, 0, 0)``.
        
        Returns
        -------
        numpy.ndarray, shape (5,)
            m (per rad).
        """
    @property
    def params(self) -> RobotParams:
        """
        A copy of the model's RobotParams.
        """
    @property
    def total_mass(self) -> float:
        """
        Total mass, kg.
        """
class LinearizedPlant:
    """
    The continuous-time linearization ``d(δx)/dt = A δx + B δu`` of the actuated plant about an
    equilibrium, from ``RobotModel.linearize``. State x = (q, dq), (10,) rad and rad/s; input u the
    four motor torques (wheel, arm 1, arm 2, arm 3), (4,) N·m; the body joint θ0 is passive.
    Read-only copies.
    """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def a(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(m, n)"]:
        """
        A, (10, 10): [[0, I], [-M⁻¹ ∂G/∂q, -M⁻¹ (∂H/∂dq + D)]], 1/s² and 1/s.
        """
    @property
    def b(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(m, n)"]:
        """
        B, (10, 4): [[0], [M⁻¹ S]], rad/(s²·N·m).
        """
    @property
    def dq(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5,)"]:
        """
        (5,) rad/s.
        """
    @property
    def equilibrium_input(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(4,)"]:
        """
        u_eq, (4,) N·m: the motor torques that hold the equilibrium.
        """
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(5,)"]:
        """
        (5,) rad.
        """
class FloorStep:
    """
    A vertical step of a FloorProfile, ``[[floor]]`` ``kind = "step"`` in a scenario file.
    
    Keyword arguments: ``start`` and ``height`` (required), ``stiffness`` and ``damping`` (both or
    neither), ``edge_radius``.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('start', 'height', 'stiffness', 'damping', 'edge_radius')
    _required: typing.ClassVar[tuple] = ('start', 'height')
    kind: typing.ClassVar[str] = 'step'
    @staticmethod
    def example(start: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> FloorStep:
        """
        A feature of this kind that fits on a level floor: a start for building one key by key, and
        what a field's value is tried against to find the key an error is reported under.
        
        Parameters
        ----------
        start : float, optional
            x where it begins, m (0 by default).
        """
    def __copy__(self) -> FloorStep:
        ...
    def __deepcopy__(self, memo: dict) -> FloorStep:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of start, height, stiffness, damping, edge_radius.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: FloorStep | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> FloorStep:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    def validate(self) -> None:
        """
        Raise ValueError if the feature is invalid on its own (FloorProfile.add also checks where it goes), naming the kind, the field and the value.
        """
    @property
    def damping(self) -> typing.Any:
        """
        s/m: the surface's Hunt-Crossley damping (NaN: the floor's, ContactParams.floor_damping).
        """
    @damping.setter
    def damping(self, arg0: typing.Any) -> None:
        ...
    @property
    def edge_radius(self) -> typing.Any:
        """
        m: the top edge rounded to this radius (0: sharp), at most |height|.
        """
    @edge_radius.setter
    def edge_radius(self, arg0: typing.Any) -> None:
        ...
    @property
    def height(self) -> typing.Any:
        """
        m: the rise (negative: a step down).
        """
    @height.setter
    def height(self, arg0: typing.Any) -> None:
        ...
    @property
    def start(self) -> typing.Any:
        """
        m: x of the edge.
        """
    @start.setter
    def start(self, arg0: typing.Any) -> None:
        ...
    @property
    def stiffness(self) -> typing.Any:
        """
        N/m: the surface's normal stiffness for the compliant contact from this feature's start to the next feature's (NaN, the default: the floor's, ContactParams.floor_stiffness); with damping, both or neither.
        """
    @stiffness.setter
    def stiffness(self, arg0: typing.Any) -> None:
        ...
class FloorRamp:
    """
    A straight ramp of a FloorProfile with sharp corners, ``kind = "ramp"`` in a scenario file.
    
    Keyword arguments: ``start``, ``length`` and ``rise`` (required), ``stiffness`` and ``damping``.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('start', 'length', 'rise', 'stiffness', 'damping')
    _required: typing.ClassVar[tuple] = ('start', 'length', 'rise')
    kind: typing.ClassVar[str] = 'ramp'
    @staticmethod
    def example(start: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> FloorRamp:
        """
        A feature of this kind that fits on a level floor: a start for building one key by key, and
        what a field's value is tried against to find the key an error is reported under.
        
        Parameters
        ----------
        start : float, optional
            x where it begins, m (0 by default).
        """
    def __copy__(self) -> FloorRamp:
        ...
    def __deepcopy__(self, memo: dict) -> FloorRamp:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of start, length, rise, stiffness, damping.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: FloorRamp | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> FloorRamp:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    def validate(self) -> None:
        """
        Raise ValueError if the feature is invalid on its own (FloorProfile.add also checks where it goes), naming the kind, the field and the value.
        """
    @property
    def damping(self) -> typing.Any:
        """
        s/m: the surface's Hunt-Crossley damping (NaN: the floor's, ContactParams.floor_damping).
        """
    @damping.setter
    def damping(self, arg0: typing.Any) -> None:
        ...
    @property
    def length(self) -> typing.Any:
        """
        m: its extent along x (> 0).
        """
    @length.setter
    def length(self, arg0: typing.Any) -> None:
        ...
    @property
    def rise(self) -> typing.Any:
        """
        m (negative: down).
        """
    @rise.setter
    def rise(self, arg0: typing.Any) -> None:
        ...
    @property
    def start(self) -> typing.Any:
        """
        m: x of its foot.
        """
    @start.setter
    def start(self, arg0: typing.Any) -> None:
        ...
    @property
    def stiffness(self) -> typing.Any:
        """
        N/m: the surface's normal stiffness for the compliant contact from this feature's start to the next feature's (NaN, the default: the floor's, ContactParams.floor_stiffness); with damping, both or neither.
        """
    @stiffness.setter
    def stiffness(self, arg0: typing.Any) -> None:
        ...
class FloorBump:
    """
    A smooth bump of a FloorProfile (four tangent arcs), ``kind = "bump"`` in a scenario file.
    
    Keyword arguments: ``start``, ``width`` and ``height`` (required), ``stiffness`` and ``damping``.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('start', 'width', 'height', 'stiffness', 'damping')
    _required: typing.ClassVar[tuple] = ('start', 'width', 'height')
    kind: typing.ClassVar[str] = 'bump'
    @staticmethod
    def example(start: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> FloorBump:
        """
        A feature of this kind that fits on a level floor: a start for building one key by key, and
        what a field's value is tried against to find the key an error is reported under.
        
        Parameters
        ----------
        start : float, optional
            x where it begins, m (0 by default).
        """
    def __copy__(self) -> FloorBump:
        ...
    def __deepcopy__(self, memo: dict) -> FloorBump:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of start, width, height, stiffness, damping.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: FloorBump | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> FloorBump:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    def validate(self) -> None:
        """
        Raise ValueError if the feature is invalid on its own (FloorProfile.add also checks where it goes), naming the kind, the field and the value.
        """
    @property
    def damping(self) -> typing.Any:
        """
        s/m: the surface's Hunt-Crossley damping (NaN: the floor's, ContactParams.floor_damping).
        """
    @damping.setter
    def damping(self, arg0: typing.Any) -> None:
        ...
    @property
    def height(self) -> typing.Any:
        """
        m: its peak (negative: a dip), |height| < width/2.
        """
    @height.setter
    def height(self, arg0: typing.Any) -> None:
        ...
    @property
    def start(self) -> typing.Any:
        """
        m: x where it begins.
        """
    @start.setter
    def start(self, arg0: typing.Any) -> None:
        ...
    @property
    def stiffness(self) -> typing.Any:
        """
        N/m: the surface's normal stiffness for the compliant contact from this feature's start to the next feature's (NaN, the default: the floor's, ContactParams.floor_stiffness); with damping, both or neither.
        """
    @stiffness.setter
    def stiffness(self, arg0: typing.Any) -> None:
        ...
    @property
    def width(self) -> typing.Any:
        """
        m: its extent along x (> 0).
        """
    @width.setter
    def width(self, arg0: typing.Any) -> None:
        ...
class FloorRoughness:
    """
    Seeded random roughness of a FloorProfile, ``kind = "roughness"`` in a scenario file.
    
    Keyword arguments: ``start``, ``length``, ``amplitude``, ``cell`` and ``seed`` (required),
    ``stiffness`` and ``damping``.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('start', 'length', 'amplitude', 'cell', 'seed', 'stiffness', 'damping')
    _required: typing.ClassVar[tuple] = ('start', 'length', 'amplitude', 'cell', 'seed')
    kind: typing.ClassVar[str] = 'roughness'
    @staticmethod
    def example(start: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> FloorRoughness:
        """
        A feature of this kind that fits on a level floor: a start for building one key by key, and
        what a field's value is tried against to find the key an error is reported under.
        
        Parameters
        ----------
        start : float, optional
            x where it begins, m (0 by default).
        """
    def __copy__(self) -> FloorRoughness:
        ...
    def __deepcopy__(self, memo: dict) -> FloorRoughness:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of start, length, amplitude, cell, seed, stiffness, damping.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: FloorRoughness | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> FloorRoughness:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    def validate(self) -> None:
        """
        Raise ValueError if the feature is invalid on its own (FloorProfile.add also checks where it goes), naming the kind, the field and the value.
        """
    @property
    def amplitude(self) -> typing.Any:
        """
        m: heights uniform in [-amplitude, amplitude] (>= 0).
        """
    @amplitude.setter
    def amplitude(self, arg0: typing.Any) -> None:
        ...
    @property
    def cell(self) -> typing.Any:
        """
        m: the spacing of the random heights (> 0).
        """
    @cell.setter
    def cell(self, arg0: typing.Any) -> None:
        ...
    @property
    def damping(self) -> typing.Any:
        """
        s/m: the surface's Hunt-Crossley damping (NaN: the floor's, ContactParams.floor_damping).
        """
    @damping.setter
    def damping(self, arg0: typing.Any) -> None:
        ...
    @property
    def length(self) -> typing.Any:
        """
        m: its extent along x (> 0).
        """
    @length.setter
    def length(self, arg0: typing.Any) -> None:
        ...
    @property
    def seed(self) -> typing.Any:
        """
        The generator's seed, 0..2**64-1.
        """
    @seed.setter
    def seed(self, arg0: typing.Any) -> None:
        ...
    @property
    def start(self) -> typing.Any:
        """
        m: x where it begins.
        """
    @start.setter
    def start(self, arg0: typing.Any) -> None:
        ...
    @property
    def stiffness(self) -> typing.Any:
        """
        N/m: the surface's normal stiffness for the compliant contact from this feature's start to the next feature's (NaN, the default: the floor's, ContactParams.floor_stiffness); with damping, both or neither.
        """
    @stiffness.setter
    def stiffness(self, arg0: typing.Any) -> None:
        ...
class FloorProfile:
    """
    The floor under the wheel, z(x) in m: flat (z = 0) by default, or a chain of features laid out
    left to right: steps, ramps, smooth bumps and seeded random roughness. Each ``add_*`` returns the
    profile, so calls chain::
    
        floor = FloorProfile().add_step(1.0, 0.02).add_step(1.6, -0.02)
    
    A profile pickles, compares by its features and round-trips through :attr:`features` (a list of
    dicts, the form scenario files use). A feature is also an object of its kind's class
    (:class:`FloorStep`, :class:`FloorRamp`, :class:`FloorBump`, :class:`FloorRoughness`, by kind
    in :attr:`feature_types`), built from the same field list.
    """
    __hash__: typing.ClassVar[None] = None
    feature_types: typing.ClassVar[dict] = {'step': FloorStep, 'ramp': FloorRamp, 'bump': FloorBump, 'roughness': FloorRoughness}
    @staticmethod
    def bump_radius(width: typing.SupportsFloat | typing.SupportsIndex, height: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        The radius of add_bump's arcs, m.
        
        Parameters
        ----------
        width : float
            m.
        height : float
            m.
        """
    def __eq__(self, arg0: FloorProfile) -> bool:
        ...
    def __getstate__(self) -> tuple[list]:
        ...
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, features: collections.abc.Iterable) -> None:
        """
        A profile from a list of features: dicts (see :attr:`features`) or feature objects.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def add(self, feature: typing.Any) -> FloorProfile:
        """
        Add a feature after the last one.
        
        Parameters
        ----------
        feature : FloorStep, FloorRamp, FloorBump, FloorRoughness or dict
        """
    def add_bump(self, start: typing.SupportsFloat | typing.SupportsIndex, width: typing.SupportsFloat | typing.SupportsIndex, height: typing.SupportsFloat | typing.SupportsIndex) -> FloorProfile:
        """
        A smooth bump: four tangent arcs of radius ``bump_radius(width, height) = (w² + 4h²)/(16|h|)``.
        
        Parameters
        ----------
        start : float
            x where it begins, m.
        width : float
            Its extent along x, m (> 0).
        height : float
            Its peak, m (negative: a dip).
        """
    def add_ramp(self, start: typing.SupportsFloat | typing.SupportsIndex, length: typing.SupportsFloat | typing.SupportsIndex, rise: typing.SupportsFloat | typing.SupportsIndex) -> FloorProfile:
        """
        A straight ramp with sharp corners.
        
        Parameters
        ----------
        start : float
            x of its foot, m.
        length : float
            Its extent along x, m (> 0).
        rise : float
            m (negative: down).
        """
    def add_roughness(self, start: typing.SupportsFloat | typing.SupportsIndex, length: typing.SupportsFloat | typing.SupportsIndex, amplitude: typing.SupportsFloat | typing.SupportsIndex, cell: typing.SupportsFloat | typing.SupportsIndex, seed: typing.SupportsInt | typing.SupportsIndex) -> FloorProfile:
        """
        Seeded random roughness: heights uniform in [-amplitude, amplitude] joined by straight pieces
        (the same profile on every machine for the same seed).
        
        Parameters
        ----------
        start : float
            x where it begins, m.
        length : float
            Its extent along x, m (> 0).
        amplitude : float
            m (>= 0).
        cell : float
            Spacing of the random heights, m (> 0).
        seed : int
            Seed of the generator.
        """
    def add_step(self, position: typing.SupportsFloat | typing.SupportsIndex, height: typing.SupportsFloat | typing.SupportsIndex) -> FloorProfile:
        """
        A vertical step.
        
        Parameters
        ----------
        position : float
            x of the edge, m.
        height : float
            Rise, m (negative: a step down).
        """
    def height(self, x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
        """
        The floor's height, m (the top where a step is vertical).
        
        Parameters
        ----------
        x : float or array_like
            m.
        """
    @property
    def end(self) -> float:
        """
        x where the last feature ends, m (-inf when flat).
        """
    @property
    def features(self) -> list:
        """
        The features, a list of dicts.
        """
    @property
    def final_height(self) -> float:
        """
        z after the last feature, m.
        """
    @property
    def is_flat(self) -> bool:
        """
        No features.
        """
class CentrePath:
    """
    The path of the centre of a wheel of radius R rolling on a floor profile: the floor offset by R,
    arcs of radius R about convex corners, kinks where the wheel touches two points at once (the
    foot of a step). The arc length along it is R·φ, and equals x on the level floor before the
    first feature.
    
    Parameters
    ----------
    profile : FloorProfile
    wheel_radius : float
        R, m (0 < R <= 2).
    """
    def __init__(self, profile: FloorProfile, wheel_radius: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def at(self, wheel_angle: typing.SupportsFloat | typing.SupportsIndex) -> CentrePathPoint:
        """
        The CentrePathPoint at a wheel angle.
        
        Parameters
        ----------
        wheel_angle : float
            φ = θw + θ0, rad.
        """
    def centre(self, arc_length: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(m, 2)"]:
        """
        Axle positions along the path, for drawing: an (n, 2) array of (x, z), m.
        
        Parameters
        ----------
        arc_length : array_like
            σ = R φ, m.
        """
    def kink_angle(self, kink: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        The turn of the path's tangent at a kink, rad (> 0: the path turns up).
        
        Parameters
        ----------
        kink : int
            Index into :attr:`kinks`.
        """
    @property
    def kinks(self) -> list[float]:
        """
        Arc lengths of the kinks, m.
        """
    @property
    def radius(self) -> float:
        """
        R, m.
        """
class ContactParams:
    """
    The wheel's contact with the floor (the ``[contact]`` table of a scenario file). With
    ``compliant=None`` (the default) a floor with features uses the compliant contact: the axle free
    in the plane, pressed into a tyre that envelops the floor under it and a compliant floor
    (docs/terrain.md, "The compliant contact"); the level floor keeps rigid rolling, with which it
    agrees. ``compliant=True`` uses the compliant contact on every floor, ``compliant=False`` rigid
    rolling without slip on the floor's centre path (the stiff limit) on every floor. The defaults
    are a solid rubber tyre on carpet. Every field is validated when set (``ValueError`` names it and
    the value).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('compliant', 'friction_coefficient', 'tyre_stiffness', 'tyre_damping', 'floor_stiffness', 'floor_damping', 'slip_velocity', 'air_time_limit')
    _required: typing.ClassVar[tuple] = tuple()
    def __copy__(self) -> ContactParams:
        ...
    def __deepcopy__(self, memo: dict) -> ContactParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of compliant, friction_coefficient, tyre_stiffness, tyre_damping, floor_stiffness, floor_damping, slip_velocity, air_time_limit.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: ContactParams | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> ContactParams:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    @property
    def air_time_limit(self) -> typing.Any:
        """
        s: longer in the air ends the run with left_floor.
        """
    @air_time_limit.setter
    def air_time_limit(self, arg0: typing.Any) -> None:
        ...
    @property
    def compliant(self) -> typing.Any:
        """
        None (the default: compliant on a floor with features, rigid on the level floor), True (compliant everywhere) or False (rigid rolling everywhere).
        """
    @compliant.setter
    def compliant(self, arg0: typing.Any) -> None:
        ...
    @property
    def floor_damping(self) -> typing.Any:
        """
        s/m, the floor's Hunt–Crossley damping α (>= 0).
        """
    @floor_damping.setter
    def floor_damping(self, arg0: typing.Any) -> None:
        ...
    @property
    def floor_stiffness(self) -> typing.Any:
        """
        N/m² per metre of contact length, the floor's (where no [[floor]] feature sets its own).
        """
    @floor_stiffness.setter
    def floor_stiffness(self, arg0: typing.Any) -> None:
        ...
    @property
    def friction_coefficient(self) -> typing.Any:
        """
        μ, Coulomb's (>= 0).
        """
    @friction_coefficient.setter
    def friction_coefficient(self, arg0: typing.Any) -> None:
        ...
    @property
    def slip_velocity(self) -> typing.Any:
        """
        m/s, the friction's regularization: F_t = -μ F_n v / sqrt(v² + slip_velocity²).
        """
    @slip_velocity.setter
    def slip_velocity(self, arg0: typing.Any) -> None:
        ...
    @property
    def tyre_damping(self) -> typing.Any:
        """
        s/m, the tyre's Hunt–Crossley damping α (>= 0; 0 is elastic).
        """
    @tyre_damping.setter
    def tyre_damping(self, arg0: typing.Any) -> None:
        ...
    @property
    def tyre_stiffness(self) -> typing.Any:
        """
        N/m², the tyre's radial stiffness per metre of contact length (> 0).
        """
    @tyre_stiffness.setter
    def tyre_stiffness(self, arg0: typing.Any) -> None:
        ...
class ContactForces:
    """
    The compliant contact's action on the wheel.
    """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    @property
    def axle_torque(self) -> float:
        """
        N·m, positive as φ.
        """
    @property
    def contacts(self) -> int:
        """
        Stretches of floor in contact (0: in the air).
        """
    @property
    def elastic_energy(self) -> float:
        """
        J, ∫ ½ k δ² dξ over the contact length.
        """
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        (2,) N, (x, z) on the wheel.
        """
    @property
    def normal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        (2,) unit, radial at the deepest point, towards the axle.
        """
    @property
    def normal_force(self) -> float:
        """
        N, summed over the points.
        """
    @property
    def penetration(self) -> float:
        """
        m, the deepest local deflection (floor above the undeformed rim).
        """
    @property
    def penetration_rate(self) -> float:
        """
        m/s.
        """
    @property
    def point(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        (2,) m, the deepest point.
        """
    @property
    def slip_velocity(self) -> float:
        """
        m/s.
        """
    @property
    def tangential_force(self) -> float:
        """
        N, summed.
        """
class CompliantContact:
    """
    A wheel of radius R against a floor profile: a tyre that envelops the floor, springs over
    the contact length (per metre, the tyre and the surface in series) with Hunt–Crossley damping
    on each one's deflection rate (never pulling) and regularized Coulomb friction
    (docs/terrain.md).
    
    Parameters
    ----------
    floor : FloorProfile
    params : ContactParams
    wheel_radius : float
        R, m.
    """
    def __init__(self, floor: FloorProfile, params: ContactParams, wheel_radius: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def damping(self, piece: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        The combined Hunt–Crossley damping on a piece of the floor, s/m.
        
        Parameters
        ----------
        piece : int
            Index into the floor's pieces (-1: the level floor of a flat profile).
        """
    def forces(self, centre: numpy.typing.ArrayLike, velocity: numpy.typing.ArrayLike, wheel_rate: typing.SupportsFloat | typing.SupportsIndex) -> ContactForces:
        """
        The contact forces on the wheel.
        
        Parameters
        ----------
        centre : array_like, shape (2,)
            The axle's (x, z), m.
        velocity : array_like, shape (2,)
            Its velocity, m/s.
        wheel_rate : float
            φ̇, rad/s (positive rolling towards +X).
        """
    def resting_height(self, x: typing.SupportsFloat | typing.SupportsIndex, load: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        The axle's height at which a wheel at rest at ``x`` carries ``load`` vertically, m.
        
        Parameters
        ----------
        x : float
            m.
        load : float
            N, > 0.
        """
    def stiffness(self, piece: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        The tyre in series with a piece of the floor, N/m² (per metre of contact length).
        
        Parameters
        ----------
        piece : int
            Index into the floor's pieces (-1: the level floor of a flat profile).
        """
    @property
    def max_stiffness(self) -> float:
        """
        N/m, a bound on the normal stiffness: the stiffest tyre-and-surface pair per metre over the disc's width 2R.
        """
class JointFriction:
    """
    Coulomb + viscous joint friction with separate values per direction.
    
    The friction torque (a load, N·m, positive for positive velocity) is
    ``coulomb_pos·s(v) + viscous_pos·v`` for v > 0 and ``coulomb_neg·s(v) + viscous_neg·v``
    for v < 0, with the sign smoothed as ``s(v) = tanh(v / velocity_band)``: continuous through
    zero, so fixed-step integration keeps its order; below about ``velocity_band`` the Coulomb part
    fades (a regularized model, not a sticking one). Immutable: ``replace()`` gives a changed copy.
    
    Parameters
    ----------
    coulomb_pos, coulomb_neg : float
        Coulomb friction magnitudes F⁺, F⁻, N·m, >= 0.
    viscous_pos, viscous_neg : float
        Viscous coefficients D⁺, D⁻, N·m·s/rad, >= 0.
    velocity_band : float
        Width of the smoothed sign, rad/s, > 0.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('coulomb_pos', 'coulomb_neg', 'viscous_pos', 'viscous_neg', 'velocity_band')
    _required: typing.ClassVar[tuple] = tuple()
    @staticmethod
    def symmetric(coulomb: typing.SupportsFloat | typing.SupportsIndex, viscous: typing.SupportsFloat | typing.SupportsIndex, velocity_band: typing.SupportsFloat | typing.SupportsIndex = 0.01) -> JointFriction:
        """
        The same Coulomb and viscous values in both directions.
        
        Parameters
        ----------
        coulomb : float
            N·m.
        viscous : float
            N·m·s/rad.
        velocity_band : float, optional
            rad/s.
        """
    def __copy__(self) -> JointFriction:
        ...
    def __deepcopy__(self, memo: dict) -> JointFriction:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of coulomb_pos, coulomb_neg, viscous_pos, viscous_neg, velocity_band.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: JointFriction | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> JointFriction:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    def torque(self, velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
        """
        Friction torque at ``velocity``.
        
        Parameters
        ----------
        velocity : float or array_like
            rad/s.
        
        Returns
        -------
        float or numpy.ndarray
            N·m, the shape of ``velocity``.
        """
    @property
    def coulomb_neg(self) -> typing.Any:
        """
        F⁻, N·m.
        """
    @property
    def coulomb_pos(self) -> typing.Any:
        """
        F⁺, N·m.
        """
    @property
    def velocity_band(self) -> typing.Any:
        """
        rad/s.
        """
    @property
    def viscous_neg(self) -> typing.Any:
        """
        D⁻, N·m·s/rad.
        """
    @property
    def viscous_pos(self) -> typing.Any:
        """
        D⁺, N·m·s/rad.
        """
class ActuatorParams:
    """
    A motor of the plant: ideal current driver (eq. (38)), torque constant, current limit, friction.
    
    Parameters
    ----------
    torque_constant : float
        Kt, N·m/A at the joint (gear ratio included), > 0.
    current_limit : float
        A, > 0 (``inf``: no limit); the torque limit is ``torque_constant * current_limit``.
    friction : JointFriction, optional
        The joint's true friction (none by default).
    
    Every field is validated when set (``ValueError`` names the field and the value).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('torque_constant', 'current_limit', 'friction')
    _required: typing.ClassVar[tuple] = tuple()
    def __copy__(self) -> ActuatorParams:
        ...
    def __deepcopy__(self, memo: dict) -> ActuatorParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of torque_constant, current_limit, friction.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: ActuatorParams | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def joint_torque(self, current_reference: typing.SupportsFloat | typing.SupportsIndex, velocity: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Torque on the joint, motor torque minus friction, N·m.
        
        Parameters
        ----------
        current_reference : float
            A.
        velocity : float
            rad/s.
        """
    def motor_torque(self, current_reference: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Torque the motor applies, ``Kt * clip(current_reference)``, N·m.
        
        Parameters
        ----------
        current_reference : float
            A.
        """
    def replace(self, **kwargs) -> ActuatorParams:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    @property
    def current_limit(self) -> typing.Any:
        """
        A.
        """
    @current_limit.setter
    def current_limit(self, arg0: typing.Any) -> None:
        ...
    @property
    def friction(self) -> typing.Any:
        """
        The true JointFriction (immutable; assign a new one).
        """
    @friction.setter
    def friction(self, arg0: typing.Any) -> None:
        ...
    @property
    def torque_constant(self) -> typing.Any:
        """
        Kt, N·m/A.
        """
    @torque_constant.setter
    def torque_constant(self, arg0: typing.Any) -> None:
        ...
class DisturbanceObserver:
    """
    Disturbance observer of one motor (paper eq. (46)-(47), Fig. 8).
    
    Estimates ``τ_dis = Ktn·I − Mn·q̈``, everything the nominal motor model does not explain,
    low-passed by ``g/(s + g)``. Discrete-time: the current is held over each sample and the
    acceleration is the backward difference of the velocity, so the raw estimate
    ``Ktn·I[k−1] − Mn·(q̇[k] − q̇[k−1])/Ts`` is exact for the nominal plant; the low-pass uses its
    exact pole ``exp(−g·Ts)``. A step load is estimated as ``1 − exp(−g t)`` at the samples.
    
    Parameters
    ----------
    gain : float
        g_ob, rad/s (paper: 30). ``gain * sample_time`` must be in (0, 0.5].
    nominal_inertia : float
        Mn, kg·m².
    nominal_torque_constant : float
        Ktn, N·m/A.
    sample_time : float
        Ts, s.
    """
    def __copy__(self) -> DisturbanceObserver:
        ...
    def __deepcopy__(self, memo: dict) -> DisturbanceObserver:
        ...
    def __init__(self, gain: typing.SupportsFloat | typing.SupportsIndex, nominal_inertia: typing.SupportsFloat | typing.SupportsIndex, nominal_torque_constant: typing.SupportsFloat | typing.SupportsIndex, sample_time: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def reset(self, velocity: typing.SupportsFloat | typing.SupportsIndex | None = None) -> None:
        """
        Forget the history (estimate 0).
        
        Parameters
        ----------
        velocity : float, optional
            rad/s, taken as the previous sample so that the next update already differentiates.
        """
    def update(self, current: typing.SupportsFloat | typing.SupportsIndex, velocity: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Advance one sample.
        
        Parameters
        ----------
        current : float
            A, the current that drove the motor over the interval ending now.
        velocity : float
            rad/s, measured now.
        
        Returns
        -------
        float
            The disturbance estimate, N·m. The first update after ``reset()`` only records the
            velocity.
        """
    @property
    def estimate(self) -> float:
        """
        τ̂_dis, N·m.
        """
    @property
    def gain(self) -> float:
        """
        rad/s.
        """
    @property
    def nominal_inertia(self) -> float:
        """
        kg·m².
        """
    @property
    def nominal_torque_constant(self) -> float:
        """
        N·m/A.
        """
    @property
    def raw_estimate(self) -> float:
        """
        The unfiltered estimate of the last update, N·m.
        """
    @property
    def sample_time(self) -> float:
        """
        s.
        """
class ReactionTorqueObserver:
    """
    Reaction torque observer of one motor (paper eq. (48)-(49), Fig. 9).
    
    ``τ_reac = τ_dis − τ_int − (F + D·q̇)``: the disturbance minus the known interactive torque
    (from the model, see :meth:`RobotModel.interactive_torque`) and the identified friction,
    low-passed by ``g/(s + g)``, discretized as :class:`DisturbanceObserver`. For a horizontal
    force F on the wheel it estimates ``−R·F``; ``environment_force(R)`` is the paper's
    ``F_env = τ_reac / R`` (eq. (23)), the force the wheel exerts on the environment.
    
    Parameters
    ----------
    gain : float
        g_reac, rad/s (paper: 30); ``gain * sample_time`` in (0, 0.5].
    nominal_inertia : float
        Mn, kg·m².
    nominal_torque_constant : float
        Ktn, N·m/A.
    sample_time : float
        Ts, s.
    friction : JointFriction, optional
        The identified friction to remove (none by default).
    """
    def __copy__(self) -> ReactionTorqueObserver:
        ...
    def __deepcopy__(self, memo: dict) -> ReactionTorqueObserver:
        ...
    def __init__(self, gain: typing.SupportsFloat | typing.SupportsIndex, nominal_inertia: typing.SupportsFloat | typing.SupportsIndex, nominal_torque_constant: typing.SupportsFloat | typing.SupportsIndex, sample_time: typing.SupportsFloat | typing.SupportsIndex, friction: JointFriction | None = None) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def environment_force(self, lever_arm: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        ``F_env = τ̂_reac / lever_arm`` (eq. (23)), N.
        
        Parameters
        ----------
        lever_arm : float
            m; the wheel radius R for the wheel motor.
        """
    def reset(self, velocity: typing.SupportsFloat | typing.SupportsIndex | None = None) -> None:
        """
        Forget the history (estimate 0).
        
        Parameters
        ----------
        velocity : float, optional
            rad/s, taken as the previous sample.
        """
    def update(self, current: typing.SupportsFloat | typing.SupportsIndex, velocity: typing.SupportsFloat | typing.SupportsIndex, interactive_torque: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> float:
        """
        Advance one sample.
        
        Parameters
        ----------
        current : float
            A, over the interval ending now.
        velocity : float
            rad/s, measured now.
        interactive_torque : float, optional
            τ_int over the interval, N·m (0: not compensated).
        
        Returns
        -------
        float
            τ̂_reac, N·m.
        """
    @property
    def estimate(self) -> float:
        """
        τ̂_reac, N·m.
        """
    @property
    def friction(self) -> JointFriction:
        """
        The JointFriction it removes.
        """
    @property
    def gain(self) -> float:
        """
        rad/s.
        """
    @property
    def nominal_inertia(self) -> float:
        """
        kg·m².
        """
    @property
    def nominal_torque_constant(self) -> float:
        """
        N·m/A.
        """
    @property
    def raw_estimate(self) -> float:
        """
        The unfiltered estimate of the last update, N·m.
        """
    @property
    def sample_time(self) -> float:
        """
        s.
        """
class WorkspaceObserver:
    """
    Workspace observer of the arm's COG task (paper Fig. 7).
    
    Per axis, ``ẍ_err = g/(s + g)(ẍ_ref − ẍ)`` with ẍ from pseudo-differentiation of the measured
    workspace velocity: the acceleration the task fell short of its reference. Add it to the next
    workspace reference. Discretized as :class:`DisturbanceObserver`.
    
    Parameters
    ----------
    gain : float
        g_w, rad/s (paper: 60); ``gain * sample_time`` in (0, 0.5].
    sample_time : float
        Ts, s.
    """
    def __copy__(self) -> WorkspaceObserver:
        ...
    def __deepcopy__(self, memo: dict) -> WorkspaceObserver:
        ...
    def __init__(self, gain: typing.SupportsFloat | typing.SupportsIndex, sample_time: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def reset(self, velocity: numpy.typing.ArrayLike | None = None) -> None:
        """
        Forget the history (estimate 0).
        
        Parameters
        ----------
        velocity : array_like, shape (2,), optional
            m/s, taken as the previous sample.
        """
    def update(self, acceleration_reference: numpy.typing.ArrayLike, velocity: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        Advance one sample.
        
        Parameters
        ----------
        acceleration_reference : array_like, shape (2,)
            m/s², the reference applied over the interval ending now.
        velocity : array_like, shape (2,)
            m/s, the workspace velocity measured now.
        
        Returns
        -------
        numpy.ndarray, shape (2,)
            ẍ_err, m/s².
        """
    @property
    def estimate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        ẍ_err (2,), m/s².
        """
    @property
    def gain(self) -> float:
        """
        rad/s.
        """
    @property
    def sample_time(self) -> float:
        """
        s.
        """
class PseudoDifferentiator:
    """
    The paper's pseudo-differentiator s·g/(s + g) of a sampled signal, discretized as the DOB:
    ``y[k] = a y[k-1] + (1 - a) (u[k] - u[k-1]) / Ts``, ``a = exp(-g Ts)``. A ramp ``c t`` from
    rest gives ``c (1 - exp(-g t))`` at the samples.
    
    Parameters
    ----------
    cutoff : float
        g, rad/s, below the Nyquist rate π / sample_time.
    sample_time : float
        Ts, s.
    """
    def __copy__(self) -> PseudoDifferentiator:
        ...
    def __deepcopy__(self, memo: dict) -> PseudoDifferentiator:
        ...
    def __init__(self, cutoff: typing.SupportsFloat | typing.SupportsIndex, sample_time: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def reset(self, input: typing.SupportsFloat | typing.SupportsIndex, derivative: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Take ``input`` as the previous sample and ``derivative`` as the current estimate.
        
        Parameters
        ----------
        input : float
        derivative : float, optional
        """
    def update(self, input: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Advance one sample.
        
        Parameters
        ----------
        input : float
            The signal now.
        
        Returns
        -------
        float
            Its derivative estimate, the signal's unit per s.
        """
    @property
    def cutoff(self) -> float:
        """
        g, rad/s.
        """
    @property
    def output(self) -> float:
        """
        The last estimate.
        """
    @property
    def pole(self) -> float:
        """
        exp(-g Ts).
        """
    @property
    def sample_time(self) -> float:
        """
        Ts, s.
        """
class AccelerationController:
    """
    Observer-based acceleration control of one motor (paper Fig. 5, 8).
    
    ``I_ref = (Mn·q̈_ref + τ̂_dis) / Ktn``, saturated to ±``current_limit``, with Mn, Ktn and
    τ̂_dis from its disturbance observer (which is always updated, and told the saturated
    current). With ``compensate=False`` the estimate is not fed back.
    
    Parameters
    ----------
    observer : DisturbanceObserver
        Copied; its history is kept.
    current_limit : float, optional
        A, > 0 (``inf``: none).
    compensate : bool, optional
        Feed the disturbance estimate back.
    """
    def __copy__(self) -> AccelerationController:
        ...
    def __deepcopy__(self, memo: dict) -> AccelerationController:
        ...
    def __init__(self, observer: DisturbanceObserver, current_limit: typing.SupportsFloat | typing.SupportsIndex = ..., compensate: bool = True) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def reset(self, velocity: typing.SupportsFloat | typing.SupportsIndex | None = None) -> None:
        """
        Forget the history (current 0, estimate 0).
        
        Parameters
        ----------
        velocity : float, optional
            rad/s, taken as the observer's previous sample.
        """
    def update(self, acceleration_reference: typing.SupportsFloat | typing.SupportsIndex, velocity: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Advance one sample.
        
        Parameters
        ----------
        acceleration_reference : float
            q̈_ref, rad/s².
        velocity : float
            q̇ measured now, rad/s.
        
        Returns
        -------
        float
            I_ref, A, to hold until the next sample.
        """
    @property
    def compensate(self) -> bool:
        """
        Whether τ̂_dis is fed back.
        """
    @compensate.setter
    def compensate(self, arg1: bool) -> None:
        ...
    @property
    def current(self) -> float:
        """
        The current of the last update, A.
        """
    @property
    def current_limit(self) -> float:
        """
        A.
        """
    @property
    def observer(self) -> DisturbanceObserver:
        """
        A copy of the disturbance observer.
        """
    @property
    def saturated(self) -> bool:
        """
        Whether the last update hit the limit.
        """
class BalanceGains:
    """
    Gains of the balance law (15): ``θ̈w = Kpd (θ0 − θ0_cmd) + Kvd θ̇0 − …``.
    
    With the sign of gravity corrected, the closed loop is
    ``s² + (R Kvd / l0) s + (R Kpd − g) / l0`` (corrected (16)-(17)), so balance needs ``R Kpd > g``.
    
    Parameters
    ----------
    kpd : float
        (rad/s²)/rad.
    kvd : float
        (rad/s²)/(rad/s).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('kpd', 'kvd')
    _required: typing.ClassVar[tuple] = tuple()
    @staticmethod
    def default_design(wheel_radius: typing.SupportsFloat | typing.SupportsIndex = 0.2, body_length: typing.SupportsFloat | typing.SupportsIndex = 0.125, gravity: typing.SupportsFloat | typing.SupportsIndex = 9.81) -> BalanceGains:
        """
        The default, on the cart model (13): the paper's ωn with ζ = 1 through the
        corrected (17) with l0 (Kpd ≈ 108.6, Kvd ≈ 12.2).
        
        Parameters
        ----------
        wheel_radius : float, optional
            R, m.
        body_length : float, optional
            l0, m.
        gravity : float, optional
            g, m/s².
        """
    @staticmethod
    def for_robot(model: RobotModel, posture: numpy.typing.ArrayLike, natural_frequency: typing.SupportsFloat | typing.SupportsIndex, damping_ratio: typing.SupportsFloat | typing.SupportsIndex) -> BalanceGains:
        """
        Gains for (ωn, ζ) on the actual robot's body equation, with the wheel motor's reaction torque
        that the paper's (13) leaves out (docs/errata.md): from the θ0 row of the full model, the arm
        joints held, ``(M11 − M10) θ̈0 = k θ0 − (M10/R) ẍ``.
        
        Parameters
        ----------
        model : RobotModel
        posture : array_like, shape (5,)
            rad; θ0 is taken as 0.
        natural_frequency : float
            ωn, rad/s.
        damping_ratio : float
            ζ.
        """
    @staticmethod
    def from_response(natural_frequency: typing.SupportsFloat | typing.SupportsIndex, damping_ratio: typing.SupportsFloat | typing.SupportsIndex, wheel_radius: typing.SupportsFloat | typing.SupportsIndex = 0.2, body_length: typing.SupportsFloat | typing.SupportsIndex = 0.125, gravity: typing.SupportsFloat | typing.SupportsIndex = 9.81) -> BalanceGains:
        """
        Gains for a natural frequency and damping ratio through the corrected (17).
        
        Parameters
        ----------
        natural_frequency : float
            ωn, rad/s.
        damping_ratio : float
            ζ.
        wheel_radius : float, optional
            R, m.
        body_length : float, optional
            l0, m.
        gravity : float, optional
            g, m/s².
        """
    @staticmethod
    def paper_printed() -> BalanceGains:
        """
        Table 7 as printed (Kpd = 10.5, Kvd = 27.2): they cannot balance the corrected model.
        """
    @staticmethod
    def paper_response(wheel_radius: typing.SupportsFloat | typing.SupportsIndex = 0.2, body_length: typing.SupportsFloat | typing.SupportsIndex = 0.125, gravity: typing.SupportsFloat | typing.SupportsIndex = 9.81) -> BalanceGains:
        """
        The (ωn ≈ 9.76 rad/s, ζ ≈ 2.23) the paper's own (17) gives its printed gains, realized on the
        corrected model: Kpd = 108.6, Kvd = 27.2.
        
        Parameters
        ----------
        wheel_radius : float, optional
            R, m.
        body_length : float, optional
            l0, m.
        gravity : float, optional
            g, m/s².
        """
    @staticmethod
    def robot_default() -> BalanceGains:
        """
        The default gains (``PaperControllerConfig()``, ``robot_design()``): ``for_robot`` on Table 6's robot at the paper scenario's arm
        posture (0.8, -1.4, 0.6) rad with ωn = 9.76 rad/s, ζ = 1, the body equation with the wheel
        motor's reaction (docs/errata.md).
        """
    def __copy__(self) -> BalanceGains:
        ...
    def __deepcopy__(self, memo: dict) -> BalanceGains:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of kpd, kvd.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: BalanceGains | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def damping_ratio(self, wheel_radius: typing.SupportsFloat | typing.SupportsIndex = 0.2, body_length: typing.SupportsFloat | typing.SupportsIndex = 0.125, gravity: typing.SupportsFloat | typing.SupportsIndex = 9.81) -> float:
        """
        ζ of the corrected closed loop (NaN when unstable).
        
        Parameters
        ----------
        wheel_radius : float, optional
            R, m.
        body_length : float, optional
            l0, m.
        gravity : float, optional
            g, m/s².
        """
    def natural_frequency_squared(self, wheel_radius: typing.SupportsFloat | typing.SupportsIndex = 0.2, body_length: typing.SupportsFloat | typing.SupportsIndex = 0.125, gravity: typing.SupportsFloat | typing.SupportsIndex = 9.81) -> float:
        """
        ωn² of the corrected closed loop, rad²/s² (negative: unstable).
        
        Parameters
        ----------
        wheel_radius : float, optional
            R, m.
        body_length : float, optional
            l0, m.
        gravity : float, optional
            g, m/s².
        """
    def replace(self, **kwargs) -> BalanceGains:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    @property
    def kpd(self) -> typing.Any:
        """
        Kpd, (rad/s²)/rad.
        """
    @kpd.setter
    def kpd(self, arg0: typing.Any) -> None:
        ...
    @property
    def kvd(self) -> typing.Any:
        """
        Kvd, (rad/s²)/(rad/s).
        """
    @kvd.setter
    def kvd(self, arg0: typing.Any) -> None:
        ...
class BalanceController:
    """
    The balance law (15) and the command integration (18)-(19), one sample per update.
    
    Parameters
    ----------
    gains : BalanceGains
    sample_time : float
        Ts, s.
    """
    def __init__(self, gains: BalanceGains, sample_time: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def reset(self, wheel_angle: typing.SupportsFloat | typing.SupportsIndex, wheel_rate: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Start the integrated command at the wheel's measured angle and rate.
        
        Parameters
        ----------
        wheel_angle : float
            rad (absolute).
        wheel_rate : float
            rad/s.
        """
    def update(self, body_angle: typing.SupportsFloat | typing.SupportsIndex, body_rate: typing.SupportsFloat | typing.SupportsIndex, angle_command: typing.SupportsFloat | typing.SupportsIndex, rate_command: typing.SupportsFloat | typing.SupportsIndex, interaction: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> float:
        """
        One sample of (15).
        
        Parameters
        ----------
        body_angle : float
            θ0, rad.
        body_rate : float
            θ̇0, rad/s.
        angle_command : float
            θ0_cmd, rad.
        rate_command : float
            θ̇0_cmd, rad/s.
        interaction : float, optional
            M1 l_d θ̈_d / ((m0 + M1) R), rad/s².
        
        Returns
        -------
        float
            θ̈w_cmd (absolute wheel angle), rad/s².
        """
    @property
    def acceleration_command(self) -> float:
        """
        rad/s².
        """
    @property
    def angle_command(self) -> float:
        """
        rad.
        """
    @property
    def gains(self) -> typing.Any:
        """
        BalanceGains, read-only (the controller was designed on them: build a new one to change them).
        """
    @property
    def rate_command(self) -> float:
        """
        rad/s.
        """
    @property
    def sample_time(self) -> float:
        """
        Ts, s.
        """
class WheelGains:
    """
    Wheel position PD (22): Kp = 900 s⁻², Kv = 60 s⁻¹ (Table 7); with the acceleration command fed
    forward unless ``acceleration_feedforward`` is False (the printed (22)).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('kp', 'kv', 'acceleration_feedforward')
    _required: typing.ClassVar[tuple] = tuple()
    def __copy__(self) -> WheelGains:
        ...
    def __deepcopy__(self, memo: dict) -> WheelGains:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of kp, kv, acceleration_feedforward.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: WheelGains | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> WheelGains:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    @property
    def acceleration_feedforward(self) -> typing.Any:
        """
        Add ẍ_cmd to (22).
        """
    @acceleration_feedforward.setter
    def acceleration_feedforward(self, arg0: typing.Any) -> None:
        ...
    @property
    def kp(self) -> typing.Any:
        """
        Kp, s⁻².
        """
    @kp.setter
    def kp(self, arg0: typing.Any) -> None:
        ...
    @property
    def kv(self) -> typing.Any:
        """
        Kv, s⁻¹.
        """
    @kv.setter
    def kv(self, arg0: typing.Any) -> None:
        ...
class ComplianceParams:
    """
    The compliance filter (24), ``M ẍ_e + D ẋ_e + K x_e = A F_env``; ``enabled=False`` gives the
    experiment's conventional PD. Build it from (27) with :meth:`from_response`.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('enabled', 'mass', 'damping', 'stiffness', 'force_gain')
    _required: typing.ClassVar[tuple] = tuple()
    @staticmethod
    def from_response(natural_frequency: typing.SupportsFloat | typing.SupportsIndex, damping_ratio: typing.SupportsFloat | typing.SupportsIndex, compliance: typing.SupportsFloat | typing.SupportsIndex) -> ComplianceParams:
        """
        From (27): ω_env² = K/M, 2 ζ_env ω_env = D/M, C_env = A/K, with M = 1.
        
        Parameters
        ----------
        natural_frequency : float
            ω_env, rad/s.
        damping_ratio : float
            ζ_env.
        compliance : float
            C_env, m/N.
        """
    @staticmethod
    def off() -> ComplianceParams:
        """
        Switched off: the conventional PD.
        """
    @staticmethod
    def paper_experiment() -> ComplianceParams:
        """
        Table 7: ω_env = 5 rad/s, ζ_env = 1, C_env = 5e-5 m/N.
        """
    @staticmethod
    def paper_simulation() -> ComplianceParams:
        """
        Table 5: ω_env = 10 rad/s, ζ_env = 1, C_env = 1e-4 m/N.
        """
    def __copy__(self) -> ComplianceParams:
        ...
    def __deepcopy__(self, memo: dict) -> ComplianceParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of enabled, mass, damping, stiffness, force_gain.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: ComplianceParams | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> ComplianceParams:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    @property
    def compliance(self) -> float:
        """
        C_env, m/N.
        """
    @property
    def damping(self) -> typing.Any:
        """
        D_env.
        """
    @damping.setter
    def damping(self, arg0: typing.Any) -> None:
        ...
    @property
    def damping_ratio(self) -> float:
        """
        ζ_env.
        """
    @property
    def enabled(self) -> typing.Any:
        """
        Whether the filter acts.
        """
    @enabled.setter
    def enabled(self, arg0: typing.Any) -> None:
        ...
    @property
    def force_gain(self) -> typing.Any:
        """
        A_env.
        """
    @force_gain.setter
    def force_gain(self, arg0: typing.Any) -> None:
        ...
    @property
    def mass(self) -> typing.Any:
        """
        M_env.
        """
    @mass.setter
    def mass(self, arg0: typing.Any) -> None:
        ...
    @property
    def natural_frequency(self) -> float:
        """
        rad/s.
        """
    @property
    def stiffness(self) -> typing.Any:
        """
        K_env.
        """
    @stiffness.setter
    def stiffness(self, arg0: typing.Any) -> None:
        ...
class CompliantWheelController:
    """
    The wheel's position PD (22) with the compliance filter (24), i.e. (25), one sample per update.
    
    Parameters
    ----------
    gains : WheelGains
    compliance : ComplianceParams
    sample_time : float
        Ts, s.
    """
    def __init__(self, gains: WheelGains, compliance: ComplianceParams, sample_time: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def reset(self) -> None:
        """
        Zero the compliance filter.
        """
    def update(self, position_command: typing.SupportsFloat | typing.SupportsIndex, velocity_command: typing.SupportsFloat | typing.SupportsIndex, acceleration_command: typing.SupportsFloat | typing.SupportsIndex, position: typing.SupportsFloat | typing.SupportsIndex, velocity: typing.SupportsFloat | typing.SupportsIndex, environment_force: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        One sample of (25).
        
        Parameters
        ----------
        position_command : float
            x_cmd, m.
        velocity_command : float
            ẋ_cmd, m/s.
        acceleration_command : float
            ẍ_cmd, m/s² (fed forward if the gains say so).
        position : float
            x, m.
        velocity : float
            ẋ, m/s.
        environment_force : float
            F_env, N (the force on the environment).
        
        Returns
        -------
        float
            ẍ_ref, m/s².
        """
    @property
    def compliance_acceleration(self) -> float:
        """
        ẍ_e, m/s².
        """
    @property
    def compliance_position(self) -> float:
        """
        x_e, m.
        """
    @property
    def compliance_velocity(self) -> float:
        """
        ẋ_e, m/s.
        """
    @property
    def sample_time(self) -> float:
        """
        Ts, s.
        """
class ArmCogGains:
    """
    The arm's COG task (28)-(36) over the virtual second pendulum (arm COG relative to the
    shoulder): K_hp = 900, K_hv = 60 (Table 7), the null-space terms, the projector and the
    workspace observer (g_w = 60 rad/s).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('khp', 'khv', 'null_damping', 'null_stiffness', 'project_null_space', 'use_workspace_observer', 'workspace_gain', 'body_acceleration_cutoff')
    _required: typing.ClassVar[tuple] = tuple()
    def __copy__(self) -> ArmCogGains:
        ...
    def __deepcopy__(self, memo: dict) -> ArmCogGains:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of khp, khv, null_damping, null_stiffness, project_null_space, use_workspace_observer, workspace_gain, body_acceleration_cutoff.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: ArmCogGains | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> ArmCogGains:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    @property
    def body_acceleration_cutoff(self) -> typing.Any:
        """
        g of the pseudo-differentiator giving θ̈0 from the measured θ̇0 with the workspace observer off, rad/s, below the Nyquist rate π/Ts.
        """
    @body_acceleration_cutoff.setter
    def body_acceleration_cutoff(self, arg0: typing.Any) -> None:
        ...
    @property
    def khp(self) -> typing.Any:
        """
        K_hp, s⁻².
        """
    @khp.setter
    def khp(self, arg0: typing.Any) -> None:
        ...
    @property
    def khv(self) -> typing.Any:
        """
        K_hv, s⁻¹.
        """
    @khv.setter
    def khv(self, arg0: typing.Any) -> None:
        ...
    @property
    def null_damping(self) -> typing.Any:
        """
        k_v of (36), s⁻¹.
        """
    @null_damping.setter
    def null_damping(self, arg0: typing.Any) -> None:
        ...
    @property
    def null_stiffness(self) -> typing.Any:
        """
        Posture stiffness, s⁻².
        """
    @null_stiffness.setter
    def null_stiffness(self, arg0: typing.Any) -> None:
        ...
    @property
    def project_null_space(self) -> typing.Any:
        """
        Apply (I − J⁺J).
        """
    @project_null_space.setter
    def project_null_space(self, arg0: typing.Any) -> None:
        ...
    @property
    def use_workspace_observer(self) -> typing.Any:
        """
        Compensate with the workspace observer.
        """
    @use_workspace_observer.setter
    def use_workspace_observer(self, arg0: typing.Any) -> None:
        ...
    @property
    def workspace_gain(self) -> typing.Any:
        """
        g_w, rad/s.
        """
    @workspace_gain.setter
    def workspace_gain(self, arg0: typing.Any) -> None:
        ...
class ArmCogController:
    """
    The arm's COG task (28)-(36) on the virtual second pendulum, with the workspace observer.
    
    Parameters
    ----------
    gains : ArmCogGains
    weights : array_like, shape (3,)
        The diagonal of W (the arm's nominal inertias), kg·m².
    sample_time : float
        Ts, s.
    posture_command : array_like, shape (3,)
        q_cmd of the null-space term, rad.
    """
    def __init__(self, gains: ArmCogGains, weights: numpy.typing.ArrayLike, sample_time: typing.SupportsFloat | typing.SupportsIndex, posture_command: numpy.typing.ArrayLike) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def reset(self, model: RobotModel, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> None:
        """
        Start from a measured state.
        
        Parameters
        ----------
        model : RobotModel
        q : array_like, shape (5,)
            rad.
        dq : array_like, shape (5,)
            rad/s.
        """
    def update(self, model: RobotModel, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, cog_command: numpy.typing.ArrayLike, cog_velocity_command: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(3,)"]:
        """
        One sample.
        
        Parameters
        ----------
        model : RobotModel
            The controller's model.
        q : array_like, shape (5,)
            rad.
        dq : array_like, shape (5,)
            rad/s.
        cog_command : array_like, shape (2,)
            Arm COG relative to the shoulder, m.
        cog_velocity_command : array_like, shape (2,)
            m/s.
        
        Returns
        -------
        numpy.ndarray, shape (3,)
            Arm joint acceleration references, rad/s².
        """
    @property
    def body_acceleration(self) -> float:
        """
        θ̈0 of the last update (the measured θ̇0 pseudo-differentiated), rad/s².
        """
    @property
    def cog(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        Arm COG rel. shoulder, (2,) m.
        """
    @property
    def sample_time(self) -> float:
        """
        Ts, s.
        """
    @property
    def workspace_reference(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        ẍ' applied, (2,) m/s².
        """
class MotionProfile:
    """
    Trapezoidal straight-line motion of the wheel's travel: at rest (balancing) until
    ``start_time``, then ``speed`` reached at ``acceleration``, stopping after ``distance``.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('start_time', 'speed', 'acceleration', 'distance')
    _required: typing.ClassVar[tuple] = tuple()
    def __copy__(self) -> MotionProfile:
        ...
    def __deepcopy__(self, memo: dict) -> MotionProfile:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of start_time, speed, acceleration, distance.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: MotionProfile | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def evaluate(self, t: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float, float]:
        """
        The reference at time ``t``.
        
        Parameters
        ----------
        t : float
            s.
        
        Returns
        -------
        tuple of float
            (travel m from the start, velocity m/s, acceleration m/s²).
        """
    def replace(self, **kwargs) -> MotionProfile:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    @property
    def acceleration(self) -> typing.Any:
        """
        m/s².
        """
    @acceleration.setter
    def acceleration(self, arg0: typing.Any) -> None:
        ...
    @property
    def distance(self) -> typing.Any:
        """
        m (inf: never stops).
        """
    @distance.setter
    def distance(self, arg0: typing.Any) -> None:
        ...
    @property
    def speed(self) -> typing.Any:
        """
        m/s.
        """
    @speed.setter
    def speed(self, arg0: typing.Any) -> None:
        ...
    @property
    def start_time(self) -> typing.Any:
        """
        s (inf: never moves).
        """
    @start_time.setter
    def start_time(self, arg0: typing.Any) -> None:
        ...
class MotionGains:
    """
    The outer loop from the trajectory error to the COG lean.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('position_gain', 'velocity_gain', 'hold_velocity_gain', 'max_acceleration', 'tracking_error_bound', 'integral_gain', 'integral_release_gain', 'integral_release_margin', 'max_push')
    _required: typing.ClassVar[tuple] = tuple()
    @staticmethod
    def cart_model_default() -> MotionGains:
        """
        The defaults before issue 15 (``PaperControllerConfig.cart_model_design()``), tuned with
        ``BalanceGains.default_design()`` and the cart model's lean: k_x = 3, k_v = 4, k_hold = 0.1,
        1 m/s², no error bound.
        """
    @staticmethod
    def robot_design() -> MotionGains:
        """
        The defaults (``MotionGains()``, ``PaperControllerConfig.robot_design()``): k_x = 1, k_v = 2,
        k_hold = 0.03, 0.3 m/s² (with the true lean, 1 m/s² asks for 0.39 rad), error bound 0.3 m; the
        load integral k_i = 0.3, k_u = 20, margin 0.05 m/s, max_push = 0.5 m/s².
        """
    @staticmethod
    def robot_design_without_integral() -> MotionGains:
        """
        ``robot_design()`` without the load integral (``integral_gain = 0``): the defaults of issue 15
        before it.
        """
    def __copy__(self) -> MotionGains:
        ...
    def __deepcopy__(self, memo: dict) -> MotionGains:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of position_gain, velocity_gain, hold_velocity_gain, max_acceleration, tracking_error_bound, integral_gain, integral_release_gain, integral_release_margin, max_push.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: MotionGains | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> MotionGains:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    @property
    def hold_velocity_gain(self) -> typing.Any:
        """
        Drift damping while balancing in place, s⁻¹.
        """
    @hold_velocity_gain.setter
    def hold_velocity_gain(self, arg0: typing.Any) -> None:
        ...
    @property
    def integral_gain(self) -> typing.Any:
        """
        k_i, s⁻³: the load integral grows at k_i·sat_b(x_ref − x); 0: no integral.
        """
    @integral_gain.setter
    def integral_gain(self, arg0: typing.Any) -> None:
        ...
    @property
    def integral_release_gain(self) -> typing.Any:
        """
        k_u, s⁻²: the load integral also falls by k_u·(|ẋ − ẋ_c| − m) per s while the robot runs faster than the commanded speed ẋ_c in the integral's direction by more than the margin m.
        """
    @integral_release_gain.setter
    def integral_release_gain(self, arg0: typing.Any) -> None:
        ...
    @property
    def integral_release_margin(self) -> typing.Any:
        """
        m, m/s: the speed excess the release ignores.
        """
    @integral_release_margin.setter
    def integral_release_margin(self, arg0: typing.Any) -> None:
        ...
    @property
    def max_acceleration(self) -> typing.Any:
        """
        m/s².
        """
    @max_acceleration.setter
    def max_acceleration(self, arg0: typing.Any) -> None:
        ...
    @property
    def max_push(self) -> typing.Any:
        """
        m/s²: the load integral's limit, |I| ≤ max_push.
        """
    @max_push.setter
    def max_push(self, arg0: typing.Any) -> None:
        ...
    @property
    def position_gain(self) -> typing.Any:
        """
        k_x, s⁻².
        """
    @position_gain.setter
    def position_gain(self, arg0: typing.Any) -> None:
        ...
    @property
    def tracking_error_bound(self) -> typing.Any:
        """
        b, m: the reference waits while the robot lags it by more than b/2 (stopped at b) and the error is clamped to ±b; inf: neither (before issue 15).
        """
    @tracking_error_bound.setter
    def tracking_error_bound(self, arg0: typing.Any) -> None:
        ...
    @property
    def velocity_gain(self) -> typing.Any:
        """
        k_v, s⁻¹.
        """
    @velocity_gain.setter
    def velocity_gain(self, arg0: typing.Any) -> None:
        ...
class MotionReference:
    """
    The motion profile's reference with a clock that waits: the profile time advances by σ·Ts per
    sample, σ = clamp(2 (1 − L/b), 0, 1) with L the robot's lag behind the reference in the
    direction of travel and b the error bound; velocity and acceleration are σ times the profile's.
    
    Parameters
    ----------
    profile : MotionProfile
    error_bound : float
        b, m, > 0 (inf: never waits).
    sample_time : float
        Ts, s.
    """
    def __init__(self, profile: MotionProfile, error_bound: typing.SupportsFloat | typing.SupportsIndex, sample_time: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def start(self, position: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Start the profile at the robot's travel (τ = 0).
        
        Parameters
        ----------
        position : float
            m.
        """
    def update(self, position: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float, float]:
        """
        The reference at this sample for the robot at ``position`` (m).
        
        Parameters
        ----------
        position : float
            m.
        
        Returns
        -------
        tuple of float
            (x_ref m, absolute; velocity m/s; acceleration m/s²).
        """
    @property
    def clock_rate(self) -> float:
        """
        σ of the last update.
        """
    @property
    def profile_time(self) -> float:
        """
        τ, s.
        """
    @property
    def waiting(self) -> bool:
        """
        Whether the last update slowed the clock.
        """
class ContactState:
    """
    Where the wheel is, as the simulator's floor contact has it: what an environment acts on.
    Read from the contact (right on a floor profile), with the plant's wheel radius.
    """
    @staticmethod
    def level(wheel_radius: typing.SupportsFloat | typing.SupportsIndex, wheel_angle: typing.SupportsFloat | typing.SupportsIndex, wheel_angle_rate: typing.SupportsFloat | typing.SupportsIndex) -> ContactState:
        """
        The level floor at wheel angle φ = θw + θ0.
        
        Parameters
        ----------
        wheel_radius : float
            R, m.
        wheel_angle : float
            φ, rad.
        wheel_angle_rate : float
            φ̇, rad/s.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def axle_position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        (2,) m, the wheel centre's (x, z).
        """
    @property
    def axle_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        (2,) m/s (zero while wedged).
        """
    @property
    def floor_point(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(2,)"]:
        """
        (2,) m, where the wheel touches the floor (wedged: on the stretch before the kink).
        """
    @property
    def reference_position(self) -> float:
        """
        x^ref of (53), m: the controller's signal 'wheel_reference_position' at its last sample (NaN when it publishes none).
        """
    @property
    def reference_velocity(self) -> float:
        """
        ẋ^ref, m/s: the controller's signal 'wheel_reference_velocity' (NaN when it publishes none).
        """
    @property
    def wedged(self) -> bool:
        """
        Whether the wheel sits in a kink.
        """
    @property
    def wheel_radius(self) -> float:
        """
        R, m (the plant's).
        """
class Environment:
    """
    What the world does to the wheel, as parameters: :func:`twowheel.simulate` runs a copy of the
    environment, so one instance serves any number of runs (also at once) and is never written.
    Subclass it and define ``wheel_force(time, q, dq, contact)`` (N, +X, called at every
    integrator stage, so it must depend only on its arguments and on state set in ``sample``);
    optionally ``sample(time, q, dq, contact)`` (once per controller sample) and ``reset()``.
    ``contact`` is a :class:`ContactState` (an override of the older ``(time, q, dq)`` form is
    called without it). A Python subclass is copied for each run (``copy.deepcopy`` of its
    attributes, or its own ``__deepcopy__``). Switch a force on or off in ``sample``, not by
    ``time`` in ``wheel_force``: the last stage of the interval before a switch at a sample instant
    lands on it, or just past it, and the force would leak into that interval (a first-order error
    in the plant step).
    """
    def __init__(self) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def reset(self) -> None:
        """
        Called before a run.
        """
    def sample(self, time: typing.SupportsFloat | typing.SupportsIndex, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "(5,)"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "(5,)"], contact: ContactState) -> None:
        """
        Called at each controller sample with the true state.
        
        Parameters
        ----------
        time : float
            s.
        q : numpy.ndarray, shape (5,)
            rad.
        dq : numpy.ndarray, shape (5,)
            rad/s.
        contact : ContactState
            The wheel as the floor contact has it (axle position and velocity, floor point, R).
        """
    def wheel_force(self, time: typing.SupportsFloat | typing.SupportsIndex, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "(5,)"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "(5,)"], contact: ContactState) -> float:
        """
        Horizontal force on the wheel centre.
        
        Parameters
        ----------
        time : float
            s.
        q : numpy.ndarray, shape (5,)
            rad.
        dq : numpy.ndarray, shape (5,)
            rad/s.
        contact : ContactState
            The wheel as the floor contact has it at this integrator stage.
        
        Returns
        -------
        float
            N, +X.
        """
class FreeFloor(Environment):
    """
    No environment force: the wheel meets only the floor (the scenario's FloorProfile, flat by default).
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
class ConstantWheelForce(Environment):
    """
    A known horizontal force on the wheel over the sample intervals that start in
    ``[start_time, end_time)``: switched in ``sample``, so ``wheel_force`` ignores its ``time`` and
    gives what the last ``sample`` switched on (no force before the first; a window holding no
    sample instant never acts).
    
    Parameters
    ----------
    force : float
        N, +X.
    start_time : float
        s.
    end_time : float, optional
        s (inf by default).
    """
    def __getstate__(self) -> tuple[float, float, float]:
        ...
    def __init__(self, force: typing.SupportsFloat | typing.SupportsIndex, start_time: typing.SupportsFloat | typing.SupportsIndex, end_time: typing.SupportsFloat | typing.SupportsIndex = ...) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def end_time(self) -> float:
        """
        s.
        """
    @property
    def force(self) -> float:
        """
        N.
        """
    @property
    def start_time(self) -> float:
        """
        s.
        """
class SpringDamperObstacle(Environment):
    """
    The spring-damper law (52) and the window the paper's obstacle has in both readings of (53),
    the base of :class:`SpringDamperContact` (the penetration measured from the wheel) and
    :class:`ReferenceSpringDamperContact` (from the controller's reference): with p (m) the
    penetration of the surface and ṗ (m/s) its rate, ``F = −(K_e p + D_e·min(1, p/1 mm)·ṗ)`` while
    ``p > 0``, clipped to push only (N, +X); the contact exists over the sample intervals that start
    in ``[start_time, end_time)``, the surface placed, unless given, when the window opens. Not
    constructed itself.
    """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def law(self, penetration: typing.SupportsFloat | typing.SupportsIndex, rate: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        (52): the force for a penetration and its rate.
        
        Parameters
        ----------
        penetration : float
            p, m (≤ 0: apart).
        rate : float
            ṗ, m/s.
        
        Returns
        -------
        float
            N, +X (≤ 0: it pushes, never pulls).
        """
    @property
    def damping(self) -> float:
        """
        D_e, N·s/m.
        """
    @property
    def end_time(self) -> float:
        """
        s.
        """
    @property
    def placed_surface(self) -> float:
        """
        The surface this instance's own sample() calls placed, m (NaN until placed; a simulation places it in its copy, never here).
        """
    @property
    def start_time(self) -> float:
        """
        s.
        """
    @property
    def stiffness(self) -> float:
        """
        K_e, N/m.
        """
    @property
    def surface(self) -> float:
        """
        Surface position as configured, m (NaN: placed at start_time).
        """
class SpringDamperContact(SpringDamperObstacle):
    """
    Spring-damper obstacle (52) acting on the wheel's actual position (errata 9), a physical wall:
    the named variant of the paper's obstacle (:class:`ReferenceSpringDamperContact` is (53) as
    printed, and the paper scenario's); the wheel rebounds off it. While the wheel's
    front (the contact state's axle x plus the plant's wheel radius) passes the surface by p > 0,
    ``F = −(K_e p + D_e ṗ)``, clipped to push only.
    
    Parameters
    ----------
    stiffness : float
        K_e, N/m (Table 5: 6000).
    damping : float
        D_e, N·s/m (Table 5: 600).
    start_time, end_time : float
        The contact exists over the sample intervals that start in ``[start_time, end_time)``, s
        (switched in ``sample``; ``wheel_force`` ignores its ``time``). Keyword-only unless the
        deprecated ``radius`` is given.
    surface : float, optional
        Surface position, m; by default where the wheel's front is at the first sample at or after
        ``start_time``.
    radius : float, optional
        Deprecated and ignored (DeprecationWarning): the contact uses the plant's wheel radius.
        The older positional form ``(stiffness, damping, radius, start_time, end_time[, surface])``
        still works.
    """
    @staticmethod
    def paper_injection(radius: typing.Any = None) -> SpringDamperContact:
        """
        The paper's force injection: Table 5's obstacle, contact from 4.5 s to 5.0 s, the surface where
        the wheel's front is at 4.5 s.
        
        Parameters
        ----------
        radius : float, optional
            Deprecated and ignored (DeprecationWarning): the plant's wheel radius is used.
        """
    def __getstate__(self) -> tuple:
        ...
    @typing.overload
    def __init__(self, stiffness: typing.SupportsFloat | typing.SupportsIndex, damping: typing.SupportsFloat | typing.SupportsIndex, radius: typing.SupportsFloat | typing.SupportsIndex, start_time: typing.SupportsFloat | typing.SupportsIndex, end_time: typing.SupportsFloat | typing.SupportsIndex, surface: typing.SupportsFloat | typing.SupportsIndex = ...) -> None:
        ...
    @typing.overload
    def __init__(self, stiffness: typing.SupportsFloat | typing.SupportsIndex, damping: typing.SupportsFloat | typing.SupportsIndex, *, start_time: typing.SupportsFloat | typing.SupportsIndex, end_time: typing.SupportsFloat | typing.SupportsIndex, surface: typing.SupportsFloat | typing.SupportsIndex = ...) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
class ReferenceSpringDamperContact(SpringDamperObstacle):
    """
    The paper's obstacle as (52)-(53) print it: ``Δx = x_env − x^ref`` is measured from the
    controller's position reference x^ref (``contact.reference_position``: the controller's signal
    ``wheel_reference_position``, m, and ``wheel_reference_velocity``, m/s), not from the wheel. With
    ``p = x^ref + R − surface`` and ``ṗ = ẋ^ref``, ``F = −(K_e p + D_e·min(1, p/1 mm)·ṗ)`` while
    ``p > 0``, clipped to push only (N, +X): SpringDamperContact's law, only Δx's origin differs. The
    reference that keeps moving into the object keeps the force on through the window; the
    compliance, moving the reference back, yields to it. The force is decided in ``sample`` from the
    reference published at that sample and held over the interval. The paper scenario's environment
    (:func:`twowheel.paper_scenario`).
    
    Parameters
    ----------
    stiffness : float
        K_e, N/m (Table 5: 6000).
    damping : float
        D_e, N·s/m (Table 5: 600).
    start_time, end_time : float
        The contact exists over the sample intervals that start in ``[start_time, end_time)``, s.
    surface : float, optional
        Surface position, m; by default where the reference's front (x^ref + R) is at the first
        sample at or after ``start_time``.
    
    Raises
    ------
    ValueError
        From the run, at the first sample in the window whose reference is not finite: the
        controller publishes no ``wheel_reference_position`` / ``wheel_reference_velocity``.
    """
    @staticmethod
    def paper_injection() -> ReferenceSpringDamperContact:
        """
        The paper's force injection (§6A): Table 5's obstacle, contact from 4.5 s to 5.0 s, the surface
        where the reference's front is at 4.5 s.
        """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, stiffness: typing.SupportsFloat | typing.SupportsIndex, damping: typing.SupportsFloat | typing.SupportsIndex, *, start_time: typing.SupportsFloat | typing.SupportsIndex, end_time: typing.SupportsFloat | typing.SupportsIndex, surface: typing.SupportsFloat | typing.SupportsIndex = ...) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def force(self, reference_position: typing.SupportsFloat | typing.SupportsIndex, reference_velocity: typing.SupportsFloat | typing.SupportsIndex, wheel_radius: typing.SupportsFloat | typing.SupportsIndex, surface: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        F of (52)-(53): the closed form ``sample`` evaluates.
        
        Parameters
        ----------
        reference_position : float
            x^ref, m.
        reference_velocity : float
            ẋ^ref, m/s.
        wheel_radius : float
            R, m.
        surface : float
            x_s, m.
        
        Returns
        -------
        float
            N, +X (≤ 0: it pushes, never pulls).
        """
class Measurement:
    """
    What a controller sees at a sample: ``time`` (s), ``q`` (5,) rad and ``dq`` (5,) rad/s from the
    robot's sensors (with the scenario's noise), never the plant's true state.
    """
    def __init__(self, time: typing.SupportsFloat | typing.SupportsIndex, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    @property
    def dq(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (5,) rad/s, a read-only array.
        """
    @property
    def q(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (5,) rad, a read-only array.
        """
    @property
    def time(self) -> float:
        """
        s.
        """
class PaperControllerConfig:
    """
    Everything the paper's controller is configured by; defaults are Tables 5-7 where the paper
    gives a value and the documented choices elsewhere (docs/controller.md).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('sample_time', 'model', 'balance', 'wheel', 'compliance', 'arm', 'motion', 'motion_gains', 'dob_gain', 'rtob_gain', 'nominal_inertias', 'nominal_torque_constants', 'current_limits', 'disturbance_compensation', 'rtob_friction', 'rtob_interactive_torque', 'pendulum_interaction', 'arm_cog_control', 'pseudo_differentiation', 'differentiator_cutoff', 'wheel_reaction_lean', 'obstacle_reference')
    _required: typing.ClassVar[tuple] = tuple()
    @staticmethod
    def cart_model_design() -> PaperControllerConfig:
        """
        The defaults before issue 15, everything designed on the cart model (13), which does not hold
        for this robot (docs/errata.md): ``BalanceGains.default_design()`` (Kpd = 108.6, Kvd = 12.2), raw
        backward differences, the cart model's lean, ``MotionGains.cart_model_default()`` (no waiting).
        """
    @staticmethod
    def paper_printed() -> PaperControllerConfig:
        """
        ``cart_model_design()`` with Table 7's printed balance gains (``BalanceGains.paper_printed()``,
        Kpd = 10.5, Kvd = 27.2), which cannot balance the corrected model: the paper's values by name.
        """
    @staticmethod
    def robot_design() -> PaperControllerConfig:
        """
        The controller designed on the corrected model for a real robot (issue 15, docs/controller.md),
        the defaults since issue 15: ``BalanceGains.robot_default()``, pseudo-differentiation at
        100 rad/s, the lean with the wheel's reaction and ``MotionGains.robot_design()`` (the waiting
        reference, the load integral). Set ``model`` to the plant's.
        """
    @staticmethod
    def robot_design_without_integral() -> PaperControllerConfig:
        """
        ``robot_design()`` with ``MotionGains.robot_design_without_integral()``: the default of issue 15
        before the motion loop's load integral.
        """
    def __copy__(self) -> PaperControllerConfig:
        ...
    def __deepcopy__(self, memo: dict) -> PaperControllerConfig:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of sample_time, model, balance, wheel, compliance, arm, motion, motion_gains, dob_gain, rtob_gain, nominal_inertias, nominal_torque_constants, current_limits, disturbance_compensation, rtob_friction, rtob_interactive_torque, pendulum_interaction, arm_cog_control, pseudo_differentiation, differentiator_cutoff, wheel_reaction_lean, obstacle_reference.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: PaperControllerConfig | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> PaperControllerConfig:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first invalid field.
        """
    @property
    def arm(self) -> typing.Any:
        """
        ArmCogGains.
        """
    @arm.setter
    def arm(self, arg0: typing.Any) -> None:
        ...
    @property
    def arm_cog_control(self) -> typing.Any:
        """
        The arm's COG task (False: hold the joints).
        """
    @arm_cog_control.setter
    def arm_cog_control(self, arg0: typing.Any) -> None:
        ...
    @property
    def balance(self) -> typing.Any:
        """
        BalanceGains.
        """
    @balance.setter
    def balance(self, arg0: typing.Any) -> None:
        ...
    @property
    def compliance(self) -> typing.Any:
        """
        ComplianceParams.
        """
    @compliance.setter
    def compliance(self, arg0: typing.Any) -> None:
        ...
    @property
    def current_limits(self) -> typing.Any:
        """
        A per motor.
        """
    @current_limits.setter
    def current_limits(self, arg0: typing.Any) -> None:
        ...
    @property
    def differentiator_cutoff(self) -> typing.Any:
        """
        g of those pseudo-differentiators, rad/s, below π/Ts.
        """
    @differentiator_cutoff.setter
    def differentiator_cutoff(self, arg0: typing.Any) -> None:
        ...
    @property
    def disturbance_compensation(self) -> typing.Any:
        """
        Feed the DOB estimates back.
        """
    @disturbance_compensation.setter
    def disturbance_compensation(self, arg0: typing.Any) -> None:
        ...
    @property
    def dob_gain(self) -> typing.Any:
        """
        g_ob, rad/s.
        """
    @dob_gain.setter
    def dob_gain(self, arg0: typing.Any) -> None:
        ...
    @property
    def model(self) -> typing.Any:
        """
        The controller's nominal RobotParams.
        """
    @model.setter
    def model(self, arg0: typing.Any) -> None:
        ...
    @property
    def motion(self) -> typing.Any:
        """
        MotionProfile.
        """
    @motion.setter
    def motion(self, arg0: typing.Any) -> None:
        ...
    @property
    def motion_gains(self) -> typing.Any:
        """
        MotionGains.
        """
    @motion_gains.setter
    def motion_gains(self, arg0: typing.Any) -> None:
        ...
    @property
    def nominal_inertias(self) -> typing.Any:
        """
        Mn per motor (wheel, arm 1-3), kg·m²; 0: automatic.
        """
    @nominal_inertias.setter
    def nominal_inertias(self, arg0: typing.Any) -> None:
        ...
    @property
    def nominal_torque_constants(self) -> typing.Any:
        """
        Ktn per motor, N·m/A.
        """
    @nominal_torque_constants.setter
    def nominal_torque_constants(self, arg0: typing.Any) -> None:
        ...
    @property
    def obstacle_reference(self) -> typing.Any:
        """
        What the controller publishes as (53)'s x^ref (signals wheel_reference_position, wheel_reference_velocity): 'acceleration' (ẍ^ref of (25) integrated twice, the default), 'motion' (the motion profile's reference) or 'compliance' (x_cmd − x_e).
        """
    @obstacle_reference.setter
    def obstacle_reference(self, arg0: typing.Any) -> None:
        ...
    @property
    def pendulum_interaction(self) -> typing.Any:
        """
        The θ̈_d term of (15).
        """
    @pendulum_interaction.setter
    def pendulum_interaction(self, arg0: typing.Any) -> None:
        ...
    @property
    def pseudo_differentiation(self) -> typing.Any:
        """
        Derivatives of measured signals (joint accelerations, θ̇_d and θ̈_d of (15)) through pseudo-differentiators s·g/(s + g); False: raw backward differences (before issue 15).
        """
    @pseudo_differentiation.setter
    def pseudo_differentiation(self, arg0: typing.Any) -> None:
        ...
    @property
    def rtob_friction(self) -> typing.Any:
        """
        The identified wheel friction the RTOB removes.
        """
    @rtob_friction.setter
    def rtob_friction(self, arg0: typing.Any) -> None:
        ...
    @property
    def rtob_gain(self) -> typing.Any:
        """
        g_reac, rad/s.
        """
    @rtob_gain.setter
    def rtob_gain(self, arg0: typing.Any) -> None:
        ...
    @property
    def rtob_interactive_torque(self) -> typing.Any:
        """
        Remove τ_int (from the model) in the RTOB.
        """
    @rtob_interactive_torque.setter
    def rtob_interactive_torque(self, arg0: typing.Any) -> None:
        ...
    @property
    def sample_time(self) -> typing.Any:
        """
        Ts, s.
        """
    @sample_time.setter
    def sample_time(self, arg0: typing.Any) -> None:
        ...
    @property
    def wheel(self) -> typing.Any:
        """
        WheelGains.
        """
    @wheel.setter
    def wheel(self, arg0: typing.Any) -> None:
        ...
    @property
    def wheel_reaction_lean(self) -> typing.Any:
        """
        The lean for an acceleration with the wheel motor's reaction on the body (M10·a/R = g·Σm·x_COG); False: the cart model's atan(a·z/(g·l0)) (before issue 15).
        """
    @wheel_reaction_lean.setter
    def wheel_reaction_lean(self, arg0: typing.Any) -> None:
        ...
class Controller:
    """
    A sampled controller the simulator runs. Subclass it in Python and define
    ``sample_time()`` (s), ``reset(measurement)`` and ``update(measurement)`` returning the four
    motor currents (A: wheel, arm 1-3). Each call into Python costs a GIL round trip per sample.
    """
    def __init__(self) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def reset(self, measurement: Measurement) -> None:
        """
        Called once with the first measurement.
        
        Parameters
        ----------
        measurement : Measurement
        """
    def sample_time(self) -> float:
        """
        Ts, s.
        """
    def signal_names(self) -> list[str]:
        """
        The names of the signals the controller logs (none unless overridden), read once per run
        before ``reset``: they label the result's outputs after the plant's, so each must be a
        non-empty str, unique, and none of the result's own labels.
        
        Returns
        -------
        list of str
        """
    def signals(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(m,)"]:
        """
        The values of the signals after the last ``update``, one per name of ``signal_names()`` (NaN
        for a value not written). A Python subclass that declares signal names overrides this; the
        simulator calls it once per sample after ``update``, a second GIL round trip.
        
        Returns
        -------
        numpy.ndarray, shape (len(signal_names()),)
        """
    def update(self, measurement: Measurement) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(4,)"]:
        """
        One sample.
        
        Parameters
        ----------
        measurement : Measurement
        
        Returns
        -------
        numpy.ndarray, shape (4,)
            Current references, A.
        """
class PaperController(Controller):
    """
    The paper's controller (Fig. 5-6): balance (15), compliant wheel PD (25) with the RTOB,
    the arm COG task (32)-(36) with the workspace observer, the motion loop, DOB acceleration
    control of every motor.
    
    Parameters
    ----------
    config : PaperControllerConfig, optional
    """
    def __copy__(self) -> typing.Any:
        ...
    def __deepcopy__(self, memo: dict) -> typing.Any:
        ...
    def __init__(self, config: PaperControllerConfig | None = None) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def config(self) -> typing.Any:
        """
        A read-only copy of the configuration (writes raise AttributeError).
        """
    @property
    def nominal_inertias(self) -> tuple[float, float, float, float]:
        """
        Mn per motor in use after reset, kg·m².
        """
class PlantParams:
    """
    The plant: the robot's rigid-body parameters and one ActuatorParams per motor (wheel, arm 1-3).
    ``PlantParams.paper()`` is the default of the paper scenario (docs/controller.md).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('robot', 'actuators')
    _required: typing.ClassVar[tuple] = tuple()
    @staticmethod
    def paper() -> PlantParams:
        """
        The paper scenario's plant.
        """
    def __copy__(self) -> PlantParams:
        ...
    def __deepcopy__(self, memo: dict) -> PlantParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of robot, actuators.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: PlantParams | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> PlantParams:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    @property
    def actuators(self) -> typing.Any:
        """
        Tuple of 4 ActuatorParams (wheel, arm 1-3), views of the plant's; assign a whole sequence to replace them.
        """
    @actuators.setter
    def actuators(self, arg0: typing.Any) -> None:
        ...
    @property
    def robot(self) -> typing.Any:
        """
        RobotParams.
        """
    @robot.setter
    def robot(self, arg0: typing.Any) -> None:
        ...
class SensorNoise:
    """
    Gaussian sensor noise per coordinate, from its own seeded generator (the same sequence on every
    machine).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('angle_std', 'rate_std', 'seed')
    _required: typing.ClassVar[tuple] = tuple()
    @staticmethod
    def realistic(seed: typing.SupportsInt | typing.SupportsIndex = 0) -> SensorNoise:
        """
        The noise of the ``realistic`` sensors: on the body (index 1) a BMI088-class MEMS gyro's
        0.014 °/s/√Hz over the 500 Hz band of a 1 kHz sample (rate_std 5.5e-3 rad/s) and 1e-3 rad on
        the IMU's fused inclination; none on the encoders, whose error is their quantization.
        
        Parameters
        ----------
        seed : int
            Seed of the generator.
        """
    def __copy__(self) -> SensorNoise:
        ...
    def __deepcopy__(self, memo: dict) -> SensorNoise:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of angle_std, rate_std, seed.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: SensorNoise | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> SensorNoise:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    @property
    def angle_std(self) -> typing.Any:
        """
        (5,) rad.
        """
    @angle_std.setter
    def angle_std(self, arg0: typing.Any) -> None:
        ...
    @property
    def rate_std(self) -> typing.Any:
        """
        (5,) rad/s.
        """
    @rate_std.setter
    def rate_std(self, arg0: typing.Any) -> None:
        ...
    @property
    def seed(self) -> typing.Any:
        """
        Seed of the generator.
        """
    @seed.setter
    def seed(self, arg0: typing.Any) -> None:
        ...
class SensorModel:
    """
    What the sensors are besides their noise, per coordinate of q = (θw, θ0, θ1, θ2, θ3); the
    default is ideal (the paper reproduction). Applied in this order: the angle plus ``angle_bias``
    and the noise, quantized to ``encoder_counts`` per revolution (the nearest count); the rate
    plus ``rate_bias`` and the noise or, with ``rates_from_counts``, the pseudo-derivative of the
    quantized angle; everything ``delay`` old; then the SensorFaults. ``SensorModel.realistic()``
    is a real robot's (docs/controller.md, "Sensors").
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('encoder_counts', 'rates_from_counts', 'rate_cutoff', 'angle_bias', 'rate_bias', 'delay')
    _required: typing.ClassVar[tuple] = tuple()
    @staticmethod
    def realistic() -> SensorModel:
        """
        17-bit encoders (131072 counts/rev) on the four motors with rates from their counts
        (300 rad/s pseudo-differentiator); a gyro bias of 0.05 °/s and an inclination bias of 1e-3 rad
        on the body; no delay. Its noise: ``SensorNoise.realistic()``.
        """
    def __copy__(self) -> SensorModel:
        ...
    def __deepcopy__(self, memo: dict) -> SensorModel:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of encoder_counts, rates_from_counts, rate_cutoff, angle_bias, rate_bias, delay.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: SensorModel | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> SensorModel:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    def validate(self, sample_time: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Raise ValueError naming the first invalid field and its value.
        
        Parameters
        ----------
        sample_time : float
            The controller's Ts, s.
        """
    @property
    def angle_bias(self) -> typing.Any:
        """
        (5,) rad, constant offsets (index 1: the IMU's inclination).
        """
    @angle_bias.setter
    def angle_bias(self, arg0: typing.Any) -> None:
        ...
    @property
    def delay(self) -> typing.Any:
        """
        s: 0 or a whole number of the controller's samples.
        """
    @delay.setter
    def delay(self, arg0: typing.Any) -> None:
        ...
    @property
    def encoder_counts(self) -> typing.Any:
        """
        (5,) counts per revolution, whole numbers > 0, or inf (not quantized).
        """
    @encoder_counts.setter
    def encoder_counts(self, arg0: typing.Any) -> None:
        ...
    @property
    def rate_bias(self) -> typing.Any:
        """
        (5,) rad/s, constant offsets (index 1: the gyro's).
        """
    @rate_bias.setter
    def rate_bias(self, arg0: typing.Any) -> None:
        ...
    @property
    def rate_cutoff(self) -> typing.Any:
        """
        g of that pseudo-differentiator, rad/s, below π/Ts.
        """
    @rate_cutoff.setter
    def rate_cutoff(self, arg0: typing.Any) -> None:
        ...
    @property
    def rates_from_counts(self) -> typing.Any:
        """
        The quantized coordinates' rates from their counts through a pseudo-differentiator.
        """
    @rates_from_counts.setter
    def rates_from_counts(self, arg0: typing.Any) -> None:
        ...
class SensorFault:
    """
    A sensor fault on one coordinate, its angle and its rate, during ``[start_time, end_time)``:
    ``mode="freeze"`` holds the last good measurement (taken while no fault was active on that
    coordinate), ``mode="nan"`` feeds NaN to the controller. The paper's controller rejects a NaN
    measurement and the run ends with a SimulationError naming the step, the time, the signal and
    the fault.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('coordinate', 'start_time', 'end_time', 'mode')
    _required: typing.ClassVar[tuple] = tuple()
    def __copy__(self) -> SensorFault:
        ...
    def __deepcopy__(self, memo: dict) -> SensorFault:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of coordinate, start_time, end_time, mode.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: SensorFault | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> SensorFault:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first invalid field.
        """
    @property
    def coordinate(self) -> typing.Any:
        """
        Index into q, 0..4 (1: the body's inclination sensor and gyro).
        """
    @coordinate.setter
    def coordinate(self, arg0: typing.Any) -> None:
        ...
    @property
    def end_time(self) -> typing.Any:
        """
        s (inf: until the end of the run).
        """
    @end_time.setter
    def end_time(self, arg0: typing.Any) -> None:
        ...
    @property
    def mode(self) -> typing.Any:
        """
        'freeze' or 'nan'.
        """
    @mode.setter
    def mode(self, arg0: typing.Any) -> None:
        ...
    @property
    def start_time(self) -> typing.Any:
        """
        s.
        """
    @start_time.setter
    def start_time(self, arg0: typing.Any) -> None:
        ...
class SimulationOptions:
    """
    Duration, largest RK4 plant step (each sample interval takes ceil(Ts / plant_step) equal steps),
    fall limit, initial state, sensor noise and sensor faults of a run.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('duration', 'plant_step', 'fall_angle', 'initial_q', 'initial_dq', 'noise', 'sensor_faults', 'contact', 'sensors')
    _required: typing.ClassVar[tuple] = tuple()
    def __copy__(self) -> SimulationOptions:
        ...
    def __deepcopy__(self, memo: dict) -> SimulationOptions:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of duration, plant_step, fall_angle, initial_q, initial_dq, noise, sensor_faults, contact, sensors.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: SimulationOptions | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> SimulationOptions:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    def validate(self, sample_time: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Raise ValueError naming the first invalid option.
        
        Parameters
        ----------
        sample_time : float
            The controller's sample time, s (at most 1e6 plant steps).
        """
    @property
    def contact(self) -> typing.Any:
        """
        ContactParams: rigid rolling (default) or the compliant contact.
        """
    @contact.setter
    def contact(self, arg0: typing.Any) -> None:
        ...
    @property
    def duration(self) -> typing.Any:
        """
        s.
        """
    @duration.setter
    def duration(self, arg0: typing.Any) -> None:
        ...
    @property
    def fall_angle(self) -> typing.Any:
        """
        |θ0| beyond this ends the run, rad.
        """
    @fall_angle.setter
    def fall_angle(self, arg0: typing.Any) -> None:
        ...
    @property
    def initial_dq(self) -> typing.Any:
        """
        (5,) rad/s.
        """
    @initial_dq.setter
    def initial_dq(self, arg0: typing.Any) -> None:
        ...
    @property
    def initial_q(self) -> typing.Any:
        """
        (5,) rad.
        """
    @initial_q.setter
    def initial_q(self, arg0: typing.Any) -> None:
        ...
    @property
    def noise(self) -> typing.Any:
        """
        SensorNoise.
        """
    @noise.setter
    def noise(self, arg0: typing.Any) -> None:
        ...
    @property
    def plant_step(self) -> typing.Any:
        """
        The largest RK4 step, s: each sample interval Ts takes ceil(Ts / plant_step) equal steps (1e-3: one step per 1 ms sample).
        """
    @plant_step.setter
    def plant_step(self, arg0: typing.Any) -> None:
        ...
    @property
    def sensor_faults(self) -> typing.Any:
        """
        Tuple of SensorFault, read-only copies; assign a whole sequence to change them.
        """
    @sensor_faults.setter
    def sensor_faults(self, arg0: typing.Any) -> None:
        ...
    @property
    def sensors(self) -> typing.Any:
        """
        SensorModel: quantization, biases, rates from counts, delay.
        """
    @sensors.setter
    def sensors(self, arg0: typing.Any) -> None:
        ...
class SimulationLog:
    """
    The raw log of a run, sampled at the controller's instants, in python-control's orientation:
    one row per channel. Every array property is a view of the log's memory (no copy; it keeps the
    log alive). :func:`twowheel.simulate` wraps it in a SimulationResult.
    """
    input_labels: typing.ClassVar[list] = ['current_wheel', 'current_arm_1', 'current_arm_2', 'current_arm_3']
    state_labels: typing.ClassVar[list] = ['theta_w', 'theta_0', 'theta_1', 'theta_2', 'theta_3', 'dtheta_w', 'dtheta_0', 'dtheta_1', 'dtheta_2', 'dtheta_3']
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    @property
    def fall_time(self) -> float:
        """
        s, NaN if it did not fall.
        """
    @property
    def fell(self) -> bool:
        """
        Whether |θ0| passed the fall angle.
        """
    @property
    def hops(self) -> list:
        """
        list of dict: the compliant contact's flights of the wheel (start_time s, air_time s, landing_impulse N·s), in order.
        """
    @property
    def impact_count(self) -> int:
        """
        Kinks crossed.
        """
    @property
    def impact_energy_loss(self) -> float:
        """
        J, kinetic energy removed by the impacts.
        """
    @property
    def inputs(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (4, n) the current references, A, labelled by input_labels.
        """
    @property
    def left_floor(self) -> bool:
        """
        Whether the wheel left the floor: rigid rolling, the floor's normal force went negative; compliant contact, longer in the air than contact.air_time_limit (the run ends there).
        """
    @property
    def left_floor_time(self) -> float:
        """
        s, NaN if it did not.
        """
    @property
    def output_labels(self) -> list[str]:
        """
        list of str, one per row of outputs.
        """
    @property
    def outputs(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (m, n) the plant's outputs then the controller's signals, labelled by output_labels.
        """
    @property
    def plant_step(self) -> float:
        """
        s, the RK4 step taken.
        """
    @property
    def sample_time(self) -> float:
        """
        s.
        """
    @property
    def signal_names(self) -> list[str]:
        """
        list of str, the controller's signals (the last rows of outputs).
        """
    @property
    def states(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (10, n) the true q (rad) then dq (rad/s), labelled by state_labels.
        """
    @property
    def time(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (n,) s.
        """
class CancelToken:
    """
    Stops the runs it is given, from any thread: ``token.cancel()`` ends each within about a
    millisecond of plant steps, raising :class:`RunCancelled` in the thread that runs it.
    
    Give it to ``twowheel.simulate(scenario, cancel=token)``; ``twowheel.run_sweep`` makes its own to
    stop its running runs on Ctrl-C. Copies share the flag. It cannot be pickled: a run in another
    process cannot see it.
    """
    def __getstate__(self) -> typing.Any:
        ...
    def __init__(self) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def cancel(self) -> None:
        """
        Ask every run holding this token to stop.
        """
    @property
    def cancelled(self) -> bool:
        """
        bool, whether cancel() was called.
        """
class LqrControllerConfig:
    """
    Everything LqrController is configured by (docs/controller.md, "The LQR baseline"). The gain
    rows are zero by default: ``twowheel.lqr_design(...)`` returns a designed configuration.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('sample_time', 'wheel_radius', 'equilibrium_q', 'equilibrium_torques', 'gain_wheel', 'gain_arm_1', 'gain_arm_2', 'gain_arm_3', 'motion', 'tracking_error_bound', 'nominal_torque_constants', 'current_limits', 'wheel_friction')
    _required: typing.ClassVar[tuple] = tuple()
    def __copy__(self) -> LqrControllerConfig:
        ...
    def __deepcopy__(self, memo: dict) -> LqrControllerConfig:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments: any of sample_time, wheel_radius, equilibrium_q, equilibrium_torques, gain_wheel, gain_arm_1, gain_arm_2, gain_arm_3, motion, tracking_error_bound, nominal_torque_constants, current_limits, wheel_friction.
        """
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def _invalid_field(self, check: collections.abc.Callable, base: LqrControllerConfig | None = None) -> typing.Any:
        """
        The dotted name of the first field that makes ``check(obj)`` raise ValueError, the fields taken one at a time in order over the defaults (or over ``base``, which must pass; None if none does): the key an error is reported under, e.g. ``'balance.kpd'``.
        """
    def replace(self, **kwargs) -> LqrControllerConfig:
        """
        A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first invalid field.
        """
    @property
    def current_limits(self) -> typing.Any:
        """
        A per motor.
        """
    @current_limits.setter
    def current_limits(self, arg0: typing.Any) -> None:
        ...
    @property
    def equilibrium_q(self) -> typing.Any:
        """
        (5,) rad, the equilibrium the gain was designed about; its θw is not used.
        """
    @equilibrium_q.setter
    def equilibrium_q(self, arg0: typing.Any) -> None:
        ...
    @property
    def equilibrium_torques(self) -> typing.Any:
        """
        u_eq, (4,) N·m (wheel, arm 1-3).
        """
    @equilibrium_torques.setter
    def equilibrium_torques(self, arg0: typing.Any) -> None:
        ...
    @property
    def gain_arm_1(self) -> typing.Any:
        """
        Arm motor 1's row of K, (10,).
        """
    @gain_arm_1.setter
    def gain_arm_1(self, arg0: typing.Any) -> None:
        ...
    @property
    def gain_arm_2(self) -> typing.Any:
        """
        Arm motor 2's row of K, (10,).
        """
    @gain_arm_2.setter
    def gain_arm_2(self, arg0: typing.Any) -> None:
        ...
    @property
    def gain_arm_3(self) -> typing.Any:
        """
        Arm motor 3's row of K, (10,).
        """
    @gain_arm_3.setter
    def gain_arm_3(self, arg0: typing.Any) -> None:
        ...
    @property
    def gain_wheel(self) -> typing.Any:
        """
        The wheel motor's row of K, (10,), N·m/rad and N·m·s/rad.
        """
    @gain_wheel.setter
    def gain_wheel(self, arg0: typing.Any) -> None:
        ...
    @property
    def motion(self) -> typing.Any:
        """
        MotionProfile: the travel the wheel follows.
        """
    @motion.setter
    def motion(self, arg0: typing.Any) -> None:
        ...
    @property
    def nominal_torque_constants(self) -> typing.Any:
        """
        Ktn per motor, N·m/A.
        """
    @nominal_torque_constants.setter
    def nominal_torque_constants(self, arg0: typing.Any) -> None:
        ...
    @property
    def sample_time(self) -> typing.Any:
        """
        Ts, s.
        """
    @sample_time.setter
    def sample_time(self, arg0: typing.Any) -> None:
        ...
    @property
    def tracking_error_bound(self) -> typing.Any:
        """
        b, m: the reference waits beyond a lag of b and the travel error is clamped to ±b.
        """
    @tracking_error_bound.setter
    def tracking_error_bound(self, arg0: typing.Any) -> None:
        ...
    @property
    def wheel_friction(self) -> typing.Any:
        """
        The identified wheel friction, compensated at the reference's rate (zero: none).
        """
    @wheel_friction.setter
    def wheel_friction(self, arg0: typing.Any) -> None:
        ...
    @property
    def wheel_radius(self) -> typing.Any:
        """
        R of the controller's model, m.
        """
    @wheel_radius.setter
    def wheel_radius(self, arg0: typing.Any) -> None:
        ...
class LqrController(Controller):
    """
    State feedback u = u_eq + F̂(θ̇w_ref) − K (x − x_ref(t)) about an equilibrium, following the motion
    profile, the currents u / Ktn clipped at the limits (docs/controller.md, "The LQR baseline").
    Design it with ``twowheel.lqr_design``.
    
    Parameters
    ----------
    config : LqrControllerConfig, optional
    """
    def __copy__(self) -> typing.Any:
        ...
    def __deepcopy__(self, memo: dict) -> typing.Any:
        ...
    def __getstate__(self) -> tuple[typing.Any]:
        ...
    def __init__(self, config: LqrControllerConfig | None = None) -> None:
        ...
    def __reduce_ex__(self, protocol: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def config(self) -> typing.Any:
        """
        A read-only copy of the configuration (writes raise AttributeError).
        """
    @property
    def gain(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(m, n)"]:
        """
        K, (4, 10): the gain rows stacked (wheel, arm 1-3), a copy.
        """
def _simulate(plant: PlantParams, controller: Controller, environment: Environment, options: SimulationOptions, floor: FloorProfile = ..., progress: typing.Any = None, cancel: CancelToken | None = None) -> SimulationLog:
    """
    Run a controller against the plant (the GIL is released; Python overrides take it back).
    
    The run copies the plant, the options, the floor, the environment and a PaperController before
    it releases the GIL; a Python controller or environment is called in place (``twowheel.simulate``
    gives each run a copy of it).
    
    Parameters
    ----------
    plant : PlantParams
    controller : Controller
    environment : Environment
    options : SimulationOptions
    floor : FloorProfile, optional
        The floor the wheel rolls on (flat by default).
    progress : callable, optional
        Called as ``progress(samples_done, samples_total)`` every 1000 samples and at the end.
    cancel : CancelToken, optional
        Setting it stops the run with RunCancelled. In the main thread, SIGINT (Ctrl-C) stops it
        too, with KeyboardInterrupt, whether or not a token is given.
    
    Returns
    -------
    SimulationLog
    """
def euler_step(f: collections.abc.Callable, t: typing.SupportsFloat | typing.SupportsIndex, x: numpy.typing.ArrayLike, dt: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(m,)"]:
    """
    One explicit Euler step of ``dx/dt = f(t, x)`` from ``(t, x)`` over ``dt``.
    
    Parameters
    ----------
    f : callable
        ``f(t, x) -> dx`` as in :func:`integrate`.
    t : float
        s.
    x : array_like, shape (n,)
    dt : float
        s, finite and > 0.
    
    Returns
    -------
    numpy.ndarray, shape (n,)
    """
def free_plane_terms(model: RobotModel, s: numpy.typing.ArrayLike, ds: numpy.typing.ArrayLike) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "(7, 7)"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "(7,)"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "(7,)"]]:
    """
    The free-plane robot's (M, bias, gravity) at s = (x, z, θw, θ0, θ1, θ2, θ3).
    
    Parameters
    ----------
    model : RobotModel
    s : array_like, shape (7,)
        m, m, rad × 5.
    ds : array_like, shape (7,)
        m/s, m/s, rad/s × 5.
    
    Returns
    -------
    tuple
        M (7, 7) kg / kg·m², bias (7,) and gravity (7,) N / N·m.
    """
def integrate(f: collections.abc.Callable, x0: numpy.typing.ArrayLike, dt: typing.SupportsFloat | typing.SupportsIndex, n_steps: typing.SupportsInt | typing.SupportsIndex, *, t0: typing.SupportsFloat | typing.SupportsIndex = 0.0, method: str = 'rk4') -> tuple:
    """
    Integrate ``dx/dt = f(t, x)`` with a fixed step.
    
    Parameters
    ----------
    f : callable
        ``f(t, x) -> dx``: ``t`` float, s; ``x`` ndarray (n,); returns an array-like (n,).
        Exceptions raised by ``f`` propagate unchanged.
    x0 : array_like, shape (n,)
        Initial state.
    dt : float
        Step, s; finite and > 0.
    n_steps : int
        Number of steps, >= 0.
    t0 : float, optional
        Initial time, s.
    method : {"rk4", "euler"}, optional
        Classical fourth-order Runge-Kutta (default) or explicit Euler.
    
    Returns
    -------
    time : numpy.ndarray, shape (n_steps + 1,)
        ``t0 + k dt``, s.
    states : numpy.ndarray, shape (n_steps + 1, n)
        One row per sample, the first is ``x0``.
    
    Raises
    ------
    ValueError
        Bad arguments, or ``f`` returning the wrong number of values.
    SimulationError
        The state became NaN or infinite (the message names the step and time).
    """
def quantize_angle(angle: typing.SupportsFloat | typing.SupportsIndex, counts: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    The angle an encoder of ``counts`` per revolution reports: the nearest multiple of 2π/counts.
    
    Parameters
    ----------
    angle : float
        rad.
    counts : float
        Counts per revolution (inf: the angle itself).
    
    Returns
    -------
    float
        rad.
    """
def reduced_pendulum_model(params: RobotParams, qd: numpy.typing.ArrayLike, dqd: numpy.typing.ArrayLike, length: typing.SupportsFloat | typing.SupportsIndex, arm_mass: typing.SupportsFloat | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "(3, 3)"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "(3,)"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "(3,)"]]:
    """
    The reduced model (10) with Table 3, (11), (12) corrected.
    
    Parameters
    ----------
    params : RobotParams
    qd : array_like, shape (3,)
        (x m, θ0 rad, θ_d rad).
    dqd : array_like, shape (3,)
        m/s, rad/s, rad/s.
    length : float
        l_d, m.
    arm_mass : float
        M1, kg.
    
    Returns
    -------
    tuple
        ``(M_d (3, 3), h_d (3,), g_d (3,))``.
    """
def rk4_step(f: collections.abc.Callable, t: typing.SupportsFloat | typing.SupportsIndex, x: numpy.typing.ArrayLike, dt: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(m,)"]:
    """
    One classical RK4 step of ``dx/dt = f(t, x)`` from ``(t, x)`` over ``dt``.
    
    Parameters
    ----------
    f : callable
        ``f(t, x) -> dx`` as in :func:`integrate`.
    t : float
        s.
    x : array_like, shape (n,)
    dt : float
        s, finite and > 0.
    
    Returns
    -------
    numpy.ndarray, shape (n,)
    """
def rolling_constraint_jacobian(wheel_radius: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(7, 5)"]:
    """
    Jc = ∂s/∂q (7, 5) of rolling on the level floor: x = R (θw + θ0), z = R.
    
    Parameters
    ----------
    wheel_radius : float
        R, m.
    """
def virtual_pendulum(model: RobotModel, q: numpy.typing.ArrayLike) -> dict:
    """
    The virtual second pendulum (corrected (8)-(9)).
    
    Parameters
    ----------
    model : RobotModel
    q : array_like, shape (5,)
        rad.
    
    Returns
    -------
    dict
        ``arm_mass`` M1 (kg), ``length`` l_d (m), ``angle`` θ_d absolute (rad),
        ``relative_angle`` θ_d − θ0 (rad), ``arm_cog`` relative to the axle ((2,), m).
    """
def weighted_pseudo_inverse(jacobian: numpy.typing.ArrayLike, weights: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "(3, 2)"]:
    """
    ``J⁺ = W⁻¹ Jᵀ (J W⁻¹ Jᵀ)⁻¹`` (the paper's (33), corrected).
    
    Parameters
    ----------
    jacobian : array_like, shape (2, 3)
    weights : array_like, shape (3,)
        The diagonal of W, > 0.
    
    Returns
    -------
    numpy.ndarray, shape (3, 2)
    
    Raises
    ------
    ValueError
        If ``jacobian`` or ``weights`` is not finite, a weight is not > 0, or ``jacobian`` has
        rank < 2.
    """
__version__: str = '0.1.0'
