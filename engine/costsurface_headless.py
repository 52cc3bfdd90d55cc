"""The cost surface without QGIS, for cluster jobs on nodes that have no QGIS.

    python3 -m terrain_mobility.engine.costsurface_headless DEM=dem.vrt SOIL=soil.tif MACHINE_FILE=m.json \
        SNOW_DEPTH_M=0.3 DASK_SCHEDULER=tcp://10.0.0.5:8786 OUTPUT_RESISTANCE=res.tif OUTPUT_REASON=reason.tif

(``scripts/costsurface_headless.sh`` runs it from a checkout.)  Parameters are ``NAME=VALUE`` with the
names of ``terrainmobility:costsurface``: ``DEM``, ``SOIL`` (a raster of codes), ``SOIL_TABLE`` (a
soils.csv; default the plugin's), ``MACHINE_FILE`` (a machine JSON, required), the condition constants and
rasters (``MOISTURE_PCT`` … ``OBSTACLE_HEIGHT_RASTER``), ``SNOW_DENSITY`` (low/high), ``CHAINS``
(true/false), ``ICE_BLUE_CM``, ``ICE_SNOW_CM``, ``THAW_DAYS``, ``AIR_TEMP_C``, ``BLOCK_ROWS``,
``DASK_SCHEDULER`` and the outputs ``OUTPUT_*`` (GeoTIFF paths; at least one).  Polygon inputs (water,
disadvantage, clearance) need QGIS and are not taken here.  The blocks are the algorithm's
(:mod:`.costsurface_blocks`), so the cells equal the algorithm's with the same inputs.
"""

from __future__ import annotations

import math
import sys
import tempfile

import numpy as np

from ..model.conditions import CONSTANT_CONDITIONS, RASTER_CONDITIONS
from ..model.machine_io import machine_json, read_machine_file
from ..model.soil import load_soil_table
from . import blocks
from . import costsurface_blocks as cb
from . import raster_io as rio

OUTPUTS = {
    cb.OUTPUT_RESISTANCE: ("float32", cb.FLOAT_NODATA, 1, ("F_b kN",)),
    cb.OUTPUT_FRICTION: ("float32", cb.FLOAT_NODATA, 1, ("F_b / F_min",)),
    cb.OUTPUT_REASON: ("uint16", None, 1, ("no-go reason bits",)),
    cb.OUTPUT_ROLLING_COEFF: ("float32", cb.FLOAT_NODATA, 2, ("front axle", "rear axle")),
    cb.OUTPUT_SINKAGE: ("float32", cb.FLOAT_NODATA, 2, ("front axle", "rear axle")),
    cb.OUTPUT_SAFE_LOAD: ("float32", cb.FLOAT_NODATA, 2, ("front axle", "rear axle")),
    cb.OUTPUT_CHAINS: ("uint8", cb.CHAINS_NODATA, 1, ("chains needed",)),
    cb.OUTPUT_DISADVANTAGE: ("float32", cb.FLOAT_NODATA, 1, ("coefficient of disadvantage",)),
    cb.OUTPUT_COMPONENTS: ("float32", cb.FLOAT_NODATA, len(cb.COMPONENT_BANDS), cb.COMPONENT_BANDS),
}
MACHINE_METADATA_KEY = "TM_MACHINE"


class UsageError(ValueError):
    """A parameter the headless run cannot use (the message names it)."""


def parse(argv) -> dict:
    """``NAME=VALUE`` arguments → dict (names upper-case)."""
    params = {}
    for arg in argv:
        name, sep, value = arg.partition("=")
        if not sep or not name:
            raise UsageError(f"{arg!r}: give parameters as NAME=VALUE")
        params[name.strip().upper()] = value.strip()
    return params


def _number(params, name, lo, hi, default):
    if name not in params or params[name] == "":
        return default
    try:
        v = float(params.pop(name))
    except ValueError:
        raise UsageError(f"{name}: not a number") from None
    if math.isnan(v) or not lo <= v <= hi:
        raise UsageError(f"{name}: must be between {lo} and {hi}, got {v}")
    return v


def run(params: dict, feedback=None) -> dict:
    """Compute the cost surface of ``params`` (see the module doc); returns output name → path."""
    params = dict(params)
    for required in ("DEM", "SOIL", "MACHINE_FILE"):
        if not params.get(required):
            raise UsageError(f"{required} is required")
    machine = read_machine_file(params.pop("MACHINE_FILE"))
    soils = load_soil_table(params.pop("SOIL_TABLE", None) or None)
    scheduler = blocks.parse_scheduler(params.pop("DASK_SCHEDULER", ""))
    block_rows = params.pop("BLOCK_ROWS", "") or None
    block_rows = int(block_rows) if block_rows else None
    density = params.pop("SNOW_DENSITY", "low").lower()
    if density not in ("low", "high"):
        raise UsageError("SNOW_DENSITY: low or high")
    chains = params.pop("CHAINS", "false").lower() in ("1", "true", "yes")
    dem = params.pop("DEM")
    grid = rio.grid_from_raster(dem)
    workdir = tempfile.mkdtemp(prefix="tm-headless-")
    inputs = {"dem": rio.align_raster(dem, grid, "bilinear", workdir=workdir)}
    inputs["soil"] = rio.align_raster(params.pop("SOIL"), grid, "nearest", workdir=workdir)
    constants, ranges = {}, {}
    for c in RASTER_CONDITIONS:
        raster = params.pop(c.raster_param, "")
        value = _number(params, c.constant_param, c.min, c.max, c.default)
        if raster:
            inputs[c.name] = rio.align_raster(raster, grid, "bilinear", workdir=workdir)
            ranges[c.name] = (c.min, c.max)
        else:
            constants[c.name] = np.nan if value is None else value
    ice = {c.constant_param: _number(params, c.constant_param, c.min, c.max, c.default) for c in CONSTANT_CONDITIONS}
    outputs = {}
    for name, (dtype, nodata, bands, desc) in OUTPUTS.items():
        if params.get(name):
            meta = ((MACHINE_METADATA_KEY, machine_json(machine)),) if name == cb.OUTPUT_RESISTANCE else ()
            outputs[name] = rio.OutputSpec(params.pop(name), dtype, nodata, bands, desc, meta)
    if not outputs:
        raise UsageError("give at least one output (OUTPUT_RESISTANCE=…)")
    if params:
        raise UsageError(f"unknown or unsupported parameter(s): {', '.join(sorted(params))}")
    job = cb.block_job(machine, soils, constants, density == "high", chains, ice, set(outputs), ranges)
    written, _stats = blocks.run_block_job(job, inputs, outputs, grid, scheduler, block_rows=block_rows,
                                           feedback=feedback)
    return written


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    try:
        written = run(parse(argv))
    except (UsageError, ValueError, blocks.ClusterError, cb.OutOfRange, cb.UnknownSoilCodes) as exc:
        print(f"costsurface: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 2
    for name, path in written.items():
        print(f"{name}={path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
