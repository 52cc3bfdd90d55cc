"""Graphical-modeller models shipped with the plugin (resources/models/*.model3).

The provider lists them in the toolbox next to the algorithms: in
``TerrainMobilityProvider.loadAlgorithms`` add::

    from .algorithms.models import load_models
    for model in load_models():
        self.addAlgorithm(model)

A model's id is its name: ``terrainmobility:Stands to road with season`` (group Workflow).
Headless runs can also use the file path: ``qgis_process run resources/models/stands_to_road.model3 -- …``.
"""

from __future__ import annotations

import os
from typing import List

from qgis.core import QgsProcessingModelAlgorithm

from ..resources_support import resource_path

MODELS_DIR = resource_path("models")


def model_paths() -> List[str]:
    """Paths of the shipped .model3 files, sorted."""
    if not os.path.isdir(MODELS_DIR):
        return []
    return sorted(os.path.join(MODELS_DIR, f) for f in os.listdir(MODELS_DIR) if f.endswith(".model3"))


def load_models() -> List[QgsProcessingModelAlgorithm]:
    """The shipped models as algorithms (files that fail to load are skipped)."""
    models = []
    for path in model_paths():
        model = QgsProcessingModelAlgorithm()
        if model.fromFile(path):
            model.setSourceFilePath(path)
            models.append(model)
    return models
