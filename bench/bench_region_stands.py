"""Benchmark of terrainmobility:standstoroad at region scale: many stands, one search vs tiles with a halo.

The shared DEM (srtm_bigtujunga30m_utm11.tif, 1197 × 643 cells of 30 m) is upsampled with gdal.Warp
(bilinear) by ``--factor`` per axis (4 → 4788 × 2572 = 12.3 Mcells of 7.5 m, as bench_costsurface and
bench_route).  On its grid the bench makes (seeded, deterministic):

* RESISTANCE: a synthetic F_b raster [kN] = 9 kN + 9 kN × (1 + sin)(…) patterns of a few hundred metres
  and the DEM's slope, with no-go patches (nodata) covering ≈ 3 % of the cells;
* ROADS: a road network of sinuous lines, east–west every ``--road-spacing`` m and north–south every
  2 × that, with a ``road_class`` field;
* STANDS: ``--stands`` square stands of 20 m × 20 m at random positions, with ``stand_id``.

Each run is a fresh subprocess (headless QGIS, processing.run) reporting the algorithm's wall time, the
CPU time of the process and of its finished children (the local Dask workers), and its peak RSS.  The
runs: ``single`` (one search over the whole grid, as without the new parameters), ``local:1`` and
``local:2`` (DASK_SCHEDULER, automatic tiles of 4 × MAX_FORWARDING_M, halo MAX_FORWARDING_M) and, with
``--inprocess-tiles``, the tiles in this process.  After the runs the bench compares every stand the
tiled runs proved (halo_exceeded = 0) with the single run (same forwarding distance, cost, time and
reason) and counts the flagged stands.  Results: docs/benchmarks/region_stands.md (``--write``).

    PATH=/usr/bin:/bin QT_QPA_PLATFORM=offscreen /usr/bin/python3 bench/bench_region_stands.py \\
        --factor 4 --stands 10000 --runs 1 [--write]

Run it with no PYTHON* variables; it imports the plugin from build/pkg (the test suite's link).
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_costsurface import QGIS_CHILD_START, run_child  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEM = os.environ.get("TM_BENCH_DEM", os.path.join(ROOT, "..", "shared", "data", "srtm_bigtujunga30m_utm11.tif"))
OUT_MD = os.path.join(ROOT, "docs", "benchmarks", "region_stands.md")
CREATE = ["TILED=YES", "COMPRESS=ZSTD", "BIGTIFF=IF_SAFER"]


def make_inputs(folder: str, factor: int, n_stands: int, road_spacing_m: float, seed: int = 15) -> dict:
    """The upsampled DEM, the synthetic F_b raster, the roads and the stands in ``folder``."""
    from osgeo import gdal, ogr, osr

    gdal.UseExceptions()
    src = gdal.Open(DEM)
    nx, ny = src.RasterXSize * factor, src.RasterYSize * factor
    dem = os.path.join(folder, f"dem_x{factor}.tif")
    if not os.path.exists(dem):
        gdal.Warp(dem, DEM, width=nx, height=ny, resampleAlg="bilinear", outputType=gdal.GDT_Float32,
                  creationOptions=CREATE)
    ds = gdal.Open(dem)
    gt, wkt = ds.GetGeoTransform(), ds.GetProjection()
    cell = gt[1]
    res = os.path.join(folder, f"res_x{factor}.tif")
    rng = np.random.default_rng(seed)
    out = gdal.GetDriverByName("GTiff").Create(res, nx, ny, 1, gdal.GDT_Float32, CREATE)
    out.SetGeoTransform(gt)
    out.SetProjection(wkt)
    band = out.GetRasterBand(1)
    band.SetNoDataValue(-9999.0)
    centres = rng.uniform(0, 1, (int(3e-3 * nx * ny * cell * cell / 1e4), 2)) * (ny, nx)  # no-go patches
    radius = 40.0 / cell
    step = 256
    for r0 in range(0, ny, step):
        n = min(step, ny - r0)
        z = ds.GetRasterBand(1).ReadAsArray(0, max(0, r0 - 1), nx, n + (r0 > 0) + (r0 + n < ny)).astype(float)
        gy, gx = np.gradient(z, cell)
        gy = gy[(r0 > 0):(r0 > 0) + n]
        gx = gx[(r0 > 0):(r0 > 0) + n]
        rr, cc = np.mgrid[r0:r0 + n, 0:nx]
        x, y = cc * cell, rr * cell
        fb = 9.0 + 9.0 * (1 + np.sin(x / 310.0) * np.cos(y / 270.0)) + 20.0 * np.hypot(gx, gy)
        near = centres[(centres[:, 0] > r0 - radius) & (centres[:, 0] < r0 + n + radius)]
        for pr, pc in near:
            c0, c1 = int(max(0, pc - radius)), int(min(nx, pc + radius + 1))
            sub = (rr[:, c0:c1] - pr) ** 2 + (cc[:, c0:c1] - pc) ** 2 < radius ** 2
            fb[:, c0:c1][sub] = -9999.0
        band.WriteArray(fb.astype(np.float32), 0, r0)
    band = out = None
    srs = osr.SpatialReference()
    srs.ImportFromWkt(wkt)
    x0, y0 = gt[0], gt[3]
    width, height = nx * cell, ny * gt[5] * -1
    drv = ogr.GetDriverByName("GPKG")

    def layer(path, name, geom_type, fields):
        if os.path.exists(path):
            drv.DeleteDataSource(path)
        vds = drv.CreateDataSource(path)
        lyr = vds.CreateLayer(name, srs, geom_type)
        for fname, ftype in fields:
            lyr.CreateField(ogr.FieldDefn(fname, ftype))
        return vds, lyr

    roads = os.path.join(folder, f"roads_x{factor}.gpkg")
    vds, lyr = layer(roads, "roads", ogr.wkbLineString, [("road_class", ogr.OFTInteger)])
    lines = []
    for y in np.arange(road_spacing_m / 2, height, road_spacing_m):
        xs = np.linspace(0, width, 200)
        lines.append([(x0 + x, y0 - (y + 150 * math.sin(x / 900.0))) for x in xs])
    for x in np.arange(road_spacing_m, width, 2 * road_spacing_m):
        ys = np.linspace(0, height, 200)
        lines.append([(x0 + x + 150 * math.sin(y / 700.0), y0 - y) for y in ys])
    for k, pts in enumerate(lines):
        g = ogr.Geometry(ogr.wkbLineString)
        for px, py in pts:
            g.AddPoint_2D(px, py)
        f = ogr.Feature(lyr.GetLayerDefn())
        f.SetField("road_class", 6 + k % 2)
        f.SetGeometry(g)
        lyr.CreateFeature(f)
    vds = None
    stands = os.path.join(folder, f"stands_x{factor}_{n_stands}.gpkg")
    vds, lyr = layer(stands, "stands", ogr.wkbPolygon, [("stand_id", ogr.OFTInteger)])
    xy = rng.uniform(0.01, 0.99, (n_stands, 2)) * (width, height)
    vds.StartTransaction()
    for k, (sx, sy) in enumerate(xy):
        ring = ogr.Geometry(ogr.wkbLinearRing)
        for dx, dy in ((-10, -10), (10, -10), (10, 10), (-10, 10), (-10, -10)):
            ring.AddPoint_2D(x0 + sx + dx, y0 - sy + dy)
        g = ogr.Geometry(ogr.wkbPolygon)
        g.AddGeometry(ring)
        f = ogr.Feature(lyr.GetLayerDefn())
        f.SetField("stand_id", k + 1)
        f.SetGeometry(g)
        lyr.CreateFeature(f)
    vds.CommitTransaction()
    vds = None
    return {"dem": dem, "res": res, "roads": roads, "stands": stands, "cells": nx * ny, "cell_m": cell}


CHILD = QGIS_CHILD_START + r"""base_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
r0, c0 = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
t0 = time.perf_counter()
out = processing.run("terrainmobility:standstoroad", params, context=QgsProcessingContext(),
                     feedback=QgsProcessingFeedback())
dt = time.perf_counter() - t0
r1, c1 = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
cpu_children = (c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime)
print("RESULT " + json.dumps({"seconds": dt, "cpu_s": cpu, "cpu_children_s": cpu_children,
                              "peak_mb": r1.ru_maxrss / 1024.0, "children_peak_mb": c1.ru_maxrss / 1024.0,
                              "base_mb": base_kb / 1024.0, "reachable": out["STANDS_REACHABLE"]}))
"""


def run_once(paths: dict, folder: str, name: str, extra: dict) -> dict:
    params = {"STANDS": paths["stands"], "STAND_ID_FIELD": "stand_id", "ROADS": paths["roads"],
              "DEM": paths["dem"], "RESISTANCE": paths["res"], "PRESET": "jd1110d", "NEIGHBOURS": "8",
              "COST": "energy", "OUTPUT_ROUTES": os.path.join(folder, f"routes_{name}.gpkg"),
              "OUTPUT_STANDS": os.path.join(folder, f"stands_{name}.gpkg"),
              "OUTPUT_LANDINGS": os.path.join(folder, f"landings_{name}.gpkg"), **extra}
    return run_child(CHILD, params)


def stand_rows(path: str) -> dict:
    from osgeo import ogr

    ds = ogr.Open(path)
    lyr = ds.GetLayer(0)
    names = [lyr.GetLayerDefn().GetFieldDefn(i).GetName() for i in range(lyr.GetLayerDefn().GetFieldCount())]
    keep = ("forwarding_distance_m", "cost", "time_s", "reachable", "reason", "halo_exceeded")
    return {f.GetField("stand_id"): {k: f.GetField(k) for k in keep if k in names} for f in lyr}


def compare(single: dict, tiled: dict) -> tuple[int, int, int]:
    """(proved stands equal to the single run, proved stands that differ, flagged stands)."""
    same = differ = flagged = 0
    for sid, row in tiled.items():
        if row.get("halo_exceeded"):
            flagged += 1
            continue
        ref = single[sid]
        if all(row[k] == ref[k] for k in ("forwarding_distance_m", "cost", "time_s", "reachable", "reason")):
            same += 1
        else:
            differ += 1
    return same, differ, flagged


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--factor", type=int, default=4)
    ap.add_argument("--stands", type=int, default=10000)
    ap.add_argument("--runs", type=int, default=1)
    ap.add_argument("--halo", type=float, default=2000.0, help="MAX_FORWARDING_M of the tiled runs [m]")
    ap.add_argument("--tile", type=float, default=0.0, help="TILE_SIZE_M of the tiled runs (0: automatic)")
    ap.add_argument("--road-spacing", type=float, default=3000.0, help="east–west roads every … m")
    ap.add_argument("--workers", nargs="+", type=int, default=[1, 2])
    ap.add_argument("--inprocess-tiles", action="store_true", help="also the tiles in this process")
    ap.add_argument("--workdir", default=None)
    ap.add_argument("--write", action="store_true", help=f"write {os.path.relpath(OUT_MD, ROOT)}")
    args = ap.parse_args(argv)
    folder = args.workdir or tempfile.mkdtemp(prefix="bench_region_stands_")
    os.makedirs(folder, exist_ok=True)
    t0 = time.perf_counter()
    paths = make_inputs(folder, args.factor, args.stands, args.road_spacing)
    prep = time.perf_counter() - t0
    tiling = {"MAX_FORWARDING_M": args.halo, **({"TILE_SIZE_M": args.tile} if args.tile else {})}
    runs = [("single", "one search over the whole grid (no TILE_SIZE_M, no DASK_SCHEDULER)", {})]
    if args.inprocess_tiles:
        runs.append(("tiles", "tiles in this process", dict(tiling, TILE_SIZE_M=args.tile or 4 * args.halo)))
    runs += [(f"local{n}", f"DASK_SCHEDULER=local:{n}", dict(tiling, DASK_SCHEDULER=f"local:{n}"))
             for n in args.workers]
    rows, single = [], None
    head = ("| run | wall s (median) | CPU s: process + workers | peak RSS MB: process / largest child | "
            "stands reached | proved = single run | proved ≠ single run | flagged halo_exceeded |")
    print(head)
    print("|---|---|---|---|---|---|---|---|")
    for name, label, extra in runs:
        results = [run_once(paths, folder, name, extra) for _ in range(args.runs)]
        sec = statistics.median(r["seconds"] for r in results)
        cpu = statistics.median(r["cpu_s"] for r in results)
        cpu_w = statistics.median(r["cpu_children_s"] for r in results)
        stands = stand_rows(os.path.join(folder, f"stands_{name}.gpkg"))
        if single is None:
            single = stands
            same, differ, flagged = len(stands), 0, 0
        else:
            same, differ, flagged = compare(single, stands)
        worker_mb = f"{results[0]['children_peak_mb']:.0f}" if extra.get("DASK_SCHEDULER") else "—"
        row = (f"| {label} | {sec:.1f} | {cpu:.1f} + {cpu_w:.1f} | {results[0]['peak_mb']:.0f} / {worker_mb} | "
               f"{int(results[0]['reachable'])} | {same} | {differ} | {flagged} |")
        rows.append(row)
        print(row, flush=True)
    if args.write:
        text = [
            "# Benchmark: stands to road at region scale (one search vs tiles with a halo on Dask)", "",
            f"`bench/bench_region_stands.py --factor {args.factor} --stands {args.stands} --runs {args.runs} "
            f"--halo {args.halo:g}` (git {git_head()}). DEM: srtm_bigtujunga30m_utm11.tif upsampled ×{args.factor} "
            f"= {paths['cells'] / 1e6:.1f} Mcells of {paths['cell_m']:.1f} m; synthetic F_b (9 … 27 kN + slope, "
            f"≈ 3 % no-go patches), roads every {args.road_spacing:g} m east–west and {2 * args.road_spacing:g} m "
            f"north–south, {args.stands} stands of 20 m × 20 m; jd1110d, 8 neighbours, energy cost. Tiles: "
            f"MAX_FORWARDING_M = {args.halo:g} m, TILE_SIZE_M = "
            + (f"{args.tile:g} m" if args.tile else f"automatic ({4 * args.halo:g} m)")
            + f". Inputs made in {prep:.0f} s (not timed). CPU of the workers: RUSAGE_CHILDREN of the run "
            "(the local cluster's processes, ended with the run). Load average at the start: "
            f"{os.getloadavg()[0]:.1f}.", "", head, "|---|---|---|---|---|---|---|---|", *rows, "",
            "*proved = single run*: stands with halo_exceeded = 0 whose forwarding distance, cost, time, "
            "reachable and reason equal the single run's exactly; *proved ≠ single run* must be 0. The local "
            "cluster is started and closed by each run (inside the wall time); its workers import the plugin "
            "from this machine's files (numba kernels from the cache). The peak RSS of the workers is "
            "RUSAGE_CHILDREN's: the largest child process of the run.", "",
            "On one machine whose memory holds the grid the tiles do more work than the one search: every "
            "window (the tile and the halo on each side: 12 km × 12 km at the automatic 8 km tiles and 2 km "
            "halo) is searched, overlapping its neighbours, so the tiled runs take more CPU here. What they buy "
            "is that no process searches, or holds the move-cost table of, more than one window, and that the "
            "windows spread over the nodes of a cluster.", ""]
        if (args.factor, args.stands) != (4, 10000):
            text += ["**Status**: this is the bench's check at a reduced size, not the benchmark of issue 15 "
                     "item 6 (10^4 stands on the 12.3 Mcell DEM), which is", "",
                     "    PATH=/usr/bin:/bin QT_QPA_PLATFORM=offscreen /usr/bin/python3 bench/bench_region_stands.py "
                     "\\", "        --factor 4 --stands 10000 --runs 3 --inprocess-tiles --write", "",
                     "on the idle machine; it rewrites this page.", ""]
        with open(OUT_MD, "w", encoding="utf-8") as f:
            f.write("\n".join(text))
        print(f"wrote {OUT_MD}")
    return 0


def git_head() -> str:
    try:
        return subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "?"


if __name__ == "__main__":
    sys.exit(main())
