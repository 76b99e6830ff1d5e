"""The adversarial cases: inputs a user may give by mistake or a hostile one on purpose, each
with the clear answer it must get. Every case runs in a worker subprocess (worker.py), so a
crash or a hang fails that case instead of killing the suite.

A case's code runs with ``tw`` (twowheel), ``np`` and ``pickle`` imported; ``result`` is what a
case that must succeed leaves behind, matched against its pattern."""

from __future__ import annotations

import dataclasses
import re

PRELUDE = "import pickle, copy, threading\nimport numpy as np\nimport twowheel as tw\n"


@dataclasses.dataclass(frozen=True)
class Case:
    family: str
    code: str
    error: str | None  # the exception class (or a base class) that must be raised; None: must succeed
    pattern: str  # regex searched in the message (or in repr(result) when error is None)

    def check(self, outcome: dict) -> str | None:
        """Why `outcome` (worker.py's record) is not this case's answer, or None."""
        if outcome["outcome"] in ("crashed", "hung"):
            return f"{outcome['outcome']}: {outcome.get('message', '')}"
        if self.error is None:
            if outcome["outcome"] != "ok":
                return f"raised {outcome.get('type')}: {outcome.get('message')}\n{outcome.get('traceback', '')}"
            if not re.search(self.pattern, outcome["result"]):
                return f"result {outcome['result']!r} does not match {self.pattern!r}"
            return None
        if outcome["outcome"] != "raised":
            return f"expected {self.error}, got {outcome['outcome']}: {outcome.get('result', outcome.get('message'))}"
        if self.error not in outcome["mro"]:
            return f"expected {self.error}, got {outcome['type']}: {outcome['message']}"
        if not re.search(self.pattern, outcome["message"]):
            return f"message {outcome['message']!r} does not match {self.pattern!r}"
        if len(outcome["message"]) > 600:
            return f"message of {len(outcome['message'])} characters is not a clear answer: {outcome['message'][:300]}…"
        return None


CASES: dict[str, Case] = {}


def case(name: str, family: str, code: str, error: str | None, pattern: str) -> None:
    assert name not in CASES, name
    CASES[name] = Case(family, PRELUDE + code, error, pattern)


# --- The model: every method, every kind of bad array ------------------------------------
_BAD_ARRAYS = {
    "short": ("[0.0, 0.0, 0.0, 0.0]", "ValueError", r"must have 5 elements, got 4"),
    "nan": ("[0.0, float('nan'), 0.0, 0.0, 0.0]", "ValueError", r"must be finite, got nan at index 1"),
    "inf": ("[0.0, 0.0, float('inf'), 0.0, 0.0]", "ValueError", r"must be finite, got inf at index 2"),
    "string": ("'abcde'", "TypeError", r"must be an array-like of 5 numbers, got str"),
    "none": ("None", "TypeError", r"must be an array-like of 5 numbers, got NoneType"),
    "column": ("np.zeros((5, 1))", "ValueError", r"must be 1-D with 5 elements, got shape \(5, 1\)"),
    "complex": ("np.zeros(5, dtype=complex)", "TypeError", r"must be an array-like of 5 (real )?numbers"),
}
for kind, (value, error, message) in _BAD_ARRAYS.items():
    case(f"model.mass_matrix.q_{kind}", "model", f"tw.RobotModel().mass_matrix({value})", error, r"^q " + message)
    case(f"model.forward_dynamics.dq_{kind}", "model",
         f"tw.RobotModel().forward_dynamics(np.zeros(5), {value}, np.zeros(5))", error, r"^dq " + message)
    case(f"model.inverse_dynamics.ddq_{kind}", "model",
         f"tw.RobotModel().inverse_dynamics(np.zeros(5), np.zeros(5), {value})", error, r"^ddq " + message)
case("model.overflow", "numerics", "tw.RobotModel().forward_dynamics(np.zeros(5), np.full(5, 1e160), np.zeros(5))",
     "SimulationError", r"forward_dynamics overflowed")
case("model.wheel_force_nan", "model", "tw.RobotModel().forward_dynamics(np.zeros(5), np.zeros(5), np.zeros(5), wheel_force=float('nan'))",
     "ValueError", r"wheel_force must be finite, got nan")
case("model.joint_out_of_range", "model",
     "tw.RobotModel().interactive_torque(np.zeros(5), np.zeros(5), np.zeros(5), joint=5, nominal_inertia=1.0)",
     "ValueError", r"joint must be in 0\.\.4, got 5")
case("model.path_point_of_a_level_floor", "model",
     "m = tw.RobotModel(); p = tw.CentrePathPoint.flat(0.2, 0.3)\n"
     "q = np.array([0.25, 0.05, 0.8, -1.4, 0.6])\n"
     "result = float(np.abs(m.mass_matrix(q, p) - m.mass_matrix(q)).max())", None, r"^0\.0$")

# --- Parameters ---------------------------------------------------------------------------
for field, value, pattern in [
    ("body_mass", "-1.0", r"body_mass must be a finite number > 0, got -1"),
    ("wheel_radius", "float('nan')", r"wheel_radius must be a finite number > 0, got nan"),
    ("wheel_radius", "0.0", r"wheel_radius must be a finite number > 0, got 0"),
    ("gravity", "float('inf')", r"gravity must be .*got inf"),
    ("link_masses", "(1.0, 2.0)", r"link_masses must have 3 elements, got 2"),
    ("link_lengths", "(0.1, -0.2, 0.3)", r"link_lengths\[1\] must be .*got -0\.2"),
]:
    case(f"params.robot.{field}.{len(CASES)}", "params", f"tw.RobotParams({field}={value})", "ValueError", pattern)
case("params.robot.misspelt_keyword", "params", "tw.RobotParams(body_mas=1.0)", "TypeError", r"body_mas")
case("params.robot.positional", "params", "tw.RobotParams(1.0)", "TypeError", r"positional|keyword")
case("params.robot.string_value", "params", "tw.RobotParams(body_mass='heavy')", "TypeError", r"body_mass")
case("params.wheel_gains.misspelt", "params", "tw.WheelGains(kpp=1.0)", "TypeError", r"kpp")
case("params.balance_gains_nan", "params",
     "c = tw.PaperControllerConfig()\nc.balance = tw.BalanceGains(kpd=float('nan'))\ntw.PaperController(c)",
     "ValueError", r"kpd.*nan")
case("params.actuator_negative_limit", "params", "tw.ActuatorParams(current_limit=-1.0).validate()", "ValueError", r"current_limit.*-1")

# --- Pickle and construction --------------------------------------------------------------
_STRUCTS = ["RobotParams", "ActuatorParams", "PlantParams", "WheelGains", "BalanceGains", "ComplianceParams",
            "ArmCogGains", "MotionGains", "MotionProfile", "SensorNoise", "SensorFault", "SimulationOptions",
            "PaperControllerConfig", "JointFriction"]
for name in _STRUCTS:
    case(f"pickle.{name}.protocol0", "pickle", f"pickle.dumps(tw.{name}(), protocol=0)", "TypeError", r"protocol")
    case(f"pickle.{name}.roundtrip", "pickle",
         f"a = tw.{name}(); result = pickle.loads(pickle.dumps(a, protocol=pickle.HIGHEST_PROTOCOL)) == a", None, r"^True$")
case("pickle.RobotModel.protocol1", "pickle", "pickle.dumps(tw.RobotModel(), protocol=1)", "TypeError", r"protocol")
case("pickle.FloorProfile.protocol0", "pickle", "pickle.dumps(tw.FloorProfile().add_step(1.0, 0.01), protocol=0)", "TypeError", r"protocol")
for name, use in [
    ("FloorProfile", "height([0.0])"),
    ("RobotModel", "mass_matrix(np.zeros(5))"),
    ("CentrePath", "radius"),
    ("PaperController", "sample_time()"),
    ("DisturbanceObserver", "reset()"),
    ("ConstantWheelForce", "force"),
    ("SpringDamperContact", "stiffness"),
]:
    case(f"new_without_init.{name}", "construction",
         f"obj = tw.{name}.__new__(tw.{name})\nresult = obj.{use}", "TypeError", r"made without calling its constructor")

# --- Floors -------------------------------------------------------------------------------
case("floor.overlap", "floor", "tw.FloorProfile().add_step(0.5, 0.01).add_step(0.4, 0.01)", "ValueError",
     r"step at x = 0\.4 m overlaps")
case("floor.too_far", "floor", "tw.FloorProfile().add_step(1e4, 0.01)", "ValueError", r"within \|x\| <= 1000 m")
case("floor.too_many_cells", "floor", "tw.FloorProfile().add_roughness(0.0, 1e3, 0.01, 1e-3, 1)", "ValueError",
     r"roughness length / cell must be <= 10000")
case("floor.nan_height", "floor", "tw.FloorProfile().add_step(1.0, float('nan'))", "ValueError", r"height.*nan")
case("floor.fold_back", "floor", "tw.FloorProfile().add_step(1.0, 0.02).add_step(1.0, -0.02)", "ValueError",
     r"folds back on itself at x = 1 m")
case("floor.height_nan", "floor", "tw.FloorProfile().add_step(1.0, 0.02).height([float('nan')])", "ValueError", r"nan")
case("floor.many_features_build", "floor",
     "f = tw.FloorProfile()\nfor i in range(15000): f.add_step(0.05 * i, 1e-3 if i % 2 == 0 else -1e-3)\n"
     "g = copy.deepcopy(f)\nresult = (len(g.features), float(g.height([0.051])[0]))", None, r"^\(15000, 0\.0\)$")
case("floor.height_many_points", "floor",
     "f = tw.FloorProfile()\nfor i in range(30): f.add_roughness(10.0 * i, 9.0, 0.01, 1e-3 * 1.0, i)\n"
     "z = f.height(np.linspace(0.0, 300.0, 30000))\nresult = bool(np.all(np.abs(z) <= 0.01 + 1e-12)) and z.shape == (30000,)",
     None, r"^True$")
case("floor.pickled_feature_missing_key", "floor",
     "f = tw.FloorProfile().add_step(1.0, 0.01)\nfn, args = f.__reduce_ex__(2)[:2]\n"
     "state = f.__getstate__()\nbad = ([{'kind': 'step', 'start': 1.0}],)\ng = tw.FloorProfile.__new__(tw.FloorProfile)\n"
     "g.__setstate__(bad)", "TypeError", r"missing required keyword argument 'height'")

# --- Simulation options -------------------------------------------------------------------
_SIM = "s = tw.paper_scenario()\n"
for name, code, error, pattern in [
    ("duration_negative", "s.options.duration = -1.0", "ValueError", r"duration.*-1"),
    ("duration_nan", "s.options.duration = float('nan')", "ValueError", r"duration.*nan"),
    ("duration_memory", "s.options.duration = 1e5", "ValueError", r"duration.*bytes|duration.*memory|duration.*GB"),
    ("plant_step_tiny", "s.options.plant_step = 1e-9", "ValueError", r"plant_step"),
    ("plant_step_zero", "s.options.plant_step = 0.0", "ValueError", r"plant_step.*0"),
    ("fall_angle_negative", "s.options.fall_angle = -0.1", "ValueError", r"fall_angle.*-0\.1"),
    ("noise_negative", "s.options.noise = tw.SensorNoise(angle_std=[-1.0, 0, 0, 0, 0])", "ValueError", r"angle_std.*-1"),
    ("fault_coordinate", "s.options.sensor_faults = [tw.SensorFault(coordinate=7)]", "ValueError", r"coordinate.*7"),
    ("fault_times", "s.options.sensor_faults = [tw.SensorFault(start_time=2.0, end_time=1.0)]", "ValueError", r"end_time"),
    ("initial_q_nan", "s.options.initial_q = [0.0, float('nan'), 0.0, 0.0, 0.0]", "ValueError", r"initial_q.*nan"),
    ("tiny_wheel", "s = s.replace(plant=tw.PlantParams(robot=tw.RobotParams(wheel_radius=1e-9)))\ns.options.duration = 0.05",
     "SimulationError", r"step|time"),
]:
    case(f"simulate.{name}", "options", _SIM + code + "\ntw.simulate(s)", error, pattern)
case("simulate.one_run_fine", "options", _SIM + "s.options.duration = 0.2\nr = tw.simulate(s)\nresult = r.outcome", None, r"completed")

# --- Python controllers and environments: callbacks that answer wrongly -------------------
_CTRL = '''
class C(tw.Controller):
    def sample_time(self): return {ts}
    def reset(self, measurement): pass
    def update(self, measurement): return {out}
s = tw.paper_scenario().replace(controller=C())
s.options.duration = 0.05
'''
for name, ts, out, error, pattern in [
    ("sample_time_string", "'1e-3'", "[0.0] * 4", "TypeError", r"sample_time"),
    ("sample_time_negative", "-1e-3", "[0.0] * 4", "ValueError", r"sample_time.*-0\.001"),
    ("update_short", "1e-3", "[0.0] * 3", "ValueError", r"update.*4"),
    ("update_string", "1e-3", "'abcd'", "TypeError", r"update"),
    ("update_nan", "1e-3", "[float('nan'), 0.0, 0.0, 0.0]", "SimulationError", r"current|update|nan"),
    ("update_none", "1e-3", "None", "TypeError", r"update"),
]:
    case(f"controller.{name}", "callbacks", _CTRL.format(ts=ts, out=out) + "tw.simulate(s)", error, pattern)
case("controller.missing_override", "callbacks",
     "class C(tw.Controller):\n    def sample_time(self): return 1e-3\n"
     "s = tw.paper_scenario().replace(controller=C())\ns.options.duration = 0.05\ntw.simulate(s)",
     "TypeError", r"reset|update")
case("controller.raises", "callbacks",
     "class C(tw.Controller):\n    def sample_time(self): return 1e-3\n    def reset(self, m): pass\n"
     "    def update(self, m): raise KeyError('sensor 3')\n"
     "s = tw.paper_scenario().replace(controller=C())\ns.options.duration = 0.05\ntw.simulate(s)",
     "KeyError", r"sensor 3")
_ENV = '''
class E(tw.Environment):
    def wheel_force(self, *args): return {force}
s = tw.paper_scenario().replace(environment=E())
s.options.duration = 0.05
'''
for name, force, error, pattern in [
    ("array", "np.zeros(3)", "TypeError", r"wheel_force"),
    ("string", "'push'", "TypeError", r"wheel_force"),
    ("nan_first_sample", "float('nan')", "SimulationError", r"wheel_force|environment"),
]:
    case(f"environment.{name}", "callbacks", _ENV.format(force=force) + "tw.simulate(s)", error, pattern)

# --- Files ---------------------------------------------------------------------------------
for name, path, error, pattern in [
    ("missing", "'/nonexistent/run.toml'", "ScenarioFileError", r"/nonexistent/run\.toml"),
    ("directory", "'/'", "ScenarioFileError", r"not a regular file \(a directory\)"),
    ("zero_device", "'/dev/zero'", "ScenarioFileError", r"/dev/zero: not a regular file"),
    ("null_device", "'/dev/null'", "ScenarioFileError", r"/dev/null: not a regular file"),
]:
    case(f"scenario_file.{name}", "files", f"tw.load_scenario({path})", error, pattern)
_TOML = "import tempfile, os\nd = tempfile.mkdtemp()\np = os.path.join(d, 'run.toml')\nopen(p, 'w').write({text})\n"
for name, text, error, pattern in [
    ("syntax", "'[plant\\n'", "ScenarioFileError", r"run\.toml.*line"),
    ("unknown_key", "'[simulation]\\nduraton = 1.0\\n'", "ScenarioFileError", r"simulation\.duraton|duraton"),
    ("wrong_type", "'[simulation]\\nduration = \"long\"\\n'", "ScenarioFileError", r"duration"),
    ("negative", "'[robot]\\nwheel_radius = -1.0\\n'", "ScenarioFileError", r"wheel_radius.*-1"),
    ("deep", "'a = ' + '[' * 5000 + ']' * 5000 + '\\n'", "ScenarioFileError", r"run\.toml"),
    ("binary", "'\\x00\\x01\\x02'", "ScenarioFileError", r"run\.toml"),
]:
    case(f"scenario_file.{name}", "files", _TOML.format(text=text) + "tw.load_scenario(p)", error, pattern)
_CSV = "import tempfile, os\nd = tempfile.mkdtemp()\np = os.path.join(d, 'log.csv')\nopen(p, 'wb').write({data})\n"
for name, data, error, pattern in [
    ("bom", "'\\ufeffvelocity,torque\\n1,2\\n-1,-2\\n'.encode()", None, r"velocity"),
    ("underscore", "b'velocity,torque\\n1_0,2\\n'", "FrictionDataError", r"not a number: '1_0'"),
    ("duplicate", "b'velocity,torque,velocity\\n1,2,3\\n'", "FrictionDataError", r"'velocity' appears more than once"),
    ("empty", "b''", "FrictionDataError", r"empty"),
    ("header_only", "b'velocity,torque\\n'", "FrictionDataError", r"a header but no samples"),
    ("ragged", "b'velocity,torque\\n1,2,3\\n'", "FrictionDataError", r"line 2: 3 values for 2 columns"),
    ("latin1", "'velocity,torque\\n1,2\\n\\xe9,3\\n'.encode('latin-1')", "FrictionDataError", r"cannot read"),
]:
    tail = "result = tw.friction.load_friction_data(p)" if error is None else "tw.friction.load_friction_data(p)"
    case(f"friction_file.{name}", "files", _CSV.format(data=data) + tail, error, pattern)
case("friction_file.zero_device", "files", "tw.friction.load_friction_data('/dev/zero')", "FrictionDataError",
     r"not a regular file \(a character device\)")

# --- Threads and shared objects ------------------------------------------------------------
case("threads.one_scenario", "threads",
     "s = tw.paper_scenario()\ns.options.duration = 1.0\nserial = tw.simulate(s).q.copy()\nout = [None] * 4\n"
     "def run(i): out[i] = tw.simulate(s).q.copy()\n"
     "ts = [threading.Thread(target=run, args=(i,)) for i in range(4)]\n[t.start() for t in ts]; [t.join() for t in ts]\n"
     "result = all(np.array_equal(o, serial) for o in out)", None, r"^True$")
case("threads.mutate_during_run", "threads",
     "s = tw.paper_scenario()\ns.options.duration = 2.0\nserial = tw.simulate(s).q.copy()\nout = []\n"
     "t = threading.Thread(target=lambda: out.append(tw.simulate(s).q.copy()))\nt.start()\n"
     "for i in range(200): s.options.sensor_faults = [tw.SensorFault(coordinate=1, start_time=0.5, mode='nan')] if i % 2 else []\n"
     "t.join()\ns.options.sensor_faults = []\nresult = np.array_equal(out[0], serial)", None, r"^True$")
