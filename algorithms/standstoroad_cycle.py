"""Stands to road: the forwarding cycle's empty leg, landing → stand on RESISTANCE_EMPTY (a mixin of
:class:`.standstoroad.StandsToRoadAlgorithm`)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..i18n_support import tr
from ..model import route as mroute
from ..model.machine import machine_summary
from .route_common import MAX_P_NOGO_FIELD, read_aligned, risk_mask, route_max_p_nogo, route_search, route_surface
from .standstoroad_params import RESISTANCE_EMPTY


class StandsCycle:
    """The empty legs of the forwarding cycle."""

    def _empty_legs(self, run, req, rasters, results, road_cells) -> None:
        """The empty leg of every stand with a centre on the grid (:func:`model.route.routes_from_road_to_stands`
        on RESISTANCE_EMPTY, the machine without load): from its landing, or from the nearest road cell
        for a stand without a loaded route.  Into ``results[i]["empty"]`` / ``["empty_path"]``."""
        fb = self._empty_resistance(run, rasters)
        empty = replace(req.machine, load_mass_kg=0.0)
        surface = route_surface(self, empty, machine_summary(empty), rasters._replace(fb=fb), req.neighbours,
                                req.cost_kind, req.lateral_limit_deg, load_state="empty")
        which = [i for i, r in enumerate(results) if "cell" in r]
        landings = [tuple(results[i]["path"][-1]) if "path" in results[i] else None for i in which]
        with route_search(run) as progress:
            legs = mroute.routes_from_road_to_stands(surface, [results[i]["cell"] for i in which], landings,
                                                     road_cells, progress=progress)
        self._apply_empty_legs(rasters, results, which, legs)

    def _empty_resistance(self, run, rasters):
        """F_b of RESISTANCE_EMPTY on the grid (inf = no-go; P_NOGO's no-go cells too), refused when negative."""
        p, ctx = run.parameters, run.context
        fb, nd = read_aligned(self, p, RESISTANCE_EMPTY, ctx, rasters.grid, run.workdir)
        fb = np.where(nd, np.inf, fb.astype(float))
        if np.nanmin(np.where(np.isfinite(fb), fb, np.inf), initial=np.inf) < 0:
            self.fail(tr("{0}: cells are negative; a horizontal resistance F_b is ≥ 0 kN (use the cost surface's "
                         "OUTPUT_RESISTANCE).").format(RESISTANCE_EMPTY))
        fb, _p_nogo = risk_mask(self, p, ctx, rasters.grid, run.workdir, fb)  # the same no-go cells of P_NOGO
        return fb

    @staticmethod
    def _apply_empty_legs(rasters, results, which, legs) -> None:
        """The empty legs ``legs`` of the stands ``which`` into their results."""
        for i, leg in zip(which, legs):
            r = results[i]
            if leg.status == "ok":
                leg.stats[MAX_P_NOGO_FIELD] = route_max_p_nogo(rasters, leg.path)
                r["empty"], r["empty_path"] = leg.stats, leg.path
                if "path" not in r:
                    r["reason"] = tr("reachable empty but not loaded: {0}").format(r.get("reason", ""))
            elif "path" in r:
                r["reason"] = tr("no empty route from the landing to the stand (RESISTANCE_EMPTY)")
