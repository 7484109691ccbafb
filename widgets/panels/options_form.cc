#include "widgets/panels/options_form.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScopedValueRollback>
#include <QScrollArea>
#include <QScrollBar>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace swarmtrack {
namespace {

// A vertical-only scroll area that is never narrower than its form: the
// dock grows to show every field instead of cutting them off at the right.
class FormScrollArea : public QScrollArea {
 public:
  using QScrollArea::QScrollArea;

  QSize minimumSizeHint() const override {
    QSize size = QScrollArea::minimumSizeHint();
    if (widget()) size.setWidth(neededWidth());
    return size;
  }
  QSize sizeHint() const override {
    QSize size = QScrollArea::sizeHint();
    if (widget()) size.setWidth(std::max(neededWidth(), widget()->sizeHint().width()));
    return size;
  }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    // The form's size hints changed (fields added, a language): the dock follows.
    if (watched == widget() && event->type() == QEvent::LayoutRequest) updateGeometry();
    return QScrollArea::eventFilter(watched, event);
  }

 private:
  int neededWidth() const {
    return widget()->minimumSizeHint().width() + verticalScrollBar()->sizeHint().width() +
           2 * frameWidth();
  }
};

constexpr const char* kInvalidStyle = "background-color: #ffd0d0; border: 1px solid #d02020;";

// The member's default, kept beside it: `swap` exchanges member and default
// (twice restores both), `reset` copies the default into the member.
template <typename T>
std::pair<std::function<void()>, std::function<void()>> DefaultOf(T* value) {
  auto stored = std::make_shared<T>(*value);
  return {[value, stored] { std::swap(*value, *stored); }, [value, stored] { *value = *stored; }};
}

QString FormatDouble(double value) { return QString::number(value, 'g', 12); }

}  // namespace

OptionsForm::OptionsForm(QWidget* parent) : QWidget(parent) {
  layout_ = new QFormLayout(this);
  layout_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  // A field that does not fit beside its label goes below it, so long
  // (German) labels narrow the panel's minimum instead of cutting fields off.
  layout_->setRowWrapPolicy(QFormLayout::WrapLongRows);
  general_problems_ = new QLabel(this);
  general_problems_->setObjectName("ProblemsLabel");
  general_problems_->setWordWrap(true);
  general_problems_->setStyleSheet("color: #b01010;");
  general_problems_->hide();
  layout_->addRow(general_problems_);
}

OptionsForm::~OptionsForm() = default;

QString OptionsForm::tableText(const char* text) {
  return QCoreApplication::translate("Options", text);
}

void OptionsForm::addSection(const QString& title) {
  last_section_ = title;
  auto* heading = new QLabel(QStringLiteral("<b>%1</b>").arg(title.toHtmlEscaped()), this);
  layout_->insertRow(layout_->rowCount() - 1, heading);
}

void OptionsForm::addField(Field field, const QString& label) {
  if (auto* edit = qobject_cast<QLineEdit*>(field.editor)) {
    // Room for a value such as 0.000125: a row too narrow for it wraps instead.
    edit->setMinimumWidth(edit->fontMetrics().horizontalAdvance(QString(9, '0')) + 12);
  }
  field.editor->setObjectName(field.key);
  field.editor->setToolTip(field.tooltip);
  auto* label_widget = new QLabel(label, this);
  label_widget->setToolTip(field.tooltip);
  label_widget->setBuddy(field.editor);
  field.label = label_widget;
  layout_->insertRow(layout_->rowCount() - 1, label_widget, field.editor);
  fields_.push_back(std::move(field));
}

QLineEdit* OptionsForm::addDouble(const QString& key, const QString& label, const QString& tooltip,
                                  double* value) {
  auto* edit = new QLineEdit(FormatDouble(*value), this);
  Field field;
  field.key = key;
  field.editor = edit;
  field.tooltip = tooltip;
  field.read = [edit, value] {
    bool ok = false;
    const double parsed = edit->text().trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(parsed)) return tr("'%1' is not a number").arg(edit->text());
    *value = parsed;
    return QString();
  };
  field.write = [edit, value] { edit->setText(FormatDouble(*value)); };
  std::tie(field.swap_default, field.reset) = DefaultOf(value);
  connect(edit, &QLineEdit::textEdited, this, &OptionsForm::validate);
  addField(std::move(field), label);
  return edit;
}

QLineEdit* OptionsForm::addInt(const QString& key, const QString& label, const QString& tooltip,
                               int* value) {
  auto* edit = new QLineEdit(QString::number(*value), this);
  Field field;
  field.key = key;
  field.editor = edit;
  field.tooltip = tooltip;
  field.read = [edit, value] {
    bool ok = false;
    const int parsed = edit->text().trimmed().toInt(&ok);
    if (!ok) return tr("'%1' is not a whole number").arg(edit->text());
    *value = parsed;
    return QString();
  };
  field.write = [edit, value] { edit->setText(QString::number(*value)); };
  std::tie(field.swap_default, field.reset) = DefaultOf(value);
  connect(edit, &QLineEdit::textEdited, this, &OptionsForm::validate);
  addField(std::move(field), label);
  return edit;
}

QCheckBox* OptionsForm::addBool(const QString& key, const QString& label, const QString& tooltip,
                                bool* value) {
  auto* box = new QCheckBox(this);
  box->setChecked(*value);
  Field field;
  field.key = key;
  field.editor = box;
  field.tooltip = tooltip;
  field.read = [box, value] {
    *value = box->isChecked();
    return QString();
  };
  field.write = [box, value] { box->setChecked(*value); };
  std::tie(field.swap_default, field.reset) = DefaultOf(value);
  connect(box, &QCheckBox::toggled, this, &OptionsForm::validate);
  addField(std::move(field), label);
  return box;
}

QComboBox* OptionsForm::addChoiceField(const QString& key, const QString& label,
                                       const QString& tooltip, const QStringList& texts,
                                       std::function<int()> get, std::function<void(int)> set) {
  auto* combo = new QComboBox(this);
  combo->addItems(texts);
  combo->setCurrentIndex(get());
  Field field;
  field.key = key;
  field.editor = combo;
  field.tooltip = tooltip;
  field.read = [combo, set] {
    set(std::max(0, combo->currentIndex()));
    return QString();
  };
  field.write = [combo, get] { combo->setCurrentIndex(get()); };
  auto stored = std::make_shared<int>(get());
  field.swap_default = [get, set, stored] {
    const int current = get();
    set(*stored);
    *stored = current;
  };
  field.reset = [set, stored] { set(*stored); };
  field.choice_count = static_cast<int>(texts.size());
  field.get_choice = get;
  field.set_choice = set;
  connect(combo, &QComboBox::currentIndexChanged, this, &OptionsForm::validate);
  addField(std::move(field), label);
  return combo;
}

void OptionsForm::setValidator(Validator validator) {
  validator_ = std::move(validator);
  validate();
}

void OptionsForm::revalidate() { validate(); }

void OptionsForm::resetToDefaults() {
  {
    QScopedValueRollback<bool> guard(writing_, true);
    for (Field& field : fields_) {
      field.reset();
      field.write();
    }
  }
  validate();
}

void OptionsForm::reload() {
  {
    QScopedValueRollback<bool> guard(writing_, true);
    for (Field& field : fields_) field.write();
  }
  validate();
}

void OptionsForm::setFieldEnabled(const QString& key, bool enabled) {
  for (Field& field : fields_) {
    if (field.key != key) continue;
    field.editor->setEnabled(enabled);
    field.label->setEnabled(enabled);
  }
}

QStringList OptionsForm::keys() const {
  QStringList keys;
  for (const Field& field : fields_) keys.push_back(field.key);
  return keys;
}

QWidget* OptionsForm::field(const QString& key) const {
  for (const Field& field : fields_) {
    if (field.key == key) return field.editor;
  }
  return nullptr;
}

QStringList OptionsForm::fieldProblems(const QString& key) const {
  for (const Field& field : fields_) {
    if (field.key == key) return field.problems;
  }
  return {};
}

void OptionsForm::validate() {
  if (writing_) return;
  problems_.clear();
  for (Field& field : fields_) {
    field.problems.clear();
    const QString error = field.read();
    if (!error.isEmpty()) field.problems << error;
  }
  std::vector<std::string> problems = validator_ ? validator_() : std::vector<std::string>();
  std::vector<bool> explained(problems.size(), false);
  if (!problems.empty()) {
    for (Field& field : fields_) {
      std::vector<bool> solved(problems.size(), false);
      const auto try_value = [&] {
        const std::vector<std::string> without = validator_();
        for (size_t i = 0; i < problems.size(); ++i) {
          if (std::find(without.begin(), without.end(), problems[i]) == without.end()) {
            solved[i] = true;
          }
        }
      };
      field.swap_default();
      try_value();
      field.swap_default();
      if (field.choice_count > 0) {
        const int current = field.get_choice();
        for (int choice = 0; choice < field.choice_count; ++choice) {
          if (choice == current) continue;
          field.set_choice(choice);
          try_value();
        }
        field.set_choice(current);
      }
      for (size_t i = 0; i < problems.size(); ++i) {
        if (!solved[i]) continue;
        field.problems << QString::fromStdString(problems[i]);
        explained[i] = true;
      }
    }
  }
  QStringList general;
  for (size_t i = 0; i < problems.size(); ++i) {
    if (!explained[i]) general << QString::fromStdString(problems[i]);
  }
  for (Field& field : fields_) {
    markField(field);
    problems_ << field.problems;
  }
  problems_ << general;
  problems_.removeDuplicates();
  general_problems_->setText(general.join('\n'));
  general_problems_->setVisible(!general.isEmpty());
  const bool valid = problems_.isEmpty();
  if (valid != valid_) {
    valid_ = valid;
    emit validityChanged(valid);
  }
  emit edited();
}

void OptionsForm::markField(Field& field) {
  const bool bad = !field.problems.isEmpty();
  field.editor->setStyleSheet(bad ? kInvalidStyle : QString());
  field.editor->setToolTip(bad ? field.problems.join('\n') + "\n\n" + field.tooltip
                               : field.tooltip);
  field.label->setStyleSheet(bad ? "color: #b01010;" : QString());
}

OptionsPanel::OptionsPanel(QWidget* parent) : QWidget(parent) {
  auto* scroll = new FormScrollArea(this);
  scroll->setObjectName("OptionsScroll");
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  form_ = new OptionsForm(scroll);
  scroll->setWidget(form_);
  auto* defaults = new QPushButton(tr("&Defaults"), this);
  defaults->setObjectName("DefaultsButton");
  defaults->setToolTip(tr("Put every option back to its default value"));
  run_ = new QPushButton(tr("&Run"), this);
  run_->setObjectName("RunButton");
  run_->setDefault(true);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(defaults);
  buttons->addStretch(1);
  buttons->addWidget(run_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(scroll, 1);
  layout->addLayout(buttons);
  connect(defaults, &QPushButton::clicked, form_, &OptionsForm::resetToDefaults);
  connect(run_, &QPushButton::clicked, this, &OptionsPanel::runRequested);
  connect(form_, &OptionsForm::edited, this, &OptionsPanel::updateRunButton);
  updateRunButton();
}

void OptionsPanel::setRunning(bool running) {
  running_ = running;
  form_->setEnabled(!running);
  updateRunButton();
}

void OptionsPanel::updateRunButton() {
  run_->setEnabled(form_->isValid() && !running_);
  run_->setToolTip(form_->isValid()
                       ? tr("Start the run in the background")
                       : tr("Fix the marked options first:\n%1").arg(form_->problems().join('\n')));
}

}  // namespace swarmtrack
