"""Declared expected outputs per algorithm (``tests/qgis/cases/*.json``), in the style of QGIS core's
processing tests (``python/plugins/processing/tests/testdata/*.yaml``).

Each case names the algorithm, its parameters and the figures its outputs must have.  Parameter values
``"@name"`` are inputs made by the :func:`inputs` fixture (the sample area, a cost surface of it, start
and end points); ``"out:file.ext"`` is an output file in the case's own folder.  The figures survive any
refactoring of the inside: rasters by band (valid cells, sum, min, max; integer rasters also by an MD5
of the cells), vectors by feature count, per-field sums / value digests and total length or area, CSV
files by MD5 (JSON files by one member), numbers by value — floats within 1e-7 relative (``REL``).

``TM_CASES_WRITE=1`` (re)writes the ``expected`` blocks from the current code: do it only when a change
of the outputs is intended, and say why in the commit.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from pathlib import Path

import numpy as np
import pytest
from osgeo import gdal, ogr, osr

gdal.UseExceptions()

CASES_DIR = Path(__file__).resolve().parent / "cases"
REL = 1e-7
"""Relative tolerance of floats: the same code on QGIS 3.40 / numpy 2.2 / scipy 1.15 differs from
QGIS 3.22 / numpy 1.24 / scipy 1.10 in the last digits (a route's weighted mean forwarding
distance by 1.6e-9); 1e-7 still catches any change of a result."""
WRITE = os.environ.get("TM_CASES_WRITE") == "1"


def _all_cases():
    out = []
    for path in sorted(CASES_DIR.glob("*.json")):
        for case in json.loads(path.read_text(encoding="utf-8"))["cases"]:
            out.append(pytest.param(path, case["name"], id=f"{path.stem}:{case['name']}"))
    return out


def _points(path, cells, gt, epsg=3067):
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(epsg)
    ds = ogr.GetDriverByName("GPKG").CreateDataSource(str(path))
    lyr = ds.CreateLayer("points", srs, ogr.wkbPoint)
    lyr.CreateField(ogr.FieldDefn("name", ogr.OFTString))
    for k, (r, c) in enumerate(cells):
        f = ogr.Feature(lyr.GetLayerDefn())
        g = ogr.Geometry(ogr.wkbPoint)
        g.AddPoint_2D(gt[0] + (c + 0.5) * gt[1], gt[3] + (r + 0.5) * gt[5])
        f.SetGeometry(g)
        f.SetField("name", f"p{k}")
        lyr.CreateFeature(f)
    ds = None
    return str(path)


@pytest.fixture(scope="module")
def inputs(tmp_path_factory, provider):
    """The sample area (60 × 80 cells), its cost surface for the jd1110d, start and end points.

    The area with all till sandy (``fine_till=False``): the declared figures were written on it, and a
    change of the demo landscape is not a change of the algorithms they check."""
    import processing

    from terrain_mobility.resources import sample_area

    d = tmp_path_factory.mktemp("cases_inputs")
    paths = dict(sample_area.generate(str(d / "area"), size=(60, 80), fine_till=False))
    out = {k: str(d / f"{k}.tif") for k in ("res", "fr", "reason", "dis")}
    processing.run("terrainmobility:costsurface", {
        "DEM": paths["dem"], "SOIL": paths["soil"], "WATER": paths["water"], "PRESET": "jd1110d",
        "OUTPUT_RESISTANCE": out["res"], "OUTPUT_FRICTION": out["fr"], "OUTPUT_REASON": out["reason"],
        "OUTPUT_DISADVANTAGE": out["dis"]})
    paths.update(out)
    gt = gdal.Open(paths["dem"]).GetGeoTransform()
    paths["starts"] = _points(d / "starts.gpkg", [(5, 5), (50, 10), (30, 40)], gt)
    paths["ends"] = _points(d / "ends.gpkg", [(55, 75), (10, 70)], gt)
    return paths


def _resolve(value, inputs, out_dir):
    if isinstance(value, str) and value.startswith("@"):
        return inputs[value[1:]]
    if isinstance(value, str) and value.startswith("out:"):
        return str(out_dir / value[4:])
    if isinstance(value, list):
        return [_resolve(v, inputs, out_dir) for v in value]
    return value


# ------------------------------------------------------------------------------ figures


def raster_figures(path):
    ds = gdal.Open(str(path))
    bands = []
    for i in range(1, ds.RasterCount + 1):
        band = ds.GetRasterBand(i)
        a = band.ReadAsArray()
        nd = band.GetNoDataValue()
        valid = np.ones(a.shape, bool) if nd is None else a != nd
        if a.dtype.kind == "f":
            valid &= np.isfinite(a)
        v = a[valid].astype(float)
        fig = {"valid": int(valid.sum()), "sum": float(v.sum()) if v.size else 0.0,
               "min": float(v.min()) if v.size else None, "max": float(v.max()) if v.size else None}
        if a.dtype.kind in "iu":
            fig["md5"] = hashlib.md5(np.ascontiguousarray(a).tobytes()).hexdigest()
        bands.append(fig)
    return {"type": "raster", "size": [ds.RasterXSize, ds.RasterYSize], "bands": bands}


def _digest(values):
    return hashlib.md5("\n".join(sorted(values)).encode("utf-8")).hexdigest()


def vector_figures(path):
    ds = ogr.Open(str(path))
    lyr = ds.GetLayer(0)
    defn = lyr.GetLayerDefn()
    names = [defn.GetFieldDefn(i).GetName() for i in range(defn.GetFieldCount())]
    kinds = {defn.GetFieldDefn(i).GetName(): defn.GetFieldDefn(i).GetType() for i in range(defn.GetFieldCount())}
    sums = {n: 0.0 for n in names}
    counts = {n: 0 for n in names}
    texts = {n: [] for n in names}
    length = area = 0.0
    n = 0
    for f in lyr:
        n += 1
        g = f.GetGeometryRef()
        if g is not None:  # length of lines, area of surfaces (GDAL ≥ 3.10 gives polygons a Length)
            if g.GetDimension() == 1:
                length += g.Length()
            area += g.GetArea()
        for name in names:
            if not f.IsFieldSet(name) or f.IsFieldNull(name):
                continue
            counts[name] += 1
            if kinds[name] in (ogr.OFTInteger, ogr.OFTInteger64, ogr.OFTReal):
                sums[name] += float(f.GetField(name))
            else:
                texts[name].append(str(f.GetField(name)))
    fields = {}
    for name in names:
        if name.lower() == "fid":
            continue
        if kinds[name] in (ogr.OFTInteger, ogr.OFTInteger64, ogr.OFTReal):
            fields[name] = {"count": counts[name], "sum": sums[name]}
        else:
            fields[name] = {"count": counts[name], "md5": _digest(texts[name])}
    return {"type": "vector", "features": n, "length": length, "area": area, "fields": fields}


def file_figures(path):
    return {"type": "file", "md5": hashlib.md5(Path(path).read_bytes()).hexdigest()}


def figures(kind, value):
    if kind == "number":
        return {"type": "number", "value": float(value)}
    if kind == "raster":
        return raster_figures(value)
    if kind == "vector":
        return vector_figures(value.split("|")[0])
    if kind == "file":
        return file_figures(value)
    if kind.startswith("json:"):  # one member of a JSON file (the rest may hold paths)
        return {"type": "json", "value": json.loads(Path(value).read_text(encoding="utf-8"))[kind[5:]]}
    if kind == "exists":
        return {"type": "exists"}
    raise ValueError(kind)


def assert_same(actual, expected, where):
    if isinstance(expected, dict):
        assert isinstance(actual, dict) and set(actual) == set(expected), f"{where}: keys {actual} vs {expected}"
        for k in expected:
            assert_same(actual[k], expected[k], f"{where}.{k}")
    elif isinstance(expected, list):
        assert isinstance(actual, list) and len(actual) == len(expected), where
        for i, (a, e) in enumerate(zip(actual, expected)):
            assert_same(a, e, f"{where}[{i}]")
    elif isinstance(expected, float) and not isinstance(expected, bool):
        assert isinstance(actual, (int, float)), where
        if math.isnan(expected):
            assert math.isnan(actual), f"{where}: {actual!r} != nan"
            return
        assert math.isclose(actual, expected, rel_tol=REL, abs_tol=1e-12), f"{where}: {actual!r} != {expected!r}"
    else:
        assert actual == expected, f"{where}: {actual!r} != {expected!r}"


# ------------------------------------------------------------------------------ the runner


@pytest.mark.parametrize("case_file, case_name", _all_cases())
def test_case(case_file, case_name, inputs, run_alg, tmp_path):
    doc = json.loads(case_file.read_text(encoding="utf-8"))
    case = next(c for c in doc["cases"] if c["name"] == case_name)
    params = {k: _resolve(v, inputs, tmp_path) for k, v in case["params"].items()}
    result = run_alg(case["algorithm"], params)
    actual = {name: figures(kind, result[name]) for name, kind in case["outputs"].items()}
    if WRITE:
        case["expected"] = actual
        case_file.write_text(json.dumps(doc, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
        return
    assert "expected" in case, f"{case_name}: no expected figures; run with TM_CASES_WRITE=1"
    assert_same(actual, case["expected"], case_name)
