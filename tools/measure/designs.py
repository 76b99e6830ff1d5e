"""The controller designs the measurement scripts of this folder name, and the scenarios they
run them in.

Every script names the design a documented number belongs to (docs/controller.md, "The robot
design": ``PaperControllerConfig.robot_design()``, ``cart_model_design()``, ``paper_printed()``)
instead of taking ``PaperControllerConfig()``, so a number keeps its meaning when the default
changes. The numbers of issue 15's sections were measured on its design, which the load integral
has since changed: those scripts name it ``robot_design_without_integral()``. Imported by the scripts beside it (``python tools/measure/<script>.py`` puts this folder
on ``sys.path``).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

import twowheel as tw

#: The designs by the name docs/controller.md gives them.
DESIGNS: dict[str, Callable[[], tw.PaperControllerConfig]] = {
    "robot_design": tw.PaperControllerConfig.robot_design,
    "robot_design_without_integral": tw.PaperControllerConfig.robot_design_without_integral,
    "cart_model_design": tw.PaperControllerConfig.cart_model_design,
    "paper_printed": tw.PaperControllerConfig.paper_printed,
}


def design_config(design: str, model: tw.RobotParams) -> tw.PaperControllerConfig:
    """The controller ``design`` (a key of :data:`DESIGNS`) with ``model`` as its nominal model.

    Parameters
    ----------
    design : str
        A key of :data:`DESIGNS`.
    model : RobotParams
        The controller's nominal robot model (the plant's, as the paper scenario has it).
    """
    if design not in DESIGNS:
        raise ValueError(f"design must be one of {tuple(DESIGNS)}, got {design!r}")
    config = DESIGNS[design]()
    config.model = model
    return config


def paper_scenario(design: str, contact: str = "reference", duration: float | None = None) -> tw.Scenario:
    """``twowheel.paper_scenario(contact)`` with the controller ``design`` instead of the default.

    Parameters
    ----------
    design : str
        A key of :data:`DESIGNS`.
    contact : {"reference", "wall"}, optional
        The obstacle, as :func:`twowheel.paper_scenario` takes it.
    duration : float, optional
        The run's length, s (the scenario's 10 s if None).
    """
    scenario = tw.paper_scenario(contact)
    scenario.controller = design_config(design, scenario.plant.robot)
    if duration is not None:
        scenario.options.duration = duration
    return scenario


RAMP_START, RAMP_LENGTH, RAMP_RISE = 0.1, 1.0, 0.05  # m: a 5 % ramp from x = 0.1 m
RAMP_DURATION = 6.0  # s


def ramp_scenario(design: str) -> tw.Scenario:
    """The paper scenario with ``design``, the obstacle replaced by a 5 % ramp (rising
    :data:`RAMP_RISE` over :data:`RAMP_LENGTH` from x = :data:`RAMP_START`, m), run for
    :data:`RAMP_DURATION` s."""
    scenario = paper_scenario(design, duration=RAMP_DURATION)
    scenario.environment = tw.FreeFloor()
    floor = tw.FloorProfile()
    floor.add_ramp(RAMP_START, RAMP_LENGTH, RAMP_RISE)
    scenario.floor = floor
    return scenario


def ramp_climb(scenario: tw.Scenario) -> float:
    """How high the wheel centre has risen by the end of a run of ``scenario`` (a
    :func:`ramp_scenario`), m."""
    result = tw.simulate(scenario)
    # From where it stood: the compliant contact (docs/terrain.md) has the tyre pressed into the
    # floor by about 2 mm at rest.
    return float(np.max(result.wheel_centre[:, 1]) - result.wheel_centre[0, 1])
