"""Small GeoTIFFs for tests, written with GDAL (shared by the unit and QGIS tests)."""

import numpy as np
from osgeo import gdal, osr

gdal.UseExceptions()

_GDAL_TYPES = {
    np.dtype("float32"): gdal.GDT_Float32,
    np.dtype("float64"): gdal.GDT_Float64,
    np.dtype("int32"): gdal.GDT_Int32,
    np.dtype("int16"): gdal.GDT_Int16,
    np.dtype("uint16"): gdal.GDT_UInt16,
    np.dtype("uint8"): gdal.GDT_Byte,
}


def make_raster(path, arr, x0, y0, cell=10.0, epsg=3067, nodata=None, cell_y=None):
    """One-band GeoTIFF of ``arr`` with upper-left corner (x0, y0) and square (or cell × cell_y) cells."""
    arr = np.asarray(arr)
    ds = gdal.GetDriverByName("GTiff").Create(str(path), arr.shape[1], arr.shape[0], 1, _GDAL_TYPES[arr.dtype])
    ds.SetGeoTransform((x0, cell, 0.0, y0, 0.0, -(cell_y or cell)))
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(epsg)
    ds.SetProjection(srs.ExportToWkt())
    if nodata is not None:
        ds.GetRasterBand(1).SetNoDataValue(nodata)
    ds.GetRasterBand(1).WriteArray(arr)
    ds = None
    return str(path)


def transform_xy(x, y, src_epsg=3067, dst_epsg=4326):
    """(x, y) from one EPSG CRS to another, in x/y (longitude/latitude) order."""
    s, t = osr.SpatialReference(), osr.SpatialReference()
    s.ImportFromEPSG(src_epsg)
    t.ImportFromEPSG(dst_epsg)
    for srs in (s, t):
        srs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    return osr.CoordinateTransformation(s, t).TransformPoint(x, y)[:2]
