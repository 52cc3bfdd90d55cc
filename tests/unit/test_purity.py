"""model/ must stay pure numpy/scipy: no QGIS, Qt or processing imports."""

import ast
from pathlib import Path

MODEL = Path(__file__).resolve().parents[2] / "model"
FORBIDDEN = ("qgis", "PyQt5", "PyQt6", "qgis.PyQt", "processing", "sip", "osgeo")


def _imports(path):
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield node.module


def test_model_has_no_qgis_or_qt_imports():
    files = sorted(MODEL.rglob("*.py"))
    assert files, "model/ has no modules"
    bad = [
        (f.name, name)
        for f in files
        for name in _imports(f)
        if name.split(".")[0] in {x.split(".")[0] for x in FORBIDDEN}
    ]
    assert not bad, f"model/ must not import QGIS/Qt/GDAL: {bad}"
