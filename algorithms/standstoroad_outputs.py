"""Stands to road: the output writers (routes, stands, landings) and their styles (a mixin of
:class:`.standstoroad.StandsToRoadAlgorithm`)."""

from __future__ import annotations

from typing import Optional

import numpy as np
from qgis.core import (
    QgsFeature,
    QgsFeatureSink,
    QgsField,
    QgsFields,
    QgsGeometry,
    QgsPointXY,
    QgsProcessingUtils,
    QgsWkbTypes,
)

from ..i18n_support import tr
from . import field_types as ft
from .route_common import (
    MAX_P_NOGO_FIELD,
    ROUTE_STAT_FIELDS,
    add_route_stat_fields,
    cell_centre,
    route_line,
    routes_style,
)
from .standstoroad_params import (
    HALO_EXCEEDED_FIELD,
    OUTPUT_LANDINGS,
    OUTPUT_ROUTES,
    OUTPUT_STANDS,
    STAND_ID_FIELD,
    STAND_RESULT_FIELDS,
    STANDS,
)


class StandsOutputs:
    """The routes, stands and landings written to their sinks."""

    # ------------------------------------------------------------------------ outputs
    def _id_field(self, parameters, context, name: str) -> QgsField:
        source = self.parameterAsSource(parameters, STANDS, context)
        if self.is_set(parameters, STAND_ID_FIELD):
            f = source.fields().field(self.parameterAsString(parameters, STAND_ID_FIELD, context))
            fld = QgsField(f)
            fld.setName(name)
            return fld
        return QgsField(name, ft.LONG)

    def _write_outputs(self, run, stands, centres, results, landings, road_rows, road_fields, road_idx, gt, crs,
                       halo=False):
        """Routes (one line per leg), stands (their attributes and the forwarding figures, with ``halo`` the
        halo_exceeded flag of a tiled run) and landings."""
        rf, (sink_r, id_r) = self._route_sink(run, crs)
        sf, (sink_s, id_s) = self._stand_sink(run, crs, halo)
        lf, keep, (sink_l, id_l) = self._landing_sink(run, road_fields, crs)
        for i, (st, r) in enumerate(zip(stands, results)):
            f = QgsFeature(sf)
            if st["geom"] is not None:
                g = QgsGeometry(st["geom"])
                g.convertToMultiType()
                f.setGeometry(g)
            f.setAttributes(stand_values(st, r, centres[i]) + ([r.get(HALO_EXCEEDED_FIELD, 0)] if halo else []))
            sink_s.addFeature(f, QgsFeatureSink.FastInsert)
            write_legs(sink_r, rf, st, r, gt)
        write_landings(sink_l, lf, keep, landings, road_rows, road_idx, gt)
        out = {OUTPUT_ROUTES: id_r, OUTPUT_STANDS: id_s, OUTPUT_LANDINGS: id_l}
        self._style_outputs(run.context, out)
        return out

    def _route_sink(self, run, crs):
        """The fields of OUTPUT_ROUTES and its (sink, id)."""
        parameters, context = run.parameters, run.context
        rf = QgsFields()
        rf.append(self._id_field(parameters, context, "start_id"))
        rf.append(QgsField("end_id", ft.INT))
        add_route_stat_fields(rf)
        rf.append(self._id_field(parameters, context, "stand_id"))
        rf.append(QgsField("landing_id", ft.INT))
        rf.append(QgsField(MAX_P_NOGO_FIELD, ft.DOUBLE))
        rf.append(QgsField("leg", ft.STRING))
        return rf, run.sink(OUTPUT_ROUTES, rf, QgsWkbTypes.LineString, crs)

    def _stand_sink(self, run, crs, halo=False):
        """The fields of OUTPUT_STANDS (the stand's own, STAND_RESULT_FIELDS and, with ``halo``,
        halo_exceeded) and its (sink, id)."""
        src_fields = self.parameterAsSource(run.parameters, STANDS, run.context).fields()
        extra = QgsFields()
        for name, typ in STAND_RESULT_FIELDS + (((HALO_EXCEEDED_FIELD, ft.INT),) if halo else ()):
            extra.append(QgsField(name, typ))
        sf = QgsProcessingUtils.combineFields(src_fields, extra)
        return sf, run.sink(OUTPUT_STANDS, sf, QgsWkbTypes.MultiPolygon, crs)

    @staticmethod
    def _landing_sink(run, road_fields, crs):
        """The fields of OUTPUT_LANDINGS (its own and the road's but fid), the road fields kept, (sink, id)."""
        lf0 = QgsFields()
        for name, typ in (("landing_id", ft.INT), ("n_stands", ft.INT), ("stand_ids", ft.STRING),
                          ("weight_sum", ft.DOUBLE), ("road_fid", ft.INT)):
            lf0.append(QgsField(name, typ))
        keep = [k for k in range(road_fields.count()) if road_fields.at(k).name().lower() != "fid"]
        kept = QgsFields()
        for k in keep:
            kept.append(road_fields.at(k))
        lf = QgsProcessingUtils.combineFields(lf0, kept)
        return lf, keep, run.sink(OUTPUT_LANDINGS, lf, QgsWkbTypes.Point, crs)

    def _style_outputs(self, context, out):
        """Style the sinks Processing loads into the project (dialog runs); harmless in qgis_process."""
        for name, style in ((OUTPUT_STANDS, stands_style), (OUTPUT_ROUTES, routes_style),
                            (OUTPUT_LANDINGS, landings_style)):
            self.style_sink_on_completion(context, out.get(name), style)


# ------------------------------------------------------------------------------ features


def stand_values(st, r, centre) -> list:
    """The attributes of a stand in OUTPUT_STANDS: its own, then STAND_RESULT_FIELDS."""
    reachable = "path" in r
    empty: Optional[dict] = r.get("empty")
    vals = list(st["attrs"]) + [
        r.get("length_m") if reachable else None,
        r.get("surface_length_m") if reachable else None,
        r.get("cost") if reachable else None,
        r.get("energy_kj") if reachable else None,
        r.get("time_s") if reachable else None,
        empty["time_s"] if empty else None,
        r.get("time_s") if reachable else None,
        empty["time_s"] + r["time_s"] if empty and reachable else None,
        empty["energy_kj"] if empty else None,
        r.get("energy_kj") if reachable else None,
        r.get("max_lateral_deg") if reachable else None,
        "yes" if reachable else "no",
        r.get("reason", ""),
        r.get("landing") if reachable else None,
        centre[0] if np.isfinite(centre[0]) else None,
        centre[1] if np.isfinite(centre[1]) else None,
    ]
    return [None if v is None else v for v in vals]


def write_legs(sink_r, rf, st, r, gt) -> None:
    """A stand's route lines: its empty leg (if any), then its loaded leg (if reachable)."""
    reachable = "path" in r
    empty: Optional[dict] = r.get("empty")
    legs = ([("empty", empty, r["empty_path"])] if empty else []) + (
        [("loaded", r, r["path"])] if reachable else [])
    for leg, stats, path in legs:  # start_id / end_id: the stand and its landing, for either leg
        line = QgsFeature(rf)
        line.setGeometry(route_line(path, gt))
        landing = r.get("landing") if reachable else None
        line.setAttributes([st["id"], landing] + [float(stats[k]) for k in ROUTE_STAT_FIELDS]
                           + [st["id"], landing, stats.get(MAX_P_NOGO_FIELD), leg])
        sink_r.addFeature(line, QgsFeatureSink.FastInsert)


def write_landings(sink_l, lf, keep, landings, road_rows, road_idx, gt) -> None:
    """One point per landing (road cell centre) with its stands, their weight and the road's attributes."""
    n_road_attrs = len(keep)
    for cell, lnd in sorted(landings.items(), key=lambda kv: kv[1].id):
        k = int(road_idx[cell]) - 1
        f = QgsFeature(lf)
        f.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(*cell_centre(cell[0], cell[1], gt))))
        attrs = ([road_rows[k][1][j] for j in keep] if 0 <= k < len(road_rows) else [None] * n_road_attrs)
        f.setAttributes([lnd.id, len(lnd.stands), ",".join(str(s) for s in lnd.stands),
                         lnd.weight if lnd.has_weight else None,
                         road_rows[k][0] if 0 <= k < len(road_rows) else None] + attrs)
        sink_l.addFeature(f, QgsFeatureSink.FastInsert)


# ------------------------------------------------------------------------------ styles


def stands_style(layer):
    """Reachable stands: outlined, filled by forwarding distance class; unreachable: red hatch."""
    from qgis.core import QgsFillSymbol, QgsRuleBasedRenderer

    root = QgsRuleBasedRenderer.Rule(None)
    classes = ((0, 200, "237,248,233,110"), (200, 400, "186,228,179,110"), (400, 700, "116,196,118,110"),
               (700, 1e12, "35,139,69,110"))
    for lo, hi, colour in classes:
        sym = QgsFillSymbol.createSimple({"color": colour, "outline_color": "#1b4d1b", "outline_width": "0.3"})
        label = tr("forwarding distance {0}–{1} m").format(lo, hi) if hi < 1e11 else tr(
            "forwarding distance ≥ {0} m").format(lo)
        root.appendChild(QgsRuleBasedRenderer.Rule(
            sym, filterExp=f"\"reachable\" = 'yes' AND \"forwarding_distance_m\" >= {lo} "
                           f"AND \"forwarding_distance_m\" < {hi}", label=label))
    sym = QgsFillSymbol.createSimple({"color": "#d7301f", "style": "b_diagonal", "outline_color": "#b30000",
                                      "outline_width": "0.4"})
    root.appendChild(QgsRuleBasedRenderer.Rule(sym, filterExp="\"reachable\" = 'no'",
                                               label=tr("no route to a road")))
    layer.setRenderer(QgsRuleBasedRenderer(root))


def landings_style(layer):
    from qgis.core import QgsMarkerSymbol, QgsSingleSymbolRenderer

    sym = QgsMarkerSymbol.createSimple({"name": "square", "color": "#ffd700", "outline_color": "#000000",
                                        "size": "2.4"})
    layer.setRenderer(QgsSingleSymbolRenderer(sym))

