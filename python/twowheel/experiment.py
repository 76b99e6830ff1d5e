"""The paper's experiment in simulation: the balancing robot driving over carpet-like steps.

The paper (§6B, Fig. 18-22) drove its robot across carpets laid on the floor: without the
proposed controller it "failed to get over the carpets", with it it passed. These functions
build the same situation on a :class:`FloorProfile` and judge the outcome from the run, so the
claim can be checked as the simulation has it, for either controller and any step height.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np

from ._core import ComplianceParams, ContactParams, FloorProfile, FreeFloor, PaperControllerConfig
from .simulation import Scenario, SimulationResult, paper_scenario, realistic_sensors, simulate

CONTROLLERS = ("pd", "compliant")
"""``"pd"``: the conventional PD wheel control (compliance off); ``"compliant"``: the paper's
compliance-controlled wheel with the experiment's compliance (Table 5, experiment column)."""

SENSORS = ("ideal", "realistic")
"""``"ideal"``: the true state, as the paper's simulation (§6A) has it (the default);
``"realistic"``: a real robot's sensors (``realistic_sensors``: 17-bit encoders, a MEMS gyro's
noise and bias)."""

DESIGNS = ("default", "robot", "robot_without_integral", "cart_model")
"""``"default"``: the default controller (``PaperControllerConfig()``), since issue 15 the one
designed on the corrected model; ``"robot"``: that design by name,
``PaperControllerConfig.robot_design()``; ``"robot_without_integral"``: it without the motion
loop's load integral, ``PaperControllerConfig.robot_design_without_integral()`` (the default
before the integral); ``"cart_model"``: the defaults before issue 15,
``PaperControllerConfig.cart_model_design()`` (docs/controller.md)."""

_DESIGN_CONFIGS = {
    "default": PaperControllerConfig,
    "robot": PaperControllerConfig.robot_design,
    "robot_without_integral": PaperControllerConfig.robot_design_without_integral,
    "cart_model": PaperControllerConfig.cart_model_design,
}


def carpet_floor(height: float = 0.01, carpets: Sequence[tuple[float, float]] = ((0.5, 0.4), (1.3, 0.4))) -> FloorProfile:
    """Carpets as steps up and down: each ``(start, length)`` in m, all ``height`` m thick.

    Parameters
    ----------
    carpets : sequence of (float, float), optional
        Each carpet's ``(start, length)`` along the floor, m.
    """
    floor = FloorProfile()
    for start, length in carpets:
        floor.add_step(start, height).add_step(start + length, -height)
    return floor


def crossing_scenario(
    controller: str = "compliant",
    floor: FloorProfile | None = None,
    speed: float = 0.1,
    start_time: float = 1.0,
    duration: float | None = None,
    contact: ContactParams | None = None,
    sensors: str = "ideal",
    seed: int = 0,
    design: str = "default",
) -> Scenario:
    """The paper's robot and gains balancing, then driving at ``speed`` (m/s) from
    ``start_time`` (s) across ``floor`` (two 1 cm carpets by default). ``duration`` (s) defaults
    to the time the reference needs to pass the last feature by 0.5 m. The real robot's analogue
    is ``sensors="realistic", design="robot"``.

    Parameters
    ----------
    controller : {"compliant", "pd"}, optional
        The wheel controller: the paper's compliant wheel PD (25) or the conventional PD
        (``"pd"``, the compliance off).
    contact : ContactParams, optional
        The wheel's contact: by default (``ContactParams()``) the compliant contact on a floor
        with features and rigid rolling on the level floor; ``ContactParams(compliant=False)``
        rigid rolling on every floor (docs/terrain.md).
    sensors : str, optional
        One of :data:`SENSORS`: ideal sensors (the paper's) or the ``realistic`` preset.
    seed : int, optional
        The sensor noise's seed.
    design : str, optional
        One of :data:`DESIGNS`: the default controller, ``robot_design()`` or
        ``cart_model_design()``.
    """
    if contact is not None and not isinstance(contact, ContactParams):
        raise TypeError(f"contact must be a ContactParams, got {type(contact).__name__}")
    if controller not in CONTROLLERS:
        raise ValueError(f"controller must be one of {CONTROLLERS}, got {controller!r}")
    if sensors not in SENSORS:
        raise ValueError(f"sensors must be one of {SENSORS}, got {sensors!r}")
    if design not in DESIGNS:
        raise ValueError(f"design must be one of {DESIGNS}, got {design!r}")
    if not speed > 0:
        raise ValueError(f"speed must be > 0 m/s, got {speed!r}")
    floor = carpet_floor() if floor is None else floor
    scenario = paper_scenario()
    scenario.name = f"{controller} over the floor"
    scenario.environment = FreeFloor()
    scenario.floor = floor
    design_config = _DESIGN_CONFIGS[design]()
    design_config.model = scenario.plant.robot
    scenario.controller = design_config
    config = scenario.controller
    config.compliance = ComplianceParams.paper_experiment() if controller == "compliant" else ComplianceParams.off()
    motion = config.motion
    motion.start_time = start_time
    motion.speed = speed
    config.motion = motion
    options = scenario.options
    end = floor.end if not floor.is_flat else 0.0
    options.duration = duration if duration is not None else start_time + (end + 0.5) / speed + 2.0
    if contact is not None:
        options.contact = contact
    if sensors == "realistic":
        options = realistic_sensors(options, seed)
    scenario.options = options
    return scenario


@dataclasses.dataclass
class CrossingOutcome:
    """How a run over a floor ended.

    Attributes
    ----------
    passed : bool
        The axle ended beyond the floor's last feature, the robot upright and on the floor.
    outcome : str
        The run's own outcome: ``"completed"``, ``"fell"`` or ``"left_floor"``.
    end_time : float
        s, when the run ended.
    final_x : float
        The axle's final x, m.
    max_body_angle : float
        max |θ0| over the run, rad.
    impacts : int
        Impacts at kinks of the floor (every strike counts: a wheel that bounces back from an
        edge and tries again strikes it again).
    """

    passed: bool
    outcome: str
    end_time: float
    final_x: float
    max_body_angle: float
    impacts: int

    def describe(self) -> str:
        if self.passed:
            return f"passed (max |θ0| {self.max_body_angle:.3f} rad)"
        if self.outcome == "fell":
            return f"fell at {self.end_time:.2f} s at x = {self.final_x:.3f} m"
        if self.outcome == "left_floor":
            return f"wheel left the floor at {self.end_time:.2f} s at x = {self.final_x:.3f} m"
        return f"did not get over (stuck at x = {self.final_x:.3f} m)"


def crossing_outcome(result: SimulationResult, floor: FloorProfile) -> CrossingOutcome:
    """Judge a run over ``floor``: passed if it ended upright, on the floor, past the last
    feature.

    Parameters
    ----------
    result : SimulationResult
        A run of a crossing scenario over ``floor``.
    """
    final_x = float(result.wheel_centre[-1, 0])
    end = floor.end if not floor.is_flat else -np.inf
    return CrossingOutcome(
        passed=result.outcome == "completed" and final_x > end,
        outcome=result.outcome,
        end_time=float(result.time[-1]),
        final_x=final_x,
        max_body_angle=float(np.max(np.abs(result.body_angle))),
        impacts=result.impact_count,
    )


def run_crossing(controller: str = "compliant", floor: FloorProfile | None = None, **kwargs) -> tuple[SimulationResult, CrossingOutcome]:
    """:func:`crossing_scenario`, simulated and judged.

    Parameters
    ----------
    controller : {"compliant", "pd"}, optional
        The wheel controller, as in :func:`crossing_scenario`.
    floor : FloorProfile, optional
        The floor to cross (two 1 cm carpets by default).
    **kwargs
        The other options of :func:`crossing_scenario` (``speed``, ``start_time``, ``duration``).
    """
    scenario = crossing_scenario(controller, floor, **kwargs)
    result = simulate(scenario)
    return result, crossing_outcome(result, scenario.floor)


# The §6B claim as a designed study (many runs, pass rates with intervals) has its own module,
# crossing_study, named so that no module hides this function; it is reachable from here, with
# the single crossing it repeats.
from .crossing_study import StudyResult, WheelController, study, wilson_interval  # noqa: E402, F401
