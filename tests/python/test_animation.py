"""The GIF of a run: what a frame draws is the robot's true geometry (link lengths, the wheel on
the floor), the GIF is valid with the expected frames, bad arguments are refused by name, and a
failed render leaves no file behind."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import twowheel as tw
from twowheel import animation, experiment


@pytest.fixture(scope="module")
def flat_run():
    """The paper's robot balancing on the flat floor, 2 s."""
    scenario = tw.paper_scenario()
    options = scenario.options
    options.duration = 2.0
    scenario.options = options
    scenario.environment = tw.FreeFloor()
    return scenario, tw.simulate(scenario)


@pytest.fixture(scope="module")
def carpet_run():
    """The compliant wheel driving over the two 1 cm carpets, the whole run, with the design
    before issue 15, which gets over them (the default stops at the first edge), on rigid rolling
    by name (the frames are checked against its geometry: the wheel on the floor's surface; the
    default compliant contact presses it 2.25 mm in)."""
    scenario = experiment.crossing_scenario("compliant", design="cart_model",
                                            contact=tw.ContactParams(compliant=False))
    return scenario, tw.simulate(scenario)


@pytest.fixture(scope="module")
def short_carpet_run():
    scenario = experiment.crossing_scenario("compliant", duration=2.0)
    return scenario, tw.simulate(scenario)


def _sample_indices(result, count=40):
    return np.unique(np.linspace(0, len(result.time) - 1, count).astype(int))


def _check_links_and_wheel(scenario, frame):
    robot = scenario.plant.robot
    links = frame["links"]
    assert links.shape == (5, 2)
    np.testing.assert_allclose(links[0], frame["wheel_centre"], atol=1e-12)
    lengths = np.linalg.norm(np.diff(links, axis=0), axis=1)
    np.testing.assert_allclose(lengths, [robot.body_length, *robot.link_lengths], rtol=1e-12, atol=1e-12)
    assert frame["wheel_radius"] == robot.wheel_radius
    np.testing.assert_allclose(np.linalg.norm(frame["spoke_end"] - frame["wheel_centre"]), robot.wheel_radius, rtol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(frame["floor_normal"]), 1.0, rtol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(frame["contact_point"] - frame["wheel_centre"]), robot.wheel_radius, rtol=1e-12)
    np.testing.assert_allclose(frame["force_arrow"] * animation.FORCE_PER_METRE, frame["floor_force"], rtol=1e-12)


def test_flat_floor_frames_are_the_models_geometry_with_the_wheel_on_the_floor(flat_run):
    scenario, result = flat_run
    model = tw.RobotModel(scenario.plant.robot)
    radius = scenario.plant.robot.wheel_radius
    for k in _sample_indices(result):
        frame = animation.frame_geometry(result, scenario, int(k))
        _check_links_and_wheel(scenario, frame)
        # On a flat floor the drawing is the flat model's positions exactly.
        np.testing.assert_allclose(frame["links"], model.mass_positions(result.q[k]), atol=1e-12)
        assert frame["time"] == result.time[k]
        phi = result.q[k, 0] + result.q[k, 1]
        assert frame["wheel_angle"] == pytest.approx(phi, abs=1e-15)
        np.testing.assert_allclose(frame["spoke_end"] - frame["wheel_centre"], radius * np.array([math.sin(phi), math.cos(phi)]), atol=1e-15)
        np.testing.assert_allclose(frame["floor_normal"], [0.0, 1.0], atol=1e-12)
        contact = frame["contact_point"]
        assert abs(contact[1] - scenario.floor.height([contact[0]])[0]) < 1e-6
        assert frame["wheel_centre"][1] == pytest.approx(radius, abs=1e-6)


def test_carpet_frames_keep_the_links_and_put_the_wheel_on_the_level_floor(carpet_run):
    scenario, result = carpet_run
    radius = scenario.plant.robot.wheel_radius
    edges = np.array([f["start"] for f in scenario.floor.features])
    rolling_speed = np.abs(result.dq[:, 0] + result.dq[:, 1]) * radius
    x = result.wheel_centre[:, 0]
    # Level parts: the wheel touches a step's corner only with its axle within √(h(2R − h)) of
    # the edge (6.2 cm for these 1 cm carpets); 1 cm more keeps clear of it.
    height = max(abs(f["height"]) for f in scenario.floor.features)
    reach = math.sqrt(height * (2 * radius - height)) + 0.01
    level = np.min(np.abs(x[:, None] - edges[None, :]), axis=1) > reach
    rolling_on_level = np.flatnonzero(level & (rolling_speed > 0.02))
    on_carpet = rolling_on_level[result.wheel_centre[rolling_on_level, 1] > radius + 0.005]
    assert len(rolling_on_level) > 100 and len(on_carpet) > 100, "the run should roll on and between the carpets"
    picks = np.concatenate([rolling_on_level[:: max(1, len(rolling_on_level) // 30)], on_carpet[:: max(1, len(on_carpet) // 10)]])
    for k in picks:
        frame = animation.frame_geometry(result, scenario, int(k))
        _check_links_and_wheel(scenario, frame)
        contact = frame["contact_point"]
        floor_at_contact = scenario.floor.height([contact[0]])[0]
        assert abs(contact[1] - floor_at_contact) < 1e-6
        centre = frame["wheel_centre"]
        assert centre[1] - scenario.floor.height([centre[0]])[0] == pytest.approx(radius, abs=1e-6)
    # Anywhere on the run, crossing the edges too, the links keep their lengths.
    for k in _sample_indices(result, 60):
        _check_links_and_wheel(scenario, animation.frame_geometry(result, scenario, int(k)))


def test_frame_geometry_takes_numpy_like_indices_and_refuses_others(short_carpet_run):
    scenario, result = short_carpet_run
    n = len(result.time)
    np.testing.assert_array_equal(animation.frame_geometry(result, scenario, -1)["links"], animation.frame_geometry(result, scenario, n - 1)["links"])
    with pytest.raises(ValueError, match=rf"k must be a sample index in \[{-n}, {n}\), got {n}"):
        animation.frame_geometry(result, scenario, n)
    with pytest.raises(TypeError, match="k must be an integer"):
        animation.frame_geometry(result, scenario, 1.5)


def test_frames_are_spaced_by_speed_over_fps_and_end_on_the_last_sample(short_carpet_run):
    _, result = short_carpet_run
    n = len(result.time)
    assert result.time[-1] == pytest.approx(2.0)
    frames = animation.frame_indices(result, fps=10)
    assert len(frames) == 21
    np.testing.assert_allclose(result.time[frames], np.arange(21) * 0.1, atol=1e-9)
    np.testing.assert_allclose(np.diff(result.time[animation.frame_indices(result, fps=10, speed=2.0)]), 0.2, atol=1e-9)
    # 0.375 s apart: 0 ... 1.875 s, then the last sample so the end is shown.
    frames = animation.frame_indices(result, fps=4, speed=1.5)
    np.testing.assert_allclose(result.time[frames[:-1]], np.arange(6) * 0.375, atol=1e-9)
    assert frames[-1] == n - 1
    capped = animation.frame_indices(result, fps=10, max_frames=5)
    assert len(capped) == 5 and capped[0] == 0 and capped[-1] == n - 1


def test_animate_writes_a_gif_with_one_frame_per_sample_time(short_carpet_run, tmp_path):
    scenario, result = short_carpet_run
    out = tmp_path / "runs" / "crossing.gif"
    written = animation.animate(result, scenario, out, fps=10)
    assert written == out
    assert out.stat().st_size > 0
    with Image.open(out) as gif:
        assert gif.format == "GIF"
        assert gif.n_frames == round(result.time[-1] * 10) + 1 == 21
        assert gif.size == (480, 320)
        assert gif.info["duration"] == 100
    assert [p.name for p in out.parent.iterdir()] == ["crossing.gif"]


@pytest.mark.parametrize(
    "kwargs, error, match",
    [
        ({"fps": 0}, ValueError, r"fps must be a finite number in \(0, 100\], got 0"),
        ({"fps": -5.0}, ValueError, "fps must be .*got -5.0"),
        ({"fps": math.nan}, ValueError, "fps must be .*got nan"),
        ({"fps": math.inf}, ValueError, "fps must be .*got inf"),
        ({"fps": 500}, ValueError, "fps must be .*got 500"),
        ({"fps": "25"}, TypeError, "fps must be a finite number"),
        ({"speed": 0.0}, ValueError, "speed must be a finite number > 0, got 0.0"),
        ({"speed": -1}, ValueError, "speed must be .*got -1"),
        ({"speed": math.inf}, ValueError, "speed must be .*got inf"),
        ({"max_frames": 0}, ValueError, "max_frames must be an integer >= 1 or None, got 0"),
        ({"max_frames": 2.5}, TypeError, "max_frames must be an integer"),
        ({"path": "run.png"}, ValueError, "path must end in .gif, got '.*run.png'"),
        ({"path": "run"}, ValueError, "path must end in .gif"),
    ],
)
def test_bad_arguments_are_refused_by_name_and_write_nothing(short_carpet_run, tmp_path, kwargs, error, match):
    scenario, result = short_carpet_run
    kwargs = dict(kwargs)
    path = tmp_path / kwargs.pop("path", "run.gif")
    with pytest.raises(error, match=match):
        animation.animate(result, scenario, path, **kwargs)
    assert list(tmp_path.iterdir()) == []


def test_wrong_objects_are_type_errors(short_carpet_run, tmp_path):
    scenario, result = short_carpet_run
    with pytest.raises(TypeError, match="scenario must be a Scenario"):
        animation.animate(result, scenario.floor, tmp_path / "a.gif")
    with pytest.raises(TypeError, match="result must be a SimulationResult"):
        animation.frame_geometry(scenario, scenario, 0)
    with pytest.raises(TypeError, match="result must be a SimulationResult"):
        animation.animate(scenario, scenario, tmp_path / "a.gif")
    assert list(tmp_path.iterdir()) == []


def _failing_writer(monkeypatch, where):
    """Make the GIF writer fail: half-way through the frames, or after writing part of the file."""
    make_writer = animation._make_writer

    def broken(fps):
        writer = make_writer(fps)
        if where == "grab":
            grab = writer.grab_frame

            def grab_frame(**kwargs):
                if len(writer._frames) == 3:
                    raise RuntimeError("render failed")
                grab(**kwargs)

            writer.grab_frame = grab_frame
        else:

            def finish():
                Path(writer.outfile).write_bytes(b"GIF89a\x10\x00")
                raise OSError("disk full")

            writer.finish = finish
        return writer

    monkeypatch.setattr(animation, "_make_writer", broken)


@pytest.mark.parametrize("where, error", [("grab", RuntimeError), ("finish", OSError)])
def test_a_failed_render_leaves_no_file_and_no_temporary(short_carpet_run, tmp_path, monkeypatch, where, error):
    scenario, result = short_carpet_run
    _failing_writer(monkeypatch, where)
    # Five frames: the grab fails at the fourth, the finish after all of them.
    with pytest.raises(error):
        animation.animate(result, scenario, tmp_path / "run.gif", fps=10, max_frames=5)
    assert list(tmp_path.iterdir()) == []
    # An existing GIF is left as it was.
    existing = tmp_path / "old.gif"
    existing.write_bytes(b"old")
    with pytest.raises(error):
        animation.animate(result, scenario, existing, fps=10, max_frames=5)
    assert existing.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["old.gif"]


def test_the_last_frame_shows_the_outcome_and_the_arrow_is_drawn(short_carpet_run, tmp_path):
    scenario, result = short_carpet_run
    out = animation.animate(result, scenario, tmp_path / "short.gif", fps=10, speed=2.0, max_frames=4)
    with Image.open(out) as gif:
        assert gif.n_frames == 4
        gif.seek(gif.n_frames - 1)
        last = np.asarray(gif.convert("RGB"), dtype=int)
    # The reaction arrow's green (#2e8b57) is in the frame.
    assert np.any(np.all(np.abs(last - [0x2E, 0x8B, 0x57]) < 12, axis=-1))


def test_animate_with_a_progress_bar_writes_the_gif(short_carpet_run, tmp_path):
    scenario, result = short_carpet_run
    animation.animate(result, scenario, tmp_path / "p.gif", fps=10, max_frames=3, progress=True)
    assert (tmp_path / "p.gif").exists()
