"""TOML scenarios: the examples load, defaults are the paper's, and every error names the file,
the line and the key."""

from pathlib import Path

import re
import numpy as np
import pytest

import twowheel as tw

EXAMPLES = sorted((Path(__file__).parents[2] / "scenarios").glob("*.toml"))


def test_there_are_example_scenarios():
    assert len(EXAMPLES) >= 2


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_every_example_loads_and_runs(path):
    scenario = tw.load_scenario(path)
    scenario.options.duration = 0.5
    result = tw.simulate(scenario)
    assert result.time.size == 501 and not result.fell


def test_an_empty_file_is_the_paper_scenario(tmp_path):
    path = tmp_path / "empty.toml"
    path.write_text("")
    scenario = tw.load_scenario(path)
    paper = tw.paper_scenario()
    assert scenario.plant == paper.plant and scenario.controller == paper.controller
    assert scenario.options == paper.options and scenario.name == "empty"


@pytest.mark.parametrize("table, kind, state", [
    ("", tw.ReferenceSpringDamperContact, (6000.0, 600.0, 4.5, 5.0)),  # no [environment]: the paper's
    ('[environment]\ntype = "paper_injection"\n', tw.ReferenceSpringDamperContact, (6000.0, 600.0, 4.5, 5.0)),
    ('[environment]\ntype = "reference_spring_damper"\nstiffness = 3000.0\nstart_time = 1.0\nsurface = 0.5\n',
     tw.ReferenceSpringDamperContact, (3000.0, 600.0, 1.0, 5.0, 0.5)),
    ('[environment]\ntype = "paper_injection_wall"\n', tw.SpringDamperContact, (6000.0, 600.0, 4.5, 5.0)),
    ('[environment]\ntype = "spring_damper"\ndamping = 300.0\n', tw.SpringDamperContact, (6000.0, 300.0, 4.5, 5.0)),
])
def test_the_environment_types_of_the_papers_obstacle(tmp_path, table, kind, state):
    path = tmp_path / "contact.toml"
    path.write_text(table)
    environment = tw.load_scenario(path).environment
    assert type(environment) is kind
    assert environment.__getstate__()[:len(state)] == state


def test_a_reference_contacts_bad_value_names_the_field(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('[environment]\ntype = "reference_spring_damper"\nstiffness = -1.0\n')
    with pytest.raises(tw.ScenarioFileError, match=r"environment.*stiffness.*-1"):
        tw.load_scenario(path)
    path.write_text('[environment]\ntype = "reference_spring_damper"\nradius = 0.2\n')
    with pytest.raises(tw.ScenarioFileError, match=r"line 3: environment.radius: unknown key"):
        tw.load_scenario(path)


def test_values_reach_the_objects(tmp_path):
    path = tmp_path / "custom.toml"
    path.write_text(
        """
name = "custom"
[robot]
body_mass = 12.0
[actuators.wheel]
current_limit = 25.0
friction = { coulomb = 0.5, viscous = 2.0 }
[controller]
dob_gain = 40.0
nominal_inertias = [0.6, 0.0, 0.0, 0.0]
[controller.balance]
natural_frequency = 8.0
damping_ratio = 1.0
[controller.compliance]
preset = "paper_experiment"
[controller.motion]
speed = -0.05
distance = inf
[environment]
type = "constant_force"
force = 3.0
start_time = 1.0
[simulation]
duration = 2.0
initial_q = [0, 0.02, 0.8, -1.4, 0.6]
[noise]
seed = 5
"""
    )
    s = tw.load_scenario(path)
    assert s.name == "custom" and s.plant.robot.body_mass == 12.0
    assert s.controller.model.body_mass == 12.0  # the controller's model follows the plant
    assert s.plant.actuators[0].current_limit == 25.0
    assert s.plant.actuators[0].friction == tw.JointFriction.symmetric(0.5, 2.0)
    assert s.controller.dob_gain == 40.0 and s.controller.nominal_inertias == (0.6, 0.0, 0.0, 0.0)
    expected = tw.BalanceGains.from_response(8.0, 1.0, 0.2, 0.125, 9.81)
    assert s.controller.balance == expected
    assert s.controller.compliance == tw.ComplianceParams.paper_experiment()
    assert s.controller.motion.speed == -0.05
    assert isinstance(s.environment, tw.ConstantWheelForce) and s.environment.force == 3.0
    np.testing.assert_array_equal(s.options.initial_q, [0, 0.02, 0.8, -1.4, 0.6])
    assert s.options.noise.seed == 5


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("[robot]\nbody_weight = 3.0\n", r"bad.toml, line 2: robot.body_weight: unknown key"),
        ("[robot]\n\nbody_mass = -3.0\n", r"bad.toml, line 3: robot.body_mass: body_mass must be a finite number > 0, got -3"),
        ("[robot]\nlink_masses = [1.0, 2.0]\n", r"line 2: robot.link_masses: link_masses must have 3 elements, got 2"),
        ("[robot]\nbody_mass = \"heavy\"\n", r"line 2: robot.body_mass: "),
        ("[controller]\ndob_gain = nan\n", r"line 2: controller.dob_gain: .*got nan|controller: dob_gain must be"),
        ("[controller.balance]\npreset = \"fast\"\n", r"line 2: controller.balance.preset: must be one of"),
        ("[controller.balance]\nnatural_frequency = 8.0\n", r"controller.balance.damping_ratio: missing"),
        ("[controller.motion]\nsped = 0.1\n", r"line 2: controller.motion.sped: unknown key"),
        ("[actuators.leg]\ncurrent_limit = 1.0\n", r"actuators.leg: unknown motor"),
        ("[actuators.wheel]\nfriction = { coulomb = 1.0, coulomb_pos = 2.0 }\n", r"give either coulomb or coulomb_pos"),
        ("[environment]\ntype = \"lava\"\n", r"line 2: environment.type: must be one of"),
        ("[environment]\ntype = \"constant_force\"\nstiffness = 1.0\n", r"line 3: environment.stiffness: unknown key for type 'constant_force'"),
        ("[simulation]\nplant_step = 0.0\n", r"line 2: simulation.plant_step: "),
        ("[simulation]\ninitial_q = [0, 0, 0]\n", r"simulation.initial_q: initial_q must have 5 elements, got 3"),
        ("[plant]\nx = 1\n", r"plant: unknown key"),
        ("robot = 3\n", r"robot: must be a table"),
        ("[robot\nbody_mass = 1\n", r"bad.toml: not valid TOML: .*line 1"),
    ],
)
def test_errors_name_the_file_line_and_key(tmp_path, text, message):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(tw.ScenarioFileError, match=message):
        tw.load_scenario(path)


def test_a_missing_file_is_named(tmp_path):
    with pytest.raises(tw.ScenarioFileError, match=r"nowhere.toml: no such file"):
        tw.load_scenario(tmp_path / "nowhere.toml")
    assert issubclass(tw.ScenarioFileError, ValueError)


@pytest.mark.parametrize(
    ("feature", "key", "line"),
    [
        ('kind = "step"\nstart = nan\nheight = 0.02', "floor[0].start", 3),
        ('kind = "step"\nstart = 1.0', "floor[0].height", 1),
        ('kind = "step"\nstart = 1.0\nheight = "a"', "floor[0].height", 4),
        ('kind = "ramp"\nstart = 1.0\nlength = -1.0\nrise = 0.1', "floor[0].length", 4),
        ('kind = "bump"\nstart = 1.0\nwidth = 0.6\nheight = 0.5', "floor[0].height", 5),
        ('kind = "step"\nstart = 1.0\nheight = 0.1\nextra = 1', "floor[0].extra", 5),
        ('kind = "hill"\nstart = 1.0', "floor[0].kind", 2),
        ('kind = "step"\nstart = 0.5\nheight = 0.01\n\n[[floor]]\nkind = "step"\nstart = 0.4\nheight = 0.01',
         "floor[1].start", 8),
    ],
)
def test_a_bad_floor_feature_is_named_by_its_key_and_line(tmp_path, feature, key, line):
    # The key is found by trying the feature with each value replaced by a good one, not by
    # reading the C++ message.
    path = tmp_path / "floor.toml"
    path.write_text(f"[[floor]]\n{feature}\n")
    with pytest.raises(tw.ScenarioFileError, match=rf"floor.toml, line {line}: {re.escape(key)}: "):
        tw.load_scenario(path)


class CountingProfile:
    """FloorProfile, counting the profiles built and the features they were built from."""

    def __init__(self, monkeypatch):
        self.builds = self.features = 0
        real = tw.FloorProfile

        def build(*args):
            self.builds += 1
            self.features += len(args[0]) if args else 0
            return real(*args)

        from twowheel import scenario_file

        monkeypatch.setattr(scenario_file._core, "FloorProfile", build)


def test_a_long_floor_is_built_once_and_a_bad_feature_found_by_bisection(tmp_path, monkeypatch):
    # 2000 steps: one profile of 2000 features (each rebuilt the profile before: 2e6 feature
    # builds); with the 1501st bad, a bisection of 12 prefix builds finds it, O(n log n).
    n = 2000
    good = "".join(f'[[floor]]\nkind = "step"\nstart = {0.5 + 0.01 * i:.2f}\nheight = 0.001\n\n' for i in range(n))
    path = tmp_path / "long.toml"
    path.write_text(good)
    counting = CountingProfile(monkeypatch)
    assert len(tw.load_scenario(path).floor.features) == n
    assert (counting.builds, counting.features) == (1, n)

    # A feature that does not fit where it goes (it starts inside the one before): found by
    # the bisection.
    lines = good.splitlines(keepends=True)
    bad_line = 5 * 1500 + 3  # floor[1500]'s start (5 lines a feature)
    lines[bad_line - 1] = "start = 0.10\n"
    path.write_text("".join(lines))
    counting = CountingProfile(monkeypatch)
    with pytest.raises(tw.ScenarioFileError, match=rf"long.toml, line {bad_line}: floor\[1500\]\.start: .*overlaps"):
        tw.load_scenario(path)
    assert counting.builds <= 3 + 2 * 12  # the whole, the bisection, the good prefix and the key's search
    assert counting.features < 40 * n

    # A feature invalid on its own (deeper than the floor's bounds) is found by its own check,
    # before any profile is built.
    lines = good.splitlines(keepends=True)
    bad_line = 5 * 1500 + 4  # floor[1500]'s height
    lines[bad_line - 1] = "height = -1e9\n"
    path.write_text("".join(lines))
    counting = CountingProfile(monkeypatch)
    with pytest.raises(tw.ScenarioFileError, match=rf"long.toml, line {bad_line}: floor\[1500\]\.height: "):
        tw.load_scenario(path)
    assert counting.builds == 0


@pytest.mark.parametrize("preset, build", [
    ("default", tw.PaperControllerConfig),
    ("robot_design", tw.PaperControllerConfig.robot_design),
    ("cart_model_design", tw.PaperControllerConfig.cart_model_design),
    ("paper_printed", tw.PaperControllerConfig.paper_printed),
])
def test_a_controller_preset_sets_the_whole_design_and_the_keys_then_change_it(tmp_path, preset, build):
    path = tmp_path / "s.toml"
    path.write_text(f'[controller]\npreset = "{preset}"\ndob_gain = 25.0\nobstacle_reference = "motion"\n'
                    '[controller.motion]\nspeed = 0.2\n')
    config = tw.load_scenario(path).controller
    expected = build()
    expected.model = tw.PlantParams.paper().robot
    expected.dob_gain = 25.0
    expected.obstacle_reference = "motion"
    expected.motion.speed = 0.2
    assert config == expected


def test_the_balance_presets_and_a_bad_controller_preset(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text('[controller.balance]\npreset = "cart_model"\n')
    assert tw.load_scenario(path).controller.balance == tw.BalanceGains.default_design()
    path.write_text('[controller.balance]\npreset = "default"\n')
    assert tw.load_scenario(path).controller.balance == tw.BalanceGains.robot_default()
    path.write_text('[controller]\npreset = "fast"\n')
    with pytest.raises(tw.ScenarioFileError, match=r"controller\.preset.*must be one of"):
        tw.load_scenario(path)
    path.write_text('[controller]\nobstacle_reference = "wheel"\n')
    with pytest.raises(tw.ScenarioFileError, match=r"controller\.obstacle_reference.*'acceleration', 'motion' or 'compliance'"):
        tw.load_scenario(path)


def test_the_shipped_scenarios_are_reached_from_the_package_alone():
    # In a fresh interpreter: the README's `twowheel.scenarios.path(name)` after `import twowheel`
    # alone (it was an AttributeError unless twowheel.scenarios had been imported).
    import subprocess
    import sys

    code = "import twowheel as tw; print(tw.scenarios.path('carpet_steps').name)"
    completed = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert completed.returncode == 0, completed.stderr
    assert completed.stdout.strip() == "carpet_steps.toml"
