"""Cost surface (§7.1 horizontal factor (b)): terrain rasters + a machine → resistance, friction, reasons.

Thin Processing glue: parse parameters → align every input to the DEM grid with
:mod:`.raster_io` (GDAL warp / rasterize) → evaluate
:func:`model.terrain.horizontal_resistance` block by block → write GeoTIFFs atomically
→ style and load them.  No physics here.

The parameter names, the declared outputs, the help and the input parameters with their checks are in
:mod:`.costsurface_params`; the grid and the inputs aligned onto it in :mod:`.costsurface_inputs`; this
module holds the request, the run (resolve, execute: the blocks and the report) and the block helpers.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Dict, Optional

from ..engine import blocks
from ..engine.costsurface_blocks import (  # noqa: F401  (cell_inputs, _update_range: shared with the risk map)
    CHAINS_NODATA,
    FLOAT_NODATA,
    FORBIDDEN_COEFF,
    OUTPUT_CHAINS,
    OUTPUT_COMPONENTS,
    OUTPUT_DISADVANTAGE,
    OUTPUT_FRICTION,
    OUTPUT_REASON,
    OUTPUT_RESISTANCE,
    OUTPUT_ROLLING_COEFF,
    OUTPUT_SAFE_LOAD,
    OUTPUT_SINKAGE,
    OutOfRange,
    UnknownSoilCodes,
    _update_range,
    block_job,
    cell_inputs,
)
from ..i18n_support import tr
from ..model import reasons
from ..model.machine import Machine, machine_summary
from ..model.machine_io import machine_json
from ..model.soil import SoilTable
from . import raster_io as rio
from .costsurface_inputs import CostSurfaceInputs
from .costsurface_params import (  # noqa: F401  (the parameter names, also costsurface.<NAME>)
    AIR_TEMP_C,
    BLOCK_ROWS,
    CHAINS,
    CLEARANCE,
    CLEARANCE_HEIGHT_FIELD,
    CLEARANCE_WIDTH_FIELD,
    CONDITIONS,
    DEM,
    DIAGNOSTICS,
    DISADVANTAGE,
    DISADVANTAGE_FIELD,
    FROST_DEPTH_M,
    FROST_DEPTH_RASTER,
    HOUR,
    ICE_BLUE_CM,
    ICE_SNOW_CM,
    MOISTURE_MAX_PCT,
    MOISTURE_PCT,
    MOISTURE_RASTER,
    OBSTACLE_HEIGHT_M,
    OBSTACLE_HEIGHT_RASTER,
    OBSTACLE_M_PER_M,
    OBSTACLE_RASTER,
    RASTER_OUTPUTS,
    REPROJECT_DEM,
    SNOW_DENSITIES,
    SNOW_DENSITY,
    SNOW_DEPTH_M,
    SNOW_DEPTH_RASTER,
    THAW_DAYS,
    WATER,
    CostSurfaceParameters,
    costsurface_help,
)
from .machine_params import MACHINE_METADATA_KEY, machine_from_parameters
from .pipeline import PipelineAlgorithm
from .scheduler_params import (
    DASK_SCHEDULER,  # noqa: F401  (the parameter name, also costsurface.DASK_SCHEDULER)
    add_scheduler_parameter,
    scheduler_from_parameters,
)
from .soil_params import soil_table_from_parameters, unknown_codes_message


@dataclass(frozen=True)
class CostSurfaceRequest:
    """The parameters of one cost-surface run, read once."""

    machine: Machine
    soils: SoilTable
    dem_path: str
    reproject: bool
    high_density: bool
    chains: bool
    ice: Dict[str, float]
    """ICE_BLUE_CM, ICE_SNOW_CM, THAW_DAYS, AIR_TEMP_C."""
    block_rows: Optional[int]
    scheduler: blocks.Scheduler = blocks.Scheduler("inprocess")
    """Where the blocks run (DASK_SCHEDULER)."""


_UnknownSoilCodes = UnknownSoilCodes  # the names the risk map imports
_OutOfRange = OutOfRange


class CostSurfaceAlgorithm(CostSurfaceParameters, CostSurfaceInputs, PipelineAlgorithm):
    ALG_ID = "costsurface"
    GROUP_ID = "terrain"
    TAGS = "cost surface,friction,resistance,trafficability,soil,snow,frost,ice,no-go,bearing capacity"
    RASTER_OUTPUTS = RASTER_OUTPUTS
    FIELD_PARAMETERS = {
        **{row[0]: row[1] for row in CONDITIONS},  # moisture_pct → MOISTURE_PCT, …
        "ice_blue_cm": ICE_BLUE_CM, "ice_snow_cm": ICE_SNOW_CM, "thaw_days": THAW_DAYS, "air_temp_c": AIR_TEMP_C,
        "disadvantage": DISADVANTAGE_FIELD, "hour": HOUR, "dem": DEM,
    }
    EXPRESSION_COLUMNS = {DISADVANTAGE_FIELD: ("HOUR",)}

    def displayName(self):  # noqa: N802
        return tr("Cost surface (horizontal resistance)")

    def supportedOutputRasterLayerExtensions(self):  # noqa: N802
        """GeoTIFF, or a VRT over GeoTIFF tiles the blocks write in parallel (engine.blocks)."""
        return [*super().supportedOutputRasterLayerExtensions(), "vrt"]

    def shortHelpString(self):  # noqa: N802
        return costsurface_help()

    # ------------------------------------------------------------------ parameters
    def initAlgorithm(self, config=None):  # noqa: N802
        self.add_inputs()
        add_scheduler_parameter(self)
        self.add_raster_outputs()

    # ------------------------------------------------------------------- running
    def resolve(self, run) -> CostSurfaceRequest:
        p, ctx = run.parameters, run.context
        return CostSurfaceRequest(
            machine=machine_from_parameters(self, p, ctx),
            soils=soil_table_from_parameters(self, p, ctx),
            dem_path=self.raster_source(p, DEM, ctx),
            reproject=self.parameterAsBoolean(p, REPROJECT_DEM, ctx),
            high_density=self._density(p, ctx),
            chains=self.parameterAsBoolean(p, CHAINS, ctx),
            ice={n: self.parameterAsDouble(p, n, ctx) for n in (ICE_BLUE_CM, ICE_SNOW_CM, THAW_DAYS, AIR_TEMP_C)},
            block_rows=self.parameterAsInt(p, BLOCK_ROWS, ctx) if self.is_set(p, BLOCK_ROWS) else None,
            scheduler=scheduler_from_parameters(self, p, ctx),
        )

    def execute(self, req: CostSurfaceRequest, run):
        with run.step(tr("Reading the DEM grid"), 0, 1):
            grid, dem_path = self._grid(req, run)
        with run.step(tr("Aligning the inputs to the DEM grid"), 1, 8):
            inputs, constants, ranges, range_sources = self._align_inputs(req, run, grid, dem_path)
        with run.step(tr("Evaluating the cost surface block by block"), 8, 100):
            stats = self._evaluate(req, run, grid, inputs, constants, ranges, range_sources)
        self._report(req, run, stats)
        return dict(run.written)

    def _evaluate(self, req: CostSurfaceRequest, run, grid, inputs, constants, ranges, range_sources):
        """The blocks: every output written (the resistance carries the machine as TM_MACHINE); the stats."""
        outputs = run.raster_specs()
        outputs[OUTPUT_RESISTANCE] = replace(outputs[OUTPUT_RESISTANCE],
                                             metadata=((MACHINE_METADATA_KEY, machine_json(req.machine)),))
        job = block_job(req.machine, req.soils, constants, req.high_density, req.chains, req.ice, set(outputs),
                        ranges)
        try:
            written, stats = blocks.run_block_job(job, inputs, outputs, grid, req.scheduler, block_rows=req.block_rows,
                                                  feedback=run.feedback, progress_range=run.span)
            run.written.update(written)
        except blocks.ClusterError as exc:
            self.fail(tr("DASK_SCHEDULER: {0}").format(str(exc)))
        except OutOfRange as exc:
            src, raster, label, unit, lo, hi = range_sources[exc.args[0]]
            self._check_range(src, raster, label, unit, lo, hi)  # fails with the raster's min/max
            self.fail(tr("{0}: {1} must be between {2} and {3} {4}.").format(raster, label, lo, hi, unit))
        except UnknownSoilCodes:
            unknown = scan_unknown_codes(inputs, grid, req.soils, req.block_rows)
            self.fail(unknown_codes_message(self._soil_parameter(run.parameters), req.soils, unknown))
        run.ranges.update({name: stats[name] for name in outputs if name in stats})
        return stats

    def _report(self, req: CostSurfaceRequest, run, stats) -> None:
        """Coverage warnings, the reason-code counts and F_min in the log; the codes present for the legend."""
        parameter_of = {"soil": self._soil_parameter(run.parameters), **{c[0]: c[2] for c in CONDITIONS}}
        for text in coverage_warnings(stats, parameter_of):
            run.feedback.pushWarning(text)
        counts = stats["codes"]  # reason code → cells, only the codes present
        total = sum(counts.values())
        present = sorted(c for c, n in counts.items() if n)
        for code in present:
            run.feedback.pushInfo(tr("Reason {0} ({1}): {2} cells ({3:.1f} %)").format(
                code, reasons.describe(code), counts[code], 100.0 * counts[code] / max(total, 1)))
        summary = machine_summary(req.machine)
        run.feedback.pushInfo(tr("F_min (paved road, 0.015·W) = {0:.2f} kN").format(summary["F_MIN_KN"]))
        run.figures["reasons_present"] = present


# ----------------------------------------------------------------------------- blocks


def coverage_warnings(stats, parameter_of) -> list:
    """One sentence per input that leaves DEM cells without data: the share of the DEM it covers.

    ``parameter_of``: input name → the parameter to name."""
    total = stats.get("dem_cells", 0)
    out = []
    for name, missing in sorted(stats.get("missing", {}).items()):
        share = 100.0 * (total - missing) / max(total, 1)
        out.append(tr("{0} covers {1:.1f} % of the DEM cells with heights; the other {2} cell(s) are nodata "
                      "(reason 1).").format(parameter_of.get(name, name), share, missing))
    return out


def scan_unknown_codes(inputs, grid, soils, block_rows=None):
    """Every soil code (on land, with data) that is not in the soil table: a read-only pass."""
    found = set()
    names = {k: v for k, v in inputs.items() if k in ("dem", "soil", "water")}

    def scan(arrays, masks, win):
        need = ~masks["dem"] & ~masks["soil"]
        if "water" in arrays:
            need &= arrays["water"] == 0
        found.update(soils.unknown_codes(arrays["soil"][need]))
        return {}

    rio.process_blocks(names, {}, scan, grid, block_rows=block_rows)
    return sorted(found)

