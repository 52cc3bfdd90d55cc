"""CPU time of each effect of the cost-surface model on bench_costsurface-like inputs, optionally before/after.

The inputs are rows 1000-1511 of the factor-4 grid of ``bench_costsurface.py`` (4788 columns, 2.45 Mcells:
its soil classes, moisture, snow, frost and obstacle waves; water, a disadvantage strip, a nodata strip),
evaluated in the engine's 13-row chunks (2¹⁶ cells).  Each effect's ``evaluate`` is timed on its own
(process CPU time, so the other jobs of a shared machine weigh less; the moisture state is memoised per
block and is counted in the first effect that reads it, rolling), then ``combine`` as a whole.  Figures
are scaled to the 12.31 Mcells of the factor-4 DEM.

    python3 bench/bench_effects.py [--before DIR] [--repeats N]

``--before DIR`` (``git archive <commit> | tar -x -C DIR``) times that version on the same chunks,
interleaved with this checkout, and first checks that both give identical results (every field).
Run with a python that has numpy (Debian's python3 or ``/work/bin/tmtest --py``).  No asserts on speed.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import tempfile
import time
from dataclasses import fields
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
CELLS_FACTOR4 = 1197 * 4 * 643 * 4
FIELDS = ("resistance_kn", "friction", "reason", "disadvantage", "rolling_coeff_front", "rolling_coeff_rear",
          "sinkage_front_m", "sinkage_rear_m", "safe_load_front_kn", "safe_load_rear_kn", "chains_needed")


def package(path: Path, name: str) -> str:
    """Import ``path`` as the package ``name`` (a symlink in a temporary folder)."""
    link = Path(tempfile.mkdtemp()) / name
    os.symlink(path.resolve(), link, target_is_directory=True)
    sys.path.insert(0, str(link.parent))
    return name


def chunks(cell_conditions):
    """The bench rows as the engine's 13-row chunks of CellConditions fields (raw arrays, shape)."""
    factor, nx = 4, 1197 * 4
    codes = np.arange(1, 18, dtype="int16")
    x, y = np.arange(nx), np.arange(1000, 1512)[:, None]
    cls = ((x[None, :] // (37 * factor)) * 7 + (y // (29 * factor)) * 3) % codes.size
    wave = 0.5 + 0.5 * np.sin(x[None, :] / (50.0 * factor)) * np.cos(y / (70.0 * factor))
    water = np.zeros(cls.shape, bool)
    water[:, 500:1200] = True
    dis = np.ones(cls.shape)
    dis[:, 2000:2500], dis[:, 3000:3100] = 2.0, np.nan
    nodata = np.zeros(cls.shape, bool)
    nodata[:, 4000:4050] = True
    f = dict(soil_code=codes[cls], moisture_pct=(20 + 180 * wave).astype("float32"),
             snow_depth_m=(0.5 * wave).astype("float32"), frost_depth_m=(0.4 * (1 - wave)).astype("float32"),
             water=water, obstacle_m_per_m=(0.02 * wave).astype("float32"), disadvantage=dis, nodata=nodata)
    out = []
    for r0 in range(0, cls.shape[0], 13):
        c = cell_conditions(snow_high_density=True, chains=True, ice_blue_cm=60.0, ice_snow_cm=20.0,
                            obstacle_height_m=0.3, **{k: v[r0:r0 + 13] for k, v in f.items()})
        raw = {fl.name: np.asarray(getattr(c, fl.name)) for fl in fields(c)}
        out.append((raw, np.broadcast_shapes(*(a.shape for a in raw.values()))))
    return out, cls.size


def engine(pkg: str):
    mod = {n: importlib.import_module(f"{pkg}.model.{n}") for n in
           ("terrain", "soil", "machine", "parameters", "effects.combination", "effects.block")}
    return {"combination": mod["effects.combination"], "block": mod["effects.block"],
            "params": mod["parameters"].DEFAULTS, "machine": mod["machine"].Machine(),
            "soils": mod["soil"].load_soil_table(), "chunks": chunks(mod["terrain"].CellConditions)[0]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", help="folder with an export of an earlier commit")
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    engines = {"this checkout": engine(package(ROOT, "terrain_mobility"))}
    if args.before:
        engines = {"before": engine(package(Path(args.before), "terrain_mobility_before")), **engines}
        results = [[e["combination"].combine(e["machine"], raw, shape, e["soils"], e["params"])
                    for raw, shape in e["chunks"]] for e in engines.values()]
        for name in FIELDS:
            a, b = (np.concatenate([getattr(r, name) for r in rs]) for rs in results)
            if a.dtype != b.dtype or not np.array_equal(a, b, equal_nan=True):
                sys.exit(f"results differ: {name}")
        print("identical results (every field)")
    cells = sum(int(np.prod(shape)) for _, shape in next(iter(engines.values()))["chunks"])
    acc = {tag: {} for tag in engines}
    for _ in range(args.repeats):
        for tag, e in engines.items():
            a, comb, blk = acc[tag], e["combination"], e["block"]
            for raw, shape in e["chunks"]:
                t0 = time.process_time()
                b = blk.prepare_block(e["machine"], raw, shape, e["soils"], e["params"])
                _ = b.cell_row  # the grounds (cached)
                a["prepare + grounds"] = a.get("prepare + grounds", 0.0) + time.process_time() - t0
                for eff in comb.EFFECTS:
                    t0 = time.process_time()
                    eff.evaluate(b)
                    name = eff.__name__.rsplit(".", 1)[-1]
                    a[name] = a.get(name, 0.0) + time.process_time() - t0
                t0 = time.process_time()
                comb.combine(e["machine"], raw, shape, e["soils"], e["params"])
                a["combine (everything)"] = a.get("combine (everything)", 0.0) + time.process_time() - t0
    scale = CELLS_FACTOR4 / cells / args.repeats
    tags = list(engines)
    print(f"CPU s per {CELLS_FACTOR4 / 1e6:.2f} Mcells (mean of {args.repeats})")
    print("| part | " + " | ".join(tags) + " |")
    print("|---" * (len(tags) + 1) + "|")
    for part in acc[tags[0]]:
        print(f"| {part} | " + " | ".join(f"{acc[t][part] * scale:.3f}" for t in tags) + " |")


if __name__ == "__main__":
    main()
