"""Route glue shared by *Optimal route* and *Stands to road* (§7): one definition of each piece.

* parameters: :func:`add_grid_parameters` (DEM, RESISTANCE), :func:`add_move_parameters`
  (NEIGHBOURS, COST, LATERAL_LIMIT_DEG and the machine) and :func:`move_options`;
* rasters: :func:`read_aligned` (a raster parameter on the DEM grid) and :func:`read_route_rasters`
  (DEM heights, F_b and the optional coefficient of disadvantage, no-go as ±inf / NaN; with the
  optional P_NOGO of :func:`add_risk_parameters` the cells above MAX_P_NOGO are no-go in F_b);
* :func:`route_surface` — :func:`model.route.prepare_surface` for the machine;
* :func:`route_search` — the progress / cancel callback of a model route search in a
  pipeline step; :func:`cell_problem_text` — why a cell cannot be a route end, translated;
* cells: :func:`cell_of_point`, :func:`cell_centre`, :func:`reprojected` (a geometry in the DEM CRS);
* outputs: :data:`ROUTE_STAT_FIELDS`, :func:`add_route_stat_fields`, :func:`route_line`,
  :func:`routes_style`.
"""

from __future__ import annotations

import contextlib
import math
from typing import NamedTuple, Optional, Tuple

import numpy as np
from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsField,
    QgsGeometry,
    QgsLineString,
    QgsPoint,
    QgsProcessingParameterEnum,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterLayer,
)

from ..engine import stands_tiles as route_values
from ..i18n_support import tr, tr_noop
from ..model import route as mroute
from ..model import timing
from ..model.errors import ModelInputError
from ..model.parameters import DEFAULTS
from . import field_types as ft
from . import raster_io as rio
from .machine_params import add_machine_parameters
from .pipeline import Canceled

DEM = "DEM"
RESISTANCE = "RESISTANCE"
DISADVANTAGE = "DISADVANTAGE"
NEIGHBOURS = "NEIGHBOURS"
COST = "COST"
LATERAL_LIMIT_DEG = "LATERAL_LIMIT_DEG"
P_NOGO = "P_NOGO"
MAX_P_NOGO = "MAX_P_NOGO"
MAX_P_NOGO_FIELD = "max_p_nogo"
"""Route attribute: the largest P(no-go) of the route's cells (NULL without P_NOGO)."""

NEIGHBOUR_OPTIONS = ("8", "16")
COST_OPTIONS = tuple(mroute.COST_KINDS)  # energy, time

ROUTE_STAT_FIELDS = ("cost", "length_m", "surface_length_m", "energy_kj", "time_s", "max_slope_deg",
                     "max_lateral_deg", "mean_speed_m_s")
"""Route attributes of OUTPUT_ROUTES (after the start and end ids), keys of the model's route stats."""


# ------------------------------------------------------------------------------ parameters


def add_grid_parameters(alg) -> None:
    """DEM (defines the grid) and RESISTANCE (F_b of *Cost surface*)."""
    alg.addParameter(QgsProcessingParameterRasterLayer(DEM, tr("DEM (metres, projected CRS): defines the grid")))
    alg.addParameter(QgsProcessingParameterRasterLayer(
        RESISTANCE, tr("Horizontal resistance F_b [kN] (Cost surface output; nodata = no-go)")))


def add_risk_parameters(alg) -> None:
    """P_NOGO (the risk map of *Trafficability risk*, optional) and MAX_P_NOGO (cells above it are no-go)."""
    alg.addParameter(QgsProcessingParameterRasterLayer(
        P_NOGO, tr("Probability of no-go P (Trafficability risk output, 0–1; nodata = no-go)"), optional=True))
    alg.addParameter(QgsProcessingParameterNumber(
        MAX_P_NOGO, tr("Highest P(no-go) a route may enter (with P_NOGO)"), QgsProcessingParameterNumber.Double,
        defaultValue=0.1, minValue=0.0, maxValue=1.0))


def risk_help() -> str:
    """The help paragraph of P_NOGO / MAX_P_NOGO and the routes' max_p_nogo."""
    return tr("<p><b>Risk</b>: with P_NOGO (the Trafficability risk output, 0–1) every cell whose probability "
              "of no-go is above MAX_P_NOGO (default 0.1), or nodata, is no-go: the routes keep to cells where "
              "the go is sure enough. The routes' attribute max_p_nogo is the largest P(no-go) on the route "
              "(empty without P_NOGO).</p>")


def add_move_parameters(alg) -> None:
    """NEIGHBOURS, COST, LATERAL_LIMIT_DEG, then the machine parameters."""
    p = QgsProcessingParameterEnum(NEIGHBOURS, tr("Moves: 8 neighbours or 16 (with knight moves)"),
                                   options=list(NEIGHBOUR_OPTIONS), defaultValue="16")
    p.setUsesStaticStrings(True)
    alg.addParameter(p)
    p = QgsProcessingParameterEnum(COST, tr("Cost to minimise: energy (kJ) or time (s)"),
                                   options=list(COST_OPTIONS), defaultValue="energy")
    p.setUsesStaticStrings(True)
    alg.addParameter(p)
    alg.addParameter(QgsProcessingParameterNumber(
        LATERAL_LIMIT_DEG, tr("Lateral inclination limit [°] (§3.1.1)"), QgsProcessingParameterNumber.Double,
        defaultValue=DEFAULTS.lateral_limit_deg, minValue=0.0, maxValue=90.0))
    add_machine_parameters(alg, preset_optional=True)


def move_options(alg, parameters, context) -> Tuple[int, str, float]:
    """(neighbours 8/16, cost kind, lateral inclination limit °) of :func:`add_move_parameters`."""
    neighbours = int(alg.parameterAsEnumString(parameters, NEIGHBOURS, context) or 16)
    cost_kind = alg.parameterAsEnumString(parameters, COST, context) or "energy"
    lateral = alg.parameterAsDouble(parameters, LATERAL_LIMIT_DEG, context)
    return neighbours, cost_kind, lateral


# ------------------------------------------------------------------------------ rasters


class RouteRasters(NamedTuple):
    grid: rio.GridSpec
    crs: QgsCoordinateReferenceSystem
    """The DEM's CRS (of the grid, the points and the outputs)."""
    z: np.ndarray
    """Heights [m], NaN = DEM nodata."""
    fb: np.ndarray
    """Horizontal resistance F_b [kN], inf = no-go (nodata)."""
    disadvantage: Optional[np.ndarray]
    """Coefficient of disadvantage, inf = forbidden (nodata); None without DISADVANTAGE."""
    p_nogo: Optional[np.ndarray] = None
    """P(no-go) of the cells (NaN = nodata); None without P_NOGO.  Cells above MAX_P_NOGO are in ``fb`` as inf."""
    minima: Optional[Tuple[float, float]] = None
    """(smallest F_b of RESISTANCE's valid cells, smallest coefficient of DISADVANTAGE's valid cells or 1):
    the cost bound of point-to-point windows (RouteSurface.bound_minima), as RouteWindows takes them from
    GDAL, so that reading whole or by windows searches the same windows."""

    def route_max_p_nogo(self, path) -> Optional[float]:
        """The largest P(no-go) of the cells of a route's ``path`` [(row, col)], None without P_NOGO."""
        return route_max_p_nogo(self, path)


def aligned_path(alg, parameters, name, context, grid, workdir, resampling="nearest") -> str:
    """The path of raster parameter ``name`` on ``grid`` (itself when already on it, else aligned into
    ``workdir``); fails naming it."""
    path = alg.raster_source(parameters, name, context)
    try:
        return rio.align_raster(path, grid, resampling, workdir=workdir)
    except rio.RasterIOError as exc:
        alg.fail(tr("{0}: {1}").format(name, str(exc)))


def read_aligned(alg, parameters, name, context, grid, workdir, resampling="nearest"):
    """(values, nodata mask) of raster parameter ``name`` aligned to ``grid``; fails naming it."""
    path = aligned_path(alg, parameters, name, context, grid, workdir, resampling)
    try:
        return rio.read_full(path)
    except rio.RasterIOError as exc:
        alg.fail(tr("{0}: {1}").format(name, str(exc)))


def route_grid(alg, parameters, context):
    """(the grid of the DEM, its CRS); a DEM that is not in a projected CRS is refused."""
    dem_layer = alg.parameterAsRasterLayer(parameters, DEM, context)
    alg.require_projected(dem_layer, "DEM")
    try:
        return rio.grid_from_raster(alg.raster_source(parameters, DEM, context)), dem_layer.crs()
    except rio.RasterIOError as exc:
        alg.fail(tr("DEM: {0}").format(str(exc)))


def read_route_rasters(alg, parameters, context, workdir, grid_crs=None) -> RouteRasters:
    """The DEM (projected CRS required; its grid), RESISTANCE and the optional DISADVANTAGE on it
    (``grid_crs``: the :func:`route_grid` when already known)."""
    with timing.phase("read rasters"):
        return _read_route_rasters(alg, parameters, context, workdir, grid_crs or route_grid(alg, parameters, context))


def _read_route_rasters(alg, parameters, context, workdir, grid_crs) -> RouteRasters:
    grid, crs = grid_crs
    dem_path = alg.raster_source(parameters, DEM, context)
    try:
        dem, dem_nd = rio.read_full(rio.align_raster(dem_path, grid, "bilinear", workdir=workdir))
    except rio.RasterIOError as exc:
        alg.fail(tr("DEM: {0}").format(str(exc)))
    z = route_values.heights(dem, dem_nd)
    if not np.isfinite(z).any():
        alg.fail(tr("DEM: every cell is nodata; give a DEM with heights."))
    res, res_nd = read_aligned(alg, parameters, RESISTANCE, context, grid, workdir)
    fb = route_values.resistance(res, res_nd)
    fb_min = _refuse_negative(alg, RESISTANCE, fb, tr("a horizontal resistance F_b is ≥ 0 kN (use the cost "
                                                      "surface's OUTPUT_RESISTANCE)"))
    if not np.isfinite(fb).any():
        alg.fail(tr("RESISTANCE has no passable cell: every cell is no-go or nodata. Look at the cost "
                    "surface's reason raster (OUTPUT_REASON) to see which limit fails (e.g. snow too deep)."))
    fb, p_nogo = risk_mask(alg, parameters, context, grid, workdir, fb)
    dis, k_min = None, 1.0
    if alg.is_set(parameters, DISADVANTAGE):
        d, d_nd = read_aligned(alg, parameters, DISADVANTAGE, context, grid, workdir)
        dis = route_values.disadvantage(d, d_nd)
        k_min = _refuse_negative(alg, DISADVANTAGE, dis, tr("a coefficient of disadvantage is 0 … ∞"))
    return RouteRasters(grid, crs, z, fb, dis, p_nogo, (fb_min, k_min))


class RouteWindows:
    """The route rasters of :func:`read_route_rasters` read window by window (GDAL windowed reads)
    for the point-to-point search of one start–end pair (:class:`model.route.WindowedSurface`):
    the cost no longer grows with the grid.  The same values as the whole-raster read: rasters not
    on the DEM grid are aligned as warped VRTs (nearest neighbour, as :func:`read_aligned`), read
    by windows too.  :meth:`open` returns None when a whole-raster check would refuse the run
    (negative values, probabilities outside 0 … 1): then the caller reads the rasters whole, which
    fails with the usual message.  ``last`` holds the arrays of the last window read (with
    ``origin``), for the route's P(no-go)."""

    def __init__(self, grid, crs, dem, res, dis, p_nogo, max_p_nogo, minima):
        self.grid, self.crs = grid, crs
        self.paths = {"dem": dem, "res": res, "dis": dis, "p_nogo": p_nogo}
        self.max_p_nogo = max_p_nogo
        self.minima = minima
        self.last = None
        self.origin = (0, 0)

    @classmethod
    def open(cls, alg, parameters, context, workdir, grid, crs) -> Optional[RouteWindows]:
        def aligned(name):
            path = alg.raster_source(parameters, name, context)
            try:
                return rio.aligned_view(path, grid, "nearest", workdir=workdir)[0]
            except rio.RasterIOError as exc:
                alg.fail(tr("{0}: {1}").format(name, str(exc)))

        with timing.phase("read rasters"):
            dem = alg.raster_source(parameters, DEM, context)
            res = aligned(RESISTANCE)
            res_range = rio.band_min_max(res)
            if res_range is None or res_range[0] < 0:
                return None  # no passable cell or a negative F_b: refused by the whole-raster read
            dis = aligned(DISADVANTAGE) if alg.is_set(parameters, DISADVANTAGE) else None
            k_min = 1.0
            if dis is not None:
                dis_range = rio.band_min_max(dis)
                if dis_range is not None and dis_range[0] < 0:
                    return None
                k_min = dis_range[0] if dis_range is not None else np.inf
            p_nogo, limit = None, None
            if alg.is_set(parameters, P_NOGO):
                p_nogo = aligned(P_NOGO)
                p_range = rio.band_min_max(p_nogo)
                if p_range is not None and (p_range[0] < 0 or p_range[1] > 1):
                    return None
                limit = alg.parameterAsDouble(parameters, MAX_P_NOGO, context)
        return cls(grid, crs, dem, res, dis, p_nogo, limit, (res_range[0], k_min))

    def surface(self, alg, machine, summary, neighbours, cost_kind, lateral_limit_deg, load_state=None):
        """The :class:`model.route.WindowedSurface` of :func:`route_surface` on these windows."""
        grid = self.grid
        try:
            return mroute.WindowedSurface(
                (grid.ysize, grid.xsize), (grid.cell_size_x, grid.cell_size_y), self.read, self.minima,
                **surface_options(machine, summary, neighbours, cost_kind, lateral_limit_deg, load_state))
        except ModelInputError:
            raise
        except ValueError as exc:
            alg.fail(str(exc))

    def route_max_p_nogo(self, path) -> Optional[float]:
        """The largest P(no-go) of the cells of ``path`` (inside the last window), None without P_NOGO."""
        if self.last is None or self.last["p_nogo"] is None or not len(path):
            return None
        rows, cols = (np.asarray(path) - np.asarray(self.origin)).T
        return float(np.nanmax(self.last["p_nogo"][rows, cols]))

    def read(self, r0, r1, c0, c1):
        """(heights, F_b, coefficient of disadvantage or None) of rows r0:r1, columns c0:c1, with
        the conventions of :func:`read_route_rasters` (NaN = DEM nodata, inf = no-go / forbidden)."""
        with timing.phase("read rasters"):
            box = (r0, c0, r1 - r0, c1 - c0)
            dem, dem_nd = rio.read_box(self.paths["dem"], *box)
            z = route_values.heights(dem, dem_nd)
            res, res_nd = rio.read_box(self.paths["res"], *box)
            fb = route_values.resistance(res, res_nd)
            p = None
            if self.paths["p_nogo"] is not None:
                pv, p_nd = rio.read_box(self.paths["p_nogo"], *box)
                fb, p = route_values.risk_masked(fb, pv, p_nd, self.max_p_nogo)
            dis = None
            if self.paths["dis"] is not None:
                d, d_nd = rio.read_box(self.paths["dis"], *box)
                dis = route_values.disadvantage(d, d_nd)
        self.last, self.origin = {"z": z, "fb": fb, "dis": dis, "p_nogo": p}, (r0, c0)
        return z, fb, dis


def risk_mask(alg, parameters, context, grid, workdir, fb):
    """(F_b with the cells of P(no-go) > MAX_P_NOGO or nodata as no-go (inf), P(no-go) or None)."""
    if not alg.is_set(parameters, P_NOGO):
        return fb, None
    p, p_nd = read_aligned(alg, parameters, P_NOGO, context, grid, workdir)
    limit = alg.parameterAsDouble(parameters, MAX_P_NOGO, context)
    fb, p = route_values.risk_masked(fb, p, p_nd, limit)
    if np.any((p < 0) | (p > 1)):
        alg.fail(tr("{0}: a probability of no-go is 0 … 1; the raster has values from {1:g} to {2:g}.").format(
            P_NOGO, float(np.nanmin(p)), float(np.nanmax(p))))
    return fb, p


def route_max_p_nogo(rasters: RouteRasters, path) -> Optional[float]:
    """The largest P(no-go) of the cells of a route's ``path`` [(row, col)], None without P_NOGO."""
    if rasters.p_nogo is None or not len(path):
        return None
    rows, cols = np.asarray(path).T
    return float(np.nanmax(rasters.p_nogo[rows, cols]))


def _refuse_negative(alg, name, values, rule) -> float:
    """Fail naming raster parameter ``name`` when ``values`` (nodata = ±inf / NaN) has a negative value;
    else return the smallest value (inf when every cell is nodata)."""
    low = float(np.fmin.reduce(values, axis=None)) if values.size else np.inf
    if low < 0:
        count = int(np.count_nonzero(values < 0))
        alg.fail(tr("{0}: {1} cell(s) are negative (lowest {2:g}); {3}. Set them to nodata (no-go) or fix "
                    "the raster.").format(name, count, low, rule))
    return low


def load_state_of(machine) -> str:
    """The driving-speed parameter set of a machine as it drives: "loaded" with a load, else "empty"."""
    return "loaded" if machine.effective_load_mass_kg > 0 else "empty"


def surface_options(machine, summary, neighbours, cost_kind, lateral_limit_deg, load_state=None) -> dict:
    """The keyword arguments of :func:`model.route.prepare_surface` for the machine (``summary`` =
    machine_summary); ``load_state`` defaults to the machine's (:func:`load_state_of`)."""
    return dict(weight_kn=summary["W_TOTAL_KN"], net_power_kw=summary["NET_POWER_KW"],
                max_speed_m_s=machine.max_speed_m_s, neighbours=neighbours, cost=cost_kind,
                lateral_limit_deg=lateral_limit_deg, load_state=load_state or load_state_of(machine))


def route_surface(alg, machine, summary, rasters: RouteRasters, neighbours, cost_kind, lateral_limit_deg,
                  load_state=None):
    """:func:`model.route.prepare_surface` of the machine (``summary`` = machine_summary) on the
    rasters; ``load_state`` defaults to the machine's (:func:`load_state_of`)."""
    grid = rasters.grid
    try:
        surface = mroute.prepare_surface(
            rasters.z, rasters.fb, (grid.cell_size_x, grid.cell_size_y), disadvantage=rasters.disadvantage,
            **surface_options(machine, summary, neighbours, cost_kind, lateral_limit_deg, load_state))
    except ModelInputError:
        raise  # carries its field: the algorithm names the parameter (pipeline.map_errors)
    except ValueError as exc:
        alg.fail(str(exc))
    surface.bound_minima = rasters.minima
    return surface


# ------------------------------------------------------------------------------ search


@contextlib.contextmanager
def route_search(run):
    """Yield the ``progress`` callback of a model route search in the current step of the
    pipeline ``run``: the search's fraction moves the dialog's bar across the step, and Cancel
    stops the search (polled every few thousand settled cells); a cancelled search becomes the
    pipeline's cancel, which leaves no output."""
    feedback = run.feedback

    def progress(fraction: float) -> bool:
        run.progress(fraction)
        return feedback.isCanceled()

    try:
        yield progress if feedback is not None else None
    except mroute.SearchCancelled:
        raise Canceled() from None


CELL_PROBLEM_TEXT = {
    "outside_grid": tr_noop("outside the DEM"),
    "dem_nodata": tr_noop("on DEM nodata"),
    "no_go": tr_noop("in a no-go cell of the resistance raster"),
    "forbidden": tr_noop("in a forbidden cell (coefficient of disadvantage infinite)"),
}
"""The model's cell problem codes (model.route.CELL_PROBLEMS) in words to translate."""


def cell_problem_text(code: str) -> str:
    """Why a cell cannot be a route end (a code of model.route.CELL_PROBLEMS), translated."""
    return tr(CELL_PROBLEM_TEXT[code])


# ------------------------------------------------------------------------------ cells


def cell_of_point(x: float, y: float, geotransform, shape) -> Optional[Tuple[int, int]]:
    """(row, col) of the cell containing (x, y), or None outside the grid."""
    x0, dx, _, y0, _, dy = geotransform
    col = math.floor((x - x0) / dx)
    row = math.floor((y - y0) / dy)
    if 0 <= row < shape[0] and 0 <= col < shape[1]:
        return int(row), int(col)
    return None


def cell_centre(row: int, col: int, geotransform) -> Tuple[float, float]:
    x0, dx, _, y0, _, dy = geotransform
    return x0 + (col + 0.5) * dx, y0 + (row + 0.5) * dy


def reprojected(geometry, transform):
    """(a copy of ``geometry`` reprojected by the QgsCoordinateTransform, None), or (None, the error)."""
    g = QgsGeometry(geometry)
    try:
        g.transform(transform)
    except Exception as exc:  # QgsCsException
        return None, exc
    return g, None


# ------------------------------------------------------------------------------ outputs


def add_route_stat_fields(fields) -> None:
    """Append the :data:`ROUTE_STAT_FIELDS` (doubles) to ``fields``."""
    for name in ROUTE_STAT_FIELDS:
        fields.append(QgsField(name, ft.DOUBLE))


def route_line(path, geotransform) -> QgsGeometry:
    """The line through the centres of the route's cells (a one-cell route: a zero-length line)."""
    pts = [QgsPoint(*cell_centre(rr, cc, geotransform)) for rr, cc in path]
    if len(pts) == 1:
        pts.append(QgsPoint(pts[0].x(), pts[0].y()))
    return QgsGeometry(QgsLineString(pts))


def routes_style(layer):
    from qgis.core import QgsLineSymbol, QgsSingleSymbolRenderer

    sym = QgsLineSymbol.createSimple({"line_color": "#7a0177", "line_width": "0.6", "capstyle": "round"})
    layer.setRenderer(QgsSingleSymbolRenderer(sym))
