"""Reference comparison with GRASS r.cost (8 neighbours) and r.cost -k (16), issue 5 item 5.

On a flat DEM with uniform resistance every move costs F·h, which r.cost reproduces with
friction = F·Δx per cell (r.cost multiplies the mean friction of the two cells by the move
length in cell units).  Skipped where ``grass`` is not installed.
"""

import os
import shutil
import subprocess
import textwrap

import numpy as np
import pytest

from terrain_mobility.model import route as R

pytestmark = pytest.mark.skipif(shutil.which("grass") is None, reason="GRASS GIS not installed")

CELL = 10.0
F = 5.0


def write_ascii(path, a, cell):
    nr, nc = a.shape
    with open(path, "w") as f:
        f.write(f"ncols {nc}\nnrows {nr}\nxllcorner 0\nyllcorner 0\ncellsize {cell}\nNODATA_value -9999\n")
        np.savetxt(f, a, fmt="%.10g")


def read_ascii(path):
    with open(path) as f:
        lines = f.readlines()
    head = [ln for ln in lines[:6] if ln.split()[0].isalpha() or "_" in ln.split()[0]]
    nodata = [float(h.split()[1]) for h in head if h.lower().startswith("nodata")]
    a = np.loadtxt(lines[len(head):], ndmin=2)
    return np.where(a == nodata[0], np.nan, a) if nodata else a


def grass_rcost(tmp_path, friction, start_rc, knight):
    nr, nc = friction.shape
    write_ascii(tmp_path / "fric.asc", friction, CELL)
    x = (start_rc[1] + 0.5) * CELL
    y = (nr - start_rc[0] - 0.5) * CELL
    script = tmp_path / "run.sh"
    script.write_text(textwrap.dedent(f"""\
        set -e
        r.in.gdal -o input={tmp_path}/fric.asc output=fric --quiet
        g.region raster=fric
        r.cost {"-k" if knight else ""} input=fric output=acc start_coordinates={x},{y} --quiet
        r.out.gdal input=acc output={tmp_path}/acc.asc format=AAIGrid createopt=DECIMAL_PRECISION=10 --quiet
        """))
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
    env["PATH"] = "/usr/bin:/bin"
    subprocess.run(["grass", "--tmp-location", "XY", "--exec", "bash", str(script)],
                   check=True, capture_output=True, env=env, timeout=300)
    return read_ascii(tmp_path / "acc.asc")


@pytest.mark.parametrize("nb", [8, 16])
def test_flat_lattice_matches_grass_rcost(tmp_path, nb):
    shape, start = (21, 27), (10, 13)
    s = R.prepare_surface(np.zeros(shape), np.full(shape, F), (CELL, CELL), weight_kn=300.0,
                          net_power_kw=75.0, neighbours=nb)
    ours = R.accumulate(s, [start]).cost
    ref = grass_rcost(tmp_path, np.full(shape, F * CELL), start, knight=(nb == 16))
    # straight, diagonal and knight lattice lines from the start
    r0, c0 = start
    for n in range(1, 7):
        for dr, dc in [(0, 1), (1, 0), (1, 1), (-1, 1)] + ([(1, 2), (2, 1), (-2, 1)] if nb == 16 else []):
            r, c = r0 + n * dr, c0 + n * dc
            if 0 <= r < shape[0] and 0 <= c < shape[1]:
                assert ours[r, c] == pytest.approx(ref[r, c], rel=1e-6)
    # and the whole surface (both are exact shortest paths on the same lattice)
    np.testing.assert_allclose(ours, ref, rtol=1e-6)
