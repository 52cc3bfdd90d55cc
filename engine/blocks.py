"""Block jobs on an executor: in-process (serial or a thread pool over every core) or a Dask cluster.

A :class:`BlockJob` is what an algorithm computes per block: ``make_function(stats)`` returns the
block function of :func:`.raster_io.process_blocks` (``func(arrays, masks, window)`` → outputs), which
adds its figures to ``stats`` (a dict from ``new_stats()``).  The job is picklable (module-level
functions, :func:`functools.partial`, plain data), so the *same* block function runs on Dask workers.

:func:`run_block_job` runs a job over aligned inputs and writes the outputs:

* ``scheduler=""`` — in-process: with one core :func:`.raster_io.process_blocks` as before; with more, a
  thread pool of one thread per core computes the blocks (numpy and GDAL release the GIL) and the
  calling thread writes them;
* ``"local:N"`` — a Dask ``LocalCluster`` of N worker processes on 127.0.0.1, started and closed by
  the run; ``"tcp://HOST:PORT"`` — an existing Dask scheduler (the plugin's ``model/`` and ``engine/``
  are uploaded to its workers, see docs/cluster.md).

Every way computes each block with :func:`compute_block` (read the window of every input, run the
block function) and writes the results with the same writer, so the outputs are the same cell for
cell.  Statistics of the blocks are added up by :func:`merge_stats`.  A worker lost mid-run makes
Dask compute its blocks again elsewhere; cancel cancels the futures; on any failure no output file
is left (the outputs are hidden ``.part`` files until the last block was written).
"""

from __future__ import annotations

import concurrent.futures
import contextlib
import os
import queue
import re
import shutil
import threading
import uuid
from collections import OrderedDict
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, replace

import numpy as np
from osgeo import gdal

from . import raster_io as rio

__all__ = ["BlockJob", "ClusterError", "Scheduler", "compute_block", "merge_stats", "parse_scheduler",
           "run_block_job"]

_POLL_S = 0.2
"""How often a waiting run checks Cancel (seconds)."""


class ClusterError(RuntimeError):
    """The Dask scheduler cannot be used (unreachable, or a block failed on every try): no output written."""


@dataclass(frozen=True)
class BlockJob:
    """What one block computes: ``make_function(stats)`` → block function; ``new_stats()`` → empty stats."""

    make_function: Callable
    new_stats: Callable[[], dict] = dict


@dataclass(frozen=True)
class Scheduler:
    """Where blocks run: ``kind`` is ``"inprocess"``, ``"local"`` (``workers`` processes) or ``"tcp"``
    (``address``)."""

    kind: str
    workers: int = 0
    address: str = ""


_LOCAL = re.compile(r"local:(\d+)")
_TCP = re.compile(r"tcp://(\[[0-9a-fA-F:.]+\]|[A-Za-z0-9.-]+):(\d{1,5})")


def parse_scheduler(text) -> Scheduler:
    """``""`` → in-process; ``local:N`` → N local worker processes; ``tcp://HOST:PORT`` → that scheduler.

    Raises ValueError with what is accepted for anything else."""
    text = (text or "").strip()
    if not text:
        return Scheduler("inprocess")
    m = _LOCAL.fullmatch(text)
    if m and 1 <= int(m.group(1)) <= 1024:
        return Scheduler("local", workers=int(m.group(1)))
    m = _TCP.fullmatch(text)
    if m and 1 <= int(m.group(2)) <= 65535:
        return Scheduler("tcp", address=text)
    raise ValueError(f"{text!r} is not a Dask scheduler: use empty (in-process), local:N (N worker processes, "
                     "1 … 1024) or tcp://HOST:PORT")


def merge_stats(total: dict, part: Mapping) -> dict:
    """Add the statistics ``part`` of one block to ``total``: arrays and numbers are summed, dicts merged
    key by key, sets united, ``(lo, hi)`` ranges widened.  Returns ``total``."""
    for key, value in part.items():
        if key not in total:
            total[key] = value.copy() if isinstance(value, (np.ndarray, dict, set)) else value
        elif isinstance(value, (set, frozenset)):
            total[key] |= value
        elif isinstance(value, np.ndarray):
            total[key] += value
        elif isinstance(value, Mapping):
            merge_stats(total[key], value)
        elif isinstance(value, tuple):
            old = total[key]
            total[key] = (min(old[0], value[0]), max(old[1], value[1]))
        else:
            total[key] += value
    return total


def compute_block(job: BlockJob, inputs: Mapping[str, str], win: rio.Window, tiles=None, on_worker: bool = False):
    """One block where it runs (a thread or a Dask worker): ``(outputs, stats)`` of ``job`` on ``win``.

    ``tiles``: ``(grid, name → OutputSpec of a tile folder)`` of the ``.vrt`` outputs: this block's
    tile of each is written here (:func:`write_tile`) and left out of the returned outputs.
    The inputs are read through datasets kept open by this thread (:func:`read_block_cached`).
    ``on_worker``: this is a Dask worker process (:func:`worker_setup` runs once in it)."""
    if on_worker:
        worker_setup()
    with rio._gdal_exceptions():
        arrays, masks = read_block_cached(inputs, win)
    stats = job.new_stats()
    out = {name: np.asarray(a) for name, a in job.make_function(stats)(arrays, masks, win).items()}
    if tiles:
        grid, specs = tiles
        for name, spec in specs.items():
            write_tile(grid, spec, win, out.pop(name))
    return out, stats


_DATASETS: dict = {}
"""Thread id → (key → dataset): the input datasets each thread keeps open (:func:`read_block_cached`)."""
_BUFFERS: dict = {}
"""Thread id → (input name → array): the read buffers of each thread, reused from block to block."""
_DATASETS_LOCK = threading.Lock()
_CACHED_DATASETS = 16
"""Input datasets kept open per thread (least recently used closed first)."""


def _cached_dataset(path: str):
    """The dataset of ``path`` opened by this thread before (same file: size, modification time, inode),
    else opened now.  GDAL datasets are not shared between threads, so each thread has its own."""
    ident = threading.get_ident()
    cache = _DATASETS.get(ident)
    if cache is None:
        with _DATASETS_LOCK:
            cache = _DATASETS.setdefault(ident, OrderedDict())
    try:
        st = os.stat(path)
        key = (path, st.st_size, st.st_mtime_ns, st.st_ino)
    except OSError:  # not a local file (/vsi…): GDAL tells
        key = (path, None, None, None)
    ds = cache.get(key)
    if ds is None:
        ds = rio._open(path)
        cache[key] = ds
        while len(cache) > _CACHED_DATASETS:
            cache.popitem(last=False)
    else:
        cache.move_to_end(key)
    return ds


def drop_cached_datasets() -> None:
    """Close the input datasets every thread of this process keeps open (:func:`read_block_cached`): at the
    end of a run, so no file (e.g. a deleted temporary input) stays open.  A block reading at this moment
    keeps its dataset until its read is done."""
    with _DATASETS_LOCK:
        caches = list(_DATASETS.values())
        _DATASETS.clear()
        _BUFFERS.clear()
    for cache in caches:
        cache.clear()


def read_block_cached(inputs: Mapping[str, str], win: rio.Window):
    """:func:`.raster_io.read_block` through the datasets this thread keeps open: a VRT mosaic of many
    tiles is opened once per thread, not once per block.  The GDAL block cache of each dataset is
    flushed after the read, so memory stays that of one block.  The arrays are this thread's read
    buffers, reused by its next block (as in :func:`.raster_io.process_blocks`: a block function must
    not keep them)."""
    from osgeo import gdal_array

    arrays, masks = {}, {}
    buffers = _buffers()
    for name, path in inputs.items():
        ds = _cached_dataset(str(path))
        try:
            band = ds.GetRasterBand(1)
            dtype = np.dtype(gdal_array.GDALTypeCodeToNumericTypeCode(band.DataType))
            buf = buffers.get(name)
            if buf is None or buf.dtype != dtype or buf.shape[1] != ds.RasterXSize or buf.shape[0] < win.read_rows:
                buf = buffers[name] = np.empty((win.read_rows, ds.RasterXSize), dtype)
            arr = buf[:win.read_rows]
            if band.ReadAsArray(0, win.read_off, ds.RasterXSize, win.read_rows, buf_obj=arr) is None:
                raise rio.RasterIOError(f"cannot read rows {win.read_off}..{win.read_off + win.read_rows} of {path}")
            arrays[name] = arr
            masks[name] = rio._band_mask(band, arr, 0, win.read_off, ds.RasterXSize, win.read_rows)
        finally:
            ds.FlushCache()
    return arrays, masks


def _buffers() -> dict:
    """This thread's read buffers (input name → array), reused from block to block."""
    ident = threading.get_ident()
    buffers = _BUFFERS.get(ident)
    if buffers is None:
        with _DATASETS_LOCK:
            buffers = _BUFFERS.setdefault(ident, {})
    return buffers


_SET_UP = []

WORKER_MMAP_THRESHOLD = 32 << 20
"""glibc's ``M_MMAP_THRESHOLD`` on the workers (bytes): its dynamic maximum, what a Python process
without ``MALLOC_TRIM_THRESHOLD_`` reaches by itself."""
WORKER_TRIM_THRESHOLD = 64 << 20
"""glibc's ``M_TRIM_THRESHOLD`` on the workers (bytes): freed memory kept for reuse at most."""


def worker_setup() -> None:
    """Once per Dask worker process: one thread per block everywhere, and glibc's malloc as in a plain process.

    A Dask nanny starts its workers with ``MALLOC_TRIM_THRESHOLD_=65536``, which also freezes glibc's
    mmap threshold at 128 KB: every block temporary of the model (64 Ki cells of float64 = 512 KB)
    was then mapped and unmapped, with its pages zeroed, once per operation — twice the CPU per cell
    of the in-process run.  The thresholds are set back to the values a plain process reaches
    (:data:`WORKER_MMAP_THRESHOLD`, :data:`WORKER_TRIM_THRESHOLD`).  GDAL gets one thread
    (``GDAL_NUM_THREADS``), block functions one chunk thread (:func:`chunk_threads`), and the OpenMP/BLAS
    thread variables default to 1 for libraries loaded later (a nanny sets them already): a worker is
    one of many processes on its node."""
    if _SET_UP:
        return
    _SET_UP.append(True)
    set_chunk_threads(1)
    gdal.SetConfigOption("GDAL_NUM_THREADS", "1")
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    set_malloc_thresholds()


_MALLOC_SET = []


def set_malloc_thresholds() -> bool:
    """Fix glibc's ``M_MMAP_THRESHOLD`` and ``M_TRIM_THRESHOLD`` at :data:`WORKER_MMAP_THRESHOLD` and
    :data:`WORKER_TRIM_THRESHOLD`, once per process (a Dask worker, or the process that runs the blocks).

    With glibc's dynamic thresholds, the pool threads' arenas still return the model's block temporaries
    to the kernel and fault fresh zeroed pages in again: on the risk map (3.1 Mcells × 20 members) system
    time was 5.0 s of 17 CPU s, 1.8 s with the thresholds fixed (docs/benchmarks/risk.md).  No effect
    where the C library is not glibc.  Returns whether the thresholds are set."""
    if not _MALLOC_SET:
        ok = False
        with contextlib.suppress(OSError, AttributeError):
            import ctypes

            libc = ctypes.CDLL("libc.so.6")
            ok = bool(libc.mallopt(-3, WORKER_MMAP_THRESHOLD)) and bool(libc.mallopt(-1, WORKER_TRIM_THRESHOLD))
        _MALLOC_SET.append(ok)
    return _MALLOC_SET[0]


_CHUNK_THREADS = [0]


def set_chunk_threads(n: int) -> None:
    """Threads a block function may use for the chunks of one block (0: every core; 1 on a Dask worker)."""
    _CHUNK_THREADS[0] = max(0, int(n))


def chunk_threads() -> int:
    """Threads a block function may use for its chunks (:func:`set_chunk_threads`; default every core, ≤ 2)."""
    return _CHUNK_THREADS[0] or max(1, min(2, _cores()))


def tile_path(folder: str, win: rio.Window) -> str:
    """The GeoTIFF of block ``win`` in the tile ``folder`` of a ``.vrt`` output."""
    return os.path.join(folder, f"tile_{win.index:06d}.tif")


def write_tile(grid: rio.GridSpec, spec: rio.OutputSpec, win: rio.Window, result) -> str:
    """Write the rows of ``win`` of one output as a tiled, compressed GeoTIFF in the folder ``spec.path``
    (atomically: a hidden ``.part`` file renamed into place)."""
    path = tile_path(spec.path, win)
    if not os.path.isdir(spec.path):
        return path  # the run was given up (canceled or failed) and its folder removed: nothing to write
    tile_spec = rio.OutputSpec(path, spec.dtype, spec.nodata, spec.bands, spec.descriptions)
    temps, out_ds = {}, {}
    ok = False
    with rio._gdal_exceptions():
        try:
            rio.create_outputs({"tile": tile_spec}, grid, rio.DEFAULT_CREATION_OPTIONS, temps, out_ds,
                               yoff=win.row_off, ysize=win.n_rows)
            writer = rio._BlockWriter(out_ds, {"tile": tile_spec})
            arrays, _row_off = writer.prepare({"tile": result}, win)
            writer.write((arrays, 0))
            out_ds.clear()
            os.replace(temps["tile"], path)
            ok = True
        finally:
            out_ds.clear()
            if not ok:
                with contextlib.suppress(OSError, KeyError):
                    os.remove(temps["tile"])
    return path


def run_block_job(job: BlockJob, inputs: Mapping[str, str], outputs, grid: rio.GridSpec, scheduler="",
                  block_rows: int | None = None, halo: int = 0, feedback=None,
                  progress_range: tuple[float, float] = (0.0, 100.0), threads: int | None = None):
    """Run ``job`` over the aligned ``inputs`` and write ``outputs`` (as :func:`.raster_io.process_blocks`).

    ``scheduler``: a :class:`Scheduler` or its text (:func:`parse_scheduler`); ``threads``: threads of
    the in-process pool (default: the cores of the machine).  Returns ``(name → final path, stats)``."""
    spec = scheduler if isinstance(scheduler, Scheduler) else parse_scheduler(scheduler)
    stats = job.new_stats()
    outputs = {name: s if isinstance(s, rio.OutputSpec) else rio.OutputSpec(*s) for name, s in outputs.items()}
    if spec.kind == "inprocess":
        set_malloc_thresholds()
        n = threads or _cores()
        if n <= 1 and not any(_is_vrt(s.path) for s in outputs.values()):
            written = rio.process_blocks(inputs, outputs, job.make_function(stats), grid, block_rows=block_rows,
                                         halo=halo, feedback=feedback, progress_range=progress_range)
            return written, stats
        try:
            with ThreadPoolExecutor(max_workers=n, thread_name_prefix="tm-block") as pool:
                submit = lambda win, tiles: pool.submit(compute_block, job, inputs, win, tiles)  # noqa: E731
                written = _run(submit, n, inputs, outputs, grid, block_rows, halo, feedback, progress_range, stats,
                               cancel=_cancel_and_wait)
        finally:
            drop_cached_datasets()
        return written, stats
    with _dask_client(spec) as client:
        n = max(1, sum(w.get("nthreads", 1) for w in client.scheduler_info().get("workers", {}).values()))
        inputs = dict(inputs)
        submit = lambda win, tiles: client.submit(compute_block, job, inputs, win, tiles, True, pure=False)  # noqa: E731
        try:
            written = _run(submit, n, inputs, outputs, grid, block_rows, halo, feedback, progress_range, stats,
                           cancel=client.cancel)
        finally:
            with contextlib.suppress(Exception):  # the workers close this run's inputs (a long-lived cluster)
                client.run(drop_cached_datasets)
    return written, stats


def _cores() -> int:
    """The cores this process may run on (its CPU affinity where the system tells it)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def _cancel_and_wait(futures) -> None:
    """Cancel the blocks not started; let the running ones end (they may be writing a tile)."""
    for f in futures:
        f.cancel()
    concurrent.futures.wait(futures)


def _is_vrt(path: str) -> bool:
    return str(path).lower().endswith(".vrt")


def _run(submit, n, inputs, outputs, grid, block_rows, halo, feedback, progress_range, stats, cancel):
    """Submit the blocks (at most 2·n at a time: bounded memory), write each as it completes.

    GeoTIFF outputs are written here; ``.vrt`` outputs are tiles the blocks write into a hidden folder
    beside the VRT, which is renamed and the VRT built over it after the last block."""
    specs = {name: s for name, s in outputs.items() if not _is_vrt(s.path)}
    vrts = {name: s for name, s in outputs.items() if _is_vrt(s.path)}
    p0, p1 = progress_range
    temps, out_ds, in_ds, folders, final = {}, {}, {}, {}, {}
    ok = False
    with rio._gdal_exceptions():
        try:
            in_ds.update(rio.open_aligned_inputs(inputs, grid))
            windows, tile_rows = rio.plan_windows(grid, in_ds.values(), block_rows, halo)
            in_ds.clear()
            rio.create_outputs(specs, grid, rio._with_tile_rows(rio.DEFAULT_CREATION_OPTIONS, tile_rows), temps,
                               out_ds)
            for name, spec in vrts.items():
                folders[name] = _hidden_folder(spec.path)
            tiles = (grid, {name: replace(spec, path=folders[name]) for name, spec in vrts.items()}) if vrts else None
            writer = rio._BlockWriter(out_ds, specs)
            rows_done = 0
            with contextlib.closing(completed_in_turn(windows, lambda w: submit(w, tiles), n, feedback,
                                                      cancel)) as finished:
                for win, fut in finished:
                    result, part = future_result(fut, f"block {win.index + 1} of {win.count} (rows {win.row_off} … "
                                                      f"{win.row_off + win.n_rows})")
                    writer.write(writer.prepare(result, win))
                    merge_stats(stats, part)
                    rows_done += win.n_rows
                    if feedback is not None:
                        feedback.setProgress(p0 + (p1 - p0) * rows_done / max(1, grid.ysize))
            for name in list(out_ds):
                out_ds[name] = None  # close: writes the last tiles and the TIFF directory
            for name, spec in vrts.items():
                final[name] = _build_vrt(spec, folders[name], windows)
                del folders[name]
            ok = True
        finally:
            out_ds.clear()
            if not ok:
                for tmp in temps.values():
                    with contextlib.suppress(OSError):
                        os.remove(tmp)
                for folder in folders.values():
                    shutil.rmtree(folder, ignore_errors=True)
                for path in final.values():  # the VRTs built before one failed: none of the run's outputs stays
                    remove_vrt_output(path)
    for name, spec in specs.items():
        os.replace(temps[name], spec.path)
        final[name] = spec.path
    return final


def remove_vrt_output(path: str) -> None:
    """Remove a ``.vrt`` output and its tile folder (a failed run leaves neither)."""
    with contextlib.suppress(OSError):
        os.remove(path)
    shutil.rmtree(tiles_folder(path), ignore_errors=True)


def tiles_folder(vrt_path: str) -> str:
    """The folder of the GeoTIFF tiles of a ``.vrt`` output: ``<name>_tiles`` beside it."""
    return os.path.splitext(os.path.abspath(vrt_path))[0] + "_tiles"


def _hidden_folder(vrt_path: str) -> str:
    final = tiles_folder(vrt_path)
    folder = os.path.join(os.path.dirname(final), f".{os.path.basename(final)}.{uuid.uuid4().hex[:8]}.part")
    os.makedirs(folder)
    return folder


def _build_vrt(spec: rio.OutputSpec, folder: str, windows) -> str:
    """Rename the tile ``folder`` to its final name, build the VRT over its tiles (nodata, band
    descriptions, metadata as a GeoTIFF output has them) and move it into place."""
    final_folder = tiles_folder(spec.path)
    if os.path.isdir(final_folder):
        shutil.rmtree(final_folder)
    os.replace(folder, final_folder)
    names = [tile_path(final_folder, win) for win in windows]
    tmp = os.path.join(os.path.dirname(final_folder), f".{os.path.basename(spec.path)}.{uuid.uuid4().hex[:8]}.part.vrt")
    try:
        ds = gdal.BuildVRT(tmp, names)
        rio.describe_dataset(ds, spec)
        ds = None
        os.replace(tmp, spec.path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.remove(tmp)
        shutil.rmtree(final_folder, ignore_errors=True)
        raise
    return spec.path


def _next_done(done: queue.Queue, feedback):
    """The next finished future; Cancel is checked every :data:`_POLL_S` seconds while waiting."""
    while True:
        if feedback is not None and feedback.isCanceled():
            raise rio.ProcessingCanceled("canceled by the user")
        try:
            return done.get(timeout=_POLL_S)
        except queue.Empty:
            continue


def completed_in_turn(items: Sequence, submit, n: int, feedback, cancel):
    """Submit ``items`` (``submit(item)`` → a future; at most 2·n in flight: bounded memory) and yield
    ``(item, future)`` as each finishes.  Cancel is checked while waiting (:func:`_next_done`); the
    futures still pending when the caller stops (an error, a cancel) are given to ``cancel``."""
    done: queue.Queue = queue.Queue()
    pending = {}
    todo = list(reversed(items))
    try:
        while todo or pending:
            while todo and len(pending) < 2 * n:
                item = todo.pop()
                fut = submit(item)
                pending[fut] = item
                fut.add_done_callback(done.put)
            fut = _next_done(done, feedback)
            yield pending.pop(fut), fut
    finally:
        if pending:
            with contextlib.suppress(Exception):
                cancel(list(pending))


def future_result(fut, what: str):
    """The result of a future; one Dask gave up on (its workers died) is a :class:`ClusterError` naming ``what``."""
    try:
        return fut.result()
    except Exception as exc:
        if type(exc).__name__ == "KilledWorker":
            raise ClusterError(f"{what} failed: the Dask workers running it died ({exc})") from exc
        raise


@contextlib.contextmanager
def _dask_client(spec: Scheduler):
    """A ``distributed.Client`` for ``spec`` (a local cluster is started here and closed after the run)."""
    try:
        from distributed import Client, LocalCluster
    except ImportError as exc:
        raise ClusterError("Dask is not installed (Debian: apt install python3-dask python3-distributed)") from exc
    from . import cluster_code

    if spec.kind == "local":
        cluster_code.use_python_executable()
        with LocalCluster(n_workers=spec.workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                          dashboard_address="127.0.0.1:0", silence_logs=40) as cluster, Client(cluster) as client:
            _set_up_workers(client)
            yield client
        return
    try:
        client = Client(spec.address, timeout=10)
    except (OSError, TimeoutError) as exc:
        raise ClusterError(f"cannot reach the Dask scheduler at {spec.address}: {exc}") from exc
    try:
        cluster_code.upload(client)
        _set_up_workers(client)
        yield client
    finally:
        client.close()


def _set_up_workers(client) -> None:
    """:func:`worker_setup` on every worker now (for any task of the run, e.g. the stand tiles); a worker
    that joins later runs it with its first block (:func:`compute_block`)."""
    with contextlib.suppress(Exception):
        client.run(worker_setup)
