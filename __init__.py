"""Terrain Mobility QGIS plugin: trafficability and off-road routing for forest machines."""


def classFactory(iface):  # noqa: N802 (QGIS API name)
    """QGIS entry point: return the plugin object."""
    from .plugin import TerrainMobilityPlugin

    return TerrainMobilityPlugin(iface)
