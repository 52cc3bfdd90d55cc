"""Benchmark of terrainmobility:costsurface: cells per second end to end and peak memory.

The shared DEM (srtm_bigtujunga30m_utm11.tif, 1197 × 643 cells of 30 m) is upsampled
with gdal.Warp (bilinear) by a factor f per axis (f = 2 → 3.1 Mcells, f = 4 → 12.3
Mcells).  Synthetic inputs on the same grid switch every factor on: a soil code raster
(frictional, cohesive and organic classes), moisture, snow, frost and obstacle rasters,
water, disadvantage and clearance polygons.  Each run is a fresh subprocess (headless
QGIS, processing.run) that reports wall time of the algorithm and its peak RSS
(``ru_maxrss``) and the RSS after QGIS start-up.  Median of ``--runs`` runs.

    .venv/bin/python bench/bench_costsurface.py --factors 2 4 --runs 3 [--block-rows N] [--cpu 0]

``--scheduler local:N`` runs the blocks on a local Dask cluster.
``--cpu N`` pins every run to one CPU (the one-core figure; the block engine's I/O thread then
shares that core).  CPU s is the run's user + system time (all its threads).

Run it with PATH=/usr/bin:/bin, no PYTHON* variables, QT_QPA_PLATFORM=offscreen.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEM = os.environ.get("TM_BENCH_DEM", os.path.join(ROOT, "..", "shared", "data", "srtm_bigtujunga30m_utm11.tif"))


def make_inputs(folder: str, factor: int) -> dict:
    """Upsampled DEM and synthetic condition rasters/polygons in ``folder`` (written block by block)."""
    from osgeo import gdal, ogr, osr

    gdal.UseExceptions()
    src = gdal.Open(DEM)
    gt = src.GetGeoTransform()
    nx, ny = src.RasterXSize * factor, src.RasterYSize * factor
    dem = os.path.join(folder, f"dem_x{factor}.tif")
    gdal.Warp(dem, DEM, width=nx, height=ny, resampleAlg="bilinear",
              creationOptions=["TILED=YES", "COMPRESS=ZSTD", "BIGTIFF=IF_SAFER"])
    ds = gdal.Open(dem)
    gt = ds.GetGeoTransform()
    wkt = ds.GetProjection()
    drv = gdal.GetDriverByName("GTiff")
    paths = {"dem": dem}
    specs = {"soil": gdal.GDT_Int16, "moisture": gdal.GDT_Float32, "snow": gdal.GDT_Float32,
             "frost": gdal.GDT_Float32, "obstacle": gdal.GDT_Float32}
    out = {}
    for name, gtype in specs.items():
        paths[name] = os.path.join(folder, f"{name}_x{factor}.tif")
        o = drv.Create(paths[name], nx, ny, 1, gtype, ["TILED=YES", "COMPRESS=ZSTD", "BIGTIFF=IF_SAFER"])
        o.SetGeoTransform(gt)
        o.SetProjection(wkt)
        o.GetRasterBand(1).SetNoDataValue(0 if name == "soil" else -9999.0)
        out[name] = o
    # soil codes of the shipped table: frictional 1-6, 15-17, cohesive 7-11, organic 12-14
    codes = np.array([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17], "int16")
    rows = 512
    x = np.arange(nx)
    for r0 in range(0, ny, rows):
        n = min(rows, ny - r0)
        y = np.arange(r0, r0 + n)[:, None]
        cls = ((x[None, :] // (37 * factor)) * 7 + (y // (29 * factor)) * 3) % codes.size
        out["soil"].GetRasterBand(1).WriteArray(codes[cls], 0, r0)
        wave = 0.5 + 0.5 * np.sin(x[None, :] / (50.0 * factor)) * np.cos(y / (70.0 * factor))
        out["moisture"].GetRasterBand(1).WriteArray((20 + 180 * wave).astype("float32"), 0, r0)
        out["snow"].GetRasterBand(1).WriteArray((0.5 * wave).astype("float32"), 0, r0)
        out["frost"].GetRasterBand(1).WriteArray((0.4 * (1 - wave)).astype("float32"), 0, r0)
        out["obstacle"].GetRasterBand(1).WriteArray((0.02 * wave).astype("float32"), 0, r0)
    for o in out.values():
        o.FlushCache()
    out.clear()

    x0, y0 = gt[0], gt[3]
    w, h = nx * gt[1], -ny * gt[5]
    srs = osr.SpatialReference()
    srs.ImportFromWkt(wkt)

    def polygons(name, rects, fields):
        path = os.path.join(folder, f"{name}_x{factor}.gpkg")
        vds = ogr.GetDriverByName("GPKG").CreateDataSource(path)
        lyr = vds.CreateLayer(name, srs, ogr.wkbPolygon)
        for fname in fields:
            lyr.CreateField(ogr.FieldDefn(fname, ogr.OFTReal))
        for i, (a, b, c, d) in enumerate(rects):
            ring = ogr.Geometry(ogr.wkbLinearRing)
            for px, py in ((a, b), (c, b), (c, d), (a, d), (a, b)):
                ring.AddPoint_2D(x0 + px * w, y0 - py * h)
            poly = ogr.Geometry(ogr.wkbPolygon)
            poly.AddGeometry(ring)
            f = ogr.Feature(lyr.GetLayerDefn())
            f.SetGeometry(poly)
            for fname, values in fields.items():
                if values[i] is not None:
                    f.SetField(fname, values[i])
            lyr.CreateFeature(f)
        vds = None
        return path

    paths["water"] = polygons("water", [(0.1, 0.1, 0.25, 0.3), (0.6, 0.5, 0.8, 0.7)], {})
    paths["disadvantage"] = polygons("disadvantage", [(0.3, 0.3, 0.5, 0.5), (0.7, 0.1, 0.9, 0.2)],
                                     {"coef": [2.0, None]})
    paths["clearance"] = polygons("clearance", [(0.45, 0.0, 0.46, 1.0)], {"w": [2.5]})
    return paths


QGIS_CHILD_START = r"""
import json, os, resource, sys, time
sys.path.insert(0, os.path.join(sys.argv[1], "build", "pkg"))
sys.path.insert(0, "/usr/share/qgis/python/plugins")
from qgis.core import QgsApplication, QgsProcessingContext, QgsProcessingFeedback
app = QgsApplication([], False); app.initQgis()
from processing.core.Processing import Processing
Processing.initialize()
from terrain_mobility.plugin import TerrainMobilityPlugin
plugin = TerrainMobilityPlugin(None); plugin.initProcessing()
import processing
params = json.loads(sys.argv[2])
"""
"""The start of a benchmark child process: headless QGIS, Processing and the plugin from build/pkg, and
``params`` from the command line (run by :func:`run_child`)."""

CHILD = QGIS_CHILD_START + r"""base_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
r0 = resource.getrusage(resource.RUSAGE_SELF)
t0 = time.perf_counter()
processing.run("terrainmobility:costsurface", params, context=QgsProcessingContext(),
               feedback=QgsProcessingFeedback())
dt = time.perf_counter() - t0
r1 = resource.getrusage(resource.RUSAGE_SELF)
cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
peak_kb = r1.ru_maxrss
print("RESULT " + json.dumps({"seconds": dt, "cpu_s": cpu, "peak_mb": peak_kb / 1024.0,
                              "base_mb": base_kb / 1024.0}))
"""


def run_once(paths: dict, folder: str, block_rows=None, cpu=None, scheduler="") -> dict:
    params = {
        "DEM": paths["dem"], "SOIL": paths["soil"], "PRESET": "jd1110d",
        "MOISTURE_RASTER": paths["moisture"], "SNOW_DEPTH_RASTER": paths["snow"],
        "FROST_DEPTH_RASTER": paths["frost"], "OBSTACLE_RASTER": paths["obstacle"],
        "SNOW_DENSITY": "high", "CHAINS": True,
        "WATER": paths["water"], "ICE_BLUE_CM": 60.0, "ICE_SNOW_CM": 20.0,
        "DISADVANTAGE": paths["disadvantage"], "DISADVANTAGE_FIELD": '"coef"',
        "CLEARANCE": paths["clearance"], "CLEARANCE_WIDTH_FIELD": "w",
        "OUTPUT_RESISTANCE": os.path.join(folder, "res.tif"),
        "OUTPUT_FRICTION": os.path.join(folder, "fric.tif"),
        "OUTPUT_REASON": os.path.join(folder, "reason.tif"),
    }
    if block_rows:
        params["BLOCK_ROWS"] = block_rows
    if scheduler:
        params["DASK_SCHEDULER"] = scheduler
    return run_child(CHILD, params, cpu)


def run_child(child: str, params: dict, cpu=None) -> dict:
    """Run one benchmark child (a fresh headless QGIS process) and return the figures it prints."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
    env.update(PATH="/usr/bin:/bin", QT_QPA_PLATFORM="offscreen")
    pin = (lambda: os.sched_setaffinity(0, {cpu})) if cpu is not None else None
    proc = subprocess.run([sys.executable, "-c", child, ROOT, json.dumps(params)], capture_output=True,
                          text=True, env=env, check=False, preexec_fn=pin)
    for line in proc.stdout.splitlines():
        if line.startswith("RESULT "):
            return json.loads(line[7:])
    raise RuntimeError(f"benchmark run failed:\n{proc.stdout}\n{proc.stderr}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--factors", type=int, nargs="+", default=[2, 4])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--block-rows", type=int, default=None)
    ap.add_argument("--workdir", default=None)
    ap.add_argument("--cpu", type=int, default=None,
                    help="pin each run to this one CPU (os.sched_setaffinity): the one-core figure")
    ap.add_argument("--scheduler", default="", help="DASK_SCHEDULER of the runs (empty: in-process, every core)")
    args = ap.parse_args(argv)
    folder = args.workdir or tempfile.mkdtemp(prefix="bench_costsurface_")
    os.makedirs(folder, exist_ok=True)
    print("| factor | cells | runs | median s | Mcells/s | median CPU s | peak RSS MB | RSS after QGIS start MB |")
    print("|---|---|---|---|---|---|---|---|")
    for factor in args.factors:
        t0 = time.perf_counter()
        paths = make_inputs(folder, factor)
        prep = time.perf_counter() - t0
        from osgeo import gdal

        ds = gdal.Open(paths["dem"])
        n = ds.RasterXSize * ds.RasterYSize
        ds = None
        results = [run_once(paths, folder, args.block_rows, args.cpu, args.scheduler) for _ in range(args.runs)]
        sec = statistics.median(r["seconds"] for r in results)
        cpu = statistics.median(r["cpu_s"] for r in results)
        peak = statistics.median(r["peak_mb"] for r in results)
        base = statistics.median(r["base_mb"] for r in results)
        print(f"| {factor} | {n / 1e6:.2f} M | {args.runs} | {sec:.2f} | {n / sec / 1e6:.2f} | {cpu:.2f} | "
              f"{peak:.0f} | {base:.0f} |  (inputs made in {prep:.1f} s; runs: "
              + ", ".join(f"{r['seconds']:.2f}" for r in results) + ")", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
