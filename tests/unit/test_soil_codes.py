"""Metsäkeskus soil codes and drainage states, and the moisture mapping from the DTW (issue 12 items 1, 3)."""

import math

import numpy as np
import pytest

from terrain_mobility.model import soil_codes
from terrain_mobility.model.errors import ModelInputError
from terrain_mobility.model.moisture import moisture_from_dtw_pct, wetness_fraction
from terrain_mobility.model.soil import load_soil_table

SOILS = load_soil_table()
ISSUE_CODES = [10, 11, 12, 20, 21, 22, 23, 24, 30, 31, 32, 40, 50, 60, 61, 62, 63, 64, 65, 66, 67, 70, 80]


def test_code_list_has_every_code_of_the_issue_mapped_to_the_soil_table():
    codes = soil_codes.load_code_list()
    assert list(codes.codes) == ISSUE_CODES
    assert set(int(c) for c in codes.soil_code) <= set(int(c) for c in SOILS.codes)
    assert all(codes.names_fi) and all(codes.names_en) and all(codes.reasons)
    assert codes.names_fi[codes.codes.tolist().index(24)] == "savimaa"


def test_remapped_table_looks_metsakeskus_codes_up_as_their_soil():
    codes = soil_codes.load_code_list()
    t = soil_codes.remap_soil_table(SOILS, codes)
    for mk, soil in zip(codes.codes, codes.soil_code):
        a, b = t.row(int(mk)), SOILS.row(int(soil))
        assert a["kind"] == b["kind"]
        for col in ("friction_angle_deg", "cohesion_kpa", "natural_moisture_pct", "liquid_limit_pct"):
            assert (math.isnan(a[col]) and math.isnan(b[col])) or a[col] == b[col]
    assert t.unknown_codes(np.array([60, 99, 11])) == [99]
    peat = t.lookup(np.array([60, 61, 67]), "natural_moisture_pct")
    assert np.all(peat == SOILS.row(14)["natural_moisture_pct"])
    # the ranges go with the rows (the risk map's soil spread, E's range for the moisture)
    assert set(t.bounds) == set(SOILS.bounds)
    lo, hi = t.column_range("youngs_modulus_kpa")
    sand = int(np.flatnonzero(t.codes == 12)[0])  # 12 karkea lajittunut maalaji → sand: E 10000–80000 kPa
    assert (lo[sand], hi[sand]) == (10000.0, 80000.0)


def test_a_code_list_mapping_to_a_missing_soil_is_refused(tmp_path):
    p = tmp_path / "list.csv"
    p.write_text("# c\ncode,name_fi,name_en,soil_code,reason\n5,a,b,99,none\n", encoding="utf-8")
    with pytest.raises(ModelInputError) as e:
        soil_codes.remap_soil_table(SOILS, soil_codes.load_code_list(p))
    assert e.value.value == [99]


def test_drainage_moves_the_dtw_undrained_mire_wettest():
    states = soil_codes.load_drainage_states()
    assert list(states.codes) == [1, 2, 3, 6, 7, 8, 9]
    dtw = np.full(7, 0.5)
    eff = soil_codes.effective_dtw_m(dtw, states.codes.astype(float), states)
    by = dict(zip(states.codes.tolist(), eff.tolist()))
    assert by[6] == 0.0  # undrained mire: water table at the surface
    assert by[9] > by[1] and by[3] > by[1]  # drained: drier than undrained
    assert by[2] <= 0.3 and by[7] <= 0.3
    assert list(soil_codes.effective_dtw_m(np.full(2, 0.5), np.array([np.nan, 1.0]), states)) == [0.5, 0.5]
    with pytest.raises(ModelInputError) as e:
        soil_codes.effective_dtw_m(dtw[:2], np.array([4.0, 1.0]), states)
    assert e.value.value == [4] and e.value.field == "drainage_state"


def test_moisture_runs_from_natural_to_the_wet_end():
    dtw = np.array([0.0, 0.25, 0.5, 1.0, 3.0, np.nan])

    def moisture(soil, d=dtw):
        return moisture_from_dtw_pct(d, soil["natural_moisture_pct"], soil["liquid_limit_pct"],
                                     soil["unit_weight_kn_m3"], soil["kind"] == "organic")

    silt = SOILS.row(5)  # natural 35, LL 35
    clay = SOILS.row(9)  # rich clay: natural 85 > LL 60 → stays 85
    muddy_clay = SOILS.row(10)  # natural 92.5, LL 102.5
    w = moisture(muddy_clay)
    np.testing.assert_allclose(w[:5], [102.5, 100.0, 97.5, 92.5, 92.5])
    assert np.isnan(w[5])
    assert np.all(moisture(silt, dtw[:5]) == 35)
    assert np.all(moisture(clay, dtw[:5]) == 85)
    # no liquid limit: the saturated water content, sand γ_d = 16.65/1.15 = 14.478 kN/m³,
    # w_sat = 9.81/14.478 − 1/2.65 = 30.021 %; peat (G_s 1.5) is saturated at its natural 800 % already
    np.testing.assert_allclose(moisture(SOILS.row(3), dtw[:5]), [30.020908, 26.265681, 22.510454, 15, 15], rtol=1e-7)
    assert np.all(moisture(SOILS.row(14), dtw[:5]) == 800)
    # dry_dtw_m is overridable
    assert moisture_from_dtw_pct(1.0, 92.5, 102.5, 14.7, False, dry_dtw_m=2.0) == pytest.approx(97.5)
    np.testing.assert_allclose(wetness_fraction([0, 1, 2], 2.0), [1, 0.5, 0])
    with pytest.raises(ModelInputError):
        wetness_fraction(1.0, 0.0)
