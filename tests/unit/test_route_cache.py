"""The compiled-kernel cache cannot break routing (issue 16): importing the model as ``model`` and
as ``terrain_mobility.model`` in turn both route (each import name has its own cache), a warm cache
is used, and a corrupted cache file falls back to compiling with a log line."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from terrain_mobility.model import route as R

ROOT = Path(__file__).resolve().parents[2]

SCRIPT = r"""
import json, sys
sys.path.insert(0, sys.argv[1] + "/scripts")
if sys.argv[2] == "model":
    sys.path.insert(0, sys.argv[1])
    from model import route as R
    from model.route import _numba_kernels as nk
else:
    from plugin_import import ensure_package_path
    ensure_package_path()
    from terrain_mobility.model import route as R
    from terrain_mobility.model.route import _numba_kernels as nk
import numpy as np
s = R.prepare_surface(np.zeros((6, 7)), np.full((6, 7), 10.0), (1.0, 1.0), weight_kn=300.0, net_power_kw=75.0)
acc = R.accumulate(s, [(1, 1)], engine="numba")
hits = sum(sum(nk.__dict__[k].stats.cache_hits.values()) for k in ("_dinitz_run", "_precompute_rowmajor"))
print(json.dumps({"cost": float(acc.cost[4, 5]), "hits": hits, "dir": str(nk.cache_dir()),
                  "module": nk.__name__}))
"""


def route_in_subprocess(name, cache):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache))
    proc = subprocess.run([sys.executable, "-c", SCRIPT, str(ROOT), name], env=env, capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout.strip().splitlines()[-1]), proc.stderr


@pytest.mark.skipif(not R.numba_available(), reason="numba not installed")
def test_two_import_names_one_cache_base_and_a_corrupted_cache(tmp_path):
    a, _ = route_in_subprocess("model", tmp_path)
    b, _ = route_in_subprocess("terrain_mobility", tmp_path)
    assert a["module"] == "model.route._numba_kernels"
    assert b["module"] == "terrain_mobility.model.route._numba_kernels"
    assert a["cost"] == b["cost"] and a["cost"] > 0
    assert a["dir"] != b["dir"] and Path(a["dir"]).is_relative_to(tmp_path)
    again, _ = route_in_subprocess("model", tmp_path)   # warm: loaded from its own cache
    assert again["hits"] > 0 and again["cost"] == a["cost"]
    for f in Path(a["dir"]).rglob("*.nb[ic]"):
        f.write_bytes(b"not a numba cache file")
    broken, err = route_in_subprocess("model", tmp_path)
    assert broken["cost"] == a["cost"]
    assert "compiled-kernel cache could not be used" in err


LAZY = r"""
import json, sys
sys.path.insert(0, sys.argv[1])
from model import hydrology, route
from model.route import search
before = "numba" in sys.modules
kernels = (search.nk.AVAILABLE, hydrology.K.AVAILABLE)  # the first use imports the kernel modules
print(json.dumps({"before": before, "after": "numba" in sys.modules, "available": kernels}))
"""


def test_numba_is_imported_by_the_first_kernel_use_not_by_the_model():
    """Loading the model (as the plugin does) does not import numba; the route and hydrology kernels
    import it when first used (model/_compiled.py)."""
    proc = subprocess.run([sys.executable, "-c", LAZY, str(ROOT)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    got = json.loads(proc.stdout.strip().splitlines()[-1])
    assert got == {"before": False, "after": True, "available": [True, True]}
