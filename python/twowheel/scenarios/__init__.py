"""The example scenarios, shipped with the package.

The TOML files of the repository's ``scenarios/`` folder are installed here, so a pip-only user
has them too: ``twowheel simulate --list`` lists them and ``twowheel simulate NAME`` runs one.

Examples
--------
>>> from twowheel import scenarios
>>> "paper_force_injection" in scenarios.names()
True
>>> scenarios.path("carpet_steps").name
'carpet_steps.toml'
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

__all__ = ["names", "path"]


def _folder() -> Path:
    # An installed wheel is a folder on disk (scikit-build-core wheels are not zip-imported).
    return Path(str(resources.files(__name__)))


def names() -> list[str]:
    """The shipped scenarios' names, sorted.

    Returns
    -------
    list of str
        Each scenario's file name without ``.toml``, for :func:`path`.
    """
    return sorted(p.stem for p in _folder().glob("*.toml"))


def path(name: str) -> Path:
    """The TOML file of a shipped scenario.

    Parameters
    ----------
    name : str
        A name from :func:`names` (``"carpet_steps"``), with or without ``.toml``.

    Returns
    -------
    pathlib.Path
        The installed file, for :func:`twowheel.load_scenario`.

    Raises
    ------
    ValueError
        No shipped scenario has that name; the message lists those that exist.
    """
    if not isinstance(name, str):
        raise TypeError(f"name must be a str, got {type(name).__name__} {name!r}")
    stem = name[:-5] if name.endswith(".toml") else name
    known = names()
    if stem not in known:
        raise ValueError(f"no shipped scenario named {name!r}; the scenarios are: {', '.join(known)}")
    return _folder() / f"{stem}.toml"
