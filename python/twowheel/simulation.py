"""Scenarios, the closed-loop run and its result.

A :class:`Scenario` is plain data (it pickles): the plant, the controller (a
:class:`PaperControllerConfig` or any :class:`Controller`, including a Python subclass), the
environment and the run options. :func:`simulate` runs it in C++ with the GIL released and
returns a :class:`SimulationResult` (:mod:`twowheel.result`): time, states, inputs and labelled
outputs sampled at the controller's sample time, views of the run's log.
"""

from __future__ import annotations

import copy
import dataclasses
from typing import Any

from . import _core
from ._core import (
    CancelToken,
    Controller,
    Environment,
    FloorProfile,
    FreeFloor,
    PaperController,
    PaperControllerConfig,
    PlantParams,
    ReferenceSpringDamperContact,
    SimulationOptions,
    SpringDamperContact,
)
from .result import SimulationResult




@dataclasses.dataclass
class Scenario:
    """Everything one run needs.

    Attributes
    ----------
    plant : PlantParams
        The true robot and motors.
    controller : PaperControllerConfig, LqrControllerConfig or Controller
        A configuration of the paper's controller or of the LQR baseline, or a controller object. Every run has its
        own controller (a fresh one built from a ``PaperControllerConfig``, a copy of a
        controller object), so runs never share state and the object given is never written.
    environment : Environment
        What acts on the wheel (``FreeFloor()``: nothing); each run uses its own copy.
    options : SimulationOptions
        Duration (s), plant step (s), fall angle (rad), initial state, sensor noise and seed.
    name : str
        A label for tables and figures.
    floor : FloorProfile
        The floor the wheel rolls on (flat by default): steps, ramps, bumps, roughness.
    """

    plant: PlantParams = dataclasses.field(default_factory=PlantParams.paper)
    controller: Any = dataclasses.field(default_factory=PaperControllerConfig)
    environment: Environment = dataclasses.field(default_factory=FreeFloor)
    options: SimulationOptions = dataclasses.field(default_factory=SimulationOptions)
    name: str = "scenario"
    floor: FloorProfile = dataclasses.field(default_factory=FloorProfile)

    def replace(self, **changes: Any) -> Scenario:
        """A deep copy with top-level fields replaced.

        Parameters
        ----------
        **changes
            Fields of the scenario to replace, by name (``name``, ``plant``, ``controller``, ...).
        """
        fields = [field.name for field in dataclasses.fields(self)]
        for key in changes:
            if key not in fields:
                raise TypeError(f"Scenario has no field {key!r}; the fields are {', '.join(fields)}")
        if "name" in changes and not isinstance(changes["name"], str):
            raise TypeError(f"name must be a str, got {type(changes['name']).__name__} {changes['name']!r}")
        new = copy.deepcopy(self)
        for key, value in changes.items():
            setattr(new, key, value)
        return new

    def __deepcopy__(self, memo: dict) -> Scenario:
        # A Python subclass of Controller or Environment is copied as a run copies it (a fresh
        # instance with a deep copy of its attributes, or its own __deepcopy__): the bound
        # classes' own deepcopy refuses subclasses, which made replace(), sweep.grid and
        # lqr_scenario fail on a scenario that simulate() runs.
        copied = {}
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if isinstance(value, (Controller, Environment)) and type(value).__module__ != _core.__name__:
                copied[field.name] = _copy_for_run(value, field.name)
            else:
                copied[field.name] = copy.deepcopy(value, memo)
        return Scenario(**copied)


#: The paper scenario's obstacle models (:func:`paper_scenario`'s ``contact``).
PAPER_CONTACTS = ("reference", "wall")


def paper_scenario(contact: str = "reference") -> Scenario:
    """The paper's simulation (§6A): Tables 5-7 and the force injection.

    The robot starts at rest with the body tilted 0.05 rad, balances, drives forward at
    0.1 m/s from 2 s, and meets the spring-damper obstacle of Table 5 (K_e = 6000 N/m,
    D_e = 600 N·s/m) from 4.5 s to 5.0 s; 10 s in all. The controller's nominal model is the
    plant's, the compliance uses Table 5 (ω_env = 10 rad/s, ζ_env = 1, C_env = 1e-4 m/N).

    Parameters
    ----------
    contact : {"reference", "wall"}
        ``"reference"`` (default): (52)-(53) as printed, Δx measured from the controller's
        position reference x^ref (:class:`ReferenceSpringDamperContact`). ``"wall"``: the same
        law on the wheel's actual position, a physical wall the wheel rebounds off
        (:class:`SpringDamperContact`), this scenario's environment before issue 14.
    """
    if contact not in PAPER_CONTACTS:
        raise ValueError(f"contact must be one of {PAPER_CONTACTS}, got {contact!r}")
    plant = PlantParams.paper()
    config = PaperControllerConfig()
    config.model = plant.robot
    options = SimulationOptions()
    options.duration = 10.0
    environment = (ReferenceSpringDamperContact.paper_injection() if contact == "reference"
                   else SpringDamperContact.paper_injection())
    return Scenario(
        plant=plant,
        controller=config,
        environment=environment,
        options=options,
        name="paper" if contact == "reference" else "paper (wall)",
    )


def realistic_sensors(options: _core.SimulationOptions, seed: int = 0) -> _core.SimulationOptions:
    """``options`` with the ``realistic`` sensors: ``SensorModel.realistic()`` (17-bit encoders
    on the four motors, rates from their counts, the IMU's biases) and
    ``SensorNoise.realistic(seed)`` (a BMI088-class gyro); docs/controller.md, "Sensors".
    Returns a copy; ``options`` is not changed.

    Parameters
    ----------
    options : SimulationOptions
        The options to start from.
    seed : int, optional
        The sensor noise's seed.
    """
    if not isinstance(options, _core.SimulationOptions):
        raise TypeError(f"options must be a SimulationOptions, got {type(options).__name__}")
    result = options.replace()
    result.sensors = _core.SensorModel.realistic()
    result.noise = _core.SensorNoise.realistic(seed)
    return result


def _copy_for_run(value: Any, field: str) -> Any:
    """A run's own copy of a Python subclass of Controller or Environment: a fresh instance of
    its class with a deep copy of its attributes (or the class's own ``__deepcopy__``). The
    built-in C++ ones are copied by the run itself, before it releases the GIL."""
    cls: Any = type(value)  # Any: mypy would read cls.__new__ below as type.__new__
    if cls.__module__ == _core.__name__:
        return value
    base = Controller if isinstance(value, Controller) else Environment
    native = next(c for c in cls.__mro__ if c.__module__ == _core.__name__)
    # A __deepcopy__ of the Python classes themselves, not the built-in's (which copies only
    # the C++ part and refuses subclasses).
    python_classes = cls.__mro__[:cls.__mro__.index(native)]
    own_deepcopy = any("__deepcopy__" in c.__dict__ for c in python_classes)
    if native is not base and not own_deepcopy:
        # A subclass of a built-in (PaperController, SpringDamperContact, ...): its C++ part
        # cannot be copied from Python, and sharing it would race.
        raise TypeError(
            f"scenario.{field} ({cls.__name__}) subclasses the built-in {native.__name__} and "
            f"cannot be copied for the run; define __deepcopy__, or subclass {base.__name__}"
        )
    try:
        if own_deepcopy:
            return copy.deepcopy(value)
        copied = cls.__new__(cls)
        base.__init__(copied)
        copied.__dict__.update(copy.deepcopy(value.__dict__))
        return copied
    except Exception as error:
        raise TypeError(
            f"scenario.{field} ({cls.__name__}) cannot be copied for the run, and runs never "
            f"share a {base.__name__}: {type(error).__name__}: {error}; define __deepcopy__ "
            "for it"
        ) from error


def _controller_for(scenario: Scenario) -> Controller:
    controller = scenario.controller
    if isinstance(controller, PaperControllerConfig):
        return PaperController(controller)
    if isinstance(controller, _core.LqrControllerConfig):
        return _core.LqrController(controller)
    if isinstance(controller, Controller):
        return _copy_for_run(controller, "controller")
    raise TypeError(
        "scenario.controller must be a PaperControllerConfig, an LqrControllerConfig or a Controller, "
        f"got {type(controller).__name__}"
    )


def simulate(scenario: Scenario | None = None, *, progress: bool | Any = False,
             cancel: CancelToken | None = None) -> SimulationResult:
    """Run a scenario (the paper's by default) and return its result.

    Parameters
    ----------
    scenario : Scenario, optional
        The paper's (:func:`paper_scenario`) by default.
    progress : bool or callable, optional, keyword-only
        True: a tqdm progress bar in simulated seconds, shown only once the run has taken
        more than a second. A callable is called as ``progress(samples_done, samples_total)``
        every 1000 samples and at the end.
    cancel : CancelToken, optional, keyword-only
        ``cancel.cancel()``, from any thread, stops the run within about a millisecond of
        plant steps with :class:`RunCancelled`.

    Raises
    ------
    ValueError
        An invalid parameter (named in the message).
    SimulationError
        A non-finite current or state during the run (the message names the step and time).
        A fall is not an error: ``result.fell`` reports it.
    RunCancelled
        ``cancel`` was set during the run.
    KeyboardInterrupt
        SIGINT (Ctrl-C) during a run in the main thread: the run checks for it every 256 plant
        steps, so it stops within milliseconds whatever the controller and the progress option.
    """
    scenario = paper_scenario() if scenario is None else scenario
    if not isinstance(scenario, Scenario):
        raise TypeError(f"scenario must be a Scenario, got {type(scenario).__name__}")
    controller = _controller_for(scenario)
    for field, kind in (("plant", PlantParams), ("environment", Environment), ("options", SimulationOptions)):
        value = getattr(scenario, field)
        if not isinstance(value, kind):
            raise TypeError(f"scenario.{field} must be a {kind.__name__}, got {type(value).__name__}")
    if not isinstance(scenario.floor, FloorProfile):
        raise TypeError(f"scenario.floor must be a FloorProfile, got {type(scenario.floor).__name__}")
    environment = _copy_for_run(scenario.environment, "environment")
    bar = None
    if progress is True:
        from tqdm.auto import tqdm

        duration = round(scenario.options.duration, 3)  # s
        bar = tqdm(total=duration, unit="s", desc=scenario.name, delay=1.0,
                   bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.1f}/{total:.1f} s simulated [{elapsed}]")
        sample_time = controller.sample_time()

        def report(done: int, samples: int) -> None:
            # The last sample is at the duration, one past the samples' count × Ts: clamp.
            bar.update(min(duration, round(done * sample_time, 3)) - bar.n)  # honours the delay

        callback = report
    elif progress is False or progress is None:
        callback = None
    elif callable(progress):
        callback = progress
    else:
        raise TypeError(f"progress must be a bool or a callable, got {type(progress).__name__}")
    if cancel is not None and not isinstance(cancel, CancelToken):
        raise TypeError(f"cancel must be a CancelToken, got {type(cancel).__name__}")
    try:
        log = _core._simulate(scenario.plant, controller, environment, scenario.options,
                              scenario.floor, callback, cancel)
    finally:
        if bar is not None:
            bar.close()
    return SimulationResult._from_log(log, scenario.name)
