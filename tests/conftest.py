"""Make the repository importable as the plugin package ``terrain_mobility``.

The repository root *is* the plugin folder.  Tests import it as QGIS would, by a
symlink ``build/pkg/terrain_mobility`` → repository root on ``sys.path``.
"""

import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PKG_DIR = ROOT / "build" / "pkg"
LINK = PKG_DIR / "terrain_mobility"

PKG_DIR.mkdir(parents=True, exist_ok=True)
if not LINK.exists():
    try:
        LINK.symlink_to(ROOT, target_is_directory=True)
    except FileExistsError:
        pass
if str(PKG_DIR) not in sys.path:
    sys.path.insert(0, str(PKG_DIR))
os.environ.setdefault("QGIS_PLUGINPATH", str(PKG_DIR))
