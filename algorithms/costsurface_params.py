"""Cost surface: the parameter names, the declared outputs, the help text, the input parameters and
their checks (shared with the risk map, :mod:`.trafficabilityrisk`, through :class:`CostSurfaceParameters`)."""

from __future__ import annotations

import math

from qgis.core import (
    QgsProcessing,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterEnum,
    QgsProcessingParameterExpression,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterLayer,
)

from ..engine.costsurface_blocks import (
    CHAINS_NODATA,
    COMPONENT_BANDS,
    FLOAT_NODATA,
    OUTPUT_CHAINS,
    OUTPUT_COMPONENTS,
    OUTPUT_DISADVANTAGE,
    OUTPUT_FRICTION,
    OUTPUT_REASON,
    OUTPUT_RESISTANCE,
    OUTPUT_ROLLING_COEFF,
    OUTPUT_SAFE_LOAD,
    OUTPUT_SINKAGE,
)
from ..i18n_support import tr, tr_noop
from ..model.conditions import CONSTANT_CONDITIONS, RASTER_CONDITIONS, condition
from . import raster_io as rio
from . import styling
from .help_text import reason_legend
from .machine_params import add_machine_parameters, machine_help, machine_problems
from .pipeline import RasterOutput
from .scheduler_params import scheduler_problems
from .soil_params import add_soil_parameters, soil_problems

DEM = "DEM"
REPROJECT_DEM = "REPROJECT_DEM"
# the condition parameters, as model/conditions.py names them
MOISTURE_PCT, MOISTURE_RASTER = condition("moisture_pct").parameters
SNOW_DEPTH_M, SNOW_DEPTH_RASTER = condition("snow_depth_m").parameters
FROST_DEPTH_M, FROST_DEPTH_RASTER = condition("frost_depth_m").parameters
OBSTACLE_M_PER_M, OBSTACLE_RASTER = condition("obstacle_m_per_m").parameters
OBSTACLE_HEIGHT_M, OBSTACLE_HEIGHT_RASTER = condition("obstacle_height_m").parameters
(ICE_BLUE_CM,), (ICE_SNOW_CM,), (THAW_DAYS,), (AIR_TEMP_C,) = (
    condition(n).parameters for n in ("ice_blue_cm", "ice_snow_cm", "thaw_days", "air_temp_c"))
SNOW_DENSITY = "SNOW_DENSITY"
CHAINS = "CHAINS"
WATER = "WATER"
DISADVANTAGE = "DISADVANTAGE"
DISADVANTAGE_FIELD = "DISADVANTAGE_FIELD"
HOUR = "HOUR"
CLEARANCE = "CLEARANCE"
CLEARANCE_WIDTH_FIELD = "CLEARANCE_WIDTH_FIELD"
CLEARANCE_HEIGHT_FIELD = "CLEARANCE_HEIGHT_FIELD"
BLOCK_ROWS = "BLOCK_ROWS"

SNOW_DENSITIES = ("low", "high")
_FORBIDDEN_BURN = 1.0e30  # what the temporary layer stores for "forbidden" (float32-safe)
MOISTURE_MAX_PCT = condition("moisture_pct").max

CONDITIONS = tuple((c.name, c.constant_param, c.raster_param, c.label, c.unit, c.min, c.max, c.default)
                   for c in RASTER_CONDITIONS)
"""(name, constant parameter, raster parameter, label, unit, min, max, default) of every condition that
may be a raster: the lines of model.conditions.RASTER_CONDITIONS."""

# optional diagnostics: name → (label, dtype, nodata, bands, band descriptions)
DIAGNOSTICS = {
    OUTPUT_ROLLING_COEFF: (tr_noop("Rolling resistance coefficient μ_R (band 1 front, 2 rear)"), "float32",
                           FLOAT_NODATA, 2, ("front axle", "rear axle")),
    OUTPUT_SINKAGE: (tr_noop("Sinkage z [m] (band 1 front, 2 rear)"), "float32", FLOAT_NODATA, 2,
                     ("front axle", "rear axle")),
    OUTPUT_SAFE_LOAD: (tr_noop("Safe wheel load W_imax [kN] (band 1 front, 2 rear)"), "float32", FLOAT_NODATA, 2,
                       ("front axle", "rear axle")),
    OUTPUT_CHAINS: (tr_noop("Tyre chains needed (1 = yes)"), "uint8", CHAINS_NODATA, 1, ("chains needed",)),
    OUTPUT_DISADVANTAGE: (tr_noop("Coefficient of disadvantage (input of the route's DISADVANTAGE)"), "float32",
                          FLOAT_NODATA, 1, ("coefficient of disadvantage",)),
    OUTPUT_COMPONENTS: (tr_noop("Force components of F_b [kN] (bands rolling_kn, obstacle_kn, snow_kn)"),
                        "float32", FLOAT_NODATA, len(COMPONENT_BANDS), COMPONENT_BANDS),
}


def _range_style(name):
    """Pseudocolour over the range the blocks computed for output ``name`` (no second statistics pass)."""
    return lambda run: styling.pseudocolor_style(run.ranges.get(name))


RASTER_OUTPUTS = (
    RasterOutput(OUTPUT_RESISTANCE, tr_noop("Horizontal resistance F_b [kN]"), "float32", FLOAT_NODATA, 1,
                 ("F_b kN",), tr_noop("Resistance F_b (kN)"), _range_style(OUTPUT_RESISTANCE)),
    RasterOutput(OUTPUT_FRICTION, tr_noop("Friction F_b / F_min"), "float32", FLOAT_NODATA, 1, ("F_b / F_min",),
                 tr_noop("Friction F_b/F_min"), _range_style(OUTPUT_FRICTION)),
    RasterOutput(OUTPUT_REASON, tr_noop("No-go reason codes"), "uint16", None, 1, ("no-go reason bits",),
                 tr_noop("No-go reasons"), lambda run: styling.reason_style(run.figures["reasons_present"])),
) + tuple(
    RasterOutput(name, label, dtype, nodata, bands, desc, optional=True,
                 style=(lambda run: styling.chains_style()) if name == OUTPUT_CHAINS else _range_style(name))
    for name, (label, dtype, nodata, bands, desc) in DIAGNOSTICS.items()
)



def costsurface_help() -> str:
    """The help of *Cost surface* (HTML, translated)."""
    return tr(
        "<p>Computes the paper's cost surface of a cell (§7.1, horizontal factor (b)) for one machine: "
        "the direction-independent horizontal resistance <b>F_b = rolling + obstacle + snow</b> (kN), "
        "the dimensionless <b>friction F_b / F_min</b> (F_min = rolling on a paved road, 0.015·W) and "
        "the <b>no-go reason</b> code of every cell (bit flags; 0 = passable; several limits add up). "
        "No-go cells are nodata in the resistance and friction rasters. Slope and lateral inclination "
        "depend on the direction of travel and are applied by the route algorithm.</p>"
        "<p><b>Inputs</b> are aligned to the DEM grid with GDAL (nearest for soil codes, bilinear for "
        "moisture/snow/frost/obstacles; other CRS are reprojected). The DEM must be in a projected CRS "
        "(metres) unless <i>Reproject a geographic DEM</i> is ticked. Soil comes from a raster of soil "
        "codes or from polygons with a code field; codes must be in the soil table (soils.csv format). "
        "Each condition is a constant, or a raster that overrides it; empty moisture means the natural "
        "moisture of the soil table. Water polygons use the ice rules (§3.2.6) instead of the soil. "
        "Disadvantage polygons carry a coefficient of disadvantage (§3.1.3; a field or an expression "
        "that may use <code>@HOUR</code> or <code>\"HOUR\"</code>); an empty value or ≥ 1e9 means "
        "forbidden; outside the polygons it is 1; where polygons overlap the largest wins. Clearance "
        "polygons (gates, underpasses) hold the maximum passable width and height (m).</p>"
        "<p>Optional diagnostics: rolling coefficient, sinkage and safe wheel load (band 1 front "
        "axle, band 2 rear axle), where tyre chains are needed, and the coefficient of disadvantage "
        "raster for the route algorithm's DISADVANTAGE input (forbidden = nodata).</p>"
    ) + tr(
        "<p><b>Conditions and the paper</b>: soil water content (%) lowers the shear strength (§3.2.4, "
        "eq 3.21, table 3.6); the safe wheel load comes from plasticity theory (eq 3.10–3.16), on "
        "frozen ground from the frost plate (eq 3.22–3.23, frost depth in m); sinkage and rolling "
        "resistance follow eq 3.17–3.20; snow depth (m) gives the snow resistance F_S (eq 3.5 low, "
        "3.6 high density) and is no-go above 30 % of the tyre diameter (50 % with chains, §3.2.1); "
        "obstacles (summed height per metre, m/m) give μ_o (eq 3.4) and the highest obstacle (m) is "
        "no-go above the ground clearance (§3.1.2); lake ice follows table 3.7 (§3.2.6).</p>"
    ) + tr(
        "<p><b>Moisture beyond eq 3.21</b> (docs/model.md): wetter than the soil's natural moisture, Young's "
        "modulus falls towards the lower bound of the soil table's range (more sinkage, eq 3.19) and the unit "
        "weight of the frictional bearing term becomes buoyant towards the wet end (liquid limit, or saturation: "
        "the water-table correction); drier than natural, E rises towards the upper bound. At the natural "
        "moisture every value is the soil table's.</p>"
    ) + tr(
        "<p><b>Metsäkeskus stand data</b>: with <i>Soil codes are</i> (SOIL_CODE_LIST) = metsakeskus the soil "
        "codes are the soil types (field <code>soiltype</code>) of the Finnish Forest Centre's open forest data, "
        "mapped onto the soil table as listed in resources/metsakeskus_soiltypes.csv (docs/model.md); a stand "
        "layer is the soil input as it is, with SOIL_FIELD = soiltype.</p>"
    ) + tr(
        "<p><b>Large grids</b>: DASK_SCHEDULER runs the blocks on a Dask cluster (<code>local:N</code>: N "
        "worker processes on this machine; <code>tcp://HOST:PORT</code>: an existing scheduler whose "
        "workers see the input and output folders); empty uses every core of this machine. An output "
        "path ending in <code>.vrt</code> is written as compressed GeoTIFF tiles in the folder "
        "<i>name</i>_tiles beside it, by the workers in parallel, with the VRT over them. The cells are "
        "the same either way.</p>"
    ) + reason_legend() + machine_help()


class CostSurfaceParameters:
    """The input parameters and their checks: a mixin of :class:`.costsurface.CostSurfaceAlgorithm`."""

    def add_inputs(self):
        """The input parameters (shared with the risk map, :mod:`.trafficabilityrisk`)."""
        add = self.add_parameter
        add(QgsProcessingParameterRasterLayer(DEM, tr("DEM (metres, projected CRS): defines the grid")))
        add(QgsProcessingParameterBoolean(REPROJECT_DEM, tr("Reproject a geographic DEM to UTM"),
                                          defaultValue=False), True)
        add_soil_parameters(self, code_list=True)
        for c in RASTER_CONDITIONS:  # a constant (optional: the raster may stand in) and a raster each
            add(QgsProcessingParameterNumber(c.constant_param, f"{tr(c.label)} [{c.unit}]",
                                             QgsProcessingParameterNumber.Double, defaultValue=c.default,
                                             optional=True, minValue=c.min, maxValue=c.max), c.advanced)
            add(QgsProcessingParameterRasterLayer(c.raster_param, tr("{0} raster [{1}] (overrides the value)").format(
                tr(c.label), c.unit), optional=True), c.advanced)
        p = QgsProcessingParameterEnum(SNOW_DENSITY, tr("Snow density (eq 3.5 low: 35·h, eq 3.6 high: 60·h)"),
                                       options=list(SNOW_DENSITIES), defaultValue="low")
        p.setUsesStaticStrings(True)
        add(p)
        add(QgsProcessingParameterBoolean(CHAINS, tr("Tyre chains fitted"), defaultValue=False))
        add(QgsProcessingParameterFeatureSource(WATER, tr("Water polygons (lakes, rivers): ice rules"),
                                                [QgsProcessing.TypeVectorPolygon], optional=True))
        for c in CONSTANT_CONDITIONS:  # the lake-ice conditions: one value for the whole area
            add(QgsProcessingParameterNumber(c.constant_param, tr(c.constant_label),
                                             QgsProcessingParameterNumber.Double, defaultValue=c.default,
                                             minValue=c.min, maxValue=c.max))
        add(QgsProcessingParameterFeatureSource(DISADVANTAGE, tr("Disadvantage / forbidden polygons"),
                                                [QgsProcessing.TypeVectorPolygon], optional=True))
        add(QgsProcessingParameterExpression(
            DISADVANTAGE_FIELD, tr("Coefficient of disadvantage (field or expression; may use @HOUR)"),
            parentLayerParameterName=DISADVANTAGE, optional=True))
        add(QgsProcessingParameterNumber(HOUR, tr("Hour of the day (for the disadvantage expression)"),
                                         QgsProcessingParameterNumber.Double, defaultValue=12.0, minValue=0.0,
                                         maxValue=24.0))
        add(QgsProcessingParameterFeatureSource(CLEARANCE, tr("Clearance polygons (gates, underpasses)"),
                                                [QgsProcessing.TypeVectorPolygon], optional=True))
        add(QgsProcessingParameterField(CLEARANCE_WIDTH_FIELD, tr("Maximum passable width field [m]"),
                                        parentLayerParameterName=CLEARANCE,
                                        type=QgsProcessingParameterField.Numeric, optional=True))
        add(QgsProcessingParameterField(CLEARANCE_HEIGHT_FIELD, tr("Maximum passable height field [m]"),
                                        parentLayerParameterName=CLEARANCE,
                                        type=QgsProcessingParameterField.Numeric, optional=True))
        add_machine_parameters(self)
        add(QgsProcessingParameterNumber(BLOCK_ROWS, tr("Rows per processing block (empty: automatic)"),
                                         QgsProcessingParameterNumber.Integer, optional=True, minValue=1), True)

    def check_parameters(self, parameters, context):
        problems = list(machine_problems(self, parameters, context))
        problems += soil_problems(self, parameters, context)
        problems += scheduler_problems(self, parameters, context)
        for _name, const, _raster, label, unit, lo, hi, _default in CONDITIONS:
            if self.is_set(parameters, const):
                v = self.parameterAsDouble(parameters, const, context)
                if not (lo <= v <= hi) or math.isnan(v):
                    problems.append(tr("{0}: {1} must be between {2} and {3} {4}, got {5}.").format(
                        const, tr(label), lo, hi, unit, v))
        if self.is_set(parameters, DEM):
            layer = self.parameterAsRasterLayer(parameters, DEM, context)
            if layer is not None and layer.isValid() and layer.providerType() == "gdal" and not rio.has_data(
                    layer.source()):
                problems.append(tr("DEM: every cell is nodata; give a DEM with heights."))
        if self.is_set(parameters, CLEARANCE) and not (
            self.is_set(parameters, CLEARANCE_WIDTH_FIELD) or self.is_set(parameters, CLEARANCE_HEIGHT_FIELD)
        ):
            problems.append(tr("CLEARANCE: choose CLEARANCE_WIDTH_FIELD and/or CLEARANCE_HEIGHT_FIELD."))
        return problems
