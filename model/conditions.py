"""The cell conditions of the terrain object, declared once (issue 11).

Every numeric per-cell condition the model reads is one :class:`Condition` line of
:data:`CONDITIONS`: its :class:`CellConditions` field, unit, accepted range, default,
label, the part of the paper it feeds and the Processing parameter names that carry it
(a constant and, where the condition may vary over the map, a raster).  The cost-surface
algorithm declares its parameters from these lines, the user guide's "Feeds" column and
the sensitivity sweeps read them; the effect modules (:mod:`model.effects`) read the
fields of :class:`CellConditions`.  Strings only: nothing here imports QGIS.

Adding a condition: one line here, one field of :class:`CellConditions`, and the effect
that reads it (docs/developing.md, "Adding an effect").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, Optional, Tuple, Union

import numpy as np

__all__ = [
    "Condition",
    "CONDITIONS",
    "RASTER_CONDITIONS",
    "CONSTANT_CONDITIONS",
    "CellConditions",
    "condition",
    "feeds_by_parameter",
]

ArrayLike = Union[np.ndarray, float, bool]


def tr_noop(text: str) -> str:
    """Mark a label for the translation extractor (scripts/i18n.py); the glue translates it with tr()."""
    return text


@dataclass(frozen=True)
class Condition:
    """One per-cell condition: what it is, its range and which parameters carry it."""

    name: str
    """Field of :class:`CellConditions` (and the raster input's key in the cost-surface blocks)."""
    unit: str
    min: float
    max: float
    default: Optional[float]
    """Value where no parameter sets it; ``None`` = the soil table's value (natural moisture)."""
    label: str
    """Name of the condition; with a raster it is translatable and the parameter labels add ``[unit]``."""
    feeds: str
    """The equations / tables / sections of the paper the condition feeds (the user guide's column)."""
    constant_param: str
    """Processing parameter of a constant value."""
    raster_param: Optional[str] = None
    """Processing parameter of a raster that overrides the constant (None: constant only)."""
    constant_label: Optional[str] = None
    """Full label of the constant parameter when it is not ``"<label> [<unit>]"``."""
    advanced: bool = False
    """The parameters are advanced ones in the dialog."""

    @property
    def parameters(self) -> Tuple[str, ...]:
        """The Processing parameter names that carry this condition."""
        return (self.constant_param,) + ((self.raster_param,) if self.raster_param else ())


CONDITIONS: Tuple[Condition, ...] = (
    Condition("moisture_pct", "%", 0.0, 1200.0, None, tr_noop("Soil water content"),
              "§3.2.4, eq 3.21, table 3.6; E of eq 3.19, γ of eq 3.11 (water table)", "MOISTURE_PCT",
              "MOISTURE_RASTER"),
    Condition("snow_depth_m", "m", 0.0, 20.0, 0.0, tr_noop("Snow depth"),
              "F_S eq 3.5–3.6; no-go §3.2.1; table 6.2", "SNOW_DEPTH_M", "SNOW_DEPTH_RASTER"),
    Condition("frost_depth_m", "m", 0.0, 10.0, 0.0, tr_noop("Frost depth"),
              "frozen ground, eq 3.22–3.23", "FROST_DEPTH_M", "FROST_DEPTH_RASTER"),
    Condition("obstacle_m_per_m", "m/m", 0.0, 10.0, 0.0, tr_noop("Obstacles (summed height per metre travelled)"),
              "μ_o, eq 3.4", "OBSTACLE_M_PER_M", "OBSTACLE_RASTER"),
    Condition("obstacle_height_m", "m", 0.0, 50.0, 0.0, tr_noop("Highest obstacle"),
              "obstacle no-go, §3.1.2", "OBSTACLE_HEIGHT_M", "OBSTACLE_HEIGHT_RASTER", advanced=True),
    Condition("ice_blue_cm", "cm", 0.0, 500.0, 0.0, "Blue ice thickness",
              "effective ice, table 3.7", "ICE_BLUE_CM", constant_label=tr_noop("Blue ice thickness [cm]")),
    Condition("ice_snow_cm", "cm", 0.0, 500.0, 0.0, "Snow ice thickness",
              "effective ice (½ counts), table 3.7", "ICE_SNOW_CM",
              constant_label=tr_noop("Snow ice thickness [cm]")),
    Condition("thaw_days", "d", 0.0, 365.0, 0.0, "Days with mean temperature above 0 °C",
              "−5 t per day, §3.2.6", "THAW_DAYS", constant_label=tr_noop("Days with mean temperature above 0 °C")),
    Condition("air_temp_c", "°C", -60.0, 50.0, -5.0, "Air temperature",
              "+4 °C stop, §3.2.6", "AIR_TEMP_C", constant_label=tr_noop("Air temperature [°C]")),
)
"""Every numeric per-cell condition, in the order of the cost-surface dialog."""

RASTER_CONDITIONS: Tuple[Condition, ...] = tuple(c for c in CONDITIONS if c.raster_param)
"""Conditions given as a constant or a raster (optional parameters: the raster may stand in)."""
CONSTANT_CONDITIONS: Tuple[Condition, ...] = tuple(c for c in CONDITIONS if not c.raster_param)
"""Conditions given as one value for the whole area (the lake-ice conditions)."""


def condition(name: str) -> Condition:
    """The condition of a :class:`CellConditions` field or of a Processing parameter name."""
    for c in CONDITIONS:
        if name == c.name or name in c.parameters:
            return c
    raise KeyError(f"unknown condition {name!r}; conditions: {', '.join(c.name for c in CONDITIONS)}")


def feeds_by_parameter() -> Dict[str, str]:
    """Processing parameter name → the part of the paper it feeds, for every condition parameter."""
    return {p: c.feeds for c in CONDITIONS for p in c.parameters}


@dataclass
class CellConditions:
    """Per-cell conditions; all arrays broadcastable to one 2-D block shape, scalars allowed.

    The numeric fields are the :data:`CONDITIONS` (units in the names); the switches
    ``snow_high_density`` (eq 3.5/3.6), ``chains`` (§3.2.1) and ``water`` (ice rules,
    §3.2.6), the coefficient of disadvantage (§3.1.3) and ``nodata`` are not ranged.
    """

    soil_code: np.ndarray
    moisture_pct: ArrayLike = np.nan
    snow_depth_m: ArrayLike = 0.0
    snow_high_density: bool = False
    chains: bool = False
    frost_depth_m: ArrayLike = 0.0
    water: ArrayLike = False
    ice_blue_cm: ArrayLike = 0.0
    ice_snow_cm: ArrayLike = 0.0
    thaw_days: ArrayLike = 0.0
    air_temp_c: ArrayLike = -5.0
    obstacle_m_per_m: ArrayLike = 0.0
    obstacle_height_m: ArrayLike = 0.0
    disadvantage: ArrayLike = 1.0
    nodata: ArrayLike = False
