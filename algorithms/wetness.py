"""Wetness from the DEM (issue 12): depth to water, contributing area, streams and soil moisture.

Thin Processing glue: DEM (and water polygons, soil) onto the DEM grid with
:mod:`.raster_io` → :func:`model.hydrology.wetness` (priority-flood, D8, contributing area,
least-cost depth to water; whole arrays, numba kernels) → with soil,
:func:`model.moisture.moisture_from_dtw_pct` (the drainage state of Metsäkeskus stands moves
the DTW, :func:`model.soil_codes.effective_dtw_m`) → GeoTIFFs written atomically → styled.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np
from qgis.core import (
    NULL,
    QgsProcessing,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterFile,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterLayer,
)

from ..i18n_support import tr, tr_noop
from ..model import hydrology, soil_codes
from ..model.errors import ModelInputError
from ..model.moisture import moisture_from_dtw_pct
from ..model.parameters import DEFAULTS
from ..model.soil import ORGANIC
from . import raster_io as rio
from . import styling
from .pipeline import Canceled, PipelineAlgorithm, RasterOutput
from .soil_params import (
    SOIL,
    SOIL_VECTOR,
    add_soil_parameters,
    soil_codes_on_grid,
    soil_layer_name,
    soil_problems,
    soil_table_from_parameters,
    unknown_codes_message,
)
from .vector_io import vector_source, write_value_polygons

DEM = "DEM"
STREAM_AREA_HA = "STREAM_AREA_HA"
WATER = "WATER"
DRY_DTW_M = "DRY_DTW_M"
DRAINAGE_TABLE = "DRAINAGE_TABLE"
OUTPUT_DTW = "OUTPUT_DTW"
OUTPUT_FLOW_ACCUMULATION = "OUTPUT_FLOW_ACCUMULATION"
OUTPUT_STREAMS = "OUTPUT_STREAMS"
OUTPUT_MOISTURE = "OUTPUT_MOISTURE"

DRAINAGE_FIELD = "drainagestate"
"""Field of a Metsäkeskus stand layer with the drainage state (read from SOIL_VECTOR when present)."""
FLOAT_NODATA = -9999.0
STREAMS_NODATA = 255
USUAL_STREAM_AREA_HA = (0.5, 50.0)
"""Outside this range STREAM_AREA_HA is accepted with a warning (published values: 1–16 ha)."""


RASTER_OUTPUTS = (
    RasterOutput(OUTPUT_DTW, tr_noop("Depth to water [m]"), "float32", FLOAT_NODATA, 1, ("depth to water m",),
                 tr_noop("Depth to water (m)"),
                 lambda run: styling.wetness_style((0.0, 2.0 * run.figures["dry_dtw_m"]))),
    RasterOutput(OUTPUT_FLOW_ACCUMULATION, tr_noop("Contributing area [ha]"), "float32", FLOAT_NODATA, 1,
                 ("contributing area ha",), tr_noop("Contributing area (ha)"),
                 lambda run: styling.pseudocolor_style((0.0, 2.0 * run.figures["stream_area_ha"]))),
    RasterOutput(OUTPUT_STREAMS, tr_noop("Streams (1 = stream cell)"), "uint8", STREAMS_NODATA, 1, ("stream cell",),
                 tr_noop("Streams"), lambda run: styling.streams_style()),
    RasterOutput(OUTPUT_MOISTURE, tr_noop("Soil water content [%] (with soil)"), "float32", FLOAT_NODATA, 1,
                 ("soil water content %",), tr_noop("Soil water content (%)"),
                 lambda run: styling.pseudocolor_style(run.ranges.get(OUTPUT_MOISTURE)), optional=True),
)
"""The raster outputs; the DTW is styled over 0 … 2 × DRY_DTW_M (wet ground stands out), the contributing
area over 0 … 2 × STREAM_AREA_HA (the stream network stands out)."""


@dataclass(frozen=True)
class WetnessRequest:
    stream_area_ha: float
    dry_dtw_m: float
    dem_path: str
    has_soil: bool
    drainage: Optional[soil_codes.DrainageStates]


class WetnessAlgorithm(PipelineAlgorithm):
    ALG_ID = "wetness"
    GROUP_ID = "terrain"
    RASTER_OUTPUTS = RASTER_OUTPUTS
    FIELD_PARAMETERS = {"stream_area_ha": STREAM_AREA_HA, "dry_dtw_m": DRY_DTW_M, "dem_m": DEM, "nodata": DEM,
                        "cell_x_m": DEM, "cell_y_m": DEM}
    TAGS = "wetness,depth to water,DTW,flow accumulation,streams,moisture,priority-flood,D8,Metsäkeskus"

    def displayName(self):  # noqa: N802
        return tr("Wetness from the DEM (depth to water)")

    def shortHelpString(self):  # noqa: N802
        return tr(
            "<p>Maps where the ground is wet from the DEM alone, with the cartographic <b>depth to water</b> "
            "(DTW, m) of Murphy et al. (2007, 2009): the height above the nearest stream or water cell along "
            "the easiest way there, DTW = Σ slope × step length. Depressions are filled by Priority-Flood + ε "
            "(Barnes et al. 2014), flow goes to the steepest of the 8 neighbours (D8), and a cell is a "
            "<b>stream</b> where its contributing area reaches the flow-initiation area. A step between "
            "neighbouring cells costs the mean slope (rise/run) of the two cells times the step's horizontal "
            "length in metres, as GRASS r.cost does with the slope as friction.</p>"
            "<p><b>Flow-initiation area</b> [ha] (STREAM_AREA_HA, default 4 ha): smaller values give more "
            "streams and a wetter map. Published best values are about 1–2 ha on till and 8–16 ha on sorted "
            "sediments (Ågren et al. 2014). <b>Water polygons</b> (lakes, rivers) have DTW 0. The DEM must be "
            "in a projected CRS (metres); cells on the DEM's edge and next to nodata drain out of the grid.</p>"
            "<p><b>Outputs</b>: DTW [m]; contributing area [ha] (the cell itself included); streams (1 = stream "
            "cell, 0 = other); with soil, the <b>soil water content</b> [%] for the cost surface's "
            "MOISTURE_RASTER: the soil's natural moisture where DTW ≥ the dry-ground DTW (default 1 m), rising "
            "linearly to its wet end at DTW 0: the liquid limit, or, for soils without one, the saturated water "
            "content of the soil table's unit weight and natural moisture (never drier than natural).</p>"
        ) + tr(
            "<p><b>Soil</b> as in the cost surface: a code raster, or polygons with a code field, codes of the "
            "soil table or (SOIL_CODE_LIST = metsakeskus) the soil types of the Finnish Forest Centre's stand "
            "data (field <code>soiltype</code>). When the soil polygons have a <code>drainagestate</code> field "
            "(Metsäkeskus ojitustilanne), the drainage state moves the DTW used for the moisture: an undrained "
            "mire is at the water table, a drained peatland about 0.4 m drier (resources/metsakeskus_drainage.csv, "
            "replaceable as DRAINAGE_TABLE). The DTW output itself is the DEM's.</p>"
        )

    def initAlgorithm(self, config=None):  # noqa: N802
        add = self.add_parameter
        add(QgsProcessingParameterRasterLayer(DEM, tr("DEM (metres, projected CRS): defines the grid")))
        add(QgsProcessingParameterNumber(STREAM_AREA_HA, tr("Flow-initiation area [ha] (1–2 on till, 8–16 on "
                                                            "sorted sediments)"),
                                         QgsProcessingParameterNumber.Double, defaultValue=DEFAULTS.stream_area_ha,
                                         minValue=0.0001, maxValue=1.0e6))
        add(QgsProcessingParameterFeatureSource(WATER, tr("Water polygons (lakes, rivers): DTW 0"),
                                                [QgsProcessing.TypeVectorPolygon], optional=True))
        add_soil_parameters(self, code_list=True)
        add(QgsProcessingParameterNumber(DRY_DTW_M, tr("Depth to water of dry ground [m] (natural moisture from "
                                                       "here on)"),
                                         QgsProcessingParameterNumber.Double, defaultValue=DEFAULTS.dry_dtw_m,
                                         minValue=0.01, maxValue=100.0), True)
        add(QgsProcessingParameterFile(DRAINAGE_TABLE, tr("Drainage state table (CSV; default: shipped "
                                                          "Metsäkeskus table)"),
                                       extension="csv", optional=True), True)
        self.add_raster_outputs()

    # -------------------------------------------------------------------- checks
    def _has_soil(self, parameters) -> bool:
        return self.is_set(parameters, SOIL) or self.is_set(parameters, SOIL_VECTOR)

    def check_parameters(self, parameters, context):
        problems = []
        if self._has_soil(parameters):
            problems += soil_problems(self, parameters, context)
            try:
                self._drainage_states(parameters, context)
            except ValueError as exc:
                problems.append(tr("DRAINAGE_TABLE: {0}").format(str(exc)))
        return problems

    def _drainage_states(self, parameters, context):
        path = self.parameterAsFile(parameters, DRAINAGE_TABLE, context) if self.is_set(
            parameters, DRAINAGE_TABLE) else None
        return soil_codes.load_drainage_states(path or None)

    # ------------------------------------------------------------------- running
    def resolve(self, run) -> WetnessRequest:
        p, ctx = run.parameters, run.context
        self.require_projected(self.parameterAsRasterLayer(p, DEM, ctx), "DEM")
        has_soil = self._has_soil(p)
        return WetnessRequest(
            stream_area_ha=self.parameterAsDouble(p, STREAM_AREA_HA, ctx),
            dry_dtw_m=self.parameterAsDouble(p, DRY_DTW_M, ctx),
            dem_path=self.raster_source(p, DEM, ctx),
            has_soil=has_soil,
            drainage=self._drainage_states(p, ctx) if has_soil else None,
        )

    def execute(self, req: WetnessRequest, run):
        feedback = run.feedback
        run.figures.update(dry_dtw_m=req.dry_dtw_m, stream_area_ha=req.stream_area_ha)
        lo, hi = USUAL_STREAM_AREA_HA
        if not lo <= req.stream_area_ha <= hi:
            feedback.pushWarning(tr("STREAM_AREA_HA = {0:g} ha is outside the usual {1:g} … {2:g} ha (published "
                                    "values 1–16 ha): check the unit (hectares).").format(req.stream_area_ha, lo, hi))
        with run.step(tr("Reading the DEM and the water polygons"), 0, 3):
            grid, dem_path, dem, nodata, water = self._read(req, run)
        with run.step(tr("Slope, depressions, D8 flow, streams and depth to water"), 3, 85):
            res = self._hydrology(req, run, grid, dem, nodata, water)
        del dem
        arrays = {OUTPUT_DTW: res.dtw_m, OUTPUT_FLOW_ACCUMULATION: res.contributing_area_ha,
                  OUTPUT_STREAMS: np.where(nodata, STREAMS_NODATA, res.streams).astype(np.uint8)}
        specs = run.raster_specs()
        if OUTPUT_MOISTURE in specs:
            if req.has_soil:
                with run.step(tr("Soil water content from the depth to water"), 85, 90):
                    arrays[OUTPUT_MOISTURE] = self._moisture(run.parameters, run.context, feedback, grid,
                                                             run.workdir, res.dtw_m, water, req)
                    finite = arrays[OUTPUT_MOISTURE][np.isfinite(arrays[OUTPUT_MOISTURE])]
                    if finite.size:
                        run.ranges[OUTPUT_MOISTURE] = (float(finite.min()), float(finite.max()))
            else:
                del specs[OUTPUT_MOISTURE]
                feedback.pushInfo(tr("OUTPUT_MOISTURE needs soil (SOIL or SOIL_VECTOR): not written."))
        del res
        with run.step(tr("Writing the rasters"), 90, 100):
            run.written.update(self._write(run, grid, dem_path, arrays, specs))
        return dict(run.written)

    def _read(self, req, run):
        grid = rio.grid_from_raster(req.dem_path)
        dem_path = rio.align_raster(req.dem_path, grid, "bilinear", workdir=run.workdir)
        dem, nodata = rio.read_full(dem_path)
        water = None
        if self.is_set(run.parameters, WATER):
            src = vector_source(self, run.parameters, WATER, run.context)
            path = write_value_polygons(self, src, WATER, run.workdir, lambda f: 1.0)
            water = rio.read_full(rio.rasterize_polygons(path, grid, burn=1, dtype="uint8",
                                                         workdir=run.workdir))[0].astype(bool)
        cx, cy = grid.cell_size_x, grid.cell_size_y
        run.feedback.pushInfo(tr("Grid: {0} × {1} cells of {2:g} × {3:g} m; streams from {4:g} ha = {5:.0f} cells.")
                              .format(grid.xsize, grid.ysize, cx, cy, req.stream_area_ha,
                                      req.stream_area_ha * 1e4 / (cx * cy)))
        return grid, dem_path, dem, nodata, water

    def _hydrology(self, req, run, grid, dem, nodata, water):
        feedback = run.feedback

        def progress(fraction):
            run.progress(fraction)
            return not (feedback is not None and feedback.isCanceled())

        try:
            res = hydrology.wetness(dem.astype(np.float64), nodata, grid.cell_size_x, grid.cell_size_y,
                                    stream_area_ha=req.stream_area_ha, water=water, progress=progress)
        except hydrology.HydrologyCanceled:
            raise Canceled() from None
        n_streams = int(res.streams.sum())
        n_data = max(1, int((~nodata).sum()))
        feedback.pushInfo(tr("{0} stream cells ({1:.2f} % of the cells with data); {2:.2f} % of the cells lie in "
                             "filled depressions.").format(n_streams, 100.0 * n_streams / n_data,
                                                          100.0 * float(np.mean(res.depression_m[~nodata] > 0))))
        if n_streams == 0 and water is None:
            feedback.pushWarning(tr("No cell reaches STREAM_AREA_HA = {0:g} ha: the DTW is measured from nothing "
                                    "(all nodata). Lower STREAM_AREA_HA or give WATER.").format(req.stream_area_ha))
        res.dtw_m[~np.isfinite(res.dtw_m)] = np.nan
        return res

    def _moisture(self, parameters, context, feedback, grid, workdir, dtw_m, water, req):
        soils = soil_table_from_parameters(self, parameters, context)
        codes, missing = rio.read_full(soil_codes_on_grid(self, parameters, context, grid, workdir))
        codes = codes.astype(np.float64)
        unknown = soils.unknown_codes(codes[~missing])  # every soil cell: a bad code is wrong wherever it is
        valid = ~missing & np.isfinite(dtw_m)
        if unknown:
            self.fail(unknown_codes_message(soil_layer_name(self, parameters, context), soils, unknown))
        dtw = np.asarray(dtw_m, np.float64)
        drainage = self._drainage_on_grid(parameters, context, feedback, grid, workdir)
        if drainage is not None:
            try:
                dtw = soil_codes.effective_dtw_m(dtw, drainage, req.drainage)
            except ModelInputError as exc:
                self.fail(tr("{0}: drainage state code(s) {1} in the field '{2}' are not in {3}.").format(
                    soil_layer_name(self, parameters, context), ", ".join(map(str, exc.value)), DRAINAGE_FIELD,
                    req.drainage.source))
        safe = np.where(valid, codes, soils.codes[0])
        wet = moisture_from_dtw_pct(dtw, soils.lookup(safe, "natural_moisture_pct"),
                                    soils.lookup(safe, "liquid_limit_pct"), soils.lookup(safe, "unit_weight_kn_m3"),
                                    soils.lookup(safe, "kind") == ORGANIC, dry_dtw_m=req.dry_dtw_m)
        if water is not None:
            valid &= ~water  # water is not soil (the cost surface applies the ice rules there)
        return np.where(valid, wet, np.nan).astype(np.float32)

    def _drainage_on_grid(self, parameters, context, feedback, grid, workdir):
        """The drainagestate field of SOIL_VECTOR on the grid (NaN where none), or None without the field."""
        if not self.is_set(parameters, SOIL_VECTOR):
            return None
        source = vector_source(self, parameters, SOIL_VECTOR, context)
        names = [f.name() for f in source.fields()]
        match = [n for n in names if n.lower() == DRAINAGE_FIELD]
        if not match:
            return None
        idx = source.fields().lookupField(match[0])
        bad = []

        def value(f):
            v = f.attribute(idx)
            if v is None or v == NULL:
                return None
            try:
                return float(v)
            except (TypeError, ValueError):
                bad.append(v)
                return None

        feedback.pushInfo(tr("SOIL_VECTOR has a '{0}' field: the drainage state moves the DTW of the moisture.")
                          .format(match[0]))
        path = write_value_polygons(self, source, SOIL_VECTOR, workdir, value, problems=bad,
                                    problem_message=tr("SOIL_VECTOR: non-numeric drainage states: {0}"),
                                    empty_message=tr("SOIL_VECTOR: no polygon with a drainage state."))
        arr, miss = rio.read_full(rio.rasterize_polygons(path, grid, field="value", init=FLOAT_NODATA,
                                                         nodata=FLOAT_NODATA, dtype="float32", workdir=workdir))
        return np.where(miss, np.nan, arr.astype(np.float64))

    def _write(self, run, grid, dem_path, arrays, specs):
        """The whole arrays written through the block engine (tiled GeoTIFFs, atomic, progress, cancel)."""

        def block(_arrays, _masks, win):
            rows = slice(win.row_off, win.row_off + win.n_rows)
            return {name: arrays[name][rows] for name in specs}

        return rio.process_blocks({"dem": dem_path}, specs, block, grid, feedback=run.feedback,
                                  progress_range=run.span)
