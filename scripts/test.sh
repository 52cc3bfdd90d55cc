#!/usr/bin/env bash
# The test command of the README: set-up (idempotent), lint, then the whole test suite.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh"
cd "$ROOT"
echo "== ruff"
"$ROOT/.venv/bin/ruff" check .
echo "== pytest"
exec env -u PYTHONPATH -u PYTHONHOME PATH="$ROOT/.venv/bin:/usr/local/sbin:/usr/sbin:/usr/bin:/sbin:/bin" \
  QT_QPA_PLATFORM=offscreen XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/runtime-$(id -u)}" \
  "$ROOT/.venv/bin/python" -m pytest "$@"
