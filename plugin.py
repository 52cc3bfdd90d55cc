"""Plugin object: registers the Processing provider (also under headless qgis_process)."""

from qgis.core import QgsApplication

from .i18n_support import install_translator


class TerrainMobilityPlugin:
    def __init__(self, iface=None):
        self.iface = iface
        self.provider = None
        self.translator = None

    def initProcessing(self):  # noqa: N802 (QGIS API name)
        """Called by QGIS and by qgis_process (which calls nothing else)."""
        if self.provider is not None:
            return
        if self.translator is None:
            self.translator = install_translator()
        from .provider import TerrainMobilityProvider

        self.provider = TerrainMobilityProvider()
        QgsApplication.processingRegistry().addProvider(self.provider)

    def initGui(self):  # noqa: N802 (QGIS API name)
        self.initProcessing()

    def unload(self):
        from .algorithms import base

        base.release_post_processors()
        if self.provider is not None:
            QgsApplication.processingRegistry().removeProvider(self.provider)
            self.provider = None
