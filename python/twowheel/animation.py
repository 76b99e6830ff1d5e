"""A GIF of a run: the robot as a stick figure over the floor, the floor's reaction as an arrow.

:func:`animate` draws, at frames spaced ``speed / fps`` s of simulated time apart, the floor
profile (filled under its height), the wheel (a circle of radius R with a spoke at the wheel's
absolute angle φ = θw + θ0), the body and the three arm links through
:meth:`RobotModel.mass_positions`, the point masses as dots, and the floor's reaction on the
wheel (``result.floor_force``) as an arrow from the contact point, 1 m of arrow per
:data:`FORCE_PER_METRE` N. :func:`frame_geometry` returns what one frame draws, without
drawing, so the geometry can be tested on its own.

Matplotlib draws on its Agg canvas (no pyplot, no change to the global backend); Pillow, which
ships with matplotlib, writes the GIF. The file is written through :func:`atomic_path`: an
interrupted or failed render leaves no file (and an existing one as it was).
"""

from __future__ import annotations

import math
import numbers
from pathlib import Path
from typing import Any

import numpy as np

from ._core import CentrePath, CentrePathPoint, RobotModel
from ._files import atomic_path
from .simulation import Scenario, SimulationResult

FORCE_PER_METRE = 500.0
"""N of floor reaction per m of drawn arrow."""

FIGURE_SIZE = (6.0, 4.0)
"""The GIF's figure size, inches (at :data:`DPI`: 480 × 320 pixels)."""

DPI = 80
"""Pixels per inch of the GIF."""

MAX_FPS = 100.0
"""GIF frame delays are whole hundredths of a second, so at most 100 frames per second."""

_AXES_BOX = (0.10, 0.12, 0.98, 0.91)
"""The axes' (left, bottom, right, top) in figure fractions, fixed so frames never re-layout."""


class _Geometry:
    """What a run's frames draw, with the model and the wheel-centre path built once."""

    def __init__(self, result: SimulationResult, scenario: Scenario):
        if not isinstance(result, SimulationResult):
            raise TypeError(f"result must be a SimulationResult, got {type(result).__name__}")
        if not isinstance(scenario, Scenario):
            raise TypeError(f"scenario must be a Scenario, got {type(scenario).__name__}")
        self.result = result
        self.robot = scenario.plant.robot
        self.radius = float(self.robot.wheel_radius)
        self.model = RobotModel(self.robot)
        self.floor = scenario.floor
        self.path = CentrePath(scenario.floor, self.radius)
        self.samples = len(result.time)

    def index(self, k: Any) -> int:
        """``k`` as a sample index in [0, n) (negative counts from the end, as numpy does)."""
        if isinstance(k, bool) or not isinstance(k, numbers.Integral):
            raise TypeError(f"k must be an integer sample index, got {type(k).__name__}")
        n, index = self.samples, int(k)
        if not -n <= index < n:
            raise ValueError(f"k must be a sample index in [{-n}, {n}), got {k}")
        return index % n

    def at(self, k: int) -> dict[str, Any]:
        result = self.result
        q = result.q[k]
        centre = np.array(result.wheel_centre[k], dtype=float)
        wheel_angle = float(q[0] + q[1])
        point = CentrePathPoint()
        point.position = centre
        links = np.asarray(self.model.mass_positions(q, point), dtype=float)
        # The path's tangent dc/dφ points forward; its normal, turned a quarter counter-clockwise
        # in (x, z), points up, away from the floor. The wheel touches the floor R below the
        # axle along it (at an edge the path is an arc about the corner, so this is the corner).
        tangent = np.asarray(self.path.at(wheel_angle).tangent, dtype=float)
        normal = np.array([-tangent[1], tangent[0]]) / math.hypot(tangent[0], tangent[1])
        contact = centre - self.radius * normal
        return {
            "time": float(result.time[k]),
            "wheel_centre": centre,
            "wheel_radius": self.radius,
            "wheel_angle": wheel_angle,
            "spoke_end": centre + self.radius * np.array([math.sin(wheel_angle), math.cos(wheel_angle)]),
            "links": links,
            "floor_normal": normal,
            "contact_point": contact,
            "floor_force": np.array(result.floor_force[k], dtype=float),
            "force_arrow": np.array(result.floor_force[k], dtype=float) / FORCE_PER_METRE,
            "wedged": bool(result.wedged[k]),
        }


def frame_geometry(result: SimulationResult, scenario: Scenario, k: int) -> dict[str, Any]:
    """What the animation draws at sample ``k`` of ``result`` (the run of ``scenario``).

    Returns a dict:

    - ``time``: t_k, s.
    - ``wheel_centre``: (2,) the axle's (x, z), m; ``wheel_radius``: R, m.
    - ``wheel_angle``: the wheel's absolute angle φ = θw + θ0, rad (positive clockwise as the
      paper draws, so positive rolls forward); ``spoke_end``: (2,) m, the rim point
      ``centre + R (sin φ, cos φ)`` (straight up at φ = 0).
    - ``links``: (5, 2) m, the stick figure's points: wheel centre, body mass (= shoulder),
      link 1, 2, 3 tips (each a point mass but the first).
    - ``floor_normal``: (2,) unit normal of the wheel-centre path at the axle, pointing up.
    - ``contact_point``: (2,) m, ``centre − R · floor_normal``, where the wheel touches the floor.
    - ``floor_force``: (2,) N, the floor's reaction on the wheel; ``force_arrow``: (2,) m, the
      drawn arrow, ``floor_force / FORCE_PER_METRE``, from the contact point.
    - ``wedged``: whether the wheel sat in a kink.
    """
    geometry = _Geometry(result, scenario)
    return geometry.at(geometry.index(k))


def _positive_finite(name: str, value: Any, upper: float = math.inf) -> float:
    """``value`` as a float in (0, upper]: TypeError if it is not a number, else ValueError."""
    bound = f"in (0, {upper:g}]" if math.isfinite(upper) else "> 0"
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a finite number {bound}, got {type(value).__name__} {value!r}")
    number = float(value)
    if not (math.isfinite(number) and 0 < number <= upper):
        raise ValueError(f"{name} must be a finite number {bound}, got {value!r}")
    return number


def _checked_frame_options(fps: Any, speed: Any, max_frames: Any) -> tuple[float, float]:
    """``fps`` and ``speed`` as floats, ``max_frames`` checked; TypeError or ValueError naming them."""
    fps = _positive_finite("fps", fps, MAX_FPS)
    speed = _positive_finite("speed", speed)
    if max_frames is not None:
        if isinstance(max_frames, bool) or not isinstance(max_frames, numbers.Integral):
            raise TypeError(f"max_frames must be an integer >= 1 or None, got {type(max_frames).__name__} {max_frames!r}")
        if max_frames < 1:
            raise ValueError(f"max_frames must be an integer >= 1 or None, got {max_frames!r}")
    return fps, speed


def check_animation_options(path: str | Path, *, fps: float = 25, speed: float = 1.0,
                            max_frames: int | None = None) -> Path:
    """The checks :func:`animate` makes of its path and options, for a caller that wants them
    before the run it will animate (``twowheel animate``). Returns ``path`` as a Path.

    Parameters
    ----------
    path : str or Path
        The GIF to write (it must end in .gif).
    fps : float, optional
        Frames per second of the GIF, in (0, MAX_FPS].
    speed : float, optional
        Simulated seconds per second of playback, > 0.
    max_frames : int or None, optional
        At most this many frames (>= 1), or no limit.

    Raises
    ------
    ValueError
        ``path`` not ending in .gif, or a bad ``fps``, ``speed`` or ``max_frames`` (named).
    TypeError
        ``fps``, ``speed`` or ``max_frames`` not a number.
    """
    target = Path(path)
    if target.suffix.lower() != ".gif":
        raise ValueError(f"path must end in .gif, got {str(path)!r}")
    _checked_frame_options(fps, speed, max_frames)
    return target


def frame_indices(result: SimulationResult, *, fps: float = 25, speed: float = 1.0, max_frames: int | None = None) -> np.ndarray:
    """Sample indices of the frames, (m,) int; the options are keyword-only.

    Frames are ``speed / fps`` s of simulated time apart from the first sample, plus the last
    sample when the spacing does not land on it (so the last frame shows how the run ended).
    With ``max_frames`` and more frames than that, ``max_frames`` frames are spread evenly over
    the whole run instead (the GIF then plays faster than ``speed``).

    Parameters
    ----------
    result : SimulationResult
        The run to animate (its ``time``, s).
    fps : float, optional
        Frames per second of the GIF (> 0).
    """
    fps, speed = _checked_frame_options(fps, speed, max_frames)
    time = np.asarray(result.time, dtype=float)
    n = len(time)
    if n == 0:
        raise ValueError("result has no samples")
    span = float(time[-1] - time[0])
    spacing = speed / fps
    count = int(math.floor(span / spacing + 1e-9)) + 1
    times = time[0] + spacing * np.arange(count)
    indices = np.clip(np.searchsorted(time, times - 1e-9), 0, n - 1)
    sample = span / (n - 1) if n > 1 else 0.0
    if indices[-1] != n - 1 and time[-1] - time[indices[-1]] > 0.5 * sample:
        indices = np.append(indices, n - 1)
    if max_frames is not None and len(indices) > max_frames:
        indices = np.unique(np.rint(np.linspace(0, n - 1, int(max_frames))).astype(int))
    return indices.astype(int)


def _outcome_text(result: SimulationResult) -> str:
    if result.outcome == "fell":
        return f"fell at {result.fall_time:.2f} s"
    if result.outcome == "left_floor":
        return f"wheel left the floor at {result.left_floor_time:.2f} s"
    return "completed"


def _make_writer(fps: float):
    from matplotlib.animation import PillowWriter

    class _GifWriter(PillowWriter):
        """PillowWriter that names the format (the temporary file's suffix is not .gif) and
        keeps frames as palette images (a third of the memory of RGB)."""

        def grab_frame(self, **savefig_kwargs):
            super().grab_frame(**savefig_kwargs)
            self._frames[-1] = self._frames[-1].convert("RGB").quantize(colors=256)

        def finish(self):
            self._frames[0].save(
                self.outfile, format="GIF", save_all=True, append_images=self._frames[1:],
                duration=int(round(1000 / self.fps)), loop=0,
            )

    # matplotlib's stubs say int; the rate is only divided, and a float rate is documented here.
    return _GifWriter(fps=fps)  # type: ignore[arg-type]


def animate(
    result: SimulationResult,
    scenario: Scenario,
    path: str | Path,
    *,
    fps: float = 25,
    speed: float = 1.0,
    max_frames: int | None = None,
    progress: bool = False,
) -> Path:
    """Write a GIF of ``result`` (the run of ``scenario``) to ``path``; return the path.

    The options after ``path`` are keyword-only: ``animate(result, scenario, "run.gif", fps=10)``.

    Parameters
    ----------
    result, scenario : SimulationResult, Scenario
        The run and what it ran (its robot's dimensions and floor are drawn).
    path : str or Path
        The GIF, ending in ``.gif``; the folder is created if needed.
    fps : float
        Frames per second of the GIF, in (0, 100] (delays are rounded to 10 ms).
    speed : float
        Simulated seconds per second of playback: frames are ``speed / fps`` s of the run apart.
    max_frames : int or None
        At most this many frames, spread over the whole run (see :func:`frame_indices`).
    progress : bool
        A tqdm progress bar of the frames drawn (shown once drawing has taken a second).

    The view is 6 × 4 in at 80 dpi with equal axes (x (m), z (m)); it holds the whole run when
    that fits, else follows the axle. The floor's reaction arrow is 1 m per
    :data:`FORCE_PER_METRE` N. Frames are kept in memory until written (about 150 kB each).

    Raises
    ------
    ValueError
        A bad ``fps``, ``speed``, ``max_frames`` or ``path`` (named in the message, with the
        value); nothing is written then.
    TypeError
        ``fps``, ``speed`` or ``max_frames`` not a number, ``result`` or ``scenario`` of the
        wrong type.
    """
    target = check_animation_options(path, fps=fps, speed=speed, max_frames=max_frames)
    geometry = _Geometry(result, scenario)
    indices = frame_indices(result, fps=fps, speed=speed, max_frames=max_frames)
    fps = float(fps)
    frames = [geometry.at(int(k)) for k in indices]

    import matplotlib
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.patches import Circle

    radius = geometry.radius
    robot = geometry.robot
    reach = radius + robot.body_length + sum(robot.link_lengths)
    points = np.concatenate([f["links"] for f in frames] + [np.array([f["contact_point"] for f in frames])])
    tips = np.array([f["contact_point"] + f["force_arrow"] for f in frames])

    # A fixed window: equal axes, as wide as the axes box allows for the robot's height.
    left, bottom, right, top = _AXES_BOX
    box_ratio = (FIGURE_SIZE[0] * (right - left)) / (FIGURE_SIZE[1] * (top - bottom))
    x_low, x_high = float(points[:, 0].min()), float(points[:, 0].max())
    # The floor every mm (steps look vertical), at most 200 000 points, two reaches beyond the run.
    floor_span = x_high - x_low + 4 * reach
    floor_x = np.linspace(x_low - 2 * reach, x_high + 2 * reach, int(np.clip(floor_span / 1e-3, 2000, 200_000)))
    floor_z = np.asarray(geometry.floor.height(floor_x), dtype=float)
    z_low = min(float(floor_z.min()), float(points[:, 1].min()), float(tips[:, 1].min())) - 0.15 * reach
    z_high = max(float(points[:, 1].max()), float(tips[:, 1].max())) + 0.3 * reach
    height = z_high - z_low
    width = height * box_ratio
    whole_run = x_high - x_low + 0.4 * reach <= width
    if whole_run:
        centre_x = 0.5 * (x_low + x_high)
    else:
        # Follow the axle, slightly ahead of it so the arm stays in view.
        follow = np.array([f["wheel_centre"][0] for f in frames])

    fig = Figure(figsize=FIGURE_SIZE, dpi=DPI)
    FigureCanvasAgg(fig)
    fig.subplots_adjust(left=left, bottom=bottom, right=right, top=top)
    ax = fig.add_subplot()
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_title(result.name, fontsize=10)
    ax.set_ylim(z_low, z_high)
    ax.fill_between(floor_x, z_low - height, floor_z, color="#c8b08a", edgecolor="#6b5a3e", linewidth=1.0, zorder=1)

    wheel = Circle((0, 0), radius, facecolor="#d9d9d9", edgecolor="#333333", linewidth=1.5, zorder=2)
    ax.add_patch(wheel)
    (spoke,) = ax.plot([], [], color="#333333", linewidth=1.5, zorder=3)
    (sticks,) = ax.plot([], [], color="#1f4e9c", linewidth=2.5, solid_capstyle="round", zorder=4)
    (masses,) = ax.plot([], [], "o", color="#c0392b", markersize=6, zorder=5, label="point masses")
    (contact,) = ax.plot([], [], "o", color="black", markersize=3, zorder=6)
    arrow = ax.quiver([0.0], [0.0], [0.0], [0.0], angles="xy", scale_units="xy", scale=1.0, color="#2e8b57",
                      width=0.006, zorder=7, label=f"floor's reaction (1 m = {FORCE_PER_METRE:g} N)")
    ax.legend(loc="upper right", fontsize=7, framealpha=0.8)
    clock = ax.text(0.02, 0.96, "", transform=ax.transAxes, va="top", fontsize=9, family="monospace")
    ending = ax.text(0.02, 0.89, "", transform=ax.transAxes, va="top", fontsize=10, weight="bold",
                     bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.8, "pad": 1.5})

    def draw(j: int, frame: dict[str, Any]) -> None:
        c = frame["wheel_centre"]
        wheel.center = (c[0], c[1])
        spoke.set_data([c[0], frame["spoke_end"][0]], [c[1], frame["spoke_end"][1]])
        links = frame["links"]
        sticks.set_data(links[:, 0], links[:, 1])
        masses.set_data(links[1:, 0], links[1:, 1])
        p = frame["contact_point"]
        contact.set_data([p[0]], [p[1]])
        arrow.set_offsets([p])
        arrow.set_UVC([frame["force_arrow"][0]], [frame["force_arrow"][1]])
        wedged = "  wedged" if frame["wedged"] else ""
        clock.set_text(f"t = {frame['time']:6.2f} s{wedged}")
        ending.set_text(_outcome_text(result) if j == len(frames) - 1 else "")
        mid = centre_x if whole_run else follow[j] + 0.15 * reach
        ax.set_xlim(mid - 0.5 * width, mid + 0.5 * width)

    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=len(frames), unit="frame", desc=f"animate {target.name}", delay=1.0)
    writer = _make_writer(fps)
    try:
        with atomic_path(target) as tmp:
            with matplotlib.rc_context({"savefig.bbox": None, "savefig.facecolor": "white"}):
                writer.setup(fig, tmp, dpi=DPI)
                for j, frame in enumerate(frames):
                    draw(j, frame)
                    writer.grab_frame()
                    if bar is not None:
                        bar.update(1)
                writer.finish()
    finally:
        if bar is not None:
            bar.close()
    return target
