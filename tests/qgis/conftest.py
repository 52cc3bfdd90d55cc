"""QGIS test fixtures: the provider registered once, processing initialised."""

import pytest


@pytest.fixture(scope="session")
def provider(qgis_app):
    from processing.core.Processing import Processing
    from qgis.core import QgsApplication

    Processing.initialize()
    from terrain_mobility.plugin import TerrainMobilityPlugin

    plugin = TerrainMobilityPlugin(None)
    plugin.initProcessing()
    yield QgsApplication.processingRegistry().providerById("terrainmobility")
    plugin.unload()


@pytest.fixture()
def run_alg(provider):
    """processing.run with the provider registered."""
    import processing

    def _run(alg_id, params, context=None, feedback=None):
        return processing.run(f"terrainmobility:{alg_id}", params, context=context, feedback=feedback)

    return _run
