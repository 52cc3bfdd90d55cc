#!/usr/bin/env python3
"""Open every Terrain Mobility algorithm's Processing dialog as a person sees it and save a picture.

    make screenshots
    # = xvfb-run -a -s "-screen 0 1600x1200x24" .venv/bin/python scripts/screenshots.py

Options: ``--out DIR`` (default docs/img), ``--algs costsurface,optimalroute`` (default all),
``--locale fi`` (Finnish labels; file names get a ``_fi`` suffix), ``--size 1100x900``.

A real ``QgsApplication`` with a GUI runs (under Xvfb, or any X display), Processing is
initialised, the plugin's provider registered, and the sample area (resources/sample_area.py)
loaded into the project so the layer boxes show realistic layers.  Each dialog is
``processing.gui.AlgorithmDialog`` — the one the toolbox opens — grabbed to
``<out>/dialog_<alg id>.png`` (256 colours, kept under 200 kB).  The script
also prints, per dialog, the parameter widgets whose label text is cut off (wider than its
label), so a check in CI can catch clipped labels.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

from plugin_import import ensure_package_path

ROOT = Path(__file__).resolve().parents[1]
MAX_BYTES = 200 * 1024


# What an analyst would have filled in on the sample area (layer names of _load_sample_area).
DEMO_VALUES = {
    "costsurface": {"DEM": "dem", "SOIL": "soil", "WATER": "water", "SNOW_DEPTH_M": 0.3, "FROST_DEPTH_M": 0.2,
                    "PRESET": "komatsu875"},
    "optimalroute": {"DEM": "dem", "RESISTANCE": "resistance", "START_POINTS": "start", "END_POINTS": "end",
                     "PRESET": "komatsu875"},
    "standstoroad": {"STANDS": "stands", "STAND_ID_FIELD": "stand_id", "WEIGHT_FIELD": "volume_m3",
                     "ROADS": "roads", "DEM": "dem", "RESISTANCE": "resistance", "REASON": "reasons",
                     "DISADVANTAGE": None, "VOLUME_RASTER": "volume", "PRESET": "komatsu875"},
    "frostdepth": {"SOIL": "soil", "TEMPERATURES": "temperatures", "DATE": "2023-03-15"},
    "icebearing": {"WATER": "water", "ICE_BLUE_FIELD": "blue_ice_cm", "ICE_SNOW_FIELD": "snow_ice_cm",
                   "PRESET": "komatsu875"},
    "machinereport": {"PRESET": "komatsu875"},
    "sensitivity": {"PRESET": "komatsu875"},
}


def _load_sample_area(project, workdir: str):
    """The sample area's layers, a cost surface computed on it, and start/end points."""
    from qgis.core import QgsFeature, QgsGeometry, QgsPointXY, QgsRasterLayer, QgsVectorLayer

    from terrain_mobility.resources import sample_area

    files = sample_area.generate(workdir, size=(120, 150), cell=10.0)
    gpkg = files.get("gpkg") or os.path.join(workdir, "sample_area.gpkg")
    layers = [
        QgsRasterLayer(os.path.join(workdir, "dem.tif"), "dem"),
        QgsRasterLayer(os.path.join(workdir, "soil.tif"), "soil"),
        QgsRasterLayer(os.path.join(workdir, "volume.tif"), "volume"),
    ]
    for name in ("stands", "roads", "water"):
        layers.append(QgsVectorLayer(f"{gpkg}|layername={name}", name, "ogr"))
    csv = os.path.join(workdir, "temperatures.csv")
    if os.path.exists(csv):
        uri = f"file://{csv}?delimiter=,&detectTypes=yes&geomType=none"
        layers.append(QgsVectorLayer(uri, "temperatures", "delimitedtext"))
    try:
        import processing

        res = processing.run("terrainmobility:costsurface", {
            "DEM": layers[0].source(), "SOIL": layers[1].source(), "SNOW_DEPTH_M": 0.3, "FROST_DEPTH_M": 0.2,
            "OUTPUT_RESISTANCE": os.path.join(workdir, "resistance.tif"),
            "OUTPUT_FRICTION": os.path.join(workdir, "friction.tif"),
            "OUTPUT_REASON": os.path.join(workdir, "reasons.tif"),
        })
        layers.append(QgsRasterLayer(res["OUTPUT_RESISTANCE"], "resistance"))
        layers.append(QgsRasterLayer(res["OUTPUT_REASON"], "reasons"))
    except Exception as exc:  # the dialogs still open without it
        print(f"note: cost surface of the sample area failed: {exc}", file=sys.stderr)
    ext = layers[0].extent()
    for name, fx, fy in (("start", 0.25, 0.3), ("end", 0.8, 0.75)):
        lyr = QgsVectorLayer("Point?crs=EPSG:3067&field=id:integer", name, "memory")
        feat = QgsFeature(lyr.fields())
        feat.setAttributes([1])
        feat.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(ext.xMinimum() + fx * ext.width(),
                                                            ext.yMinimum() + fy * ext.height())))
        lyr.dataProvider().addFeatures([feat])
        layers.append(lyr)
    project.addMapLayers([lyr for lyr in layers if lyr.isValid()])


def _demo_parameters(alg_id: str, project) -> dict:
    out = {}
    for key, value in DEMO_VALUES.get(alg_id, {}).items():
        if isinstance(value, str):
            found = project.mapLayersByName(value)
            value = found[0] if found else value
        out[key] = value
    return out


def _clipped_labels(dialog):
    """Texts of labels in the parameters panel narrower than their text needs."""
    from qgis.PyQt.QtWidgets import QLabel

    out = []
    for label in dialog.findChildren(QLabel):
        if not label.isVisible() or label.wordWrap() or not label.text():
            continue
        needed = label.fontMetrics().horizontalAdvance(label.text().replace("&", ""))
        if "<" not in label.text() and needed > label.width() + 2:
            out.append(label.text())
    return out


def _save(pixmap, path: Path) -> int:
    from qgis.PyQt.QtCore import Qt
    from qgis.PyQt.QtGui import QImage

    # 256 colours are plenty for a dialog and keep the picture at a fifth of the size.
    image = pixmap.toImage().convertToFormat(QImage.Format_Indexed8, Qt.ThresholdDither | Qt.AvoidDither)
    image.save(str(path), "PNG", 9)
    return path.stat().st_size


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "img")
    ap.add_argument("--algs", default="", help="comma-separated algorithm ids (default: all)")
    ap.add_argument("--locale", default="en")
    ap.add_argument("--size", default="1100x900", help="dialog size WxH in pixels")
    ap.add_argument("--wait-ms", type=int, default=600)
    args = ap.parse_args(argv)
    width, height = (int(v) for v in args.size.lower().split("x"))
    if not os.environ.get("DISPLAY") and os.environ.get("QT_QPA_PLATFORM") != "offscreen":
        print("no X display: run under xvfb-run (make screenshots)", file=sys.stderr)
        return 2
    os.environ["TERRAIN_MOBILITY_LOCALE"] = args.locale
    ensure_package_path()

    from qgis.core import QgsApplication, QgsProject
    from qgis.PyQt.QtCore import QCoreApplication, QEventLoop, QTimer

    if not args.locale.startswith("en"):
        QgsApplication.setTranslation(args.locale[:2])  # QGIS's own strings too ([optional], Run …)
    app = QgsApplication([], True)
    app.setPrefixPath("/usr", True)
    app.initQgis()
    plugins_dir = os.path.join(QgsApplication.pkgDataPath(), "python", "plugins")  # processing lives here
    if plugins_dir not in sys.path:
        sys.path.append(plugins_dir)
    from processing.core.Processing import Processing

    Processing.initialize()
    from processing.gui.AlgorithmDialog import AlgorithmDialog

    from terrain_mobility.plugin import TerrainMobilityPlugin

    plugin = TerrainMobilityPlugin(None)
    plugin.initProcessing()
    provider = QgsApplication.processingRegistry().providerById("terrainmobility")
    from terrain_mobility.algorithms import ALGORITHMS

    wanted = [a for a in args.algs.split(",") if a] or [cls.ALG_ID for cls in ALGORITHMS]
    algs = [a for a in provider.algorithms() if a.name() in wanted]  # the shipped models are not ours to shoot
    suffix = "" if args.locale.startswith("en") else f"_{args.locale[:2]}"
    args.out.mkdir(parents=True, exist_ok=True)

    def wait(ms):
        loop = QEventLoop()
        QTimer.singleShot(ms, loop.quit)
        loop.exec_()
        QCoreApplication.processEvents()

    status = 0
    with tempfile.TemporaryDirectory() as tmp:
        _load_sample_area(QgsProject.instance(), tmp)
        for alg in algs:
            dialog = AlgorithmDialog(alg.create(), False, None)
            values = _demo_parameters(alg.name(), QgsProject.instance())
            if values:
                try:
                    dialog.setParameters(values)
                except Exception as exc:  # a renamed parameter must not stop the others
                    print(f"note: {alg.name()}: could not preset {sorted(values)}: {exc}", file=sys.stderr)
            dialog.resize(width, height)
            dialog.show()
            wait(args.wait_ms)
            path = args.out / f"dialog_{alg.name()}{suffix}.png"
            size = _save(dialog.grab(), path)
            clipped = _clipped_labels(dialog)
            print(f"{path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}: {size / 1024:.0f} kB"
                  + (f"; clipped labels: {clipped}" if clipped else ""))
            if size > MAX_BYTES:
                status = 1
            dialog.close()
            dialog.deleteLater()
            wait(50)
    plugin.unload()
    QgsProject.instance().clear()
    app.exitQgis()
    return status


if __name__ == "__main__":
    sys.exit(main())
