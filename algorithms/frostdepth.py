"""Frost depth (Weather object, §6): frost and thaw depth rasters for a day, season table and chart.

Thin Processing glue: parse parameters → soil codes on a grid (:mod:`.soil_params`) →
the weather of the day from :mod:`model.season` / :mod:`model.weather` → per-cell depths
with :func:`model.season.frost_thaw_cm` block by block (:mod:`.raster_io`) → GeoTIFFs,
CSV and HTML.  No physics here.
"""

from __future__ import annotations

import csv
import html
import os

import numpy as np
from qgis.core import (
    NULL,
    QgsProcessing,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterDestination,
    QgsProcessingParameterRasterLayer,
    QgsProcessingParameterString,
)
from qgis.PyQt.QtCore import QDate, QDateTime

from ..i18n_support import tr
from ..model.season import (
    SEASON_TABLE_COLUMNS,
    SeasonError,
    day_index,
    frost_thaw_cm,
    parse_date,
    season_scalars,
    season_table,
    temperature_series,
)
from ..model.weather import snow_insulation_coeff
from . import raster_io as rio
from . import styling
from .base import TerrainMobilityAlgorithm
from .soil_params import (
    add_soil_parameters,
    soil_codes_on_grid,
    soil_grid,
    soil_problems,
    soil_table_from_parameters,
)
from .svgchart import PALETTE, Series, line_chart

GRID = "GRID"
CELL_SIZE = "CELL_SIZE"
COLD_CONTENT_CH = "COLD_CONTENT_CH"
COLD_CONTENT_RASTER = "COLD_CONTENT_RASTER"
TEMPERATURES = "TEMPERATURES"
DATE_FIELD = "DATE_FIELD"
TEMP_FIELD = "TEMP_FIELD"
SNOW_FIELD = "SNOW_FIELD"
DATE = "DATE"
SNOW_DEPTH_M = "SNOW_DEPTH_M"
SNOW_DEPTH_RASTER = "SNOW_DEPTH_RASTER"
OUTPUT_FROST_DEPTH = "OUTPUT_FROST_DEPTH"
OUTPUT_THAW_DEPTH = "OUTPUT_THAW_DEPTH"
OUTPUT_FROST_FRONT = "OUTPUT_FROST_FRONT"
OUTPUT_SEASON_TABLE = "OUTPUT_SEASON_TABLE"
OUTPUT_HTML = "OUTPUT_HTML"

FLOAT_NODATA = -9999.0
MAX_SNOW_M = 10.0
MAX_COLD_CONTENT_CH = 500000.0


class _UnknownSoilCodes(Exception):
    def __init__(self, codes):
        super().__init__(str(codes))
        self.codes = codes


def _date_value(value):
    """A python date from a QDate / QDateTime / text / date (None for NULL or empty)."""
    if value is None or value == NULL:
        return None
    if isinstance(value, QDateTime):
        return value.date().toPyDate() if value.isValid() else None
    if isinstance(value, QDate):
        return value.toPyDate() if value.isValid() else None
    if isinstance(value, str) and not value.strip():
        return None
    return value


def _cell(value):
    return None if value is None or value == NULL else value


class FrostDepthAlgorithm(TerrainMobilityAlgorithm):
    ALG_ID = "frostdepth"
    GROUP_ID = "weather"
    TAGS = "frost,thaw,Stefan,cold content,degree hours,snow,season,weather,temperature"

    def displayName(self):  # noqa: N802
        return tr("Frost depth")

    def shortHelpString(self):  # noqa: N802
        return tr(
            "<p>Frost and thaw depth on the soil grid for one day, from the paper's Weather object (§6): "
            "Stefan's formula z = k·√F (eq 6.1, z in cm, F in °C·h, k of table 6.1 from the soil table's "
            "<code>stefan_k</code>), the snow insulation coefficient F_mod = a·F (eq 6.2, table 6.2, linear "
            "between rows) and the thaw depth d = 1.1·√P (eq 6.3, P = positive degree-hours).</p>"
            "<p><b>Weather input</b>, one of:<ul>"
            "<li><b>TEMPERATURES</b>: a table layer or CSV file with one row per day: date (yyyy-mm-dd), daily "
            "mean air temperature (°C) and optionally snow depth (m). Column names in DATE_FIELD, TEMP_FIELD, "
            "SNOW_FIELD (defaults date, temp_c, snow_m). Dates must be sorted and consecutive, every "
            "temperature present; empty snow cells are interpolated. <b>DATE</b> is the day evaluated "
            "(default: the last day). Cold content F sums 24·|T| over the frost days from the first row; "
            "warm days build the thaw sum P, which frost days refreeze.</li>"
            "<li><b>COLD_CONTENT_CH</b> (°C·h, bare ground) and/or a <b>COLD_CONTENT_RASTER</b>: no thaw.</li>"
            "</ul></p><p><b>Snow</b>: SNOW_DEPTH_RASTER (m, per cell) wins over the series' snow column, which "
            "wins over SNOW_DEPTH_M.</p>"
            "<p><b>Outputs</b> (float32 GeoTIFF on the soil grid, m, nodata where the soil is unknown):"
            "<ul><li><b>OUTPUT_FROST_DEPTH</b>: frost that bears, for the cost surface's FROST_DEPTH_RASTER — "
            "the Stefan frost depth while the surface is frozen, 0 once the surface has thawed (a thawed, "
            "over-saturated layer on frozen ground gives no pressure-spreading plate, §6.1);</li>"
            "<li><b>OUTPUT_THAW_DEPTH</b>: thawed surface layer;</li>"
            "<li>OUTPUT_FROST_FRONT (optional): the depth of the frost front k·√F_mod whatever the thaw.</li></ul>"
            "The season table (CSV) gives per soil class and day the cold content (snow-modified), frost "
            "depth (front), thaw depth, thaw sum and bearing frost; the HTML report charts it.</p>"
            "<p>Soil: SOIL raster (its grid is used) or SOIL_VECTOR polygons + SOIL_FIELD, rasterized on GRID "
            "(e.g. the DEM of the cost surface) or at CELL_SIZE over the polygons.</p>"
        )

    def initAlgorithm(self, config=None):  # noqa: N802
        add = self.add_parameter

        add_soil_parameters(self)
        add(QgsProcessingParameterRasterLayer(GRID, tr("Grid raster for soil polygons (e.g. the DEM)"),
                                              optional=True))
        add(QgsProcessingParameterNumber(CELL_SIZE, tr("Cell size for soil polygons without a grid raster [m]"),
                                         QgsProcessingParameterNumber.Double, defaultValue=10.0, minValue=0.01),
            True)
        add(QgsProcessingParameterFeatureSource(TEMPERATURES, tr("Daily temperatures (table or CSV)"),
                                                [QgsProcessing.TypeVector], optional=True))
        add(QgsProcessingParameterField(DATE_FIELD, tr("Date column"), defaultValue="date",
                                        parentLayerParameterName=TEMPERATURES, optional=True))
        add(QgsProcessingParameterField(TEMP_FIELD, tr("Daily mean air temperature column [°C]"),
                                        defaultValue="temp_c", parentLayerParameterName=TEMPERATURES, optional=True))
        add(QgsProcessingParameterField(SNOW_FIELD, tr("Snow depth column [m] (optional)"), defaultValue="snow_m",
                                        parentLayerParameterName=TEMPERATURES, optional=True))
        add(QgsProcessingParameterString(DATE, tr("Day to evaluate (yyyy-mm-dd; empty: last day of the series)"),
                                         optional=True))
        add(QgsProcessingParameterNumber(COLD_CONTENT_CH, tr("Cold content F, bare ground [°C·h] (instead of "
                                                             "temperatures)"),
                                         QgsProcessingParameterNumber.Double, optional=True, minValue=0.0,
                                         maxValue=MAX_COLD_CONTENT_CH))
        add(QgsProcessingParameterRasterLayer(COLD_CONTENT_RASTER, tr("Cold content raster [°C·h]"), optional=True))
        add(QgsProcessingParameterNumber(SNOW_DEPTH_M, tr("Snow depth [m]"), QgsProcessingParameterNumber.Double,
                                         defaultValue=0.0, minValue=0.0, maxValue=MAX_SNOW_M))
        add(QgsProcessingParameterRasterLayer(SNOW_DEPTH_RASTER, tr("Snow depth raster [m] (overrides)"),
                                              optional=True))
        add(QgsProcessingParameterRasterDestination(OUTPUT_FROST_DEPTH, tr("Frost depth (bearing) [m]")))
        add(QgsProcessingParameterRasterDestination(OUTPUT_THAW_DEPTH, tr("Thaw depth [m]")))
        add(QgsProcessingParameterRasterDestination(OUTPUT_FROST_FRONT, tr("Frost front depth [m]"), optional=True,
                                                    createByDefault=False))
        add(QgsProcessingParameterFileDestination(OUTPUT_SEASON_TABLE, tr("Season table per soil class"),
                                                  fileFilter=tr("CSV files (*.csv)"), optional=True,
                                                  createByDefault=True))
        add(QgsProcessingParameterFileDestination(OUTPUT_HTML, tr("Frost season report"),
                                                  fileFilter=tr("HTML files (*.html)"), optional=True,
                                                  createByDefault=True))

    # ------------------------------------------------------------------ checks
    def check_parameters(self, parameters, context):
        problems = soil_problems(self, parameters, context)
        series_mode = self.is_set(parameters, TEMPERATURES)
        const_mode = self.is_set(parameters, COLD_CONTENT_CH) or self.is_set(parameters, COLD_CONTENT_RASTER)
        if series_mode and const_mode:
            problems.append(tr("Give either TEMPERATURES or COLD_CONTENT_CH / COLD_CONTENT_RASTER, not both."))
        if not series_mode and not const_mode:
            problems.append(tr("Give the weather: TEMPERATURES (daily series) or COLD_CONTENT_CH / "
                               "COLD_CONTENT_RASTER (°C·h)."))
        if self.is_set(parameters, COLD_CONTENT_CH):
            v = self.parameterAsDouble(parameters, COLD_CONTENT_CH, context)
            if not (0 <= v <= MAX_COLD_CONTENT_CH):
                problems.append(tr("COLD_CONTENT_CH must be between 0 and {0} °C·h, got {1}.").format(
                    MAX_COLD_CONTENT_CH, v))
        if self.is_set(parameters, SNOW_DEPTH_M):
            v = self.parameterAsDouble(parameters, SNOW_DEPTH_M, context)
            if not (0 <= v <= MAX_SNOW_M):
                problems.append(tr("SNOW_DEPTH_M must be between 0 and {0} m, got {1}.").format(MAX_SNOW_M, v))
        if self.is_set(parameters, DATE) and not series_mode:
            try:
                self._day(parameters, context)
            except ValueError as exc:
                problems.append(tr("DATE: {0}").format(str(exc)))
        return problems

    def _day(self, parameters, context):
        raw = parameters.get(DATE)
        if isinstance(raw, (QDate, QDateTime)):
            return _date_value(raw)
        text = self.parameterAsString(parameters, DATE, context).strip()
        return parse_date(text) if text else None

    # ----------------------------------------------------------------- series
    def _series(self, parameters, context, feedback):
        source = self.parameterAsSource(parameters, TEMPERATURES, context)
        if source is None:
            self.fail(tr("TEMPERATURES: the table could not be read."))
        names = source.fields().names()

        def column(param, default, required):
            given = self.is_set(parameters, param)
            name = self.parameterAsString(parameters, param, context) if given else default
            idx = source.fields().lookupField(name) if name else -1
            if idx < 0:
                if required or given:
                    self.fail(tr("{0}: TEMPERATURES has no column '{1}' (columns: {2}).").format(
                        param, name, ", ".join(names)))
                return -1
            return idx

        i_date = column(DATE_FIELD, "date", True)
        i_temp = column(TEMP_FIELD, "temp_c", True)
        i_snow = column(SNOW_FIELD, "snow_m", False)
        dates, temps, snow = [], [], []
        for f in source.getFeatures():
            attrs = f.attributes()
            dates.append(_date_value(attrs[i_date]))
            temps.append(_cell(attrs[i_temp]))
            if i_snow >= 0:
                snow.append(_cell(attrs[i_snow]))
        dates = ["" if d is None else d for d in dates]
        try:
            series = temperature_series(dates, temps, snow if i_snow >= 0 else None)
        except SeasonError as exc:
            param = {"date": DATE_FIELD, "temp": TEMP_FIELD, "snow": SNOW_FIELD}.get(exc.column, TEMPERATURES)
            self.fail(tr("TEMPERATURES ({0}): {1}").format(param, str(exc)))
        feedback.pushInfo(tr("Temperature series: {0} days, {1} … {2}{3}.").format(
            len(series), series.first, series.last, tr(", with snow depths") if series.snow_m is not None else ""))
        return series

    # --------------------------------------------------------------------- run
    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        self.fail_on_problems(parameters, context)
        soils = soil_table_from_parameters(self, parameters, context)
        series = None
        day = None
        weather = {"cold_content_ch": 0.0, "modified_cold_content_ch": 0.0, "thaw_sum_ch": 0.0}
        if self.is_set(parameters, TEMPERATURES):
            series = self._series(parameters, context, feedback)
            try:
                day = self._day(parameters, context) or series.last
                index = day_index(series, day)
            except (ValueError, SeasonError) as exc:
                self.fail(tr("DATE: {0}").format(str(exc)))
            weather = season_scalars(series, index)
            feedback.pushInfo(tr("{0}: cold content F = {1:.0f} °C·h (snow-modified {2:.0f}), thaw sum P = "
                                 "{3:.0f} °C·h.").format(day, weather["cold_content_ch"],
                                                         weather["modified_cold_content_ch"],
                                                         weather["thaw_sum_ch"]))
        else:
            day = self._day(parameters, context)
            if self.is_set(parameters, COLD_CONTENT_CH):
                weather["cold_content_ch"] = self.parameterAsDouble(parameters, COLD_CONTENT_CH, context)
        snow_const = self.parameterAsDouble(parameters, SNOW_DEPTH_M, context) if self.is_set(
            parameters, SNOW_DEPTH_M) else 0.0

        with self.temporary_folder() as workdir:
            return self._run(parameters, context, feedback, soils, series, day, weather, snow_const, workdir)

    def _run(self, parameters, context, feedback, soils, series, day, weather, snow_const, workdir):
        cell = self.parameterAsDouble(parameters, CELL_SIZE, context) if self.is_set(parameters, CELL_SIZE) else 10.0
        grid = soil_grid(self, parameters, context, GRID, cell)
        feedback.pushInfo(tr("Grid: {0} × {1} cells of {2:g} × {3:g} m.").format(
            grid.xsize, grid.ysize, grid.cell_size_x, grid.cell_size_y))
        inputs = {"soil": soil_codes_on_grid(self, parameters, context, grid, workdir)}
        try:
            if self.is_set(parameters, COLD_CONTENT_RASTER):
                inputs["cold"] = rio.align_raster(self.raster_source(parameters, COLD_CONTENT_RASTER, context),
                                                  grid, "bilinear", workdir=workdir)
            if self.is_set(parameters, SNOW_DEPTH_RASTER):
                inputs["snow"] = rio.align_raster(self.raster_source(parameters, SNOW_DEPTH_RASTER, context),
                                                  grid, "bilinear", workdir=workdir)
        except rio.RasterIOError as exc:
            self.fail(str(exc))
        feedback.setProgress(5)

        # F per cell: the series' snow-modified F_mod when the series carries snow and no snow raster,
        # else the bare F with the cell's snow coefficient (eq 6.2) applied per cell.
        series_snow = series is not None and series.snow_m is not None and "snow" not in inputs
        cold_const = weather["modified_cold_content_ch"] if series_snow else weather["cold_content_ch"]
        has_cold_const = series is not None or self.is_set(parameters, COLD_CONTENT_CH)
        thaw_sum = weather["thaw_sum_ch"]
        if "snow" in inputs:
            feedback.pushInfo(tr("Snow: SNOW_DEPTH_RASTER per cell."))
        elif series_snow:
            feedback.pushInfo(tr("Snow: the series' snow depth column, day by day."))
        else:
            feedback.pushInfo(tr("Snow: {0:g} m everywhere.").format(snow_const))

        outputs = {
            OUTPUT_FROST_DEPTH: rio.OutputSpec(self.parameterAsOutputLayer(parameters, OUTPUT_FROST_DEPTH, context),
                                               "float32", FLOAT_NODATA, 1, ("frost depth (bearing) m",)),
            OUTPUT_THAW_DEPTH: rio.OutputSpec(self.parameterAsOutputLayer(parameters, OUTPUT_THAW_DEPTH, context),
                                              "float32", FLOAT_NODATA, 1, ("thaw depth m",)),
        }
        if self.is_set(parameters, OUTPUT_FROST_FRONT):
            path = self.parameterAsOutputLayer(parameters, OUTPUT_FROST_FRONT, context)
            if path:
                outputs[OUTPUT_FROST_FRONT] = rio.OutputSpec(path, "float32", FLOAT_NODATA, 1, ("frost front m",))
        stats = {"codes": set(), "no_k": set(), "max_frost": 0.0, "max_thaw": 0.0, "cells": 0}

        def block(arrays, masks, win):
            codes = arrays["soil"]
            nodata = masks["soil"].copy()
            known = codes[~nodata]
            unknown = soils.unknown_codes(known)
            if unknown:
                raise _UnknownSoilCodes(unknown)
            stats["codes"].update(int(c) for c in np.unique(known))
            k = soils.lookup(np.where(nodata, soils.codes[0], codes), "stefan_k")
            no_k = ~nodata & ~np.isfinite(k)
            if no_k.any():
                stats["no_k"].update(int(c) for c in np.unique(codes[no_k]))
            if "cold" in arrays:
                f = arrays["cold"].astype(float)
                f = np.where(masks["cold"], cold_const if has_cold_const else np.nan, f)
                if np.any(f[np.isfinite(f)] < 0):
                    raise ValueError(tr("COLD_CONTENT_RASTER: negative cold content; F is always ≥ 0 °C·h."))
            else:
                f = np.full(codes.shape, cold_const, dtype=float)
            if "snow" in arrays:
                snow_m = np.where(masks["snow"], snow_const, arrays["snow"].astype(float))
                if np.any(snow_m < 0):
                    raise ValueError(tr("SNOW_DEPTH_RASTER: negative snow depth."))
            else:
                snow_m = 0.0 if series_snow else snow_const
            frost, thaw, bearing = frost_thaw_cm(f, thaw_sum, k, np.asarray(snow_m, float) * 100.0)
            bad = nodata | ~np.isfinite(frost)
            result = {
                OUTPUT_FROST_DEPTH: np.where(bad, np.nan, bearing / 100.0),
                OUTPUT_THAW_DEPTH: np.where(bad, np.nan, thaw / 100.0),
            }
            if OUTPUT_FROST_FRONT in outputs:
                result[OUTPUT_FROST_FRONT] = np.where(bad, np.nan, frost / 100.0)
            good = ~bad
            if good.any():
                stats["max_frost"] = max(stats["max_frost"], float(frost[good].max()) / 100.0)
                stats["max_thaw"] = max(stats["max_thaw"], float(thaw[good].max()) / 100.0)
                stats["cells"] += int(good.sum())
            return result

        try:
            written = rio.process_blocks(inputs, outputs, block, grid, feedback=feedback, progress_range=(5.0, 90.0))
        except rio.ProcessingCanceled:
            self.fail(tr("Canceled: no output written."))
        except _UnknownSoilCodes as exc:
            self.fail(tr("SOIL: soil code(s) not in the soil table {0}: {1}. Add them to a copy of soils.csv and "
                         "give it as SOIL_TABLE.").format(soils.source, ", ".join(map(str, exc.codes))))
        except ValueError as exc:
            self.fail(str(exc))
        if stats["no_k"]:
            feedback.pushWarning(tr("Soil code(s) {0} have no stefan_k in the soil table: their cells are nodata.")
                                 .format(", ".join(map(str, sorted(stats["no_k"])))))
        if stats["cells"] == 0:
            feedback.pushWarning(tr("No cell has a soil code: the rasters are all nodata."))
        feedback.pushInfo(tr("Deepest frost front {0:.2f} m, deepest thaw {1:.2f} m.").format(
            stats["max_frost"], stats["max_thaw"]))
        results = dict(written)

        # --- season table ---------------------------------------------------------------
        present = sorted(c for c in stats["codes"] if c not in stats["no_k"]) or []
        idx = soils.index(np.array(present, dtype=np.int64)) if present else np.array([], dtype=int)
        names = [soils.names[i] for i in idx]
        ks = [float(soils.columns["stefan_k"][i]) for i in idx]
        table_snow = snow_const
        if series is not None:
            rows = season_table(series, present, names, ks, table_snow)
        else:
            rows = []
            for code, name, k in zip(present, names, ks):
                frost, thaw, bearing = frost_thaw_cm(weather["cold_content_ch"], 0.0, k, table_snow * 100.0)
                rows.append({"soil_code": code, "soil_name": name, "date": str(day) if day else "",
                             "cold_content_ch": float(snow_insulation_coeff(table_snow * 100.0))
                             * weather["cold_content_ch"],
                             "frost_depth_m": float(frost) / 100.0, "thaw_depth_m": float(thaw) / 100.0,
                             "thaw_sum_ch": 0.0, "bearing_frost_m": float(bearing) / 100.0})
        table_path = self.parameterAsFileOutput(parameters, OUTPUT_SEASON_TABLE, context)
        if table_path:
            _write_csv(table_path, rows)
            results[OUTPUT_SEASON_TABLE] = table_path
        html_path = self.parameterAsFileOutput(parameters, OUTPUT_HTML, context)
        if html_path:
            with open(html_path, "w", encoding="utf-8") as fh:
                fh.write(_html(rows, series, day, weather, stats, "snow" in inputs, series_snow, snow_const))
            results[OUTPUT_HTML] = html_path
        feedback.setProgress(100)

        self.load_on_completion(context, written[OUTPUT_FROST_DEPTH], tr("Frost depth (m)"), OUTPUT_FROST_DEPTH,
                                style=styling.pseudocolor_style((0.0, max(stats["max_frost"], 0.01))))
        self.load_on_completion(context, written[OUTPUT_THAW_DEPTH], tr("Thaw depth (m)"), OUTPUT_THAW_DEPTH,
                                style=styling.pseudocolor_style((0.0, max(stats["max_thaw"], 0.01))))
        if OUTPUT_FROST_FRONT in written:
            self.load_on_completion(context, written[OUTPUT_FROST_FRONT], tr("Frost front (m)"), OUTPUT_FROST_FRONT,
                                    style=styling.pseudocolor_style((0.0, max(stats["max_frost"], 0.01))))
        return results


def _write_csv(path, rows):
    os.makedirs(os.path.dirname(os.path.abspath(path)) or ".", exist_ok=True)
    with open(path, "w", encoding="utf-8", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(SEASON_TABLE_COLUMNS)
        for r in rows:
            w.writerow([r["soil_code"], r["soil_name"], r["date"]] + [
                f"{r[c]:.6g}" for c in SEASON_TABLE_COLUMNS[3:]])


def _html(rows, series, day, weather, stats, snow_raster, series_snow, snow_const) -> str:
    esc = html.escape
    parts = ["<html><head><meta charset='utf-8'><title>{}</title><style>"
             "body{{font-family:sans-serif}} td,th{{padding:2px 8px}} td{{text-align:right}}"
             "</style></head><body>".format(esc(tr("Frost season report")))]
    parts.append(f"<h2>{esc(tr('Frost season report'))}</h2>")
    if series is not None:
        parts.append("<p>{}</p>".format(esc(tr(
            "Daily series {0} … {1} ({2} days). Evaluated day {3}: cold content F = {4:.0f} °C·h, snow-modified "
            "F_mod = {5:.0f} °C·h, thaw sum P = {6:.0f} °C·h.").format(
                series.first, series.last, len(series), day, weather["cold_content_ch"],
                weather["modified_cold_content_ch"], weather["thaw_sum_ch"]))))
    else:
        parts.append("<p>{}</p>".format(esc(tr("Cold content given: F = {0:.0f} °C·h (bare ground); no thaw.")
                                              .format(weather["cold_content_ch"]))))
    snow_text = (tr("snow depth per cell from SNOW_DEPTH_RASTER (the table and chart use SNOW_DEPTH_M = {0:g} m)")
                 if snow_raster else tr("snow depth from the series, day by day") if series_snow
                 else tr("snow depth {0:g} m")).format(snow_const)
    parts.append("<p>{}: {}.</p>".format(esc(tr("Snow")), esc(snow_text)))
    parts.append("<p>{}</p>".format(esc(tr(
        "Frost depth z = k·√F_mod (eq 6.1, 6.2), thaw depth d = 1.1·√P (eq 6.3, at most z). The frost depth "
        "raster holds the bearing frost (z while the surface is frozen, 0 after the surface thaws)."))))
    if not rows:
        parts.append(f"<p>{esc(tr('No soil class on the grid.'))}</p></body></html>")
        return "".join(parts)
    # table of the evaluated day
    day_s = str(day) if day else ""
    on_day = [r for r in rows if r["date"] == day_s] or rows
    parts.append("<h3>{}</h3><table border='1' cellspacing='0'><tr>".format(esc(tr("Evaluated day, per soil "
                                                                                     "class"))))
    heads = [tr("Code"), tr("Soil"), tr("Cold content F_mod [°C·h]"), tr("Frost depth [m]"), tr("Thaw depth [m]"),
             tr("Bearing frost [m]")]
    parts.append("".join(f"<th>{esc(h)}</th>" for h in heads) + "</tr>")
    for r in on_day:
        parts.append("<tr><td>{}</td><td style='text-align:left'>{}</td><td>{:.0f}</td><td>{:.3f}</td>"
                     "<td>{:.3f}</td><td>{:.3f}</td></tr>".format(
                         r["soil_code"], esc(r["soil_name"]), r["cold_content_ch"], r["frost_depth_m"],
                         r["thaw_depth_m"], r["bearing_frost_m"]))
    parts.append("</table>")
    if series is not None and len(series) > 1:
        d0 = series.dates[0]
        n = len(series)
        ticks = []
        step = max(1, n // 6)
        for i in range(0, n, step):
            ticks.append((i, str(series.dates[i].astype(object))))
        marker = float((np.datetime64(day, "D") - d0).astype(int)) if day else None
        lines = []
        codes = sorted({r["soil_code"] for r in rows})
        for j, code in enumerate(codes):
            sub = [r for r in rows if r["soil_code"] == code]
            color = PALETTE[j % len(PALETTE)]
            x = list(range(len(sub)))
            lines.append(Series(f"{code} {sub[0]['soil_name']}: " + tr("frost"), x,
                                [r["frost_depth_m"] for r in sub], color))
            lines.append(Series(f"{code}: " + tr("thaw"), x, [r["thaw_depth_m"] for r in sub], color, dashed=True))
        parts.append("<h3>{}</h3>".format(esc(tr("Frost (solid) and thaw (dashed) depth through the season"))))
        parts.append(line_chart(lines, y_label=tr("depth below ground [m]"), invert_y=True, x_tick_labels=ticks,
                                marker_x=marker, marker_label=day_s, width=760, height=340))
        temps = Series(tr("daily mean air temperature [°C]"), list(range(n)), series.temp_c.tolist(), "#444")
        zero = Series("0 °C", [0, n - 1], [0.0, 0.0], "#999", dashed=True)
        parts.append(line_chart([temps, zero], y_label="°C", x_tick_labels=ticks, marker_x=marker, width=760,
                                height=220))
    parts.append("</body></html>")
    return "".join(parts)
