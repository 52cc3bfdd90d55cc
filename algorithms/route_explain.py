"""Why the route goes there, corridors and alternatives (issue 13 items 3 and 4): the route glue.

Shared by *Optimal route* and *Stands to road*:

* :func:`add_segment_parameters` — the optional COMPONENTS raster (the cost surface's
  OUTPUT_COMPONENTS) and the optional OUTPUT_SEGMENTS lines; :func:`read_components` aligns the
  three named bands to the DEM grid; :func:`write_segments` writes the stretches of every route
  (:func:`model.route.route_segments`), styled by dominant force;
* :func:`add_corridor_parameters` — CORRIDOR_PCT and the optional OUTPUT_CORRIDOR raster
  (:func:`model.route.route_corridor`).
"""

from __future__ import annotations

from typing import Optional

import numpy as np
from qgis.core import (
    QgsFeature,
    QgsFeatureSink,
    QgsField,
    QgsFields,
    QgsProcessing,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterLayer,
    QgsWkbTypes,
)

from ..i18n_support import tr, tr_noop
from ..model import route as mroute
from ..model.effects import COMPONENTS as COMPONENT_BANDS
from ..model.limits import LIMIT_BANDS
from . import field_types as ft
from . import raster_io as rio
from . import route_common as rc
from . import styling
from .pipeline import RasterOutput

COMPONENTS = "COMPONENTS"
OUTPUT_SEGMENTS = "OUTPUT_SEGMENTS"
CORRIDOR_PCT = "CORRIDOR_PCT"
OUTPUT_CORRIDOR = "OUTPUT_CORRIDOR"

CORRIDOR_NODATA = -9999.0

CORRIDOR_OUTPUT = RasterOutput(
    OUTPUT_CORRIDOR, tr_noop("Corridor: cost of the best route through each cell / optimum"), "float32",
    CORRIDOR_NODATA, 1, ("cost ratio to the optimum",), tr_noop("Corridor (cost / optimum)"), optional=True,
    style=lambda run: styling.pseudocolor_style(run.ranges.get(OUTPUT_CORRIDOR)))

SEGMENT_FIELDS = (("route_id", ft.LONG), ("from_m", ft.DOUBLE), ("to_m", ft.DOUBLE), ("length_m", ft.DOUBLE),
                  ("slope_deg", ft.DOUBLE), ("lateral_deg", ft.DOUBLE), ("f_slope_kn", ft.DOUBLE),
                  ("f_rolling_kn", ft.DOUBLE), ("f_obstacle_kn", ft.DOUBLE), ("f_snow_kn", ft.DOUBLE),
                  ("f_total_kn", ft.DOUBLE), ("energy_kj", ft.DOUBLE), ("time_s", ft.DOUBLE),
                  ("speed_m_s", ft.DOUBLE), ("nearest_limit", ft.STRING), ("limit_margin", ft.DOUBLE),
                  ("dominant", ft.STRING), ("floor_share", ft.DOUBLE), ("f_terrain_kn", ft.DOUBLE),
                  ("lateral_margin", ft.DOUBLE), ("power_margin", ft.DOUBLE), ("bearing_margin", ft.DOUBLE),
                  ("snow_margin", ft.DOUBLE), ("obstacle_margin", ft.DOUBLE))
"""OUTPUT_SEGMENTS attributes, in order: the keys of a model stretch (route_id: the route's feature)."""

DOMINANT_COLOURS = {"slope": "#d7301f", "rolling": "#8c6d31", "obstacle": "#54278f", "snow": "#2b8cbe",
                    "terrain": "#636363"}


# ------------------------------------------------------------------------------ parameters


def add_segment_parameters(alg) -> None:
    """COMPONENTS (optional raster) and OUTPUT_SEGMENTS (optional lines, off by default)."""
    alg.addParameter(QgsProcessingParameterRasterLayer(
        COMPONENTS, tr("Force components of F_b [kN] (Cost surface OUTPUT_COMPONENTS: bands rolling_kn, "
                       "obstacle_kn, snow_kn)"), optional=True))
    alg.addParameter(QgsProcessingParameterFeatureSink(
        OUTPUT_SEGMENTS, tr("Route segments (stretches of similar terrain)"), QgsProcessing.TypeVectorLine,
        optional=True, createByDefault=False))


def add_corridor_parameters(alg) -> None:
    """CORRIDOR_PCT [%] (optional); the OUTPUT_CORRIDOR raster is the algorithm's declared :data:`CORRIDOR_OUTPUT`."""
    alg.addParameter(QgsProcessingParameterNumber(
        CORRIDOR_PCT, tr("Corridor: routes costing at most this much more than the optimum [%]"),
        QgsProcessingParameterNumber.Double, defaultValue=10.0, minValue=0.0, maxValue=1000.0, optional=True))


def alternatives_help() -> str:
    return tr(
        "<p><b>Alternatives</b> (ALTERNATIVES = k > 0): per route up to k further routes by iterative "
        "penalty: the coefficient of disadvantage of the cells of each candidate is doubled and the "
        "route searched again; a candidate is kept when at most half of its horizontal length runs "
        "between cells of the routes before it. OUTPUT_ROUTES then has route_id (1, 2, … in the "
        "layer's order), rank (0 = the optimum), extra_cost_pct (true, unpenalised cost over the "
        "optimum − 1, in %) and shared_fraction; these fields are also written with OUTPUT_SEGMENTS.</p>")


def segments_help() -> str:
    return tr(
        "<p><b>Segments</b> (OUTPUT_SEGMENTS, optional): each route cut into stretches of one dominant "
        "force (the largest of |F_G|, rolling, obstacle and snow; without COMPONENTS: slope against F_b, "
        "called terrain) and one slope band (cut at −15°, −5°, 5°, 15°); stretches shorter than 50 m join "
        "the one before. Fields: route_id (the route's feature), from_m, to_m, length_m (horizontal), "
        "slope_deg (mean, signed), lateral_deg (largest), f_slope_kn, f_rolling_kn, f_obstacle_kn, "
        "f_snow_kn (means weighted by surface length; F_b split by the COMPONENTS raster of the cost "
        "surface, empty without it), f_total_kn = energy / surface length, energy_kj, time_s, speed_m_s, "
        "nearest_limit and limit_margin (1 − value / limit, the smallest on the stretch, 0 = at the limit) "
        "among lateral (inclination across the move), power (eq 2.11) and, with the cost surface's limit bands "
        "in COMPONENTS, bearing (1 − wheel load / safe wheel load), snow (1 − depth / depth limit) and obstacle "
        "(1 − obstacle height / ground clearance), dominant, floor_share (share of the length where the floor "
        "F_min binds: there f_total exceeds the sum of the forces, elsewhere it equals it), f_terrain_kn (F_b) "
        "and each limit's margin: lateral_margin, power_margin, bearing_margin, snow_margin, obstacle_margin "
        "(empty where unknown, e.g. a COMPONENTS raster with only the three force bands). The segments' "
        "energies and times add up to the route's.</p>")


def corridor_help() -> str:
    return tr(
        "<p><b>Corridor</b> (OUTPUT_CORRIDOR, optional): for each cell the cost of the best start→end "
        "route through it divided by the optimum (one search from the ends and one from each start), "
        "where it is at most 1 + CORRIDOR_PCT/100; nodata elsewhere.</p>")


# ------------------------------------------------------------------------------ inputs


def read_components(alg, parameters, context, grid, workdir, fb, feedback, box=None) -> Optional[dict]:
    """The COMPONENTS bands by name on the DEM grid (kN, NaN = nodata), or None when not set.

    ``box`` = (r0, r1, c0, c1): only that window of the grid (the last window of a windowed
    point-to-point search; ``fb`` is then that window's F_b), read by GDAL windowed reads.
    Fails naming COMPONENTS when a band is missing; warns where the components do not add up to
    the RESISTANCE raster (another cost surface's components)."""
    if not alg.is_set(parameters, COMPONENTS):
        return None
    path = alg.raster_source(parameters, COMPONENTS, context)
    names = rio.band_descriptions(path)
    missing = [n for n in COMPONENT_BANDS if n not in names]
    if missing:
        alg.fail(tr("{0}: the raster has no band named {1}; give the cost surface's OUTPUT_COMPONENTS "
                    "(bands {2}).").format(COMPONENTS, ", ".join(missing), ", ".join(COMPONENT_BANDS)))
    out = {}
    for name in COMPONENT_BANDS + tuple(n for n in LIMIT_BANDS if n in names):  # older rasters: 3 bands
        band = names.index(name) + 1
        try:
            if box is None:
                values, nd = rio.read_full(rio.align_raster(path, grid, "nearest", band=band, workdir=workdir))
            else:
                view, vband = rio.aligned_view(path, grid, "nearest", band=band, workdir=workdir)
                values, nd = rio.read_box(view, box[0], box[2], box[1] - box[0], box[3] - box[2], band=vband)
        except rio.RasterIOError as exc:
            alg.fail(tr("{0}: {1}").format(COMPONENTS, str(exc)))
        out[name] = np.where(nd, np.nan, values.astype(float))
    if fb is None:
        return out
    total = sum(np.nan_to_num(out[n]) for n in COMPONENT_BANDS)
    go = np.isfinite(fb)
    off = go & (np.abs(total - fb) > 1e-4 * np.maximum(fb, 1.0))
    if off.any():
        feedback.pushWarning(tr("{0}: in {1} of {2} passable cells the components do not add up to RESISTANCE; "
                                "are they from the same cost surface run? The segments split F_b in proportion "
                                "to them.").format(COMPONENTS, int(off.sum()), int(go.sum())))
    return out


# ------------------------------------------------------------------------------ outputs


def write_segments(run, routes, surface, components, geotransform, crs, offset=(0, 0)) -> Optional[str]:
    """OUTPUT_SEGMENTS of ``routes`` [(route feature id, path)] (None when not asked for).

    ``surface`` and ``components`` may be a window of the grid whose cell (0, 0) is the grid's
    ``offset`` = (row, col) (the last window of a windowed point-to-point search)."""
    if not run.alg.is_set(run.parameters, OUTPUT_SEGMENTS):
        return None
    fields = QgsFields()
    for name, kind in SEGMENT_FIELDS:
        fields.append(QgsField(name, kind))
    sink, dest = run.sink(OUTPUT_SEGMENTS, fields, QgsWkbTypes.LineString, crs)
    n = 0
    r0, c0 = offset
    for route_id, path in routes:
        local = [(r - r0, c - c0) for r, c in path]
        for seg in mroute.route_segments(surface, local, components):
            f = QgsFeature(fields)
            f.setGeometry(rc.route_line(path[seg["first_cell"]:seg["last_cell"] + 1], geotransform))
            values = [route_id] + [seg[name] for name, _kind in SEGMENT_FIELDS[1:]]
            f.setAttributes([None if isinstance(v, float) and v != v else v for v in values])
            sink.addFeature(f, QgsFeatureSink.FastInsert)
            n += 1
    run.feedback.pushInfo(tr("{0} route segments written.").format(n))
    return dest


def segments_style(layer):
    """Categorized by the dominant force."""
    from qgis.core import QgsCategorizedSymbolRenderer, QgsLineSymbol, QgsRendererCategory

    cats = []
    for name, colour in DOMINANT_COLOURS.items():
        sym = QgsLineSymbol.createSimple({"line_color": colour, "line_width": "1.2", "capstyle": "round"})
        cats.append(QgsRendererCategory(name, sym, name))
    layer.setRenderer(QgsCategorizedSymbolRenderer("dominant", cats))


def corridor_pct(alg, parameters, context) -> Optional[float]:
    """CORRIDOR_PCT when OUTPUT_CORRIDOR is asked for, else None."""
    if not alg.is_set(parameters, OUTPUT_CORRIDOR):
        return None
    if not alg.is_set(parameters, CORRIDOR_PCT):
        alg.fail(tr("{0}: give the percentage for OUTPUT_CORRIDOR (0 … 1000).").format(CORRIDOR_PCT))
    return alg.parameterAsDouble(parameters, CORRIDOR_PCT, context)


def write_corridor(run, surface, starts, ends, pct, grid) -> None:
    """OUTPUT_CORRIDOR: the search from the ends and one from each usable start, written as float32."""
    good_s = [c for c in starts if c and surface.cell_problem(*c) is None]
    good_e = [c for c in ends if c and surface.cell_problem(*c) is None]
    if good_s and good_e:
        with rc.route_search(run) as callback:
            ratio, _optima = mroute.route_corridor(surface, good_s, good_e, pct, progress=callback)
    else:
        ratio = np.full(surface.shape, np.nan)

    def block(arrays, masks, win):
        return {OUTPUT_CORRIDOR: ratio[win.row_off:win.row_off + win.n_rows]}

    specs = {k: v for k, v in run.raster_specs().items() if k == OUTPUT_CORRIDOR}
    run.written.update(rio.process_blocks({}, specs, block, grid, feedback=run.feedback, progress_range=run.span))
    finite = ratio[np.isfinite(ratio)]
    if finite.size:
        run.ranges[OUTPUT_CORRIDOR] = (float(finite.min()), float(finite.max()))
