"""Stands to road: the parameter and output names, the help text, the parameters and their checks
(a mixin of :class:`.standstoroad.StandsToRoadAlgorithm`)."""

from __future__ import annotations

import math

from qgis.core import (
    QgsExpression,
    QgsProcessing,
    QgsProcessingOutputNumber,
    QgsProcessingParameterEnum,
    QgsProcessingParameterExpression,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterLayer,
)

from ..i18n_support import tr
from . import field_types as ft
from . import route_explain as rx
from .machine_params import machine_help, machine_problems, resistance_machine_help
from .route_common import DISADVANTAGE, add_grid_parameters, add_move_parameters, add_risk_parameters, risk_help
from .scheduler_params import (  # noqa: F401  (DASK_SCHEDULER: also standstoroad.DASK_SCHEDULER)
    DASK_SCHEDULER,
    add_scheduler_parameter,
    scheduler_from_parameters,
    scheduler_problems,
)

STANDS = "STANDS"
STAND_ID_FIELD = "STAND_ID_FIELD"
WEIGHT_FIELD = "WEIGHT_FIELD"
ROADS = "ROADS"
ROAD_FILTER = "ROAD_FILTER"
REASON = "REASON"
RESISTANCE_EMPTY = "RESISTANCE_EMPTY"
VOLUME_RASTER = "VOLUME_RASTER"
CENTRE = "CENTRE"
MAX_FORWARDING_M = "MAX_FORWARDING_M"
TILE_SIZE_M = "TILE_SIZE_M"
HALO_EXCEEDED_FIELD = "halo_exceeded"
"""OUTPUT_STANDS field of a tiled run: 1 where the stand's best route might leave its window (flagged)."""
DEFAULT_MAX_FORWARDING_M = 2000.0
AUTO_TILE_HALOS = 4.0
"""TILE_SIZE_M = 0 (automatic): tiles of this many MAX_FORWARDING_M (a window is then 1.5² = 2.25 tiles)."""
OUTPUT_ROUTES = "OUTPUT_ROUTES"
OUTPUT_STANDS = "OUTPUT_STANDS"
OUTPUT_LANDINGS = "OUTPUT_LANDINGS"
STANDS_TOTAL = "STANDS_TOTAL"
STANDS_REACHABLE = "STANDS_REACHABLE"
MEAN_FORWARDING_DISTANCE_M = "MEAN_FORWARDING_DISTANCE_M"
MEAN_TIME_S = "MEAN_TIME_S"
WEIGHTED_MEAN_FORWARDING_DISTANCE_M = "WEIGHTED_MEAN_FORWARDING_DISTANCE_M"

CENTRES = ("centroid", "point_on_surface", "volume_weighted")

STAND_RESULT_FIELDS = (
    ("forwarding_distance_m", ft.DOUBLE),
    ("surface_distance_m", ft.DOUBLE),
    ("cost", ft.DOUBLE),
    ("energy_kj", ft.DOUBLE),
    ("time_s", ft.DOUBLE),
    ("empty_time_s", ft.DOUBLE),
    ("loaded_time_s", ft.DOUBLE),
    ("cycle_time_s", ft.DOUBLE),
    ("empty_energy_kj", ft.DOUBLE),
    ("loaded_energy_kj", ft.DOUBLE),
    ("max_lateral_deg", ft.DOUBLE),
    ("reachable", ft.STRING),
    ("reason", ft.STRING),
    ("landing_id", ft.INT),
    ("centre_x", ft.DOUBLE),
    ("centre_y", ft.DOUBLE),
)



def stands_help() -> str:
    """The help of *Stands to road* (HTML, translated)."""
    return tr(
        "<p>For every tree stand (§4) the cheapest off-road route of the machine from the stand's "
        "haulage centre to the nearest reachable road cell (§5), on the cost surface of §7: moves "
        "priced by the route model of <i>Optimal route</i> (slope resistance of table 3.1 in the "
        "direction of travel, F_b of the cells, lateral-inclination and power go/no-go per move).</p>"
        "<p>One multi-source search runs from all road cells on the reversed graph, so each stand's "
        "cost is exact for travel <b>from the stand to the road</b>, and the run time hardly grows "
        "with the number of stands.</p>"
        "<p><b>Inputs</b>: stand polygons (optional id field and volume/weight field), road lines "
        "with an optional filter expression for the roads that can take a landing (e.g. "
        "<code>\"road_class\" &gt;= 5</code>), the DEM (projected CRS), the RESISTANCE raster of "
        "<i>Cost surface</i> (F_b, kN; nodata = no-go) and optionally its coefficient of disadvantage "
        "raster and its reason raster (to say why a stand's centre is no-go). The graphical-modeller "
        "model <i>Stands to road with season</i> chains wetness and frost depth → cost surface → this "
        "algorithm.</p>"
        "<p><b>Haulage centre</b>: the polygon centroid (may fall outside a concave stand), a point "
        "guaranteed on the polygon, or the mean of the stand's cells weighted by the VOLUME_RASTER "
        "(m³/ha) — by cell area, i.e. the mean of the cell centres, when no volume raster is given.</p>"
        "<p><b>Outputs</b>: routes (one line per reachable stand, with the attributes of <i>Optimal "
        "route</i>), the stands with forwarding distance (horizontal route length, m), surface "
        "distance, cost, energy, time, reachable yes/no and the reason, and the landings (one point "
        "per road cell that receives stands, with the number of stands, their ids, their summed "
        "weight and the road's attributes). Invalid geometries are repaired; multipart stands are "
        "one stand.</p>"
        "<p><b>Forwarding cycle</b>: with RESISTANCE_EMPTY (the Cost surface of the same machine without "
        "load, load mass 0) the empty leg is routed too, from the stand's landing to the stand, with the "
        "unloaded weight and the empty driving speeds; the loaded leg runs stand → road on RESISTANCE "
        "with the loaded weight. OUTPUT_STANDS then has empty_time_s, loaded_time_s, cycle_time_s = "
        "empty + loaded [s], empty_energy_kj and loaded_energy_kj [kJ]; OUTPUT_ROUTES has one line per "
        "leg, its <code>leg</code> field says empty or loaded. A stand that is reachable empty but not "
        "loaded is reported so (reachable = no, its empty leg from the nearest road cell).</p>"
    ) + tr(
        "<p><b>Region scale: tiles and a Dask cluster</b> (advanced): with TILE_SIZE_M &gt; 0 or a "
        "DASK_SCHEDULER the stands are routed in tiles of TILE_SIZE_M [m] (0: automatic, 4 × "
        "MAX_FORWARDING_M), grouped by the tile of their haulage centre's cell; each tile is routed in a window "
        "of the tile and a halo of MAX_FORWARDING_M [m] (default 2000 m) around it, from the road cells in the "
        "window, and the tiles run in this process or on the Dask cluster of DASK_SCHEDULER (empty: in "
        "process; local:N: N local worker processes; tcp://HOST:PORT: an existing scheduler; see "
        "docs/cluster.md). A stand's result is the single-machine run's whenever the window proves that no "
        "route leaving it can be cheaper (reaching the window's border costs at least the stand's route to "
        "the road). A stand for which that cannot be proved keeps the best route inside its window but is "
        "<b>flagged</b>: OUTPUT_STANDS has the field <code>halo_exceeded</code> (1 = the best route may leave "
        "the halo: increase MAX_FORWARDING_M; 0 = exact), and the log counts them. Without TILE_SIZE_M and "
        "DASK_SCHEDULER one search covers the whole grid, as before, and there is no such field.</p>"
    ) + risk_help() + rx.segments_help() + tr("<p>In Stands to road a segment's route_id is the position of its "
                                              "route in OUTPUT_ROUTES (1, 2, …).</p>") + tr(
        "<p>With RESISTANCE_EMPTY the segments are those of the loaded legs.</p>") + resistance_machine_help() \
        + machine_help()


class StandsParameters:
    """The parameters of *Stands to road* and their checks."""

    def initAlgorithm(self, config=None):  # noqa: N802
        self.addParameter(QgsProcessingParameterFeatureSource(
            STANDS, tr("Tree stands (polygons)"), [QgsProcessing.TypeVectorPolygon]))
        self.addParameter(QgsProcessingParameterField(
            STAND_ID_FIELD, tr("Stand id field (empty: feature id)"), parentLayerParameterName=STANDS,
            optional=True))
        self.addParameter(QgsProcessingParameterField(
            WEIGHT_FIELD, tr("Volume / weight field (e.g. m³), summed per landing"), parentLayerParameterName=STANDS,
            type=QgsProcessingParameterField.Numeric, optional=True))
        self.addParameter(QgsProcessingParameterFeatureSource(
            ROADS, tr("Roads (lines)"), [QgsProcessing.TypeVectorLine]))
        self.addParameter(QgsProcessingParameterExpression(
            ROAD_FILTER, tr("Roads that can take a landing (filter expression; empty: all)"),
            parentLayerParameterName=ROADS, optional=True))
        add_grid_parameters(self)
        self.addParameter(QgsProcessingParameterRasterLayer(
            DISADVANTAGE, tr("Coefficient of disadvantage raster (Cost surface output; nodata = forbidden)"),
            optional=True))
        add_risk_parameters(self)
        self.add_parameter(QgsProcessingParameterRasterLayer(
            REASON, tr("No-go reason raster (Cost surface output, for messages)"), optional=True), advanced=True)
        self.addParameter(QgsProcessingParameterRasterLayer(
            RESISTANCE_EMPTY, tr("Horizontal resistance F_b of the machine without load [kN] (Cost surface with "
                                 "load 0; optional: also routes the empty leg road → stand)"), optional=True))
        self.addParameter(QgsProcessingParameterRasterLayer(
            VOLUME_RASTER, tr("Growing stock raster [m³/ha] (for the volume-weighted centre)"), optional=True))
        p = QgsProcessingParameterEnum(CENTRE, tr("Haulage centre of a stand"), options=list(CENTRES),
                                       defaultValue="point_on_surface")
        p.setUsesStaticStrings(True)
        self.addParameter(p)
        add_move_parameters(self)
        self.addParameter(QgsProcessingParameterFeatureSink(
            OUTPUT_ROUTES, tr("Forwarding routes"), QgsProcessing.TypeVectorLine))
        self.addParameter(QgsProcessingParameterFeatureSink(
            OUTPUT_STANDS, tr("Stands with forwarding distance"), QgsProcessing.TypeVectorPolygon))
        self.addParameter(QgsProcessingParameterFeatureSink(
            OUTPUT_LANDINGS, tr("Landings"), QgsProcessing.TypeVectorPoint))
        rx.add_segment_parameters(self)
        self.add_parameter(QgsProcessingParameterNumber(
            MAX_FORWARDING_M, tr("Halo around each tile: the window a tile is routed in [m] (with TILE_SIZE_M or "
                                 "DASK_SCHEDULER)"), QgsProcessingParameterNumber.Double,
            defaultValue=DEFAULT_MAX_FORWARDING_M, minValue=0.0), True)
        self.add_parameter(QgsProcessingParameterNumber(
            TILE_SIZE_M, tr("Tile size [m] (0: one search over the whole grid; automatic 4 × MAX_FORWARDING_M with "
                            "DASK_SCHEDULER)"), QgsProcessingParameterNumber.Double, defaultValue=0.0, minValue=0.0),
            True)
        add_scheduler_parameter(self)
        self.addOutput(QgsProcessingOutputNumber(STANDS_TOTAL, tr("Number of stands")))
        self.addOutput(QgsProcessingOutputNumber(STANDS_REACHABLE, tr("Number of stands with a route")))
        self.addOutput(QgsProcessingOutputNumber(MEAN_FORWARDING_DISTANCE_M,
                                                 tr("Mean forwarding distance of the reachable stands [m]")))
        self.addOutput(QgsProcessingOutputNumber(MEAN_TIME_S, tr("Mean one-way driving time [s]")))
        self.addOutput(QgsProcessingOutputNumber(WEIGHTED_MEAN_FORWARDING_DISTANCE_M,
                                                 tr("Weight-weighted mean forwarding distance [m]")))

    # ------------------------------------------------------------------------ checks
    def check_parameters(self, parameters, context):
        problems = list(machine_problems(self, parameters, context))
        if self.is_set(parameters, ROAD_FILTER):
            text = self.parameterAsExpression(parameters, ROAD_FILTER, context)
            if text.strip():
                expr = QgsExpression(text)
                if expr.hasParserError():
                    problems.append(tr("ROAD_FILTER: {0}").format(expr.parserErrorString()))
        problems += scheduler_problems(self, parameters, context)
        for name, low in ((MAX_FORWARDING_M, "> 0"), (TILE_SIZE_M, "≥ 0")):
            if self.is_set(parameters, name):
                value = self.parameterAsDouble(parameters, name, context)
                if not math.isfinite(value) or (value <= 0 if name == MAX_FORWARDING_M else value < 0):
                    problems.append(tr("{0}: {1:g} m is not a length {2} m; give a finite length {2} m.")
                                    .format(name, value, low))
        return problems

    def tiling(self, parameters, context):
        """(scheduler, tile size m, halo m) of a tiled run, or None for one search over the whole grid."""
        scheduler = scheduler_from_parameters(self, parameters, context)
        tile = self.parameterAsDouble(parameters, TILE_SIZE_M, context) if self.is_set(parameters, TILE_SIZE_M) else 0.0
        halo = self.parameterAsDouble(parameters, MAX_FORWARDING_M, context) if self.is_set(
            parameters, MAX_FORWARDING_M) else DEFAULT_MAX_FORWARDING_M
        if scheduler.kind == "inprocess" and tile <= 0:
            return None
        return scheduler, (tile if tile > 0 else AUTO_TILE_HALOS * halo), halo
