"""Translation plumbing: one ``tr()`` for the plugin and the .qm loader.

The translator is installed by the plugin according to the QGIS locale
(``locale/userLocale`` setting, or ``QGIS_LOCALE``/the system locale).
"""

import os

from qgis.PyQt.QtCore import QCoreApplication, QLocale, QSettings, QTranslator

CONTEXT = "TerrainMobility"
I18N_DIR = os.path.join(os.path.dirname(__file__), "i18n")
_installed = []


def tr(text: str) -> str:
    """Translate a user-visible string in the plugin's single context."""
    return QCoreApplication.translate(CONTEXT, text)


def tr_noop(text: str) -> str:
    """Mark a literal for translation without translating it now (Qt's QT_TR_NOOP).

    For labels kept in tables and translated later with ``tr(label)``: the extractor
    (scripts/i18n.py) collects the literal argument of ``tr_noop("...")``.
    """
    return text


def current_locale() -> str:
    """The locale to translate to: ``TERRAIN_MOBILITY_LOCALE``, else the QGIS user locale
    (``locale/userLocale`` when set), else the system locale (e.g. ``LANG=fi_FI.UTF-8``)."""
    env = os.environ.get("TERRAIN_MOBILITY_LOCALE")
    if env:
        return env
    value = QSettings().value("locale/userLocale", "")
    if isinstance(value, str) and value:
        return value
    return QLocale.system().name()


def install_translator(locale: str = None):
    """Load ``i18n/terrain_mobility_<lang>.qm`` for the locale; return the translator or None."""
    locale = (locale or current_locale() or "en")[:2]
    path = os.path.join(I18N_DIR, f"terrain_mobility_{locale}.qm")
    if not os.path.exists(path):
        return None
    translator = QTranslator()
    if not translator.load(path):
        return None
    QCoreApplication.installTranslator(translator)
    _installed.append(translator)  # keep a reference: Qt does not own it
    return translator


def remove_translators():
    while _installed:
        QCoreApplication.removeTranslator(_installed.pop())


def reinstall_translator(locale: str = None):
    """Replace the plugin's translator by the one for ``locale`` (tests, locale switches).

    Strings built when an algorithm instance is created (parameter labels) follow the new
    locale for instances created afterwards (``alg.create()``); names and help are
    translated on each call.
    """
    remove_translators()
    return install_translator(locale)
