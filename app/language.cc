#include "app/language.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QLocale>
#include <QPointer>
#include <QSettings>
#include <QTranslator>

namespace swarmtrack {
namespace {

constexpr const char* kLanguageKey = "preferences/language";
// qt_add_translations in app/CMakeLists.txt puts the catalogues here.
constexpr const char* kCatalogueDir = ":/i18n";

QPointer<QTranslator> app_translator;
QPointer<QTranslator> qt_translator;

void RemoveTranslator(QPointer<QTranslator>& translator) {
  if (!translator) return;
  QCoreApplication::removeTranslator(translator);
  delete translator;
}

// Loads `catalogue` for `locale` from `dir` and installs it; nullptr when no
// file fits the locale.
QTranslator* LoadTranslator(const QLocale& locale, const QString& catalogue, const QString& dir) {
  auto* translator = new QTranslator(QCoreApplication::instance());
  if (!translator->load(locale, catalogue, "_", dir)) {
    delete translator;
    return nullptr;
  }
  QCoreApplication::installTranslator(translator);
  return translator;
}

}  // namespace

QStringList AvailableLanguages() {
  QStringList languages = {"en"};
  const QStringList files = QDir(kCatalogueDir).entryList({"swarmtrack_*.qm"}, QDir::Files);
  for (const QString& file : files) {
    const QString language = file.mid(QStringLiteral("swarmtrack_").size()).chopped(3);
    if (!languages.contains(language)) languages << language;
  }
  return languages;
}

QString SystemLanguage() {
  const QLocale system = QLocale::system();
  if (system.language() == QLocale::English) return "en";
  QTranslator probe;
  if (!probe.load(system, "swarmtrack", "_", kCatalogueDir)) return "en";
  return QFileInfo(probe.filePath()).completeBaseName().mid(QStringLiteral("swarmtrack_").size());
}

QString StoredLanguage() { return QSettings().value(kLanguageKey).toString(); }

void StoreLanguage(const QString& language) {
  QSettings settings;
  if (language.isEmpty()) {
    settings.remove(kLanguageKey);
  } else {
    settings.setValue(kLanguageKey, language);
  }
}

QString LanguageDisplayName(const QString& language) {
  const QLocale locale(language);
  QString name = locale.nativeLanguageName();
  if (locale.language() == QLocale::English) {
    name = QStringLiteral("English");  // not "American English"
  } else if (locale.language() == QLocale::Chinese) {
    // Tell the script, not the country: "简体中文".
    name = locale.script() == QLocale::TraditionalChineseScript ? QStringLiteral("繁體中文")
                                                                : QStringLiteral("简体中文");
  } else if (!name.isEmpty()) {
    name[0] = name[0].toUpper();  // "Deutsch"
  }
  return name.isEmpty() ? language : name;
}

void InstallTranslators(const QString& language) {
  RemoveTranslator(app_translator);
  RemoveTranslator(qt_translator);
  const QLocale locale = language.isEmpty() ? QLocale::system() : QLocale(language);
  QLocale::setDefault(locale);
  if (locale.language() != QLocale::English) {
    app_translator = LoadTranslator(locale, "swarmtrack", kCatalogueDir);
  }
  if (app_translator) {
    // Qt's dialogs (file dialogs, standard buttons) from qt6-translations-l10n.
    qt_translator =
        LoadTranslator(locale, "qtbase", QLibraryInfo::path(QLibraryInfo::TranslationsPath));
    return;
  }
  // English, also for languages without a catalogue. Its catalogue holds only
  // the plural forms; Qt's own texts stay English too.
  app_translator = LoadTranslator(QLocale(QLocale::English), "swarmtrack", kCatalogueDir);
}

}  // namespace swarmtrack
