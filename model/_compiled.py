"""What the compiled kernels of the model share: importing numba, and importing a kernel module lazily.

The route solver (:mod:`model.route._numba_kernels`) and the hydrology (:mod:`model.hydrology._kernels`)
both use numba when it is importable and fall back (or refuse) without it; importing numba costs
≈ 0.2 s, paid by the first search or wetness run instead of by loading the plugin
(:class:`LazyModule`).  Nothing QGIS here.
"""

from __future__ import annotations

import importlib
import warnings

__all__ = ["LazyModule", "import_numba"]


def import_numba():
    """The numba module, or None when it cannot be imported (any failure means "no numba").

    llvmlite (numba ≤ 0.56) calls ``importlib.resources.path()`` at import, deprecated since
    Python 3.11: a DeprecationWarning that every ``qgis_process`` run would print.  Only that one is
    silenced."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="path is deprecated", category=DeprecationWarning,
                                module=r"llvmlite\.")
        try:  # pragma: no cover - depends on the environment
            import numba
        except Exception:  # noqa: BLE001 - any import failure means "no numba"
            return None
    return numba


class LazyModule:
    """The module ``name`` (relative to ``package``), imported on first attribute access."""

    def __init__(self, name: str, package: str | None = None):
        object.__setattr__(self, "_name", name)
        object.__setattr__(self, "_package", package)

    def _module(self):
        return importlib.import_module(object.__getattribute__(self, "_name"),
                                       object.__getattribute__(self, "_package"))

    def __getattr__(self, attr):
        return getattr(self._module(), attr)

    def __setattr__(self, attr, value):  # (tests patch kernels through it)
        setattr(self._module(), attr, value)
