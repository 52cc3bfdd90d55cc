"""Phase timings of one process (CPU seconds of all threads and wall seconds), for bench/.

Off (every call a no-op) unless the environment variable ``TM_PROFILE`` names a JSON file.
Then :func:`phase` records the named phases of a run — exclusive times: a phase nested in
another is not counted twice — and :func:`write` writes them to that file, in the order
they first ran, as ``{"phases": [[name, cpu_s, wall_s], ...], "cpu_s": …, "wall_s": …}``
(``cpu_s``/``wall_s``: the process's totals since it started, when written).  A phase run
several times (the windows of a point-to-point search) adds up under its name.
:func:`gap` records everything not yet attributed since the process started (e.g. QGIS's
start-up before the algorithm runs).  bench/bench_route_process.py prints the breakdown.
"""

from __future__ import annotations

import contextlib
import json
import os
import time
from typing import Dict, List

ENV = "TM_PROFILE"

_PATH = os.environ.get(ENV) or None
_ORDER: List[str] = []
_CPU: Dict[str, float] = {}
_WALL: Dict[str, float] = {}
_STACK: List[List[float]] = []  # per open phase: [child cpu, child wall]


def enabled() -> bool:
    return _PATH is not None


def _process_wall_s() -> float:
    """Wall seconds since this process started (Linux /proc; else since this module's import)."""
    try:
        with open("/proc/self/stat") as f:
            start_ticks = float(f.read().rsplit(")", 1)[1].split()[19])
        with open("/proc/uptime") as f:
            uptime = float(f.read().split()[0])
        return uptime - start_ticks / os.sysconf("SC_CLK_TCK")
    except (OSError, ValueError, IndexError):
        return time.perf_counter() - _T0


_T0 = time.perf_counter()


def _add(name: str, cpu: float, wall: float) -> None:
    if name not in _CPU:
        _ORDER.append(name)
        _CPU[name] = _WALL[name] = 0.0
    _CPU[name] += cpu
    _WALL[name] += wall


@contextlib.contextmanager
def phase(name: str):
    """Time the block as phase ``name`` (exclusive of the phases nested in it)."""
    if _PATH is None:
        yield
        return
    _add(name, 0.0, 0.0)  # listed in the order the phases start
    c0, w0 = time.process_time(), time.perf_counter()
    _STACK.append([0.0, 0.0])
    try:
        yield
    finally:
        cpu, wall = time.process_time() - c0, time.perf_counter() - w0
        child = _STACK.pop()
        _add(name, cpu - child[0], wall - child[1])
        if _STACK:
            _STACK[-1][0] += cpu
            _STACK[-1][1] += wall


def gap(name: str) -> None:
    """Record as ``name`` the process's CPU and wall time not yet in any phase (outside phases only)."""
    if _PATH is None or _STACK:
        return
    _add(name, max(0.0, time.process_time() - sum(_CPU.values())),
         max(0.0, _process_wall_s() - sum(_WALL.values())))


def phases() -> List[List]:
    return [[n, _CPU[n], _WALL[n]] for n in _ORDER]


def write() -> None:
    """Write the phases so far to the file of ``TM_PROFILE`` (nothing when it is not set)."""
    if _PATH is None:
        return
    with open(_PATH, "w") as f:
        json.dump({"phases": phases(), "cpu_s": time.process_time(), "wall_s": _process_wall_s()}, f)
