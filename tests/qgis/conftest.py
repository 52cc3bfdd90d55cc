"""QGIS test fixtures: the provider registered once, processing initialised."""

import pytest


@pytest.fixture(scope="session")
def provider(qgis_app):
    from processing.core.Processing import Processing
    from qgis.core import QgsApplication

    Processing.initialize()
    from terrain_mobility.plugin import TerrainMobilityPlugin

    plugin = TerrainMobilityPlugin(None)
    plugin.initProcessing()
    yield QgsApplication.processingRegistry().providerById("terrainmobility")
    plugin.unload()  # releases the style post-processors while QGIS is still alive
    # Collect every Python wrapper of a QGIS object now: wrappers that the garbage collector
    # finds only after exitQgis() crash the interpreter at exit.
    import gc

    gc.collect()


@pytest.fixture()
def run_alg(provider):
    """processing.run with the provider registered."""
    import processing

    def _run(alg_id, params, context=None, feedback=None):
        return processing.run(f"terrainmobility:{alg_id}", params, context=context, feedback=feedback)

    return _run


@pytest.fixture(scope="session")
def qgis_process(tmp_path_factory):
    """Run ``qgis_process.bin --json run ...`` headless, with the plugin enabled in a fresh profile."""
    import json
    import os
    import shutil
    import subprocess
    from pathlib import Path

    exe = shutil.which("qgis_process.bin") or "/usr/bin/qgis_process.bin"
    if not os.path.exists(exe):
        pytest.skip("qgis_process.bin is not installed")
    home = tmp_path_factory.mktemp("qgis_home")
    pkg = Path(__file__).resolve().parents[2] / "build" / "pkg"
    env = {
        "HOME": str(home),
        "PATH": "/usr/bin:/bin",
        "QT_QPA_PLATFORM": "offscreen",
        "XDG_RUNTIME_DIR": str(home),
        "QGIS_PLUGINPATH": str(pkg),
    }
    subprocess.run([exe, "plugins", "enable", "terrain_mobility"], env=env, capture_output=True, check=False)

    def _run(alg_id, params, expect_ok=True, timeout=600):
        args = [exe, "--json", "run", alg_id if ":" in alg_id or alg_id.endswith(".model3")
                else f"terrainmobility:{alg_id}", "--"]
        args += [f"{k}={v}" for k, v in params.items()]
        proc = subprocess.run(args, env=env, capture_output=True, text=True, timeout=timeout)
        if not expect_ok:
            return proc
        assert proc.returncode == 0, f"qgis_process failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
        text = proc.stdout
        return json.loads(text[text.index("{"):])

    _run.env = env
    _run.exe = exe
    return _run
