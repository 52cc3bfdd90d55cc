"""Paths to shipped resources and the one icon loader."""

import os

from qgis.PyQt.QtGui import QIcon

RESOURCES = os.path.join(os.path.dirname(__file__), "resources")


def resource_path(*parts: str) -> str:
    return os.path.join(RESOURCES, *parts)


def icon_path(name: str) -> str:
    """SVG icon ``resources/icons/<name>.svg``, falling back to the provider icon."""
    path = resource_path("icons", f"{name}.svg")
    if not os.path.exists(path):
        path = resource_path("icons", "terrain_mobility.svg")
    return path


def icon(name: str) -> QIcon:
    return QIcon(icon_path(name))
