#pragma once

#include "core/project/options_json.h"

#include <QString>
#include <QStringList>
#include <QWidget>

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

class QCheckBox;
class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;

namespace swarmtrack {

// A form over a plain options struct (COLMAP-style options with Validate()).
// Each field is bound to one member; the member's value when the field is
// added is its default. After every edit the form writes the values, asks
// the validator for the problems and marks the fields they come from: a
// problem belongs to a field when putting that field back to its default
// (or, for a choice, any other choice) makes the problem go away, so the
// options' own Validate() messages are
// used as they are, without matching their wording. Marked fields turn red
// and carry the message as tooltip; problems no single field explains are
// listed under the form. The members must outlive the form.
class OptionsForm : public QWidget {
  Q_OBJECT

 public:
  using Validator = std::function<std::vector<std::string>()>;

  explicit OptionsForm(QWidget* parent = nullptr);
  ~OptionsForm() override;

  // A bold heading over the fields that follow.
  void addSection(const QString& title);
  // Numbers are typed into line edits, so that any value can be entered and
  // the options' Validate() decides; text that is no number marks the field.
  QLineEdit* addDouble(const QString& key, const QString& label, const QString& tooltip,
                       double* value);
  QLineEdit* addInt(const QString& key, const QString& label, const QString& tooltip, int* value);
  QCheckBox* addBool(const QString& key, const QString& label, const QString& tooltip, bool* value);
  // An enum member shown as a list of (text, value) choices.
  template <typename Enum>
  QComboBox* addChoice(const QString& key, const QString& label, const QString& tooltip,
                       Enum* value, const std::vector<std::pair<QString, Enum>>& choices);

  // A field for every entry of an options table (core/project/options_json.h)
  // that has a GUI label, bound to that member of *options, under its
  // section's heading (not repeated when the form's last heading has the same
  // title). Labels, tooltips, headings and choices are translated in the
  // context "Options". Nested tables are left out. *options must outlive the form.
  template <typename Options>
  void addTable(const OptionsTable<Options>& table, Options* options);

  void setValidator(Validator validator);
  // Re-validates, e.g. when something outside the form changed (the rig).
  void revalidate();
  // Puts every field back to its default.
  void resetToDefaults();
  // Shows the members' current values, after they were set from outside.
  void reload();
  void setFieldEnabled(const QString& key, bool enabled);
  // The editor widget of a field (objectName = key), or nullptr.
  QWidget* field(const QString& key) const;
  // Every field's key, in the order the fields were added.
  QStringList keys() const;

  bool isValid() const { return problems_.isEmpty(); }
  // Every current problem, in words.
  const QStringList& problems() const { return problems_; }
  // The problems attributed to one field (empty when it is fine).
  QStringList fieldProblems(const QString& key) const;

 signals:
  void validityChanged(bool valid);
  // A value changed (after validation).
  void edited();

 private:
  struct Field {
    QString key;
    QWidget* editor = nullptr;
    QWidget* label = nullptr;
    QString tooltip;
    // Editor to member; returns an error when the text is no valid value.
    std::function<QString()> read;
    // Member to editor.
    std::function<void()> write;
    // Exchanges the member with the stored default (called twice restores).
    std::function<void()> swap_default;
    // Copies the default into the member.
    std::function<void()> reset;
    // Choice fields: the number of choices and access by index, so that a
    // problem the default does not solve (e.g. a 3D model on a weak rig) is
    // still put on the field when another choice solves it.
    int choice_count = 0;
    std::function<int()> get_choice;
    std::function<void(int)> set_choice;
    QStringList problems;
  };

  // Translated in the context of the options tables.
  static QString tableText(const char* text);

  QComboBox* addChoiceField(const QString& key, const QString& label, const QString& tooltip,
                            const QStringList& texts, std::function<int()> get,
                            std::function<void(int)> set);
  void addField(Field field, const QString& label);
  void validate();
  void markField(Field& field);

  QFormLayout* layout_ = nullptr;
  QLabel* general_problems_ = nullptr;
  QString last_section_;
  std::vector<Field> fields_;
  Validator validator_;
  QStringList problems_;
  bool valid_ = true;
  bool writing_ = false;
};

// A parameters panel: an OptionsForm in a scroll area over a button row
// (Defaults, Run). Run is enabled only while the form is valid and no run
// goes; it emits runRequested().
class OptionsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit OptionsPanel(QWidget* parent = nullptr);

  OptionsForm* form() const { return form_; }
  QPushButton* runButton() const { return run_; }
  // While a run goes the form is read-only and Run is disabled.
  void setRunning(bool running);

 signals:
  void runRequested();

 private:
  void updateRunButton();

  OptionsForm* form_ = nullptr;
  QPushButton* run_ = nullptr;
  bool running_ = false;
};

template <typename Enum>
QComboBox* OptionsForm::addChoice(const QString& key, const QString& label, const QString& tooltip,
                                  Enum* value,
                                  const std::vector<std::pair<QString, Enum>>& choices) {
  QStringList texts;
  for (const auto& choice : choices) texts << choice.first;
  auto get = [value, choices] {
    for (size_t i = 0; i < choices.size(); ++i) {
      if (choices[i].second == *value) return static_cast<int>(i);
    }
    return 0;
  };
  auto set = [value, choices](int index) { *value = choices[index].second; };
  return addChoiceField(key, label, tooltip, texts, get, set);
}

template <typename Options>
void OptionsForm::addTable(const OptionsTable<Options>& table, Options* options) {
  for (const auto& field : table.fields()) {
    if (!field.text.label || field.kind == OptionKind::kNested) continue;
    if (field.section && tableText(field.section) != last_section_) {
      addSection(tableText(field.section));
    }
    const QString key = QString::fromStdString(field.key);
    const QString label = tableText(field.text.label);
    const QString tooltip = tableText(field.text.tooltip);
    switch (field.kind) {
      case OptionKind::kNumber:
        addDouble(key, label, tooltip, &(options->*field.number));
        break;
      case OptionKind::kInteger:
        addInt(key, label, tooltip, &(options->*field.integer));
        break;
      case OptionKind::kBoolean:
        addBool(key, label, tooltip, &(options->*field.boolean));
        break;
      case OptionKind::kChoice: {
        QStringList texts;
        for (size_t i = 0; i < field.choice_names.size(); ++i) {
          texts << (i < field.choice_labels.size() ? tableText(field.choice_labels[i])
                                                   : QString::fromStdString(field.choice_names[i]));
        }
        addChoiceField(
            key, label, tooltip, texts,
            [&field, options] { return std::max(0, field.choice_index(*options)); },
            [&field, options](int index) { field.set_choice_index(options, index); });
        break;
      }
      case OptionKind::kNested:
        break;
    }
  }
}

}  // namespace swarmtrack
