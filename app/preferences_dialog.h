#pragma once

#include <QDialog>

class QComboBox;
class QMainWindow;

namespace swarmtrack {

// Edit > Preferences: the interface language (stored in QSettings, applied
// when SwarmTrack starts next).
class PreferencesDialog : public QDialog {
  Q_OBJECT

 public:
  explicit PreferencesDialog(QWidget* parent = nullptr);

  // The chosen language: a locale name, or empty for the system's.
  QString language() const;

  // Stores the choice; the dialog calls it on OK.
  void apply() const;

 private:
  QComboBox* language_ = nullptr;
};

// Appends Edit > Preferences... (PreferencesAction, Ctrl+,) to the window's
// menu named "EditMenu".
void AddPreferencesAction(QMainWindow* window);

}  // namespace swarmtrack
