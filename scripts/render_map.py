"""Render the demo map with the QGIS renderer: hillshade, cost surface, no-go cells, water, roads,
stands, routes, landings, legend, scale bar and north arrow (a QgsLayout exported to PNG).

Usable as a module (``render_map(...)`` inside a running QgsApplication) or from the command line::

    python scripts/render_map.py OUT.png --dem dem.tif --resistance res.tif --reason reason.tif \
        --gpkg sample_area.gpkg --routes routes.gpkg --stands stands.gpkg --landings landings.gpkg \
        [--title "…"]

Run it under Debian's python with QGIS (``.venv/bin/python``, no PYTHON* variables,
``QT_QPA_PLATFORM=offscreen``).
"""

from __future__ import annotations

import argparse
import os
import sys
from typing import Optional

from plugin_import import ensure_package_path


def _vector(path: str, layer: Optional[str], name: str):
    from qgis.core import QgsVectorLayer

    src = f"{path}|layername={layer}" if layer else path
    lyr = QgsVectorLayer(src, name, "ogr")
    if not lyr.isValid():
        raise RuntimeError(f"cannot open vector layer {src}")
    return lyr


def _raster(path: str, name: str):
    from qgis.core import QgsRasterLayer

    lyr = QgsRasterLayer(path, name, "gdal")
    if not lyr.isValid():
        raise RuntimeError(f"cannot open raster {path}")
    return lyr


def _band_range(layer):
    from qgis.core import QgsRasterBandStats

    st = layer.dataProvider().bandStatistics(1, QgsRasterBandStats.Min | QgsRasterBandStats.Max)
    return st.minimumValue, st.maximumValue


def _reason_codes(path: str):
    import numpy as np
    from osgeo import gdal

    ds = gdal.Open(path)
    arr = ds.GetRasterBand(1).ReadAsArray()
    return sorted(int(v) for v in np.unique(arr) if int(v) != 0)


def build_layers(dem, resistance, reason, gpkg, routes, stands, landings):
    """The styled layers, bottom first."""
    from qgis.core import (
        QgsFillSymbol,
        QgsHillshadeRenderer,
        QgsLineSymbol,
        QgsRuleBasedRenderer,
        QgsSingleSymbolRenderer,
    )

    from terrain_mobility.algorithms import standstoroad, styling

    layers = []
    hs = _raster(dem, "Hillshade")
    r = QgsHillshadeRenderer(hs.dataProvider(), 1, 315.0, 45.0)
    r.setZFactor(2.0)
    hs.setRenderer(r)
    layers.append(hs)
    if resistance:
        res = _raster(resistance, "Resistance F_b [kN]")
        lo, hi = _band_range(res)
        styling.pseudocolor_style((lo, hi))(res)
        res.setOpacity(0.55)
        layers.append(res)
    if reason:
        rs = _raster(reason, "No-go cells")
        styling.reason_style(_reason_codes(reason))(rs)
        rs.setOpacity(0.8)
        layers.append(rs)
    water = _vector(gpkg, "water", "Lake")
    water.setRenderer(QgsSingleSymbolRenderer(QgsFillSymbol.createSimple(
        {"color": "158,202,225,200", "outline_color": "#3182bd", "outline_width": "0.4"})))
    layers.append(water)
    if stands:
        st = _vector(stands, None, "Stands")
        root = QgsRuleBasedRenderer.Rule(None)
        root.appendChild(QgsRuleBasedRenderer.Rule(QgsFillSymbol.createSimple(
            {"color": "255,255,255,30", "outline_color": "#1b3d1b", "outline_width": "0.35"}),
            filterExp="\"reachable\" = 'yes'", label="stand with a route"))
        root.appendChild(QgsRuleBasedRenderer.Rule(QgsFillSymbol.createSimple(
            {"color": "#d7301f", "style": "b_diagonal", "outline_color": "#b30000", "outline_width": "0.5"}),
            filterExp="\"reachable\" = 'no'", label="stand with no route to a road"))
        st.setRenderer(QgsRuleBasedRenderer(root))
        layers.append(st)
    roads = _vector(gpkg, "roads", "Roads")
    root = QgsRuleBasedRenderer.Rule(None)
    for expr, colour, width, label in (
        ('"road_class" <= 4', "#444444", "1.2", "regional road"),
        ('"road_class" = 6', "#8c6d31", "0.8", "forest road"),
        ('"road_class" >= 7', "#8c6d31", "0.5", "winter / tractor road"),
    ):
        sym = QgsLineSymbol.createSimple({"line_color": colour, "line_width": width,
                                          "line_style": "dash" if "7" in expr else "solid"})
        root.appendChild(QgsRuleBasedRenderer.Rule(sym, filterExp=expr, label=label))
    roads.setRenderer(QgsRuleBasedRenderer(root))
    layers.append(roads)
    if routes:
        rt = _vector(routes, None, "Forwarding routes")
        standstoroad.routes_style(rt)
        layers.append(rt)
    if landings:
        ld = _vector(landings, None, "Landings")
        standstoroad.landings_style(ld)
        layers.append(ld)
    return layers


def render_map(out_png: str, dem: str, gpkg: str, resistance: Optional[str] = None, reason: Optional[str] = None,
               routes: Optional[str] = None, stands: Optional[str] = None, landings: Optional[str] = None,
               title: str = "Terrain Mobility — stands to road", subtitle: str = "", dpi: int = 96) -> str:
    """Render the map to ``out_png`` with a QgsLayout (map, legend, scale bar, north arrow, title)."""
    from qgis.core import (
        QgsLayout,
        QgsLayoutExporter,
        QgsLayoutItemLabel,
        QgsLayoutItemLegend,
        QgsLayoutItemMap,
        QgsLayoutItemScaleBar,
        QgsLayoutPoint,
        QgsLayoutSize,
        QgsLegendStyle,
        QgsMapLayerLegendUtils,
        QgsProject,
        QgsRectangle,
        QgsUnitTypes,
    )
    from qgis.PyQt.QtGui import QColor, QFont

    project = QgsProject()
    layers = build_layers(dem, resistance, reason, gpkg, routes, stands, landings)
    for lyr in layers:
        project.addMapLayer(lyr, True)
    project.setCrs(layers[0].crs())
    extent = QgsRectangle(layers[0].extent())

    layout = QgsLayout(project)
    layout.initializeDefaults()
    page = layout.pageCollection().page(0)
    page_w, page_h = 300.0, 190.0
    page.setPageSize(QgsLayoutSize(page_w, page_h, QgsUnitTypes.LayoutMillimeters))

    margin = 6.0
    map_h = page_h - 2 * margin - 12.0
    map_w = map_h * extent.width() / extent.height()
    mp = QgsLayoutItemMap(layout)
    mp.attemptMove(QgsLayoutPoint(margin, margin + 12.0, QgsUnitTypes.LayoutMillimeters))
    mp.attemptResize(QgsLayoutSize(map_w, map_h, QgsUnitTypes.LayoutMillimeters))
    mp.setLayers(list(reversed(layers)))
    mp.setCrs(layers[0].crs())
    mp.setExtent(extent)
    mp.setFrameEnabled(True)
    layout.addLayoutItem(mp)

    lab = QgsLayoutItemLabel(layout)
    lab.setText(title + (f"\n{subtitle}" if subtitle else ""))
    lab.setFont(QFont("DejaVu Sans", 12))
    lab.attemptMove(QgsLayoutPoint(margin, 2.0, QgsUnitTypes.LayoutMillimeters))
    lab.attemptResize(QgsLayoutSize(page_w - 2 * margin, 14.0, QgsUnitTypes.LayoutMillimeters))
    layout.addLayoutItem(lab)

    legend = QgsLayoutItemLegend(layout)
    legend.setLinkedMap(mp)
    legend.setTitle("Legend")
    legend.setAutoUpdateModel(False)
    model_root = legend.model().rootGroup()
    for node in list(model_root.children()):
        if node.name() == "Hillshade":
            model_root.removeChildNode(node)
    for node in model_root.findLayers():  # drop the "Band 1: …" caption of raster legends
        nodes = legend.model().layerLegendNodes(node)
        if nodes and str(nodes[0].data(0)).startswith("Band "):
            QgsMapLayerLegendUtils.setLegendNodeOrder(node, list(range(1, len(nodes))))
            legend.model().refreshLayerLegend(node)
    for style in (QgsLegendStyle.Title, QgsLegendStyle.Group, QgsLegendStyle.Subgroup, QgsLegendStyle.SymbolLabel):
        legend.setStyleFont(style, QFont("DejaVu Sans", 8 if style == QgsLegendStyle.SymbolLabel else 9))
    legend.setSymbolHeight(3.5)
    legend.setSymbolWidth(6.0)
    legend.attemptMove(QgsLayoutPoint(margin + map_w + 4.0, margin + 12.0, QgsUnitTypes.LayoutMillimeters))
    legend.setResizeToContents(True)
    layout.addLayoutItem(legend)

    sb = QgsLayoutItemScaleBar(layout)
    sb.setLinkedMap(mp)
    sb.setStyle("Single Box")
    sb.setUnits(QgsUnitTypes.DistanceMeters)
    sb.setNumberOfSegments(2)
    sb.setNumberOfSegmentsLeft(0)
    sb.setUnitsPerSegment(500.0)
    sb.setUnitLabel("m")
    fmt = sb.textFormat()
    fmt.setFont(QFont("DejaVu Sans", 7))
    fmt.setSize(7)
    sb.setTextFormat(fmt)
    sb.setBackgroundEnabled(True)
    sb.setBackgroundColor(QColor(255, 255, 255, 200))
    sb.attemptMove(QgsLayoutPoint(margin + 3.0, margin + 12.0 + map_h - 12.0, QgsUnitTypes.LayoutMillimeters))
    layout.addLayoutItem(sb)

    north = QgsLayoutItemLabel(layout)
    north.setText("▲\nN")
    north.setFont(QFont("DejaVu Sans", 11))
    north.setHAlign(0x0004)  # Qt.AlignHCenter
    north.setBackgroundEnabled(True)
    north.setBackgroundColor(QColor(255, 255, 255, 200))
    north.attemptMove(QgsLayoutPoint(margin + map_w - 10.0, margin + 14.0, QgsUnitTypes.LayoutMillimeters))
    north.attemptResize(QgsLayoutSize(8.0, 11.0, QgsUnitTypes.LayoutMillimeters))
    layout.addLayoutItem(north)

    exporter = QgsLayoutExporter(layout)
    settings = QgsLayoutExporter.ImageExportSettings()
    settings.dpi = dpi
    os.makedirs(os.path.dirname(os.path.abspath(out_png)) or ".", exist_ok=True)
    result = exporter.exportToImage(out_png, settings)
    if result != QgsLayoutExporter.Success:
        raise RuntimeError(f"map export failed ({result}): {exporter.errorMessage()}")
    _shrink_png(out_png)
    return out_png


def _shrink_png(path: str, colours: int = 255, max_bytes: int = 480_000) -> None:
    """Quantise a PNG larger than ``max_bytes`` to a palette (keeps the picture < 500 kB); needs Pillow."""
    if os.path.getsize(path) <= max_bytes:
        return
    try:
        from PIL import Image
    except ImportError:
        return
    img = Image.open(path).convert("RGB")
    img.quantize(colors=colours, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(
        path, optimize=True)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out_png")
    ap.add_argument("--dem", required=True)
    ap.add_argument("--gpkg", required=True, help="sample area GeoPackage (water and roads layers)")
    ap.add_argument("--resistance")
    ap.add_argument("--reason")
    ap.add_argument("--routes")
    ap.add_argument("--stands")
    ap.add_argument("--landings")
    ap.add_argument("--title", default="Terrain Mobility — stands to road")
    ap.add_argument("--subtitle", default="")
    ap.add_argument("--dpi", type=int, default=96)
    a = ap.parse_args(argv)
    ensure_package_path()
    from qgis.core import QgsApplication

    app = QgsApplication([], False)
    app.initQgis()
    try:
        render_map(a.out_png, a.dem, a.gpkg, a.resistance, a.reason, a.routes, a.stands, a.landings,
                   a.title, a.subtitle, a.dpi)
    finally:
        app.exitQgis()
    print(a.out_png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
