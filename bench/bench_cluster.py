"""Benchmark of the cost surface and the risk map on local Dask clusters of 1 and 2 workers (no QGIS: engine only).

The inputs are those of bench_costsurface.py at factor 4 (the shared DEM upsampled to 12.3 Mcells,
soil codes, moisture, snow, frost and obstacle rasters; no polygons).  ``--tiles N`` mirrors them
into an N × N mosaic (one VRT per input over four mirrored copies, so the seams match):
N = 9 gives 43092 × 23148 ≈ 1.0·10^9 cells.  Outputs are ``.vrt``: the workers write the GeoTIFF
tiles (cost surface: resistance, friction, reasons; risk map: P(no-go), F_b P50 and P90, reason mode).

One invocation measures, for each ``--workers`` count, the cost surface on the ``--tiles`` mosaic and
``trafficabilityrisk`` with ``--members`` members on the ``--risk-tiles`` mosaic (by default 2 × 2 =
49 Mcells: × 20 members ≈ 10^9 cell-members; 10^9 cells × 20 members would take over an hour on one
worker at ≈ 4.5 M cell-members per CPU s).  Each (job, worker count) gets a
fresh LocalCluster (one thread per worker, 127.0.0.1), started *before* the clock; the run goes
through ``engine.blocks.run_block_job`` with its ``tcp://`` address (as ``DASK_SCHEDULER`` would).
Printed per run: wall time, cells (cell-members) per second, CPU s (workers + calling process, user +
system), cells per CPU s, peak RSS of each worker (VmHWM), and the 1 → 2 worker scaling.  With
``--page`` (default docs/benchmarks/cluster.md) the results table, the scaling and the Finland-at-2 m
estimate computed from the measured per-core throughput replace the page's generated section.

    python3 bench/bench_cluster.py                       # 10^9 cells; risk 49 Mcells × 20 members; ≈ 12 min idle
    python3 bench/bench_cluster.py --tiles 2 --risk-tiles 1 --members 20    # a check in ≈ 2 min

Run it with Debian's python3 (PATH=/usr/bin:/bin, no PYTHON* variables).
"""

from __future__ import annotations

import argparse
import math
import os
import resource
import shutil
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plugin_import import ensure_package_path  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ensure_package_path()

import numpy as np  # noqa: E402
from bench_costsurface import make_inputs  # noqa: E402
from osgeo import gdal  # noqa: E402

from terrain_mobility.engine import blocks  # noqa: E402
from terrain_mobility.engine import costsurface_blocks as cb  # noqa: E402
from terrain_mobility.engine import raster_io as rio  # noqa: E402
from terrain_mobility.engine import risk_blocks as rb  # noqa: E402
from terrain_mobility.model.ensemble import Spread  # noqa: E402
from terrain_mobility.model.machine_io import preset_machine  # noqa: E402
from terrain_mobility.model.soil import load_soil_table  # noqa: E402

gdal.UseExceptions()
RASTERS = {"dem": "dem", "soil": "soil", "moisture_pct": "moisture", "snow_depth_m": "snow",
           "frost_depth_m": "frost", "obstacle_m_per_m": "obstacle"}
OPTS = ["TILED=YES", "COMPRESS=ZSTD", "BIGTIFF=IF_SAFER"]


def mirrored(path: str, folder: str) -> list:
    """Four copies of ``path``: as it is, flipped left-right, up-down and both (index = 2·flip_y + flip_x)."""
    src = gdal.Open(path)
    band = src.GetRasterBand(1)
    arr = band.ReadAsArray()
    out = []
    for k in range(4):
        a = arr[::-1] if k >= 2 else arr
        a = a[:, ::-1] if k % 2 else a
        p = os.path.join(folder, f"{os.path.splitext(os.path.basename(path))[0]}_m{k}.tif")
        if not os.path.exists(p):
            ds = gdal.GetDriverByName("GTiff").Create(p, src.RasterXSize, src.RasterYSize, 1, band.DataType, OPTS)
            ds.SetGeoTransform(src.GetGeoTransform())
            ds.SetProjection(src.GetProjection())
            if band.GetNoDataValue() is not None:
                ds.GetRasterBand(1).SetNoDataValue(band.GetNoDataValue())
            ds.GetRasterBand(1).WriteArray(np.ascontiguousarray(a))
            ds = None
        out.append(p)
    return out


def mosaic(path: str, folder: str, n: int) -> str:
    """An n × n VRT of the mirrored copies of ``path`` (tile (i, j) is copy 2·(i % 2) + j % 2)."""
    copies = mirrored(path, folder)
    src = gdal.Open(path)
    nx, ny = src.RasterXSize, src.RasterYSize
    band = src.GetRasterBand(1)
    gt = list(src.GetGeoTransform())
    dtype = gdal.GetDataTypeName(band.DataType)
    nd = band.GetNoDataValue()
    lines = [f'<VRTDataset rasterXSize="{nx * n}" rasterYSize="{ny * n}">',
             f"<SRS>{src.GetProjection()}</SRS>",
             "<GeoTransform>" + ", ".join(repr(v) for v in gt) + "</GeoTransform>",
             f'<VRTRasterBand dataType="{dtype}" band="1">']
    if nd is not None:
        lines.append(f"<NoDataValue>{nd!r}</NoDataValue>")
    for i in range(n):
        for j in range(n):
            lines.append(
                f'<SimpleSource><SourceFilename relativeToVRT="0">{copies[2 * (i % 2) + j % 2]}</SourceFilename>'
                f'<SourceBand>1</SourceBand><SrcRect xOff="0" yOff="0" xSize="{nx}" ySize="{ny}"/>'
                f'<DstRect xOff="{j * nx}" yOff="{i * ny}" xSize="{nx}" ySize="{ny}"/></SimpleSource>')
    lines += ["</VRTRasterBand>", "</VRTDataset>"]
    out = os.path.join(folder, f"{os.path.splitext(os.path.basename(path))[0]}_{n}x{n}.vrt")
    with open(out, "w", encoding="utf-8") as f:
        f.write("\n".join(lines))
    return out


ICE = {"ICE_BLUE_CM": 60.0, "ICE_SNOW_CM": 20.0, "THAW_DAYS": 0.0, "AIR_TEMP_C": -5.0}
RISK_SD = {"moisture_pct": 5.0, "snow_depth_m": 0.05, "frost_depth_m": 0.05}
"""The condition errors of the risk runs (bench_risk.py's ``all`` configuration without polygons)."""
FINLAND_CELLS = 8.0e10
"""Finland's national laser-scanning DEM at 2 m, cells (≈ 338 000 km² / 4 m²)."""
NODE_CORES = 32
"""Cores of the node of the estimate."""


def job():
    constants = {"obstacle_height_m": 0.0}
    return cb.block_job(preset_machine("jd1110d"), load_soil_table(), constants, True, True, ICE,
                        {cb.OUTPUT_RESISTANCE, cb.OUTPUT_FRICTION, cb.OUTPUT_REASON})


def risk_job(members: int):
    spread = Spread(members=members, seed=1, soil_spread=True, sd=dict(RISK_SD))
    return rb.risk_job(preset_machine("jd1110d"), load_soil_table(), True, True, ICE, spread,
                       {"obstacle_height_m": 0.0}, {}, {}, (0.1, 0.9))


def outputs(folder: str, ext: str) -> dict:
    return {cb.OUTPUT_RESISTANCE: rio.OutputSpec(os.path.join(folder, f"res.{ext}"), "float32", cb.FLOAT_NODATA),
            cb.OUTPUT_FRICTION: rio.OutputSpec(os.path.join(folder, f"fric.{ext}"), "float32", cb.FLOAT_NODATA),
            cb.OUTPUT_REASON: rio.OutputSpec(os.path.join(folder, f"reason.{ext}"), "uint16", None)}


def risk_outputs(folder: str, ext: str) -> dict:
    return {rb.OUTPUT_P_NOGO: rio.OutputSpec(os.path.join(folder, f"p_nogo.{ext}"), "float32", cb.FLOAT_NODATA),
            rb.OUTPUT_RESISTANCE_P50: rio.OutputSpec(os.path.join(folder, f"p50.{ext}"), "float32", cb.FLOAT_NODATA),
            rb.OUTPUT_RESISTANCE_P90: rio.OutputSpec(os.path.join(folder, f"p90.{ext}"), "float32", cb.FLOAT_NODATA),
            rb.OUTPUT_REASON_MODE: rio.OutputSpec(os.path.join(folder, f"mode.{ext}"), "uint16", None)}


def _peak_mb():
    """Peak resident memory of this process (VmHWM), MB."""
    with open("/proc/self/status", encoding="ascii") as f:
        for line in f:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _cpu_s():
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def _inputs(folder: str, tiles: int) -> dict:
    base = {v: os.path.join(folder, f"{v}_x4.tif") for v in RASTERS.values()}
    if not all(os.path.exists(p) for p in base.values()):
        base = make_inputs(folder, 4)
    return {k: (mosaic(base[v], folder, tiles) if tiles > 1 else base[v]) for k, v in RASTERS.items()}


def run_cluster(what: str, members: int, inputs: dict, folder: str, workers: int, block_rows: int, ext: str) -> dict:
    """One run on a fresh LocalCluster of ``workers`` workers: wall s, CPU s, peak RSS of each worker."""
    import distributed

    grid = rio.grid_from_raster(inputs["dem"])
    out = os.path.join(folder, f"out_{what}_w{workers}")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    if what == "costsurface":
        the_job, specs = job(), outputs(out, ext)
    else:
        the_job, specs = risk_job(members), risk_outputs(out, ext)
    try:
        with distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                                      dashboard_address="127.0.0.1:0", memory_limit=0, silence_logs=40) as cluster, \
                distributed.Client(cluster) as client:
            c0 = sum(client.run(_cpu_s).values()) + _cpu_s()
            t = time.perf_counter()
            blocks.run_block_job(the_job, inputs, specs, grid, cluster.scheduler_address, block_rows=block_rows)
            dt = time.perf_counter() - t
            cpu = sum(client.run(_cpu_s).values()) + _cpu_s() - c0
            peaks = sorted(client.run(_peak_mb).values())
    finally:
        shutil.rmtree(out, ignore_errors=True)
    units = grid.n_cells * (members if what != "costsurface" else 1)
    return {"what": what, "workers": workers, "cells": grid.n_cells, "xsize": grid.xsize, "ysize": grid.ysize,
            "members": members if what != "costsurface" else 1, "units": units, "wall_s": dt, "cpu_s": cpu,
            "peak_mb": peaks}


def run_inprocess(inputs: dict, folder: str, threads: int, block_rows: int, ext: str) -> dict:
    grid = rio.grid_from_raster(inputs["dem"])
    out = os.path.join(folder, f"out_t{threads}")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    t, c = time.perf_counter(), _cpu_s()
    try:
        blocks.run_block_job(job(), inputs, outputs(out, ext), grid, "", block_rows=block_rows, threads=threads)
    finally:
        shutil.rmtree(out, ignore_errors=True)
    return {"what": "costsurface", "workers": 0, "threads": threads, "cells": grid.n_cells, "xsize": grid.xsize,
            "ysize": grid.ysize, "members": 1, "units": grid.n_cells, "wall_s": time.perf_counter() - t,
            "cpu_s": _cpu_s() - c, "peak_mb": [_peak_mb()]}


def row(r: dict) -> str:
    what = "cost surface" if r["what"] == "costsurface" else f"risk map, {r['members']} members"
    where = (f"in-process, {r['threads']} thread(s)" if not r["workers"] else
             f"local cluster, {r['workers']} worker{'s' if r['workers'] > 1 else ''}")
    unit = "Mcells" if r["members"] == 1 else "M cell-members"
    rate, per_cpu = r["units"] / r["wall_s"] / 1e6, r["units"] / r["cpu_s"] / 1e6
    return (f"| {what} | {r['xsize']} × {r['ysize']} = {r['cells'] / 1e6:,.1f} Mcells | {where} | {r['wall_s']:.1f} | "
            f"{rate:.2f} {unit}/s | {r['cpu_s']:.1f} | {per_cpu:.2f} | "
            + ", ".join(f"{v:.0f}" for v in r["peak_mb"]) + " |")


def scaling(results: list, what: str):
    """Wall time of 1 worker / wall time of 2 workers for ``what`` (None without both runs)."""
    w = {r["workers"]: r["wall_s"] for r in results if r["what"] == what and r["workers"]}
    return w[1] / w[2] if 1 in w and 2 in w else None


def per_core(results: list, what: str):
    """Units (cells or cell-members) per CPU s of the one-worker run (else the smallest cluster)."""
    runs = sorted((r for r in results if r["what"] == what and r["workers"]), key=lambda r: r["workers"])
    return runs[0]["units"] / runs[0]["cpu_s"] if runs else None


def estimate(results: list) -> list:
    """The Finland-at-2 m lines, computed from the measured per-core throughput and the 1 → 2 scaling."""
    lines = []
    for what, members, name in (("costsurface", 1, "cost surface"), ("risk", None, "risk map")):
        rate = per_core(results, what)
        if rate is None:
            continue
        m = members or next(r["members"] for r in results if r["what"] == what)
        cpu_s = FINLAND_CELLS * m / rate
        eff = min(1.0, (scaling(results, what) or 2.0) / 2.0)
        node_h = cpu_s / (NODE_CORES * eff) / 3600.0
        lines.append(
            f"* **{name}{'' if m == 1 else f', {m} members'}**: {FINLAND_CELLS:.0e} cells × {m} / "
            f"{rate / 1e6:.2f} M per CPU s = {cpu_s:,.0f} CPU s = **{cpu_s / 3600:,.1f} core-hours**; with the "
            f"measured parallel efficiency {eff:.2f} (1 → 2 workers) that is **{node_h:,.2f} h on one "
            f"{NODE_CORES}-core node**, {node_h * 60 / 8:,.1f} min on 8 such nodes "
            f"({max(1, math.ceil(node_h))} node(s) for about an hour), if storage keeps up.")
    return lines


BEGIN, END = "<!-- bench_cluster.py: begin -->", "<!-- bench_cluster.py: end -->"


def page_section(results: list, argv: list, load: tuple) -> str:
    lines = [BEGIN, "", f"Generated by `python3 bench/bench_cluster.py {' '.join(argv)}` on "
             f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, load average {load[0]:.2f} before and "
             f"{load[1]:.2f} after (2 cores). One run each."
             + (" **The machine was loaded: the wall times, the throughput per second and the scaling are not "
                "those of free cores** (CPU per cell is less affected)." if max(load) > 1.0 else ""), "",
             "| job | grid | run | wall s | throughput | CPU s | per CPU s | peak RSS per worker MB |",
             "|---|---|---|---|---|---|---|---|"]
    lines += [row(r) for r in results]
    lines.append("")
    for what, name in (("costsurface", "cost surface"), ("risk", "risk map")):
        s = scaling(results, what)
        if s is not None:
            lines.append(f"* Scaling 1 → 2 workers, {name}: **{s:.2f}×** (goal ≥ 1.7×).")
    lines += ["", "Finland at 2 m from these figures (the one-worker run's throughput per CPU second; the formula "
              "is `estimate()` in bench/bench_cluster.py):", ""] + estimate(results) + ["", END]
    return "\n".join(lines)


def write_page(page: str, section: str) -> None:
    text = ""
    if os.path.exists(page):
        with open(page, encoding="utf-8") as f:
            text = f.read()
    if BEGIN in text and END in text:
        text = text[:text.index(BEGIN)] + section + text[text.index(END) + len(END):]
    else:
        text = text.rstrip("\n") + "\n\n" + section + "\n"
    with open(page, "w", encoding="utf-8") as f:
        f.write(text)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tiles", type=int, default=9,
                    help="mosaic of the cost surface: N × N copies (9: 10^9 cells; 0: no cost-surface run)")
    ap.add_argument("--risk-tiles", type=int, default=2, help="mosaic of the risk map (0: no risk run)")
    ap.add_argument("--members", type=int, default=20)
    ap.add_argument("--workers", type=int, nargs="*", default=[1, 2])
    ap.add_argument("--inprocess", type=int, nargs="*", default=[])
    ap.add_argument("--block-rows", type=int, default=256, help="0: automatic (as BLOCK_ROWS empty)")
    ap.add_argument("--workdir", default=None, help="inputs are kept here between invocations")
    ap.add_argument("--ext", default="vrt", choices=["vrt", "tif"])
    ap.add_argument("--page", default=os.path.join(ROOT, "docs", "benchmarks", "cluster.md"),
                    help="page whose generated section is replaced ('' : none)")
    args = ap.parse_args(argv)
    folder = args.workdir or tempfile.mkdtemp(prefix="bench_cluster_")
    os.makedirs(folder, exist_ok=True)
    block_rows = args.block_rows or None
    load0 = os.getloadavg()[0]
    t0 = time.perf_counter()
    inputs = _inputs(folder, args.tiles) if args.tiles else None
    risk_inputs = _inputs(folder, args.risk_tiles) if args.risk_tiles else None
    print(f"inputs ready in {time.perf_counter() - t0:.1f} s; block rows {args.block_rows or 'automatic'}", flush=True)
    print("| job | grid | run | wall s | throughput | CPU s | per CPU s | peak RSS per worker MB |")
    print("|---|---|---|---|---|---|---|---|", flush=True)
    results = []
    for threads in args.inprocess if inputs else ():
        results.append(run_inprocess(inputs, folder, threads, block_rows, args.ext))
        print(row(results[-1]), flush=True)
    for what, ins in (("costsurface", inputs), ("risk", risk_inputs)):
        if ins is None:
            continue
        for n in args.workers:
            results.append(run_cluster(what, args.members, ins, folder, n, block_rows, args.ext))
            print(row(results[-1]), flush=True)
        s = scaling(results, what)
        if s is not None:
            print(f"scaling 1 → 2 workers ({what}): {s:.2f}×", flush=True)
    section = page_section(results, argv, (load0, os.getloadavg()[0]))
    print("\n".join(estimate(results)))
    if args.page:
        write_page(args.page, section)
        print(f"wrote {args.page}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
