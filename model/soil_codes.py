"""Soil code lists: soil codes of other data sets mapped onto the soil table, and drainage states.

``terrain_mobility`` codes are the codes of the soil table itself (``resources/soils.csv``).
``metsakeskus`` codes are the soil types (maaperä, field ``soiltype``) of the Finnish Forest
Centre's open forest data; ``resources/metsakeskus_soiltypes.csv`` maps each one to a row of
the soil table with the reason (docs/model.md, "Metsäkeskus soil codes").
:func:`remap_soil_table` turns the soil table into one keyed by the list's codes, so every
algorithm looks those codes up as they are.

The drainage states (ojitustilanne, field ``drainagestate``) of the same data move the depth
to water used for the moisture (:func:`effective_dtw_m`, ``resources/metsakeskus_drainage.csv``).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path
from typing import List, Optional, Union

import numpy as np

from .errors import ModelInputError
from .soil import SoilTable

__all__ = ["CODE_LISTS", "TERRAIN_MOBILITY", "METSAKESKUS", "CodeList", "DrainageStates", "load_code_list",
           "load_drainage_states", "remap_soil_table", "effective_dtw_m", "METSAKESKUS_SOILTYPES",
           "METSAKESKUS_DRAINAGE"]

TERRAIN_MOBILITY = "terrain_mobility"
METSAKESKUS = "metsakeskus"
CODE_LISTS = (TERRAIN_MOBILITY, METSAKESKUS)
"""Values of SOIL_CODE_LIST: the soil table's own codes, or Metsäkeskus soil types."""

_RESOURCES = Path(__file__).resolve().parents[1] / "resources"
METSAKESKUS_SOILTYPES = _RESOURCES / "metsakeskus_soiltypes.csv"
METSAKESKUS_DRAINAGE = _RESOURCES / "metsakeskus_drainage.csv"


def _rows(path: Path):
    """(line number, row dict) of a CSV whose lines starting with # are comments."""
    lines = Path(path).read_text(encoding="utf-8-sig").splitlines()
    numbered = [(n, ln) for n, ln in enumerate(lines, start=1) if ln.strip() and not ln.lstrip().startswith("#")]
    reader = csv.DictReader([ln for _, ln in numbered])
    for (n, _), row in zip(numbered[1:], reader):
        yield n, {(k or "").strip(): (v or "").strip() for k, v in row.items() if k is not None}


def _int(value: str, path, n, column) -> int:
    try:
        f = float(value)
    except ValueError:
        f = math.nan
    if not math.isfinite(f) or f != int(f):
        raise ValueError(f"{path}, row {n}, column '{column}': not an integer: {value!r}")
    return int(f)


def _float(value: str, path, n, column, empty=math.nan) -> float:
    if value == "":
        return empty
    try:
        return float(value)
    except ValueError:
        raise ValueError(f"{path}, row {n}, column '{column}': not a number: {value!r}") from None


@dataclass(frozen=True)
class CodeList:
    """Codes of another data set, each mapped to a soil-table code (``soil_code``)."""

    codes: np.ndarray
    soil_code: np.ndarray
    names_fi: List[str]
    names_en: List[str]
    reasons: List[str]
    source: str

    def unknown(self, codes) -> List[int]:
        """The distinct values of ``codes`` (NaN ignored) that are not in the list (sorted; fractions too)."""
        c = np.asarray(codes, dtype=float).ravel()
        c = np.unique(c[np.isfinite(c)])
        return [int(v) if v == int(v) else v for v in c[~np.isin(c, self.codes)]]


def load_code_list(path: Union[str, Path, None] = None) -> CodeList:
    """Read a code list (default: the Metsäkeskus soil types); columns code,name_fi,name_en,soil_code,reason."""
    p = Path(path) if path is not None else METSAKESKUS_SOILTYPES
    rows = [(n, r) for n, r in _rows(p)]
    codes = [_int(r["code"], p, n, "code") for n, r in rows]
    if len(set(codes)) != len(codes):
        raise ValueError(f"{p}: duplicate codes")
    return CodeList(np.array(codes, np.int64), np.array([_int(r["soil_code"], p, n, "soil_code") for n, r in rows],
                                                        np.int64),
                    [r["name_fi"] for _, r in rows], [r["name_en"] for _, r in rows],
                    [r["reason"] for _, r in rows], str(p))


def remap_soil_table(table: SoilTable, codes: CodeList) -> SoilTable:
    """The soil table keyed by the list's codes: row ``code`` holds the properties of row ``soil_code``.

    Raises :class:`~model.errors.ModelInputError` (code ``unknown_code``, field
    ``soil_code``) when the list maps to a code the table does not have.
    """
    idx = table.index(codes.soil_code)
    if (idx < 0).any():
        missing = sorted(set(int(c) for c in codes.soil_code[idx < 0]))
        raise ModelInputError(f"the code list {codes.source} maps to soil code(s) {missing} that the soil table "
                              f"{table.source} does not have", code="unknown_code", field="soil_code", value=missing)
    order = np.argsort(codes.codes)
    idx = idx[order]
    return SoilTable(
        codes=codes.codes[order],
        names=[f"{codes.names_en[i]} → {table.names[j]}" for i, j in zip(order, idx)],
        kind=table.kind[idx],
        columns={name: values[idx] for name, values in table.columns.items()},
        source=f"{codes.source} → {table.source}",
        bounds={name: (lo[idx], hi[idx]) for name, (lo, hi) in table.bounds.items()},
    )


@dataclass(frozen=True)
class DrainageStates:
    """Drainage state codes with their DTW offset and cap (m): effective DTW = min(DTW + offset, cap)."""

    codes: np.ndarray
    dtw_offset_m: np.ndarray
    dtw_max_m: np.ndarray
    names_en: List[str]
    source: str


def load_drainage_states(path: Union[str, Path, None] = None) -> DrainageStates:
    """Read a drainage table (default: Metsäkeskus drainage states); offsets and caps must be ≥ 0."""
    p = Path(path) if path is not None else METSAKESKUS_DRAINAGE
    rows = [(n, r) for n, r in _rows(p)]
    codes = [_int(r["code"], p, n, "code") for n, r in rows]
    off = [_float(r["dtw_offset_m"], p, n, "dtw_offset_m", 0.0) for n, r in rows]
    cap = [_float(r["dtw_max_m"], p, n, "dtw_max_m", math.inf) for n, r in rows]
    if min(off + cap) < 0 or any(math.isnan(v) for v in off + cap):
        raise ValueError(f"{p}: dtw_offset_m and dtw_max_m must be ≥ 0")
    order = np.argsort(codes)
    return DrainageStates(np.array(codes, np.int64)[order], np.array(off)[order], np.array(cap)[order],
                          [rows[i][1]["name_en"] for i in order], str(p))


def effective_dtw_m(dtw_m, drainage_code, states: Optional[DrainageStates] = None) -> np.ndarray:
    """DTW moved by the drainage state: min(DTW + offset, cap) where a code is given (NaN: unchanged).

    Raises :class:`~model.errors.ModelInputError` (code ``unknown_code``, field
    ``drainage_state``, value = the unknown codes) for codes not in ``states``.
    """
    states = states or load_drainage_states()
    dtw = np.asarray(dtw_m, dtype=float)
    code = np.asarray(drainage_code, dtype=float)
    given = np.isfinite(code)
    pos = np.searchsorted(states.codes, np.where(given, code, states.codes[0]))
    pos = np.clip(pos, 0, states.codes.size - 1)
    known = states.codes[pos] == code
    if (given & ~known).any():
        bad = sorted(set(float(v) for v in code[given & ~known]))
        bad = [int(v) if v == int(v) else v for v in bad]
        raise ModelInputError(f"drainage state code(s) {bad} not in {states.source}", code="unknown_code",
                              field="drainage_state", value=bad)
    moved = np.minimum(dtw + states.dtw_offset_m[pos], states.dtw_max_m[pos])
    return np.where(given, moved, dtw)
