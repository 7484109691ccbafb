#include "app/preferences_dialog.h"

#include "app/language.h"

#include <QAction>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QKeySequence>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QVBoxLayout>

namespace swarmtrack {

PreferencesDialog::PreferencesDialog(QWidget* parent) : QDialog(parent) {
  setObjectName("PreferencesDialog");
  setWindowTitle(tr("Preferences"));
  language_ = new QComboBox(this);
  language_->setObjectName("LanguageCombo");
  language_->addItem(tr("System Default (%1)").arg(LanguageDisplayName(SystemLanguage())),
                     QString());
  for (const QString& language : AvailableLanguages()) {
    language_->addItem(LanguageDisplayName(language), language);
  }
  const int stored = language_->findData(StoredLanguage());
  language_->setCurrentIndex(stored >= 0 ? stored : 0);

  auto* note =
      new QLabel(tr("The new language is used when SwarmTrack is started next time."), this);
  note->setObjectName("RestartNote");
  note->setWordWrap(true);

  auto* form = new QFormLayout;
  form->addRow(tr("&Language:"), language_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    apply();
    accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(note);
  layout->addStretch(1);
  layout->addWidget(buttons);
}

QString PreferencesDialog::language() const { return language_->currentData().toString(); }

void PreferencesDialog::apply() const { StoreLanguage(language()); }

void AddPreferencesAction(QMainWindow* window) {
  auto* edit_menu = window->findChild<QMenu*>("EditMenu");
  if (!edit_menu) return;
  edit_menu->addSeparator();
  QAction* action = edit_menu->addAction(PreferencesDialog::tr("&Preferences..."));
  action->setObjectName("PreferencesAction");
  action->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Comma));
  action->setMenuRole(QAction::PreferencesRole);
  QObject::connect(action, &QAction::triggered, window, [window] {
    PreferencesDialog dialog(window);
    dialog.exec();
  });
}

}  // namespace swarmtrack
