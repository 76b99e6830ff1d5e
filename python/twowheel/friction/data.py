"""Friction data from files: per-test averages, samples, or raw time series."""

from __future__ import annotations

import csv
import dataclasses
import math
import re
from pathlib import Path

import numpy as np

from .._files import unreadable_reason

# The largest friction log read, bytes: a day of 1 kHz samples of a few columns is ~100 MB.
MAX_FILE_BYTES = 1 << 30


class FrictionDataError(ValueError):
    """Friction data that cannot be used; the message names the file, the line and the problem."""


@dataclasses.dataclass(frozen=True)
class FrictionData:
    """Friction samples: ``velocity`` (rad/s) and ``torque`` (N·m), one entry per sample or per
    averaged constant-velocity test, and where they came from.

    Parameters
    ----------
    source : str, optional
        Where the samples came from (a file name, ``"data"``), for messages.
    """

    velocity: np.ndarray
    torque: np.ndarray
    source: str = "data"


def steady_segments(time, velocity, torque, *, window: float = 0.2, tolerance: float = 0.02,
                    min_speed: float = 1e-3, min_duration: float = 0.3,
                    source: str = "data") -> FrictionData:
    """Average each constant-velocity stretch of a raw log into one sample.

    A sample is steady when, over the ``window`` (s) that ends at it, the velocity stays within
    ``tolerance`` (relative to its mean, plus 1e-3 rad/s) of its mean; each run of steady samples
    faster than ``min_speed`` (rad/s) and longer than ``min_duration`` (s) becomes one
    (velocity, torque) pair, its means over the run less its first ``window`` (where a
    low-passed torque estimate is still settling). Shorter runs (a wobble through the tolerance
    while settling) are dropped.

    Parameters
    ----------
    time, velocity, torque : array_like, shape (n,)
        s (increasing), rad/s, N·m.
    source : str, optional
        What the log is called in error messages (a file name).
    """
    t = np.asarray(time, dtype=float)
    v = np.asarray(velocity, dtype=float)
    tau = np.asarray(torque, dtype=float)
    if not (t.shape == v.shape == tau.shape) or t.ndim != 1:
        raise FrictionDataError(f"{source}: time, velocity and torque must be 1-D of one length")
    for name, array in (("time", t), ("velocity", v), ("torque", tau)):
        bad = np.flatnonzero(~np.isfinite(array))
        if bad.size:
            raise FrictionDataError(f"{source}: {name}[{bad[0]}] must be finite, got {array[bad[0]]}")
    if t.size < 2 or np.any(np.diff(t) <= 0):
        raise FrictionDataError(f"{source}: time must increase strictly, with at least 2 samples")
    for name, value, low in (("window", window, "> 0"), ("tolerance", tolerance, ">= 0"),
                             ("min_speed", min_speed, ">= 0"), ("min_duration", min_duration, ">= 0")):
        if not (isinstance(value, (int, float, np.floating, np.integer)) and math.isfinite(value)
                and (value > 0 if low == "> 0" else value >= 0)):
            raise FrictionDataError(f"{name} must be a finite number {low}, got {value!r}")
    steady = np.zeros(t.size, dtype=bool)
    start = 0
    for k in range(t.size):
        while t[k] - t[start] > window:
            start += 1
        if t[k] - t[0] < window:
            continue
        segment = v[start : k + 1]
        mean = segment.mean()
        steady[k] = abs(mean) > min_speed and np.max(np.abs(segment - mean)) <= tolerance * abs(mean) + 1e-3
    velocities, torques = [], []
    k = 0
    while k < t.size:
        if not steady[k]:
            k += 1
            continue
        end = k
        while end + 1 < t.size and steady[end + 1] and np.sign(v[end + 1]) == np.sign(v[k]):
            end += 1
        if t[end] - t[k] >= min_duration:
            keep = slice(int(np.searchsorted(t, t[k] + window)), end + 1)
            velocities.append(v[keep].mean())
            torques.append(tau[keep].mean())
        k = end + 1
    return FrictionData(np.array(velocities), np.array(torques), source)


# A decimal number as a log writes it: Python's float() also takes "1_0" (as 10), " nan " and
# "infinity", which no logger means.
_DECIMAL = re.compile(r"[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?")


def _number(text: str, path: Path, line: int, column: str) -> float:
    stripped = text.strip()
    if stripped.lower() in ("nan", "+nan", "-nan", "inf", "+inf", "-inf", "infinity", "+infinity", "-infinity"):
        raise FrictionDataError(f"{path}, line {line}: column {column!r}: {stripped} is not a finite number")
    if not _DECIMAL.fullmatch(stripped):
        raise FrictionDataError(f"{path}, line {line}: column {column!r}: not a number: {text!r}")
    value = float(stripped)
    if math.isnan(value) or math.isinf(value):
        raise FrictionDataError(f"{path}, line {line}: column {column!r}: {text.strip()} is not a finite number")
    return value


def _columns(names, path: Path):
    names = [n.strip().lower() for n in names]
    repeated = sorted({n for n in names if n in ("time", "velocity", "torque") and names.count(n) > 1})
    if repeated:
        raise FrictionDataError(
            f"{path}, line 1: column{'s' if len(repeated) > 1 else ''} {', '.join(map(repr, repeated))} "
            f"appear{'s' if len(repeated) == 1 else ''} more than once (which one to read is ambiguous)"
        )
    missing = [c for c in ("velocity", "torque") if c not in names]
    if missing:
        raise FrictionDataError(
            f"{path}, line 1: missing column{'s' if len(missing) > 1 else ''} {', '.join(map(repr, missing))} "
            f"(the header has {', '.join(map(repr, names)) or 'nothing'})"
        )
    return names


def load_friction_data(path: str | Path, **segment_options) -> FrictionData:
    """Read friction data from a CSV or NPZ file.

    CSV: a header row, then one row per sample; columns ``velocity`` (rad/s) and ``torque``
    (N·m), in any order, other columns ignored. With a ``time`` column (s) the file is a raw log
    and its constant-velocity segments are found by :func:`steady_segments` (options passed
    through). NPZ: arrays with the same names.

    Parameters
    ----------
    path : str or pathlib.Path
        The CSV or NPZ file.
    **segment_options
        Options of :func:`steady_segments` for a raw log (``window``, ``tolerance``,
        ``min_speed``, ``min_duration``).

    Raises
    ------
    FrictionDataError
        An empty or unreadable file, a missing column, a non-numeric or non-finite value (with
        its line), or arrays of different lengths.
    """
    path = Path(path)
    reason = unreadable_reason(path, MAX_FILE_BYTES)
    if reason is not None:
        raise FrictionDataError(f"{path}: {reason}")
    if path.suffix.lower() == ".npz":
        try:
            with np.load(path, allow_pickle=False) as archive:
                arrays = {k.lower(): np.asarray(archive[k], dtype=float).ravel() for k in archive.files}
        except (OSError, ValueError) as error:
            raise FrictionDataError(f"{path}: not a readable NPZ file: {error}") from None
        _columns(list(arrays), path)
        lengths = {k: a.size for k, a in arrays.items() if k in ("time", "velocity", "torque")}
        if len(set(lengths.values())) > 1:
            raise FrictionDataError(f"{path}: arrays of different lengths: {lengths}")
        if arrays["velocity"].size == 0:
            raise FrictionDataError(f"{path}: empty (no samples)")
        for name in lengths:
            bad = np.flatnonzero(~np.isfinite(arrays[name]))
            if bad.size:
                raise FrictionDataError(f"{path}: {name}[{bad[0]}] is not a finite number")
        if "time" in arrays:
            return steady_segments(arrays["time"], arrays["velocity"], arrays["torque"], source=str(path), **segment_options)
        return FrictionData(arrays["velocity"], arrays["torque"], str(path))

    try:
        # utf-8-sig: a spreadsheet's CSV export often starts with a byte-order mark.
        with path.open(newline="", encoding="utf-8-sig") as handle:
            rows = list(csv.reader(handle))
    except (OSError, UnicodeDecodeError) as error:
        raise FrictionDataError(f"{path}: cannot read: {error}") from None
    numbered = [(i + 1, r) for i, r in enumerate(rows) if any(cell.strip() for cell in r)]
    if not numbered:
        raise FrictionDataError(f"{path}: empty file")
    header_line, header = numbered[0]
    names = _columns(header, path)
    if len(numbered) == 1:
        raise FrictionDataError(f"{path}: empty (a header but no samples)")
    wanted = [c for c in ("time", "velocity", "torque") if c in names]
    values: dict[str, list[float]] = {c: [] for c in wanted}
    for line, row in numbered[1:]:
        if len(row) != len(names):
            raise FrictionDataError(f"{path}, line {line}: {len(row)} values for {len(names)} columns")
        for c in wanted:
            values[c].append(_number(row[names.index(c)], path, line, c))
    arrays = {c: np.array(v) for c, v in values.items()}
    if "time" in arrays:
        return steady_segments(arrays["time"], arrays["velocity"], arrays["torque"], source=str(path), **segment_options)
    return FrictionData(arrays["velocity"], arrays["torque"], str(path))
