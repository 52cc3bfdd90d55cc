"""Attribute field types for QgsField, on every QGIS the plugin supports.

QGIS ≥ 3.38 takes ``QMetaType.Type`` (and PyQt6 / QGIS 4 has no ``QVariant.Type``); 3.22–3.36
take ``QVariant.Type``.  Algorithms use these names instead of either.
"""

from qgis.core import Qgis

if Qgis.QGIS_VERSION_INT >= 33800:
    from qgis.PyQt.QtCore import QMetaType

    STRING = QMetaType.Type.QString
    DOUBLE = QMetaType.Type.Double
    INT = QMetaType.Type.Int
    LONG = QMetaType.Type.LongLong
    BOOL = QMetaType.Type.Bool
else:  # QGIS 3.22 – 3.36
    from qgis.PyQt.QtCore import QVariant

    STRING = QVariant.String
    DOUBLE = QVariant.Double
    INT = QVariant.Int
    LONG = QVariant.LongLong
    BOOL = QVariant.Bool
