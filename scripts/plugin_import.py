"""Import this checkout as the plugin package ``terrain_mobility`` (as tests/conftest.py does).

The repository root *is* the plugin folder; a symlink ``build/pkg/terrain_mobility`` → root on
``sys.path`` makes ``import terrain_mobility`` work from the development tree.  Used by the
scripts next to this file (``from plugin_import import ensure_package_path``).
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "build" / "pkg"


def ensure_package_path() -> Path:
    """Create the symlink if needed, put its folder first on ``sys.path`` (once); return the folder."""
    link = PKG / "terrain_mobility"
    PKG.mkdir(parents=True, exist_ok=True)
    if not link.exists():
        try:
            link.symlink_to(ROOT, target_is_directory=True)
        except FileExistsError:
            pass
    if str(PKG) not in sys.path:
        sys.path.insert(0, str(PKG))
    return PKG
