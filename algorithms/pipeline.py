"""The pipeline every Terrain Mobility algorithm runs through (a template method).

:class:`PipelineAlgorithm.processAlgorithm` is the same for every algorithm:

1. the checks of :meth:`~.base.TerrainMobilityAlgorithm.check_parameters`;
2. **every output path checked before any work** (:meth:`Run.check_outputs`): a writable folder
   and an extension the output can have (raster: GeoTIFF, ``.tif``/``.tiff``; vector: a format
   OGR writes), the message naming the output parameter.  ``TEMPORARY_OUTPUT`` becomes a temporary
   file; a mandatory output given no value (left out, None, "": a model's output nobody named) is
   written to a temporary file too; an optional one given no value is skipped (not written);
3. ``resolve(run)`` → a typed request (a dataclass): the parameters read once;
4. ``execute(request, run)`` → the results, by named steps (:meth:`Run.step`: progress text,
   percentage and cancel check in one line, Gusnet's idiom); raster outputs are declared once
   in :attr:`PipelineAlgorithm.RASTER_OUTPUTS` (:class:`RasterOutput`: name, label, dtype,
   nodata, bands, band descriptions, style) and written through :meth:`Run.raster_specs`;
   vector outputs through :meth:`Run.sink`;
5. errors mapped once (:meth:`PipelineAlgorithm.map_errors`): a
   :class:`model.errors.ModelInputError` becomes the translated sentence naming the
   Processing parameter of its ``field`` (:attr:`PipelineAlgorithm.FIELD_PARAMETERS`), a cancel
   becomes "Canceled: no output written.";
6. on failure or cancel **every output of the run is removed** (:meth:`Run.discard`); on success
   the declared raster outputs are styled with the figures computed in the run and loaded.
"""

from __future__ import annotations

import contextlib
import gc
import os
import shutil
import tempfile
import time
import traceback
from dataclasses import dataclass
from typing import Any, Callable, Dict, Iterator, List, Optional, Tuple

from qgis.core import (
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingOutputLayerDefinition,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterRasterDestination,
    QgsProcessingParameters,
    QgsProperty,
)

from ..i18n_support import tr
from ..model.errors import ModelInputError
from ..model.machine_io import MachineError
from . import raster_io as rio
from .base import FLAG_OPTIONAL, TerrainMobilityAlgorithm
from .machine_params import machine_error_text


class Canceled(Exception):
    """The user pressed Cancel (raised by :meth:`Run.check_canceled`)."""


Styler = Callable[[Any], None]
"""A callable that styles a loaded layer (see :mod:`.styling`)."""


@dataclass(frozen=True)
class RasterOutput:
    """One raster output of an algorithm: the destination parameter and how the file is written.

    ``label`` (parameter description) and ``layer_name`` (the layer loaded into the project) are
    untranslated literals marked with ``tr_noop``; ``style(run)`` returns the styler of the loaded
    layer from the figures of the run (e.g. ``run.ranges[name]``), or None.  Optional outputs are
    written only when the user asks for them."""

    name: str
    label: str
    dtype: str
    nodata: Optional[float]
    bands: int = 1
    descriptions: Tuple[str, ...] = ()
    layer_name: str = ""
    style: Optional[Callable[[Run], Optional[Styler]]] = None
    optional: bool = False
    advanced: bool = False

    def parameter(self) -> QgsProcessingParameterRasterDestination:
        return QgsProcessingParameterRasterDestination(self.name, tr(self.label), optional=self.optional,
                                                       createByDefault=not self.optional)


_SIDECARS = ("-wal", "-shm", "-journal", ".aux.xml", ".ovr")
_NON_FILE_PREFIXES = ("memory:", "ogr:", "postgres:", "postgis:", "spatialite:", "oracle:", "mssql:")


def _temporary(value):
    """``TEMPORARY_OUTPUT`` in place of an empty destination value (a layer definition keeps its project and
    layer name)."""
    if isinstance(value, QgsProcessingOutputLayerDefinition):
        value = QgsProcessingOutputLayerDefinition(value)
        value.sink = QgsProperty.fromValue(QgsProcessing.TEMPORARY_OUTPUT)
        return value
    return QgsProcessing.TEMPORARY_OUTPUT


def _can_create_in(folder: str) -> bool:
    """True when a file can be created in ``folder`` (tried: permissions alone say nothing to root)."""
    try:
        fd, probe = tempfile.mkstemp(prefix=".tm_probe_", dir=folder)
    except OSError:
        return False
    os.close(fd)
    with contextlib.suppress(OSError):
        os.remove(probe)
    return True


def _stat(path: str):
    try:
        st = os.stat(path)
    except OSError:
        return None
    return st.st_mtime_ns, st.st_size


class Run:
    """The state of one run: parameters, context, feedback, output paths, figures for styling."""

    def __init__(self, alg: PipelineAlgorithm, parameters, context, feedback):
        self.alg = alg
        self.parameters = parameters
        self.context = context
        self.feedback = feedback
        self.workdir: Optional[str] = None
        self.paths: Dict[str, str] = {}
        """Output parameter → the file path of this run (resolved once, checked before any work)."""
        self.ranges: Dict[str, Tuple[float, float]] = {}
        """Output name → (min, max) computed while writing it (the styling reuses them)."""
        self.figures: Dict[str, Any] = {}
        """Anything else the styles need (e.g. the reason codes present)."""
        self.written: Dict[str, str] = {}
        self._before: Dict[str, Tuple[Any, bool]] = {}
        """Output file → (its stat before the run or None, True when the run writes the whole file)."""
        self._sinks: List[Any] = []
        self._folders: List[str] = []
        self._span = (0.0, 100.0)

    # --- progress by named step ---------------------------------------------------------------
    def check_canceled(self) -> None:
        if self.feedback is not None and self.feedback.isCanceled():
            raise Canceled()

    @contextlib.contextmanager
    def step(self, name: str, start_pct: float, end_pct: float) -> Iterator[Run]:
        """A named step from ``start_pct`` to ``end_pct``: progress text, cancel check before and after.

        Inside, :attr:`span` is the step's range (e.g. the ``progress_range`` of a block loop)
        and :meth:`progress` sets a fraction of it."""
        self.check_canceled()
        self._span = (float(start_pct), float(end_pct))
        t0 = time.perf_counter()
        if self.feedback is not None:
            self.feedback.setProgressText(name)
            self.feedback.setProgress(start_pct)
        yield self
        self.check_canceled()
        if self.feedback is not None:
            self.feedback.setProgress(end_pct)
            self.feedback.pushDebugInfo(tr("{0}: {1:.2f} s").format(name, time.perf_counter() - t0))

    @property
    def span(self) -> Tuple[float, float]:
        return self._span

    def progress(self, fraction: float) -> None:
        """Progress at ``fraction`` (0 … 1) of the current step."""
        if self.feedback is not None:
            p0, p1 = self._span
            self.feedback.setProgress(p0 + (p1 - p0) * min(max(fraction, 0.0), 1.0))

    # --- outputs ------------------------------------------------------------------------------
    def check_outputs(self) -> None:
        """Resolve every output path once and refuse a bad one before any work, naming the parameter."""
        self.parameters = dict(self.parameters)  # a mandatory output left empty gets its temporary value here
        for p in self.alg.destinationParameterDefinitions():
            name = p.name()
            optional = bool(p.flags() & FLAG_OPTIONAL)
            if not self.alg.is_set(self.parameters, name):  # None, "", an empty layer definition
                if optional:
                    continue  # an optional output not asked for (skipped): not written
                # a mandatory output nobody named (a model's unnamed output, a script that left it out)
                self.parameters[name] = _temporary(self.parameters.get(name))
            found = self._destination(p)
            if found is None and not optional and isinstance(
                    p, (QgsProcessingParameterRasterDestination, QgsProcessingParameterFileDestination)):
                self.parameters[name] = _temporary(self.parameters.get(name))  # e.g. an expression giving ""
                found = self._destination(p)
            if found is None:
                continue
            path, accepted, whole_file = found
            self._check_path(name, path, accepted)
            self._make_folder(os.path.dirname(os.path.abspath(path)))
            self.paths[name] = path
            self._before[path] = (_stat(path), whole_file)

    def _destination(self, p) -> Optional[Tuple[str, Optional[List[str]], bool]]:
        """(file path, accepted extensions or None for any, True when the run writes the whole file) of a
        destination parameter; None when it is not a file (a memory layer, a database table)."""
        alg, parameters, context = self.alg, self.parameters, self.context
        if isinstance(p, QgsProcessingParameterRasterDestination):
            path = alg.parameterAsOutputLayer(parameters, p.name(), context)
            return (path, [e.lower() for e in alg.supportedOutputRasterLayerExtensions()], True) if path else None
        if isinstance(p, QgsProcessingParameterFileDestination):
            path = alg.parameterAsFileOutput(parameters, p.name(), context)
            return (path, None, True) if path else None
        if isinstance(p, QgsProcessingParameterFeatureSink):
            uri = QgsProcessingParameters.parameterAsOutputLayer(p, parameters, context)
            if not uri or uri.startswith(_NON_FILE_PREFIXES):
                return None
            path = uri.split("|")[0]
            provider = alg.provider()
            accepted = [e.lower() for e in provider.supportedOutputVectorLayerExtensions()] if provider else None
            # no extension: QGIS picks the format; "|layername=…": a layer added to an existing GeoPackage
            return path, accepted if os.path.splitext(path)[1] else None, "|" not in uri
        return None

    def _make_folder(self, folder: str) -> None:
        """Create a missing output folder (removed again, when empty, if the run fails)."""
        missing = []
        while not os.path.exists(folder):
            missing.append(folder)
            folder = os.path.dirname(folder)
        for path in reversed(missing):
            os.mkdir(path)
            self._folders.append(path)

    def _check_path(self, name: str, path: str, accepted: Optional[List[str]]) -> None:
        ext = os.path.splitext(path)[1].lstrip(".").lower()
        if accepted is not None and ext not in accepted:
            self.alg.fail(tr("{0}: '{1}' cannot be written as .{2}; this output is written as {3}. Give a file "
                             "name ending in .{4}.").format(name, os.path.basename(path), ext or "…",
                                                            ", ".join("." + e for e in accepted[:6]), accepted[0]))
        if os.path.isdir(path):
            self.alg.fail(tr("{0}: '{1}' is a folder; give a file name.").format(name, path))
        existing = os.path.dirname(os.path.abspath(path))
        while not os.path.exists(existing):
            existing = os.path.dirname(existing)
        if not (os.path.isdir(existing) and _can_create_in(existing)) or (
                os.path.exists(path) and not os.access(path, os.W_OK)):
            self.alg.fail(tr("{0}: cannot write '{1}': the folder {2} is not writable. Choose another folder.")
                          .format(name, os.path.basename(path), existing))

    def raster_specs(self) -> Dict[str, rio.OutputSpec]:
        """The :class:`raster_io.OutputSpec` of the declared raster outputs of this run (those asked for)."""
        specs = {}
        for out in self.alg.RASTER_OUTPUTS:
            if self.paths.get(out.name):
                specs[out.name] = rio.OutputSpec(self.paths[out.name], out.dtype, out.nodata, out.bands,
                                                 out.descriptions)
        return specs

    def sink(self, name: str, fields, wkb_type, crs):
        """``parameterAsSink`` of output ``name``, kept so that a failure can close and remove it."""
        sink, dest = self.alg.parameterAsSink(self.parameters, name, self.context, fields, wkb_type, crs)
        if sink is None:
            raise QgsProcessingException(self.alg.invalidSinkError(self.parameters, name))
        self._sinks.append(sink)
        return sink, dest

    def close_sinks(self) -> None:
        """Drop the run's references to its sinks (the files are complete once the sinks are gone)."""
        self._sinks.clear()

    def discard(self, exc: Optional[BaseException] = None) -> None:
        """Remove every output this run created or changed (a failure or a cancel leaves none behind)."""
        self.close_sinks()
        if exc is not None:
            traceback.clear_frames(exc.__traceback__)  # the frames may still hold open sinks
        gc.collect()
        for path, (before, whole_file) in self._before.items():
            now = _stat(path)
            if now is None or now == before or (before is not None and not whole_file):
                continue  # untouched, or a file that held other layers before this run
            for p in [path] + [path + s for s in _SIDECARS]:
                with contextlib.suppress(OSError):
                    os.remove(p)
            if path.lower().endswith(".vrt"):  # a block output's VRT: its tile folder goes with it
                from ..engine.blocks import tiles_folder

                shutil.rmtree(tiles_folder(path), ignore_errors=True)
        for folder in reversed(self._folders):
            with contextlib.suppress(OSError):
                os.rmdir(folder)  # only when empty

    def load_rasters(self) -> None:
        """Style (with the run's figures) and load every declared raster output written."""
        for out in self.alg.RASTER_OUTPUTS:
            if out.name in self.written:
                style = out.style(self) if out.style is not None else None
                self.alg.load_on_completion(self.context, self.written[out.name], tr(out.layer_name or out.label),
                                            out.name, style=style)


class PipelineAlgorithm(TerrainMobilityAlgorithm):
    """Base of the algorithms that run the pipeline: subclasses declare :attr:`RASTER_OUTPUTS` and
    :attr:`FIELD_PARAMETERS` and implement :meth:`resolve` and :meth:`execute`."""

    RASTER_OUTPUTS: Tuple[RasterOutput, ...] = ()
    FIELD_PARAMETERS: Dict[str, str] = {}
    """Model field (``ModelInputError.field``) → the Processing parameter it comes from."""
    USES_WORKDIR = True

    def add_raster_outputs(self) -> None:
        """Add the destination parameters of :attr:`RASTER_OUTPUTS` (call from ``initAlgorithm``)."""
        for out in self.RASTER_OUTPUTS:
            self.add_parameter(out.parameter(), out.advanced)

    def resolve(self, run: Run):
        """The typed request of this run, read once from ``run.parameters`` (override)."""
        raise NotImplementedError

    def execute(self, request, run: Run) -> Dict[str, Any]:
        """The work: named steps, outputs written; returns the results (override)."""
        raise NotImplementedError

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        parameters = self.enum_indices_as_text(parameters)
        self.fail_on_problems(parameters, context)
        run = Run(self, parameters, context, feedback)
        try:
            run.check_outputs()
            with self.map_errors(), self._workdir(run):
                results = self.execute(self.resolve(run), run)
                run.close_sinks()
                run.check_canceled()
        except BaseException as exc:
            run.discard(exc)
            raise
        run.load_rasters()
        if feedback is not None:
            feedback.setProgress(100)
        return results

    @contextlib.contextmanager
    def _workdir(self, run: Run):
        if not self.USES_WORKDIR:
            yield None
            return
        with self.temporary_folder() as workdir:
            run.workdir = workdir
            yield workdir

    # --- errors -------------------------------------------------------------------------------
    @contextlib.contextmanager
    def map_errors(self):
        """Every error of a run as the one message a forester reads (QgsProcessingException)."""
        try:
            yield
        except QgsProcessingException:
            raise
        except (Canceled, rio.ProcessingCanceled):
            raise QgsProcessingException(tr("Canceled: no output written.")) from None
        except ModelInputError as exc:
            raise QgsProcessingException(self.model_error_text(exc)) from exc
        except ValueError as exc:  # RasterIOError and the model's plain ValueErrors
            raise QgsProcessingException(str(exc)) from exc

    def parameter_of(self, field: Optional[str]) -> Optional[str]:
        """The Processing parameter of a model field (None when the algorithm does not know it)."""
        return self.FIELD_PARAMETERS.get(field) if field else None

    def model_error_text(self, exc: ModelInputError) -> str:
        """The translated sentence of a model error, naming the parameter it concerns."""
        subject = self.parameter_of(exc.field) or exc.field
        if isinstance(exc, MachineError):
            text = machine_error_text(exc)
        else:
            text = model_error_sentence(exc)
        if exc.index is not None:
            subject = tr("{0} (item {1})").format(subject or "", exc.index)
        return tr("{0}: {1}").format(subject, text) if subject else text


def model_error_sentence(exc: ModelInputError) -> str:
    """The translated sentence of a model error by its ``code`` (the model's English otherwise)."""
    d, v = exc.details, exc.value
    if exc.code == "out_of_range" and "minimum" in d and "maximum" in d:
        return tr("{0} is outside the accepted range ({1} … {2}).").format(v, d["minimum"], d["maximum"])
    if exc.code == "not_finite":
        return tr("{0} is not a finite number.").format(v)
    if exc.code == "not_whole":
        return tr("{0} is not a whole number.").format(v)
    if exc.code == "unknown_code":
        return tr("code(s) {0} are not known.").format(v)
    return exc.message
