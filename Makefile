# Thin wrappers: the logic lives in scripts/ so CI without make can call it directly.
# Python is the project venv (Debian python + QGIS); scripts/setup.sh creates it.
PYTHON ?= .venv/bin/python
QGIS_ENV = env -u PYTHONPATH -u PYTHONHOME PATH=$(CURDIR)/.venv/bin:/usr/bin:/bin

.PHONY: help translations translations-check package screenshots docs test demo

help:
	@echo "make translations        extract tr() strings into i18n/*.ts, compile .qm (lrelease)"
	@echo "make translations-check  fail if a source string is missing or untranslated"
	@echo "make package             dist/terrain_mobility-<version>.zip, metadata validated"
	@echo "make screenshots         Processing dialogs under Xvfb -> docs/img/dialog_<alg>.png"
	@echo "make docs                docs/algorithms.md from the algorithms (help, parameters, legend)"
	@echo "make test                scripts/test.sh (set-up, ruff, pytest)"
	@echo "make demo                scripts/demo.sh"

translations:
	$(PYTHON) scripts/i18n.py extract
	$(PYTHON) scripts/i18n.py release

translations-check:
	$(PYTHON) scripts/i18n.py check

package:
	$(PYTHON) scripts/package.py

screenshots:
	$(QGIS_ENV) xvfb-run -a -s "-screen 0 1600x1200x24" $(PYTHON) scripts/screenshots.py

docs:
	$(QGIS_ENV) QT_QPA_PLATFORM=offscreen $(PYTHON) scripts/algorithm_docs.py

test:
	bash scripts/test.sh

demo:
	bash scripts/demo.sh
