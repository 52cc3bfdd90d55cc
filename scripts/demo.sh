#!/usr/bin/env bash
# The README's main-job command: set-up (idempotent), then the full demo on the embedded sample
# area — frost depth → cost surface → stands to road through qgis_process for summer, frozen
# winter and spring thaw, results in demo_output/ (GeoTIFFs, GeoPackages, map.png) and a summary.
# Extra arguments go to scripts/demo.py (e.g. --out DIR, --size ROWS COLS, --seasons summer).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh"
cd "$ROOT"
exec env -u PYTHONPATH -u PYTHONHOME -u PYTHONSTARTUP -u PYENV_VERSION \
  PATH="$ROOT/.venv/bin:/usr/local/sbin:/usr/sbin:/usr/bin:/sbin:/bin" \
  QT_QPA_PLATFORM=offscreen XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/runtime-$(id -u)}" \
  "$ROOT/.venv/bin/python" "$ROOT/scripts/demo.py" "$@"
