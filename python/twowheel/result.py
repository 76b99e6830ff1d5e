"""The result of a run, in python-control's ``TimeResponseData`` shape.

:func:`twowheel.simulate` returns a :class:`SimulationResult`: ``time`` (n,), ``states``
(10, n), ``inputs`` (4, n) and ``outputs`` (m, n), one row per channel as python-control
orders them, each row named by ``state_labels``, ``input_labels`` and ``output_labels``. The
rows are views of the run's log (no copy). The outputs are the plant's signals (what the
sensors measured, the motor torques, the wheel's travel, the forces, the centres of mass) and
then the controller's named signals (``Controller.signal_names()``).

The named attributes of earlier versions (``result.q`` (n, 5), ``result.wheel_force``,
``result.reference_position``, …) are views of the same rows, time along the first axis.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from typing import Any

import numpy as np

_JOINTS = ("w", "0", "1", "2", "3")
_MOTORS = ("wheel", "arm_1", "arm_2", "arm_3")

#: Attributes of earlier versions that gather output rows, time along the first axis: the
#: name, its labels (one label: a (n,) array, several: (n, k)), and whether the controller
#: logs it (then an all-NaN array stands in when the controller does not).
_OUTPUT_GROUPS: dict[str, tuple[tuple[str, ...], bool]] = {
    "measured_q": (tuple(f"measured_theta_{j}" for j in _JOINTS), False),
    "measured_dq": (tuple(f"measured_dtheta_{j}" for j in _JOINTS), False),
    "motor_torques": (tuple(f"motor_torque_{m}" for m in _MOTORS), False),
    "wheel_centre": (("wheel_centre_x", "wheel_centre_z"), False),
    "floor_force": (("floor_force_x", "floor_force_z"), False),
    "cog": (("cog_x", "cog_z"), False),
    "arm_cog": (("arm_cog_x", "arm_cog_z"), False),
    "disturbance_estimates": (tuple(f"disturbance_estimate_{m}" for m in _MOTORS), True),
    "arm_cog_command": (("cog_command_x", "cog_command_z"), True),
}
#: The paper controller's scalar signals, all-NaN for a controller that does not log them.
_CONTROLLER_SIGNALS = (
    "reference_position", "body_angle_command", "wheel_position_command",
    "reaction_torque_estimate", "environment_force_estimate", "compliance_position",
    "pendulum_length", "pendulum_angle",
)


class ResultPlot:
    """What :meth:`SimulationResult.plot` drew, as python-control's ``ControlPlot``.

    Attributes
    ----------
    lines : list of list of matplotlib.lines.Line2D
        The lines of each axes, top to bottom.
    axes : numpy.ndarray of matplotlib.axes.Axes, shape (3,)
    figure : matplotlib.figure.Figure

    Indexing and iterating go through ``axes`` (``plot()[0]`` is the top axes), as when
    ``plot`` returned the axes.
    """

    def __init__(self, lines: list[list[Any]], axes: np.ndarray, figure: Any):
        self.lines, self.axes, self.figure = lines, axes, figure

    def __getitem__(self, index: Any) -> Any:
        return self.axes[index]

    def __iter__(self) -> Iterator[Any]:
        return iter(self.axes)

    def __len__(self) -> int:
        return len(self.axes)

    def __repr__(self) -> str:
        return f"ResultPlot({len(self.axes)} axes, {sum(map(len, self.lines))} lines)"


class SimulationResult:
    """Signals of one run, sampled at t_k = k·Ts, in python-control's shape.

    Parameters
    ----------
    input_labels : sequence of str
        One label per row of ``inputs``.

    Attributes
    ----------
    time : ndarray (n,)
        s.
    states : ndarray (10, n)
        The true state: q (rad) then dq (rad/s), rows ``theta_w theta_0 theta_1 theta_2
        theta_3 dtheta_w … dtheta_3``.
    inputs : ndarray (4, n)
        The current references, A, held until the next sample: ``current_wheel``,
        ``current_arm_1`` … ``current_arm_3``.
    outputs : ndarray (m, n)
        The plant's signals, then the controller's (``output_labels`` names them):
        ``measured_theta_w`` … ``measured_dtheta_3`` (what the controller saw, rad, rad/s),
        ``motor_torque_wheel`` … ``motor_torque_arm_3`` (``Kt·clip(I)``, N·m),
        ``wheel_position`` (the travel ``R (θw + θ0)``, m: x on a flat floor, the arc length
        along the wheel centre's path on a profile), ``wheel_force`` (the true environment
        force on the wheel, N, +X), ``wheel_centre_x``, ``wheel_centre_z`` (m),
        ``floor_force_x``, ``floor_force_z`` (the floor's reaction on the wheel, N),
        ``floor_normal_force``, ``floor_tangential_force`` (N), ``floor_axle_torque`` (N·m,
        positive as the wheel's angle), ``wedged`` (1 where the wheel sat in a kink),
        ``cog_x``, ``cog_z`` (true COG relative to the axle, m), ``arm_cog_x``,
        ``arm_cog_z`` (the arm's COG relative to the shoulder, m); then the controller's
        signals (the paper controller's and their units: ``PaperController.signal_names``).
    state_labels, input_labels, output_labels : list of str
    fell : bool
        Whether |θ0| passed the fall angle (the run then ends there).
    fall_time : float or None
        s.
    left_floor : bool
        Whether the wheel left the floor (the run ends there): with rigid rolling, the floor's
        normal force went negative (that model has no flight phase); with the compliant
        contact (``options.contact.compliant``), the wheel was in the air longer than
        ``contact.air_time_limit``.
    left_floor_time : float or None
        s.
    impact_count : int
        Impacts at kinks of the floor (plastic; every strike counts).
    impact_energy_loss : float
        J, the kinetic energy those impacts removed.
    hops : list of dict
        The compliant contact's flights of the wheel that ended in a landing: ``start_time``
        (s), ``air_time`` (s), ``landing_impulse`` (N·s, ∫F_n dt over the landing's
        compression). Empty with rigid rolling.
    sample_time, plant_step : float
        s.
    name : str

    Every label is also an attribute (``result.wheel_force``, ``result.theta_0``, a Python
    controller's ``result.my_signal``), a (n,) view. So are the names of earlier versions:
    ``q``, ``dq``, ``measured_q``, ``measured_dq`` (n, 5); ``currents``, ``motor_torques``,
    ``disturbance_estimates`` (n, 4); ``wheel_centre``, ``floor_force``, ``cog``, ``arm_cog``,
    ``arm_cog_command`` (n, 2); ``wedged`` (n,) of bool; ``wheel_torque`` (N·m),
    ``body_angle`` (rad), ``wheel_force_estimate`` (the RTOB's ``−τ̂_reac / R``, N). The
    paper controller's signals (``reference_position``, ``body_angle_command``,
    ``disturbance_estimates``, …) are all NaN when the controller does not log them.
    """

    def __init__(self, *, time: np.ndarray, states: np.ndarray, inputs: np.ndarray,
                 outputs: np.ndarray, state_labels: Sequence[str], input_labels: Sequence[str],
                 output_labels: Sequence[str], fell: bool, fall_time: float | None,
                 left_floor: bool, left_floor_time: float | None, impact_count: int,
                 impact_energy_loss: float, sample_time: float, plant_step: float,
                 name: str = "scenario", hops: Sequence[dict] = ()):
        self.time = time
        self.states, self.inputs, self.outputs = states, inputs, outputs
        self.state_labels, self.input_labels = list(state_labels), list(input_labels)
        self.output_labels = list(output_labels)
        n = time.shape[0]
        for array, labels, what in ((states, self.state_labels, "states"),
                                    (inputs, self.input_labels, "inputs"),
                                    (outputs, self.output_labels, "outputs")):
            if array.shape != (len(labels), n):
                raise ValueError(f"{what} must have shape ({len(labels)}, {n}) (one row per label, "
                                 f"one column per time), got {array.shape}")
        self.fell, self.fall_time = fell, fall_time
        self.left_floor, self.left_floor_time = left_floor, left_floor_time
        self.impact_count, self.impact_energy_loss = impact_count, impact_energy_loss
        self.hops = [dict(hop) for hop in hops]
        self.sample_time, self.plant_step, self.name = sample_time, plant_step, name
        self._cache: dict[str, np.ndarray] = {}

    @classmethod
    def _from_log(cls, log: Any, name: str) -> SimulationResult:
        """The result of a ``_core.SimulationLog`` (whose arrays it views)."""
        return cls(
            time=log.time, states=log.states, inputs=log.inputs, outputs=log.outputs,
            state_labels=log.state_labels, input_labels=log.input_labels,
            output_labels=log.output_labels, fell=bool(log.fell),
            fall_time=None if math.isnan(log.fall_time) else float(log.fall_time),
            left_floor=bool(log.left_floor),
            left_floor_time=None if math.isnan(log.left_floor_time) else float(log.left_floor_time),
            impact_count=int(log.impact_count), impact_energy_loss=float(log.impact_energy_loss),
            sample_time=log.sample_time, plant_step=log.plant_step, name=name, hops=log.hops,
        )

    # The sizes, as python-control's responses have them.
    @property
    def nstates(self) -> int:
        return len(self.state_labels)

    @property
    def ninputs(self) -> int:
        return len(self.input_labels)

    @property
    def noutputs(self) -> int:
        return len(self.output_labels)

    def _rows(self, labels: Sequence[str]) -> np.ndarray:
        """The output rows named `labels`, time along the first axis: (n,) for one label,
        (n, k) for k (a view when they are adjacent, as every group of the log is)."""
        index = [self.output_labels.index(label) for label in labels]
        if len(index) == 1:
            return self.outputs[index[0]]
        if index == list(range(index[0], index[0] + len(index))):
            return self.outputs[index[0]:index[-1] + 1].T
        return self.outputs[index].T

    def _cached(self, key: str, make: Any) -> np.ndarray:
        # One array per name, so that `result.q is result.q` (``t, q = result`` relies on it).
        if key not in self._cache:
            self._cache[key] = make()
        return self._cache[key]

    def _group(self, name: str) -> np.ndarray:
        labels, from_controller = _OUTPUT_GROUPS.get(name, ((name,), True))
        if from_controller and not all(label in self.output_labels for label in labels):
            shape = (self.time.shape[0],) if len(labels) == 1 else (self.time.shape[0], len(labels))
            return self._cached(name, lambda: np.full(shape, np.nan))
        return self._cached(name, lambda: self._rows(labels))

    @property
    def q(self) -> np.ndarray:
        """θ (rad), (n, 5): the first five states."""
        return self._cached("q", lambda: self.states[:5].T)

    @property
    def dq(self) -> np.ndarray:
        """θ̇ (rad/s), (n, 5): the last five states."""
        return self._cached("dq", lambda: self.states[5:].T)

    @property
    def currents(self) -> np.ndarray:
        """The inputs, A, (n, 4): wheel, arm 1-3."""
        return self._cached("currents", lambda: self.inputs.T)

    @property
    def wedged(self) -> np.ndarray:
        """(n,) of bool: where the wheel sat in a kink (against a step it could not climb)."""
        return self._cached("wedged", lambda: self._rows(["wedged"]) > 0.5)

    @property
    def wheel_torque(self) -> np.ndarray:
        """The wheel motor's torque, N·m, (n,)."""
        return self.motor_torques[:, 0]

    @property
    def body_angle(self) -> np.ndarray:
        """θ0, rad, (n,)."""
        return self.q[:, 1]

    @property
    def wheel_force_estimate(self) -> np.ndarray:
        """The RTOB's estimate of the force on the wheel, ``−τ̂_reac / R``, N, (n,)."""
        return self._cached("wheel_force_estimate", lambda: -self.environment_force_estimate)

    @property
    def outcome(self) -> str:
        """``"fell"``, ``"left_floor"`` or ``"completed"``."""
        return "fell" if self.fell else "left_floor" if self.left_floor else "completed"

    def __getattr__(self, name: str) -> np.ndarray:
        # Only for names that are not attributes: a label, or a name of earlier versions.
        if name.startswith("_") or "_cache" not in self.__dict__:
            raise AttributeError(name)
        if name in _OUTPUT_GROUPS or name in _CONTROLLER_SIGNALS or name in self.output_labels:
            return self._group(name)
        for labels, rows in ((self.state_labels, self.states), (self.input_labels, self.inputs)):
            if name in labels:
                return rows[labels.index(name)]
        raise AttributeError(f"SimulationResult has no attribute or signal {name!r}; its outputs "
                             f"are {', '.join(self.output_labels)}")

    def __dir__(self) -> list[str]:
        return sorted(set(super().__dir__()) | set(_OUTPUT_GROUPS) | set(_CONTROLLER_SIGNALS)
                      | set(self.state_labels) | set(self.input_labels) | set(self.output_labels))

    def __getstate__(self) -> dict[str, Any]:
        # The cache holds views of the rows pickled anyway.
        return {key: value for key, value in self.__dict__.items() if key != "_cache"}

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)
        self._cache = {}

    def __iter__(self) -> Iterator[np.ndarray]:
        """``t, q = result`` (python-control's responses unpack as ``t, y``; here the second
        item stays q, as in earlier versions)."""
        return iter((self.time, self.q))

    def __repr__(self) -> str:
        def names(labels: list[str]) -> str:
            shown = labels if len(labels) <= 6 else labels[:3] + ["…"] + labels[-2:]
            return ", ".join(shown)

        n = self.time.shape[0]
        span = f"{self.time[0]:g}-{self.time[-1]:g} s" if n else "no samples"
        return (f"SimulationResult({self.name!r}: {self.outcome}, {n} samples at "
                f"Ts = {self.sample_time:g} s, {span}\n"
                f"  states ({self.nstates}): {names(self.state_labels)}\n"
                f"  inputs ({self.ninputs}): {names(self.input_labels)}\n"
                f"  outputs ({self.noutputs}): {names(self.output_labels)})")

    def to_pandas(self):
        """A pandas DataFrame indexed by time (s), one column per label: the states, the
        inputs, then the outputs."""
        import pandas as pd

        labels = self.state_labels + self.input_labels + self.output_labels
        values = np.concatenate([self.states, self.inputs, self.outputs]).T
        return pd.DataFrame(values, columns=labels, index=pd.Index(self.time, name="time (s)"))

    def plot(self, ax=None) -> ResultPlot:
        """Body angle (rad), wheel torque (N·m) and the force on the wheel (N) against time (s),
        on three stacked axes (created if ``ax`` is None, else three axes given). The force axes
        show the environment's force, the true load the RTOB estimates (``wheel_load_force``:
        the environment's force plus what the floor does beyond level rolling, a step's push
        back, a slope, slip) and the RTOB's estimate.

        Returns
        -------
        ResultPlot
            Its ``lines`` (per axes), ``axes`` and ``figure``.
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(3, 1, sharex=True, figsize=(7, 7), constrained_layout=True)
        from matplotlib.axes import Axes

        axes = np.asarray(ax, dtype=object).ravel()
        for a in axes:
            if not isinstance(a, Axes):
                raise TypeError(f"ax must hold 3 matplotlib Axes (body angle, torque, force), got {type(a).__name__}")
        if axes.size != 3:
            raise ValueError(f"ax must hold 3 axes (body angle, torque, force), got {axes.size}")
        lines = [
            axes[0].plot(self.time, self.body_angle, label="θ0")
            + axes[0].plot(self.time, self.body_angle_command, "--", label="θ0 command"),
            axes[1].plot(self.time, self.wheel_torque),
            axes[2].plot(self.time, self.wheel_force, label="environment (true)")
            + axes[2].plot(self.time, self.wheel_force_estimate, "--", label="RTOB estimate")
            + axes[2].plot(self.time, self.wheel_load_force, ":", label="environment + floor (true load)"),
        ]
        axes[0].set_ylabel("body angle (rad)")
        axes[1].set_ylabel("wheel torque (N·m)")
        axes[2].set_ylabel("force on the wheel (N)")
        # Time on every axis that no axis below it shares its x with (all three side by side,
        # only the bottom one when stacked with a shared x).
        for i, a in enumerate(axes):
            if not any(a.get_shared_x_axes().joined(a, b) for b in axes[i + 1:]):
                a.set_xlabel("time (s)")
        for a in axes:
            if a.get_legend_handles_labels()[0]:
                a.legend(loc="best")
        axes[0].set_title(self.name)
        return ResultPlot(lines, axes, axes[0].figure)
