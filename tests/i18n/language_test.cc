// The interface language: the catalogues built into the binary really
// translate the main window, Qt's own texts follow, the preferences store
// the choice, and the toolbar and icons are in place.
#include "app/language.h"

#include "app/main_window.h"
#include "app/preferences_dialog.h"
#include "widgets/document/error_text.h"
#include "widgets/scene/vtk_view_widget.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QMap>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QToolBar>
#include <gtest/gtest.h>

#include <memory>

namespace swarmtrack {
namespace {

// Top-level menu titles by the menus' object names.
QMap<QString, QString> MenuTitles(const QString& language) {
  InstallTranslators(language);
  MainWindow window;
  QMap<QString, QString> titles;
  for (QAction* action : window.menuBar()->actions()) {
    if (QMenu* menu = action->menu()) titles.insert(menu->objectName(), menu->title());
  }
  return titles;
}

class LanguageTest : public ::testing::Test {
 protected:
  void TearDown() override { InstallTranslators("en"); }
};

TEST_F(LanguageTest, CataloguesAreBuiltIn) {
  const QStringList languages = AvailableLanguages();
  EXPECT_TRUE(languages.contains("en"));
  EXPECT_TRUE(languages.contains("de"));
  EXPECT_TRUE(languages.contains("zh_CN"));
  EXPECT_EQ(LanguageDisplayName("de"), "Deutsch");
  EXPECT_EQ(LanguageDisplayName("zh_CN"), QString::fromUtf8("简体中文"));
  EXPECT_EQ(LanguageDisplayName("en"), "English");
  EXPECT_TRUE(languages.contains(SystemLanguage())) << SystemLanguage().toStdString();
}

// English needs a catalogue for its plurals only.
TEST_F(LanguageTest, EnglishPluralForms) {
  InstallTranslators("en");
  const char* context = "swarmtrack::MainWindow";
  EXPECT_EQ(QCoreApplication::translate(context, "%n frame(s)", nullptr, 1), "1 frame");
  EXPECT_EQ(QCoreApplication::translate(context, "%n frame(s)", nullptr, 25), "25 frames");
  InstallTranslators("de");
  EXPECT_EQ(QCoreApplication::translate(context, "%n frame(s)", nullptr, 1), "1 Frame");
  EXPECT_EQ(QCoreApplication::translate(context, "%n frame(s)", nullptr, 25), "25 Frames");
  InstallTranslators("zh_CN");
  EXPECT_EQ(QCoreApplication::translate(context, "%n frame(s)", nullptr, 25),
            QString::fromUtf8("25 帧"));
}

TEST_F(LanguageTest, GermanMenuTitles) {
  const QMap<QString, QString> titles = MenuTitles("de");
  EXPECT_EQ(titles.value("FileMenu"), "&Datei");
  EXPECT_EQ(titles.value("EditMenu"), "&Bearbeiten");
  EXPECT_EQ(titles.value("ViewMenu"), "&Ansicht");
  EXPECT_EQ(titles.value("ToolsMenu"), "&Werkzeuge");
  EXPECT_EQ(titles.value("HelpMenu"), "&Hilfe");
}

TEST_F(LanguageTest, ChineseMenuTitles) {
  const QMap<QString, QString> titles = MenuTitles("zh_CN");
  EXPECT_EQ(titles.value("FileMenu"), QString::fromUtf8("文件(&F)"));
  EXPECT_EQ(titles.value("EditMenu"), QString::fromUtf8("编辑(&E)"));
  EXPECT_EQ(titles.value("ViewMenu"), QString::fromUtf8("视图(&V)"));
  EXPECT_EQ(titles.value("ToolsMenu"), QString::fromUtf8("工具(&T)"));
  EXPECT_EQ(titles.value("HelpMenu"), QString::fromUtf8("帮助(&H)"));
}

// Menus the other parts of the window add (a Tracks menu, say) are
// translated too: no top-level title stays English.
TEST_F(LanguageTest, EveryMenuTitleIsTranslated) {
  const QMap<QString, QString> english = MenuTitles("en");
  EXPECT_EQ(english.value("FileMenu"), "&File");
  for (const char* language : {"de", "zh_CN"}) {
    const QMap<QString, QString> translated = MenuTitles(language);
    EXPECT_EQ(translated.keys(), english.keys());
    for (auto it = english.begin(); it != english.end(); ++it) {
      // German keeps some words ("Tracks"); Chinese changes every title.
      if (QString(language) == "zh_CN") {
        EXPECT_NE(translated.value(it.key()), it.value()) << it.key().toStdString();
      }
      EXPECT_FALSE(translated.value(it.key()).isEmpty()) << it.key().toStdString();
    }
  }
}

// The accelerator of an entry: the letter after a single '&'.
QChar Mnemonic(const QString& text) {
  for (int i = 0; i + 1 < text.size(); ++i) {
    if (text[i] != '&') continue;
    if (text[i + 1] != '&') return text[i + 1].toLower();
    ++i;  // "&&" is a literal '&'
  }
  return {};
}

// Entries of one menu that share an accelerator, e.g. "&Datei: s: A | B".
QStringList AcceleratorClashes(const QString& path, const QList<QAction*>& actions) {
  QStringList clashes;
  QMap<QChar, QStringList> texts;
  for (QAction* action : actions) {
    if (action->isSeparator()) continue;
    const QChar mnemonic = Mnemonic(action->text());
    if (!mnemonic.isNull()) texts[mnemonic] << action->text();
    if (action->menu()) {
      clashes << AcceleratorClashes(path + " > " + action->text(), action->menu()->actions());
    }
  }
  for (auto it = texts.begin(); it != texts.end(); ++it) {
    if (it.value().size() > 1) clashes << path + ": " + it.key() + ": " + it.value().join(" | ");
  }
  return clashes;
}

// The translations choose their own accelerators: within one menu (and the
// menu bar) no two entries share one.
TEST_F(LanguageTest, TranslatedMenusHaveDistinctAccelerators) {
  for (const char* language : {"de", "zh_CN"}) {
    InstallTranslators(language);
    MainWindow window;
    const QStringList clashes = AcceleratorClashes(language, window.menuBar()->actions());
    EXPECT_TRUE(clashes.isEmpty()) << clashes.join("\n").toStdString();
  }
}

TEST_F(LanguageTest, QtsOwnTextsFollowWhenInstalled) {
  const QString qt_dir = QLibraryInfo::path(QLibraryInfo::TranslationsPath);
  if (!QFileInfo::exists(qt_dir + "/qtbase_de.qm")) {
    GTEST_SKIP() << "Qt's translations (qt6-translations-l10n) are not installed in "
                 << qt_dir.toStdString();
  }
  InstallTranslators("de");
  QDialogButtonBox buttons(QDialogButtonBox::Cancel);
  EXPECT_EQ(buttons.button(QDialogButtonBox::Cancel)->text().remove('&'), "Abbrechen");
  InstallTranslators("en");
  QDialogButtonBox english(QDialogButtonBox::Cancel);
  EXPECT_EQ(english.button(QDialogButtonBox::Cancel)->text().remove('&'), "Cancel");
}

TEST_F(LanguageTest, CoreErrorsReachTheUserTranslated) {
  const Error error(ErrorCode::kParse, "expected a number", ErrorLocation{"rig.yml", 4, "K"});
  InstallTranslators("de");
  EXPECT_EQ(ErrorText(error), QString::fromUtf8("Die Datei hat nicht das erwartete Format.\n"
                                                "Ort: rig.yml, Zeile 4, Feld \u201eK\u201c\n"
                                                "Details: expected a number"));
  InstallTranslators("zh_CN");
  EXPECT_EQ(ErrorText(error), QString::fromUtf8("文件格式不符合要求。\n"
                                                "位置：rig.yml，第 4 行，字段“K”\n"
                                                "详细信息：expected a number"));
}

TEST_F(LanguageTest, PreferencesStoreTheLanguageForTheNextStart) {
  StoreLanguage({});
  PreferencesDialog dialog;
  auto* combo = dialog.findChild<QComboBox*>("LanguageCombo");
  ASSERT_NE(combo, nullptr);
  EXPECT_EQ(dialog.language(), "");  // follows the system until chosen
  EXPECT_EQ(combo->count(), AvailableLanguages().size() + 1);
  combo->setCurrentIndex(combo->findData("zh_CN"));
  dialog.apply();
  EXPECT_EQ(StoredLanguage(), "zh_CN");
  PreferencesDialog reopened;
  EXPECT_EQ(reopened.language(), "zh_CN");
  combo->setCurrentIndex(0);
  dialog.apply();
  EXPECT_EQ(StoredLanguage(), "");
}

TEST_F(LanguageTest, ToolbarPreferencesAndIcon) {
  InstallTranslators("en");
  MainWindow window;
  EXPECT_FALSE(window.windowIcon().isNull());
  auto* preferences = window.findChild<QAction*>("PreferencesAction");
  ASSERT_NE(preferences, nullptr);
  EXPECT_EQ(preferences->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_Comma));
  auto* edit_menu = window.findChild<QMenu*>("EditMenu");
  ASSERT_NE(edit_menu, nullptr);
  EXPECT_TRUE(edit_menu->actions().contains(preferences));

  auto* toolbar = window.findChild<QToolBar*>("MainToolBar");
  ASSERT_NE(toolbar, nullptr);
  const QList<QAction*> actions = toolbar->actions();
  for (int i = 0; i < actions.size(); ++i) {
    QAction* action = actions[i];
    if (action->isSeparator()) {
      // Separators only between groups: never first, last or doubled.
      EXPECT_GT(i, 0);
      EXPECT_LT(i, actions.size() - 1);
      if (i + 1 < actions.size()) {
        EXPECT_FALSE(actions[i + 1]->isSeparator());
      }
      continue;
    }
    EXPECT_FALSE(action->icon().isNull()) << action->objectName().toStdString();
    EXPECT_FALSE(action->text().isEmpty()) << action->objectName().toStdString();
  }
}

}  // namespace
}  // namespace swarmtrack

int main(int argc, char** argv) {
  swarmtrack::VtkViewWidget::SetUpDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SwarmTrackTests");
  // Settings in a fresh folder: the user's stored language plays no part.
  QTemporaryDir config;
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, config.path());
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
