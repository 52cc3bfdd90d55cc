"""horizontal_resistance reproduces the reference results stored in tests/unit/data/terrain_*.npz.

The fixtures were written by the original, straightforward implementation (commit db3a667,
tests/unit/data/make_terrain_fixtures.py) on seeded random 40×40 blocks covering every
branch: water with/without enough ice, +4 °C stop, frozen/unfrozen (and frost exactly at
the 5 cm threshold), every soil kind, NaN moisture/snow/frost/ice/obstacles, snow beyond
the 30 %/50 % limits with and without chains, forbidden and NaN disadvantage, nodata,
float codes with NaN, scalar and broadcast inputs, a user soil table (frictional soil with
cohesion, φ outside 20-40°, no liquid limit, SINKAGE) and parameter overrides.  Any
speed-up of the model must keep these numbers (rtol 1e-9, not bit for bit) and reason codes
(exactly).  tests/unit/test_effects_property.py holds the combined effects equal to a plain
cell-by-cell evaluation of the sub-models on random blocks.

The fixtures are of the paper's equations: the moisture relations added since (E between its range
and the buoyant γ of the Nγ term, docs/model.md "Moisture, E and the water table") are switched off
for them (:data:`PAPER_ONLY`); with the defaults the results differ from them only on soil cells
whose water content is not their soil's natural moisture (test below).
"""

from dataclasses import fields
from pathlib import Path

import numpy as np
import pytest

from terrain_mobility.model import terrain
from terrain_mobility.model.parameters import DEFAULTS
from terrain_mobility.model.soil import load_soil_table
from terrain_mobility.model.terrain import CellConditions, ResistanceResult, horizontal_resistance

from .data.make_terrain_fixtures import CASES, build

DATA = Path(__file__).resolve().parent / "data"
PAPER_ONLY = {"youngs_wet_share": 0.0, "youngs_dry_share": 0.0, "water_table_share": 0.0}
"""The parameters that switch the moisture relations beyond eq 3.21 off (E and γ as in the soil table)."""


def load(name, tmp_path, paper_only=True):
    """(machine, CellConditions, soils, params, the npz) of a fixture; the params without the moisture relations."""
    f = np.load(DATA / f"terrain_{name}.npz")
    machine, soils, params = build(str(f["machine"]), str(f["soils_csv"]), str(f["params"]), tmp_path)
    if paper_only:
        params = params.with_overrides(**PAPER_ONLY)
    cond = {}
    for fld in fields(CellConditions):
        v = f[f"in_{fld.name}"]
        cond[fld.name] = v.item() if v.ndim == 0 else v
    return machine, CellConditions(**cond), soils, params, f


def assert_matches_fixture(r, f):
    """Every output of ``r`` equals the fixture's: integers and flags exactly, the same inf/NaN
    positions, finite values within 1e-9 relative (not bit for bit: numpy builds and CPU features
    round differently, issue 16)."""
    for fld in fields(ResistanceResult):
        if fld.name == "components":  # off by default: not part of the fixtures (test_effects checks them)
            continue
        got, want = np.asarray(getattr(r, fld.name)), f[f"out_{fld.name}"]
        assert got.shape == want.shape, fld.name
        assert got.dtype == want.dtype, fld.name
        if want.dtype.kind in "biu":
            np.testing.assert_array_equal(got, want, err_msg=fld.name)
        else:
            np.testing.assert_array_equal(np.isnan(got), np.isnan(want), err_msg=fld.name)
            np.testing.assert_array_equal(np.isposinf(got), np.isposinf(want), err_msg=fld.name)
            np.testing.assert_allclose(got, want, rtol=1e-9, atol=0, err_msg=fld.name)


@pytest.mark.parametrize("chunk", [None, 97])
@pytest.mark.parametrize("name", sorted(CASES))
def test_reproduces_reference_fixture(name, chunk, tmp_path, monkeypatch):
    if chunk:  # internal row chunks (of 2 rows here) must not change anything
        monkeypatch.setattr(terrain, "_CHUNK_CELLS", chunk)
    machine, cond, soils, params, f = load(name, tmp_path)
    assert_matches_fixture(horizontal_resistance(machine, cond, soils, params), f)


@pytest.mark.parametrize("name", sorted(CASES))
def test_moisture_relations_change_only_cells_off_natural_moisture(name, tmp_path):
    # with the defaults, a cell's results differ from the paper's only where its own water content is given
    # and is not its soil's natural moisture (docs/model.md "Moisture, E and the water table")
    machine, cond, soils, params, f = load(name, tmp_path, paper_only=False)
    got = horizontal_resistance(machine, cond, soils, params)
    shape = f["out_reason"].shape
    codes = np.broadcast_to(np.asarray(cond.soil_code, float), shape)
    w = np.broadcast_to(np.asarray(cond.moisture_pct, float), shape)
    known = np.isfinite(codes) & (soils.index(np.where(np.isfinite(codes), codes, -1).astype(np.int64)) >= 0)
    nat = np.where(known, soils.lookup(np.where(known, codes, soils.codes[0]).astype(np.int64),
                                       "natural_moisture_pct"), np.nan)
    off_natural = known & ~np.isnan(w) & (w != nat) & ~np.broadcast_to(np.asarray(cond.water, bool), shape)
    differs = np.zeros(shape, bool)
    for fld in fields(ResistanceResult):
        if fld.name == "components":
            continue
        a, b = np.asarray(getattr(got, fld.name)), f[f"out_{fld.name}"]
        # floats as in assert_matches_fixture: within 1e-9 relative (numpy builds round differently, issue 16)
        same = (np.isclose(a, b, rtol=1e-9, atol=0) | (np.isnan(a) & np.isnan(b))) if a.dtype.kind == "f" else a == b
        differs |= ~np.broadcast_to(same, shape)
    assert not np.any(differs & ~off_natural)
    assert np.any(differs)  # the fixtures do have wet and dry cells: the relations act on them


@pytest.mark.parametrize("layout", ["fortran", "strided"])
def test_memory_layout_does_not_matter(layout, tmp_path):
    # the evaluation writes through flat views of its own arrays: Fortran-ordered or strided
    # inputs must give the results of C-ordered ones (within rounding: SIMD loops may differ)
    machine, given, soils, params, f = load("mixed", tmp_path)
    cond = {}
    for fld in fields(CellConditions):
        v = np.asarray(getattr(given, fld.name))
        if v.ndim == 2:
            v = np.asfortranarray(v) if layout == "fortran" else np.repeat(np.repeat(v, 2, 0), 2, 1)[::2, ::2]
        cond[fld.name] = v.item() if v.ndim == 0 else v
    assert_matches_fixture(horizontal_resistance(machine, CellConditions(**cond), soils, params), f)
    # and with the moisture relations (cells with their own E and γ, written through flat views)
    defaults = params.with_overrides(**{k: getattr(DEFAULTS, k) for k in PAPER_ONLY})
    c_ordered = horizontal_resistance(machine, given, soils, defaults)
    got = horizontal_resistance(machine, CellConditions(**cond), soils, defaults)
    assert_matches_fixture(got, {f"out_{fld.name}": np.asarray(getattr(c_ordered, fld.name))
                                 for fld in fields(ResistanceResult) if fld.name != "components"})


def test_chunked_errors_name_every_unknown_code(monkeypatch):
    # unknown codes in different internal chunks: the message lists all of them, as for one block
    monkeypatch.setattr(terrain, "_CHUNK_CELLS", 10)
    codes = np.full((8, 10), 3)
    codes[1, 2], codes[6, 9] = 99, 123
    with pytest.raises(ValueError, match="99, 123"):
        horizontal_resistance(terrain.Machine(), CellConditions(soil_code=codes), load_soil_table())
    codes = codes.astype(float)
    codes[1, 2], codes[6, 9] = 3.5, 4.25
    with pytest.raises(ValueError, match=r"\[3.5, 4.25\]"):
        horizontal_resistance(terrain.Machine(), CellConditions(soil_code=codes), load_soil_table())
