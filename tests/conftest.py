"""Make the repository importable as the plugin package ``terrain_mobility``.

The repository root *is* the plugin folder.  Tests import it as QGIS would, by a
symlink ``build/pkg/terrain_mobility`` → repository root on ``sys.path``
(the same helper the scripts use: ``scripts/plugin_import.py``).
"""

import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
from plugin_import import ensure_package_path  # noqa: E402

os.environ.setdefault("QGIS_PLUGINPATH", str(ensure_package_path()))
