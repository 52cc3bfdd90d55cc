"""The soil's moisture state of every cell of a block: E of eq 3.19 and γ of the Nγ term (docs/model.md).

Not an effect of its own (it adds no resistance and no reason): the rolling, bearing and frost
effects read the soil properties the water content changes from here, once per block
(:meth:`Block.memo`).  The physics is :mod:`model.moisture`: the wet end w_wet per soil row
(:func:`~model.moisture.wet_end_moisture_pct`), the saturation fraction s and dryness d of a
water content, Young's modulus between the table's range (:func:`~model.moisture.moist_youngs_modulus_kpa`)
and the buoyant unit weight (:func:`~model.moisture.buoyant_unit_weight_kn_m3`).

A constant moisture changes the per-row values (one per soil row, as the paper's θ of eq 3.21);
with a moisture raster the rows keep the table's values and the cells whose water content differs
from their soil's natural moisture are listed with their own E and γ (``youngs_cells``,
``unit_weight_cells``: sorted flat indices of unfrozen-or-frozen soil cells and the values there).
Only cells where a value differs from the row's are listed, so at natural moisture (NaN, no raster,
or a raster equal to the natural moisture) nothing is listed and every result is the table's.
"""

from __future__ import annotations

import numpy as np

from ..moisture import (
    buoyant_unit_weight_kn_m3,
    dryness_fraction,
    moist_youngs_modulus_kpa,
    saturation_fraction,
    wet_end_moisture_pct,
)
from ..soil import FRICTIONAL, ORGANIC
from .block import Block, flat

__all__ = ["soil_rows", "state", "unit_weight_of"]


def soil_rows(b: Block) -> dict:
    """Per soil row: natural moisture, wet end w_wet (%), E and its range (kPa), γ of the Nγ term (kN/m³)."""
    def make():
        soils, p = b.soils, b.params
        cols = soils.columns
        nat = cols["natural_moisture_pct"]
        frictional = soils.kind == FRICTIONAL
        e_min, e_max = soils.column_range("youngs_modulus_kpa")
        return {
            "natural_pct": nat,
            "wet_pct": wet_end_moisture_pct(nat, cols["liquid_limit_pct"], cols["unit_weight_kn_m3"],
                                            soils.kind == ORGANIC, p),
            "youngs_kpa": cols["youngs_modulus_kpa"], "youngs_min_kpa": e_min, "youngs_max_kpa": e_max,
            "unit_weight_kn_m3": np.where(frictional, np.nan_to_num(cols["unit_weight_kn_m3"], nan=0.0), 0.0),
            "frictional": frictional,
        }
    return b.memo("moisture_rows", make)


def state(b: Block) -> dict:
    """``youngs_rows``, ``unit_weight_rows`` (per soil row, at a constant moisture) and, for a moisture
    raster, ``youngs_cells`` / ``unit_weight_cells``: (sorted flat cell indices, values) where a cell's own
    water content gives another E / γ than its row, and ``unit_weight_block``: every cell's γ."""
    def make():
        rows, p = soil_rows(b), b.params
        moisture = b.value("moisture_pct")
        out = {"youngs_cells": None, "unit_weight_cells": None, "unit_weight_block": None}
        k = b.n_rows
        if moisture.ndim == 0:
            w = float(moisture)
            s_rows = saturation_fraction(w, rows["natural_pct"], rows["wet_pct"])
            d_rows = dryness_fraction(w, rows["natural_pct"])
        else:
            s_rows = d_rows = np.zeros(k)
        out["youngs_rows"] = moist_youngs_modulus_kpa(rows["youngs_kpa"], rows["youngs_min_kpa"],
                                                      rows["youngs_max_kpa"], s_rows, d_rows, p)
        out["unit_weight_rows"] = buoyant_unit_weight_kn_m3(rows["unit_weight_kn_m3"], s_rows, p)
        if moisture.ndim:
            out.update(_raster_cells(b, rows))
            cells, gamma = out["unit_weight_cells"]
            if cells.size:
                block = out["unit_weight_rows"].take(b.row)
                flat(block)[cells] = gamma
                out["unit_weight_block"] = block
        return out
    return b.memo("moisture_state", make)


def _raster_cells(b: Block, rows: dict) -> dict:
    """The soil cells whose raster water content changes E or γ from their row's value."""
    p = b.params
    empty = (np.zeros(0, np.intp), np.zeros(0))
    # rows whose E or γ can move at all: a range of E on the wet / dry side, a frictional soil with a wet end
    wet_e = (rows["youngs_min_kpa"] < rows["youngs_kpa"]) & (p.youngs_wet_share > 0)
    dry_e = (rows["youngs_max_kpa"] > rows["youngs_kpa"]) & (p.youngs_dry_share > 0)
    wet_g = rows["frictional"] & (rows["wet_pct"] > rows["natural_pct"]) & (rows["unit_weight_kn_m3"] > 0) & (
        p.water_table_share > 0)
    movable = wet_e | dry_e | wet_g
    if not movable.any():
        return {"youngs_cells": empty, "unit_weight_cells": empty}
    row = flat(b.row)
    w_all = flat(b.block("moisture_pct"))
    # the natural moisture of the movable rows, NaN elsewhere: one gather finds the cells off natural moisture
    nat_movable = np.where(movable, rows["natural_pct"], np.nan)
    cells = np.flatnonzero((w_all != nat_movable.take(row)) & ~np.isnan(nat_movable.take(row)) & ~np.isnan(w_all)
                           & flat(b.need_soil))
    r = row.take(cells)
    w, nat = w_all.take(cells), rows["natural_pct"].take(r)
    s = saturation_fraction(w, nat, rows["wet_pct"].take(r))
    d = dryness_fraction(w, nat)
    out = {}
    e_cells = np.flatnonzero((s > 0) & wet_e.take(r) | (d > 0) & dry_e.take(r))
    if e_cells.size:
        re = r.take(e_cells)
        e_row = rows["youngs_kpa"].take(re)
        e_cell = moist_youngs_modulus_kpa(e_row, rows["youngs_min_kpa"].take(re), rows["youngs_max_kpa"].take(re),
                                          np.where(wet_e.take(re), s.take(e_cells), 0.0),
                                          np.where(dry_e.take(re), d.take(e_cells), 0.0), p)
        keep = e_cell != e_row
        out["youngs_cells"] = (cells.take(e_cells)[keep], e_cell[keep])
    else:
        out["youngs_cells"] = empty
    g_cells = np.flatnonzero((s > 0) & wet_g.take(r))
    if g_cells.size:
        rg = r.take(g_cells)
        g_row = rows["unit_weight_kn_m3"].take(rg)
        g_cell = buoyant_unit_weight_kn_m3(g_row, s.take(g_cells), p)
        keep = g_cell != g_row
        out["unit_weight_cells"] = (cells.take(g_cells)[keep], g_cell[keep])
    else:
        out["unit_weight_cells"] = empty
    return out


def unit_weight_of(b: Block, cells: np.ndarray) -> np.ndarray:
    """γ of the Nγ term (kN/m³) of the flat soil ``cells``: their row's, or their own water content's."""
    st = state(b)
    if st["unit_weight_block"] is not None:
        return flat(st["unit_weight_block"]).take(cells)
    return st["unit_weight_rows"].take(flat(b.row).take(cells))
