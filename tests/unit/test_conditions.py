"""The condition spec (model/conditions.py): complete, consistent, one line per condition."""

from dataclasses import fields

import pytest

from terrain_mobility.model.conditions import (
    CONDITIONS,
    CONSTANT_CONDITIONS,
    RASTER_CONDITIONS,
    CellConditions,
    condition,
    feeds_by_parameter,
)

NOT_RANGED = {"soil_code", "snow_high_density", "chains", "water", "disadvantage", "nodata"}
"""CellConditions fields that are not a ranged condition: the soil class, switches, the cost multiplier."""


def test_every_numeric_cell_condition_has_one_spec_line():
    names = [c.name for c in CONDITIONS]
    assert len(names) == len(set(names))
    assert set(names) == {f.name for f in fields(CellConditions)} - NOT_RANGED
    assert set(RASTER_CONDITIONS) | set(CONSTANT_CONDITIONS) == set(CONDITIONS)


def test_ranges_defaults_and_parameter_names_are_consistent():
    params = [p for c in CONDITIONS for p in c.parameters]
    assert len(params) == len(set(params))
    for c in CONDITIONS:
        assert c.min < c.max, c.name
        assert c.default is None or c.min <= c.default <= c.max, c.name
        assert c.feeds and c.label and c.unit, c.name
        assert c.constant_param.isupper() and (c.raster_param or "X").isupper(), c.name
        assert (c.constant_label is None) == bool(c.raster_param), c.name  # a raster label needs [unit]
        assert condition(c.name) is c and all(condition(p) is c for p in c.parameters)
    with pytest.raises(KeyError, match="unknown condition"):
        condition("SOIL")
    assert feeds_by_parameter()["MOISTURE_RASTER"] == ("§3.2.4, eq 3.21, table 3.6; E of eq 3.19, γ of eq 3.11 "
                                                       "(water table)")
    assert set(feeds_by_parameter()) == set(params)


def test_the_public_parameters_of_issue_3_stay():
    # parameter names, ranges and defaults are a public contract (qgis_process scripts, models)
    got = {c.name: (c.constant_param, c.raster_param, c.min, c.max, c.default) for c in CONDITIONS}
    assert got == {
        "moisture_pct": ("MOISTURE_PCT", "MOISTURE_RASTER", 0.0, 1200.0, None),
        "snow_depth_m": ("SNOW_DEPTH_M", "SNOW_DEPTH_RASTER", 0.0, 20.0, 0.0),
        "frost_depth_m": ("FROST_DEPTH_M", "FROST_DEPTH_RASTER", 0.0, 10.0, 0.0),
        "obstacle_m_per_m": ("OBSTACLE_M_PER_M", "OBSTACLE_RASTER", 0.0, 10.0, 0.0),
        "obstacle_height_m": ("OBSTACLE_HEIGHT_M", "OBSTACLE_HEIGHT_RASTER", 0.0, 50.0, 0.0),
        "ice_blue_cm": ("ICE_BLUE_CM", None, 0.0, 500.0, 0.0),
        "ice_snow_cm": ("ICE_SNOW_CM", None, 0.0, 500.0, 0.0),
        "thaw_days": ("THAW_DAYS", None, 0.0, 365.0, 0.0),
        "air_temp_c": ("AIR_TEMP_C", None, -60.0, 50.0, -5.0),
    }


def test_sensitivity_sweeps_take_the_condition_ranges():
    from terrain_mobility.model.sensitivity import NON_NEGATIVE, SWEPT_CONDITIONS, value_problems

    assert {c.constant_param for c in SWEPT_CONDITIONS} == {"MOISTURE_PCT", "SNOW_DEPTH_M", "FROST_DEPTH_M"}
    assert {c.constant_param for c in SWEPT_CONDITIONS} <= NON_NEGATIVE
    assert value_problems("MOISTURE_PCT", [0.0, 1200.0]) == []
    assert value_problems("MOISTURE_PCT", [1300.0]) == ["MOISTURE_PCT: must be at most 1200 %, got 1300"]
    assert value_problems("FROST_DEPTH_M", [-0.1])[0].startswith("FROST_DEPTH_M: must not be negative")
    assert value_problems("SNOW_DEPTH_M", [25.0]) == ["SNOW_DEPTH_M: must be at most 20 m, got 25"]
