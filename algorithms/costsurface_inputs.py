"""Cost surface: the DEM grid and every input aligned onto it (GDAL warp / rasterize), the condition-raster
range checks and the disadvantage / clearance polygons (a mixin of :class:`.costsurface.CostSurfaceAlgorithm`,
shared with the risk map)."""

from __future__ import annotations

import math
import os
from concurrent.futures import ThreadPoolExecutor
from functools import partial

import numpy as np
from qgis.core import (
    NULL,
    QgsExpression,
    QgsExpressionContext,
    QgsExpressionContextScope,
    QgsExpressionContextUtils,
    QgsFeature,
    QgsField,
    QgsFields,
)

from ..engine.costsurface_blocks import FORBIDDEN_COEFF
from ..i18n_support import tr
from . import field_types as ft
from . import raster_io as rio
from .costsurface_params import (
    _FORBIDDEN_BURN,
    CLEARANCE,
    CLEARANCE_HEIGHT_FIELD,
    CLEARANCE_WIDTH_FIELD,
    CONDITIONS,
    DEM,
    DISADVANTAGE,
    DISADVANTAGE_FIELD,
    HOUR,
    SNOW_DENSITY,
    WATER,
)
from .soil_params import SOIL, SOIL_VECTOR, soil_codes_on_grid
from .vector_io import vector_source, write_value_polygons


def _rasterize_all(calls):
    """Run the GDAL rasterizations ``calls`` (name → callable → path) side by side on the cores (GDAL releases
    the GIL; each call has its own datasets); name → path, the first error raised."""
    if len(calls) <= 1:
        return {name: call() for name, call in calls.items()}
    # GDAL's exception switch is global: on here for the whole pool, so no call turns it off for another
    with rio._gdal_exceptions(), ThreadPoolExecutor(max_workers=min(len(calls), max(1, os.cpu_count() or 1)),
                                                    thread_name_prefix="tm-rasterize") as pool:
        futures = {name: pool.submit(call) for name, call in calls.items()}
        return {name: f.result() for name, f in futures.items()}


class CostSurfaceInputs:
    """The inputs on the DEM grid: a mixin of :class:`.costsurface.CostSurfaceAlgorithm`."""

    def _grid(self, req, run):
        """The DEM grid (the DEM reprojected to UTM first when asked) and the DEM path on it."""
        dem_layer = self.parameterAsRasterLayer(run.parameters, DEM, run.context)
        dem_path = req.dem_path
        if dem_layer.crs().isGeographic() and req.reproject:
            run.feedback.pushInfo(tr("Reprojecting the geographic DEM to UTM (bilinear)…"))
            dem_path = rio.reproject_dem(dem_path, workdir=run.workdir)
        elif not req.reproject:
            self.require_projected(dem_layer, "DEM")
        try:
            grid = rio.grid_from_raster(dem_path)
        except rio.RasterIOError as exc:
            self.fail(tr("DEM: {0}").format(str(exc)))
        run.feedback.pushInfo(tr("Grid: {0} × {1} cells of {2:g} × {3:g} m.").format(
            grid.xsize, grid.ysize, grid.cell_size_x, grid.cell_size_y))
        return grid, dem_path

    def _align_inputs(self, req, run, grid, dem_path):
        """Every input on the grid: (inputs name → path, constants, ranges checked in the blocks, their sources)."""
        parameters, context, workdir = run.parameters, run.context, run.workdir
        inputs = {"dem": rio.align_raster(dem_path, grid, "bilinear", workdir=workdir),
                  "soil": soil_codes_on_grid(self, parameters, context, grid, workdir)}
        constants = {}
        ranges, range_sources = {}, {}
        for name, const, raster, label, unit, lo, hi, default in CONDITIONS:
            if self.is_set(parameters, raster):
                src = self.raster_source(parameters, raster, context)
                inputs[name] = rio.align_raster(src, grid, "bilinear", workdir=workdir)
                if inputs[name] == str(src) and lo <= 0.0 <= hi:
                    # already on the grid: its cells are the blocks' cells, checked there (no extra pass)
                    ranges[name] = (lo, hi)
                    range_sources[name] = (src, raster, tr(label), unit, lo, hi)
                else:
                    self._check_range(src, raster, tr(label), unit, lo, hi)
            elif self.is_set(parameters, const):
                constants[name] = self.parameterAsDouble(parameters, const, context)
            else:
                constants[name] = np.nan if default is None else default
        burn = {}  # input → the rasterize_polygons call (the features are read here, in this thread)
        if self.is_set(parameters, WATER):
            path = self._write_polygons(parameters, WATER, context, workdir, lambda f: 1.0)
            burn["water"] = partial(rio.rasterize_polygons, path, grid, burn=1, dtype="uint8", workdir=workdir)
        if self.is_set(parameters, DISADVANTAGE):
            path = self._write_disadvantage(parameters, context, workdir, run.feedback)
            burn["disadvantage"] = partial(rio.rasterize_polygons, path, grid, field="value", init=1.0,
                                           dtype="float32", workdir=workdir)
        if self.is_set(parameters, CLEARANCE):
            path = self._write_clearance(parameters, context, workdir, req.machine, run.feedback)
            if path:
                burn["clearance"] = partial(rio.rasterize_polygons, path, grid, burn=1, dtype="uint8",
                                            all_touched=True, workdir=workdir)
        inputs.update(_rasterize_all(burn))
        return inputs, constants, ranges, range_sources

    def _soil_parameter(self, parameters) -> str:
        return SOIL_VECTOR if self.is_set(parameters, SOIL_VECTOR) else SOIL

    def _density(self, parameters, context) -> bool:
        if not self.is_set(parameters, SNOW_DENSITY):
            return False
        return self.parameterAsEnumString(parameters, SNOW_DENSITY, context) == "high"

    def _check_range(self, path, name, label, unit, lo, hi, band=1):
        """Refuse a condition raster (band ``band``) with values outside [lo, hi] (GDAL min/max, exact)."""
        ds = rio._open(path)
        band = ds.GetRasterBand(band)
        try:
            vmin, vmax = band.ComputeRasterMinMax(False)
        except RuntimeError:
            return  # all nodata: every cell becomes NODATA
        if vmin < lo - 1e-9 or vmax > hi + 1e-9:
            self.fail(tr("{0}: {1} must be between {2} and {3} {4}; the raster has values from {5:g} to {6:g} "
                         "(set those cells to nodata or fix them).").format(name, label, lo, hi, unit, vmin, vmax))

    def _write_polygons(self, parameters, name, context, workdir, value_of, source=None, order=False,
                        problems=None, problem_message="{0}"):
        """Copy polygons of ``name`` with a numeric ``value`` = value_of(feature) (None: skip) to a GPKG
        (:func:`.vector_io.write_value_polygons`)."""
        source = source or vector_source(self, parameters, name, context)
        return write_value_polygons(self, source, name, workdir, value_of, order=order, problems=problems,
                                    problem_message=problem_message)

    def _write_disadvantage(self, parameters, context, workdir, feedback):
        source = vector_source(self, parameters, DISADVANTAGE, context)
        text = self.parameterAsExpression(parameters, DISADVANTAGE_FIELD, context) if self.is_set(
            parameters, DISADVANTAGE_FIELD) else ""
        hour = self.parameterAsDouble(parameters, HOUR, context)
        if not text.strip():
            feedback.pushInfo(tr("DISADVANTAGE without a coefficient: every polygon is forbidden."))
            return self._write_polygons(parameters, DISADVANTAGE, context, workdir, lambda f: _FORBIDDEN_BURN,
                                        source=source)
        expr = QgsExpression(text)
        if expr.hasParserError():
            self.fail(tr("DISADVANTAGE_FIELD: {0}").format(expr.parserErrorString()))
        fields = QgsFields(source.fields())
        add_hour = fields.lookupField("HOUR") < 0
        if add_hour:
            fields.append(QgsField("HOUR", ft.DOUBLE))
        ctx = QgsExpressionContext()
        ctx.appendScope(QgsExpressionContextUtils.globalScope())
        if context.project() is not None:
            ctx.appendScope(QgsExpressionContextUtils.projectScope(context.project()))
        scope = QgsExpressionContextScope()
        scope.setVariable("HOUR", hour)
        scope.setVariable("hour", hour)
        ctx.appendScope(scope)
        ctx.setFields(fields)
        expr.prepare(ctx)
        problems = []

        def coeff(f):
            g = QgsFeature(fields, f.id())
            attrs = list(f.attributes())
            if add_hour:
                attrs.append(hour)
            g.setAttributes(attrs)
            ctx.setFeature(g)
            v = expr.evaluate(ctx)
            if expr.hasEvalError():
                problems.append(f"feature {f.id()}: {expr.evalErrorString()}")
                return None
            if v is None or v == NULL or (isinstance(v, str) and not v.strip()):
                return _FORBIDDEN_BURN  # empty = forbidden (§3.1.3, ∞)
            try:
                v = float(v)
            except (TypeError, ValueError):
                problems.append(f"feature {f.id()}: {v!r} is not a number")
                return None
            if math.isnan(v) or v < 0:
                problems.append(f"feature {f.id()}: {v} (must be 0 … ∞)")
                return None
            return _FORBIDDEN_BURN if v >= FORBIDDEN_COEFF else v

        return self._write_polygons(
            parameters, DISADVANTAGE, context, workdir, coeff, source=source, order=True, problems=problems,
            problem_message=tr("DISADVANTAGE_FIELD: the coefficient of disadvantage must be a number 0 … ∞ "
                               "(empty = forbidden): {0}"))

    def _write_clearance(self, parameters, context, workdir, machine, feedback):
        source = vector_source(self, parameters, CLEARANCE, context)
        idx = {}
        for pname in (CLEARANCE_WIDTH_FIELD, CLEARANCE_HEIGHT_FIELD):
            if self.is_set(parameters, pname):
                name = self.parameterAsString(parameters, pname, context)
                i = source.fields().lookupField(name)
                if i < 0:
                    self.fail(tr("{0}: CLEARANCE has no field '{1}'.").format(pname, name))
                idx[pname] = i
        problems = []

        def limit(f, pname):
            if pname not in idx:
                return None
            v = f.attribute(idx[pname])
            if v is None or v == NULL:
                return None
            try:
                return float(v)
            except (TypeError, ValueError):
                problems.append(f"feature {f.id()}: {v!r}")
                return None

        def blocked(f):
            w = limit(f, CLEARANCE_WIDTH_FIELD)
            h = limit(f, CLEARANCE_HEIGHT_FIELD)
            too_wide = w is not None and machine.width_m > w
            too_high = h is not None and machine.height_m > h
            return 1.0 if (too_wide or too_high) else None

        rows = [f for f in source.getFeatures() if blocked(f)]
        if problems:
            self.fail(tr("CLEARANCE: non-numeric width/height: {0}").format("; ".join(problems[:10])))
        if not rows:
            feedback.pushInfo(tr("CLEARANCE: the machine ({0:g} m wide, {1:g} m high) fits every passage.").format(
                machine.width_m, machine.height_m))
            return None
        return self._write_polygons(parameters, CLEARANCE, context, workdir, blocked, source=source)

