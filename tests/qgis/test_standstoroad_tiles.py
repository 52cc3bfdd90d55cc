"""terrainmobility:standstoroad in tiles (TILE_SIZE_M, MAX_FORWARDING_M, DASK_SCHEDULER): every stand not
flagged halo_exceeded has the very figures and routes of the single search over the whole grid, in
process, on a local Dask cluster and through qgis_process; one tile over the whole grid is the
single-machine run; without tiling OUTPUT_STANDS has no halo_exceeded field."""

import pytest

from terrain_mobility.algorithms.standstoroad_params import STAND_RESULT_FIELDS
from tests.qgis.test_standstoroad import _features, _run, area, empty_res  # noqa: F401  (fixtures)

SAME = [name for name, _ in STAND_RESULT_FIELDS if name != "landing_id"]
"""Fields of OUTPUT_STANDS a proved stand shares with the whole-grid run (landing ids are numbered over
all stands, so a flagged stand's other landing can renumber them; the landing cell is compared instead)."""


def _by_stand(out):
    stands = {a["stand_id"]: a for a, _ in _features(out["OUTPUT_STANDS"])}
    routes = {(a["stand_id"], a["leg"]): line.ExportToWkt() for a, line in _features(out["OUTPUT_ROUTES"])}
    return stands, routes


@pytest.fixture(scope="module")
def whole(provider, area, empty_res, tmp_path_factory):  # noqa: F811
    import processing

    def run_alg(alg_id, params, feedback=None):
        return processing.run(f"terrainmobility:{alg_id}", params, feedback=feedback)

    return _by_stand(_run(run_alg, area, tmp_path_factory.mktemp("whole"), COST="time", RESISTANCE_EMPTY=empty_res))


def _tiled(run_alg, area, empty_res, folder, feedback=None, **extra):  # noqa: F811
    return _by_stand(_run(run_alg, area, folder, feedback, COST="time", RESISTANCE_EMPTY=empty_res, TILE_SIZE_M=500.0,
                          MAX_FORWARDING_M=250.0, **extra))


def _assert_proved_equal(tiled, whole):
    stands, routes = tiled
    w_stands, w_routes = whole
    assert "halo_exceeded" not in next(iter(w_stands.values()))
    proved = [s for s in stands.values() if s["halo_exceeded"] == 0]
    flagged = [s for s in stands.values() if s["halo_exceeded"] == 1]
    assert len(proved) + len(flagged) == len(stands) == len(w_stands)
    for s in proved:
        w = w_stands[s["stand_id"]]
        assert {k: s[k] for k in SAME} == {k: w[k] for k in SAME}, s["stand_id"]
        for leg in ("empty", "loaded"):
            assert routes.get((s["stand_id"], leg)) == w_routes.get((s["stand_id"], leg))
    for s in flagged:
        assert "MAX_FORWARDING_M" in s["reason"]
    return proved, flagged


def test_tiles_in_process_equal_the_whole_grid_where_proved(run_alg, area, empty_res, whole, tmp_path):  # noqa: F811
    proved, flagged = _assert_proved_equal(_tiled(run_alg, area, empty_res, tmp_path), whole)
    assert len(proved) > 40 and flagged  # 250 m halos: most stands proved, some flagged


def test_one_tile_over_the_grid_is_the_single_machine_run(run_alg, area, empty_res, whole, tmp_path):  # noqa: F811
    stands, routes = _by_stand(_run(run_alg, area, tmp_path, COST="time", RESISTANCE_EMPTY=empty_res,
                                    TILE_SIZE_M=1e6, MAX_FORWARDING_M=2000.0))
    assert all(s["halo_exceeded"] == 0 for s in stands.values())
    w_stands, w_routes = whole
    for sid, s in stands.items():
        assert {k: v for k, v in s.items() if k != "halo_exceeded"} == w_stands[sid]
    assert routes == w_routes


def test_local_cluster_equals_in_process_tiles(run_alg, area, empty_res, tmp_path):  # noqa: F811
    pytest.importorskip("distributed")
    here = _tiled(run_alg, area, empty_res, tmp_path / "here")
    there = _tiled(run_alg, area, empty_res, tmp_path / "there", DASK_SCHEDULER="local:2")
    assert there == here


def test_qgis_process_local_cluster(qgis_process, run_alg, area, empty_res, whole, tmp_path):  # noqa: F811
    """qgis_process with DASK_SCHEDULER=local:2 (automatic tiles of 4 × MAX_FORWARDING_M)."""
    pytest.importorskip("distributed")
    params = {"STANDS": area["stands"], "STAND_ID_FIELD": "stand_id", "WEIGHT_FIELD": "volume_m3",
              "ROADS": area["roads"], "ROAD_FILTER": '"road_class" >= 6', "DEM": area["dem"], "RESISTANCE": area["res"],
              "REASON": area["reason"],
              "NEIGHBOURS": "16", "COST": "time", "LATERAL_LIMIT_DEG": 8.5, "CENTRE": "point_on_surface",
              "RESISTANCE_EMPTY": empty_res, "MAX_FORWARDING_M": 250.0, "DASK_SCHEDULER": "local:2",
              "OUTPUT_ROUTES": str(tmp_path / "routes.gpkg"), "OUTPUT_STANDS": str(tmp_path / "stands.gpkg"),
              "OUTPUT_LANDINGS": str(tmp_path / "landings.gpkg")}
    out = qgis_process("standstoroad", params)
    proved, _flagged = _assert_proved_equal(_by_stand(out["results"]), whole)
    assert len(proved) > 40


@pytest.mark.parametrize("scheduler", ["", "local:2"])
def test_cancel_between_tiles_writes_nothing(run_alg, area, empty_res, tmp_path, scheduler):  # noqa: F811
    """Cancel pressed once the first tiles are done (progress inside the search step) stops the run, in
    process and on a local cluster (the futures not done are cancelled), and leaves no output."""
    if scheduler:
        pytest.importorskip("distributed")
    from qgis.core import QgsProcessingException, QgsProcessingFeedback

    seen = []

    class Feedback(QgsProcessingFeedback):
        def setProgress(self, p):  # noqa: N802
            seen.append(p)
            super().setProgress(p)
            if 21 < p < 85:
                self.cancel()

    out = tmp_path / "out"
    with pytest.raises(QgsProcessingException, match="Canceled"):
        _tiled(run_alg, area, empty_res, out, feedback=Feedback(), DASK_SCHEDULER=scheduler)
    assert any(21 < p < 85 for p in seen)
    assert not any(out.iterdir())
