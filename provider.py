"""The Processing provider ``terrainmobility``."""

from qgis.core import QgsProcessingProvider

from .i18n_support import tr
from .resources_support import icon


class TerrainMobilityProvider(QgsProcessingProvider):
    def id(self):
        return "terrainmobility"

    def name(self):
        return tr("Terrain mobility")

    def longName(self):  # noqa: N802
        return tr("Terrain mobility: trafficability and off-road routing for forest machines")

    def icon(self):
        return icon("terrain_mobility")

    def supportedOutputRasterLayerExtensions(self):  # noqa: N802
        from .algorithms.base import RASTER_EXTENSIONS

        return list(RASTER_EXTENSIONS)  # every raster output is a GeoTIFF

    def loadAlgorithms(self):  # noqa: N802
        from .model import timing

        with timing.phase("plugin load (imports, algorithms, models)"):
            from .algorithms import ALGORITHMS
            from .algorithms.models import load_models

            for cls in ALGORITHMS:
                self.addAlgorithm(cls())
            for model in load_models():  # shipped graphical-modeller chains (resources/models)
                self.addAlgorithm(model)
