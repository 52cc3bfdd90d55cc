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
    youngs_log_ratios,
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
            "youngs_log_ratios": youngs_log_ratios(cols["youngs_modulus_kpa"], e_min, e_max),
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
    e, e_min, e_max = rows["youngs_kpa"], rows["youngs_min_kpa"], rows["youngs_max_kpa"]
    gamma, nat_rows, wet_rows = rows["unit_weight_kn_m3"], rows["natural_pct"], rows["wet_pct"]
    # rows whose E or γ can move at all: a range of E on the wet / dry side, a frictional soil with a wet end
    movable = ((e_min < e) & (p.youngs_wet_share > 0)) | ((e_max > e) & (p.youngs_dry_share > 0)) | (
        (gamma > 0) & (wet_rows > nat_rows) & (p.water_table_share > 0))
    if not movable.any():
        return {"youngs_cells": empty, "unit_weight_cells": empty}
    row = flat(b.row)
    w_all = flat(b.block("moisture_pct"))
    # one gather of the movable rows' natural moisture (NaN elsewhere) finds the cells off natural moisture
    off = np.abs(w_all - np.where(movable, nat_rows, np.nan).take(row)) > 0  # NaN (either side) is not off
    off &= flat(b.need_soil)
    cells = np.flatnonzero(off)
    r = row.take(cells)
    w, nat = w_all.take(cells), nat_rows.take(r)
    s = saturation_fraction(w, nat, wet_rows.take(r))
    d = dryness_fraction(w, nat)
    # a row without a range keeps E (E_min = E_max = E), a non-frictional row has γ 0: both stay as they are
    e_row = e.take(r)
    log_min, log_max = rows["youngs_log_ratios"]
    e_cell = moist_youngs_modulus_kpa(e_row, None, None, s, d, p, log_ratios=(log_min.take(r), log_max.take(r)))
    g_row = gamma.take(r)
    g_cell = buoyant_unit_weight_kn_m3(g_row, s, p)
    ke, kg = np.flatnonzero(e_cell != e_row), np.flatnonzero(g_cell != g_row)  # (indices + take: faster than masks)
    return {"youngs_cells": (cells.take(ke), e_cell.take(ke)), "unit_weight_cells": (cells.take(kg), g_cell.take(kg))}


def unit_weight_of(b: Block, cells: np.ndarray) -> np.ndarray:
    """γ of the Nγ term (kN/m³) of the flat soil ``cells``: their row's, or their own water content's."""
    st = state(b)
    if st["unit_weight_block"] is not None:
        return flat(st["unit_weight_block"]).take(cells)
    return st["unit_weight_rows"].take(flat(b.row).take(cells))
