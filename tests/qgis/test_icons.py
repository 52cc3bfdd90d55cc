"""Icons: the provider and every algorithm show a real, algorithm-specific SVG icon."""

import os

import pytest
from qgis.core import QgsApplication
from qgis.PyQt.QtGui import QColor
from qgis.PyQt.QtSvg import QSvgRenderer


def _drawn_pixels(icon, size=32):
    """Number of non-transparent pixels of the icon rendered at ``size`` px (0 for a null icon)."""
    if icon.isNull():
        return 0
    image = icon.pixmap(size, size).toImage()
    return sum(
        1 for y in range(0, image.height(), 2) for x in range(0, image.width(), 2)
        if QColor(image.pixel(x, y)).alpha() > 0
    )


def _algorithms(provider):
    """The provider's own algorithms (shipped graphical models carry QGIS's model icon)."""
    from terrain_mobility.algorithms import ALGORITHMS

    ids = {cls.ALG_ID for cls in ALGORITHMS}
    algs = QgsApplication.processingRegistry().providerById("terrainmobility").algorithms()
    return [a for a in algs if a.name() in ids]


def test_provider_icon_is_not_null(provider):
    assert not provider.icon().isNull()
    assert _drawn_pixels(provider.icon()) > 100  # 16×16 samples: a filled 32 px badge


def test_every_algorithm_has_its_own_valid_svg(provider):
    from terrain_mobility.algorithms import ALGORITHMS
    from terrain_mobility.resources_support import resource_path

    algs = _algorithms(provider)
    assert len(algs) == len(ALGORITHMS) >= 1
    fallback = resource_path("icons", "terrain_mobility.svg")
    for alg in provider.algorithms():  # models included: none shows a blank icon
        assert not alg.icon().isNull(), alg.id()
    for alg in algs:
        path = alg.svgIconPath()
        # The fallback (provider icon) would hide a missing file: each algorithm has its own.
        assert os.path.basename(path) == f"{alg.name()}.svg", alg.id()
        assert os.path.abspath(path) != os.path.abspath(fallback)
        renderer = QSvgRenderer(path)
        assert renderer.isValid(), path
        assert renderer.defaultSize().width() == 32 and renderer.defaultSize().height() == 32, path
        assert not alg.icon().isNull(), alg.id()
        assert _drawn_pixels(alg.icon()) > 100, alg.id()


@pytest.mark.parametrize("name", ["terrain_mobility", "machinereport", "costsurface", "optimalroute",
                                  "frostdepth", "icebearing", "sensitivity", "standstoroad"])
def test_shipped_icon_files(name, qgis_app):
    from terrain_mobility.resources_support import icon, icon_path, resource_path

    assert icon_path(name) == resource_path("icons", f"{name}.svg")
    assert QSvgRenderer(icon_path(name)).isValid()
    assert _drawn_pixels(icon(name)) > 100


def test_missing_icon_falls_back_to_provider_icon(qgis_app):
    from terrain_mobility.resources_support import icon_path, resource_path

    assert icon_path("no_such_algorithm") == resource_path("icons", "terrain_mobility.svg")
