// The form made from an options table has one editor per labelled field,
// bound to that field: an edit in the form changes the option, and the
// option's value shows in the form.
#include "widgets/panels/options_form.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <gtest/gtest.h>

namespace swarmtrack {
namespace {

// Edits the field's editor to another value, as a person would.
template <typename Options>
void EditField(QWidget* editor, const typename OptionsTable<Options>::Field& field,
               const Options& options) {
  switch (field.kind) {
    case OptionKind::kNumber: {
      auto* edit = qobject_cast<QLineEdit*>(editor);
      ASSERT_NE(edit, nullptr);
      edit->setText(QString::number(options.*field.number + 0.5));
      emit edit->textEdited(edit->text());
      break;
    }
    case OptionKind::kInteger: {
      auto* edit = qobject_cast<QLineEdit*>(editor);
      ASSERT_NE(edit, nullptr);
      edit->setText(QString::number(options.*field.integer + 1));
      emit edit->textEdited(edit->text());
      break;
    }
    case OptionKind::kBoolean: {
      auto* box = qobject_cast<QCheckBox*>(editor);
      ASSERT_NE(box, nullptr);
      box->setChecked(!box->isChecked());
      break;
    }
    case OptionKind::kChoice: {
      auto* combo = qobject_cast<QComboBox*>(editor);
      ASSERT_NE(combo, nullptr);
      ASSERT_EQ(combo->count(), static_cast<int>(field.choice_names.size()));
      combo->setCurrentIndex((combo->currentIndex() + 1) % combo->count());
      break;
    }
    case OptionKind::kNested:
      break;
  }
}

template <typename Options>
void CheckTable(const OptionsTable<Options>& table) {
  Options options;
  OptionsForm form;
  form.addTable(table, &options);
  QStringList expected;
  for (const auto& field : table.fields()) {
    if (field.text.label && field.kind != OptionKind::kNested) {
      expected << QString::fromStdString(field.key);
    }
  }
  EXPECT_EQ(form.keys(), expected);
  for (const auto& field : table.fields()) {
    if (!field.text.label || field.kind == OptionKind::kNested) continue;
    SCOPED_TRACE(field.key);
    QWidget* editor = form.field(QString::fromStdString(field.key));
    ASSERT_NE(editor, nullptr);
    EXPECT_FALSE(editor->toolTip().isEmpty());
    const Options before = options;
    EditField<Options>(editor, field, options);
    // Exactly this field changed.
    Options expected_options = before;
    const nlohmann::ordered_json changed = field.get(options);
    EXPECT_NE(changed, field.get(before));
    ASSERT_TRUE(field.set(changed, &expected_options, "", "").has_value() == false);
    EXPECT_EQ(table.ToJson(options), table.ToJson(expected_options));
    // Back to the default from outside: the form shows it.
    options = Options();
    form.reload();
    const Options shown = options;
    form.revalidate();
    EXPECT_EQ(table.ToJson(options), table.ToJson(shown));
  }
}

TEST(OptionsFormTable, EveryLabelledFieldIsBoundToItsOption) {
  CheckTable(DetectionOptionsTable());
  CheckTable(ReconstructionOptionsTable());
  CheckTable(ReconstructionRunOptionsTable());
  CheckTable(RunCheckOptionsTable());
}

TEST(OptionsFormTable, SectionsAreNotRepeated) {
  ReconstructionRunOptions run;
  OptionsForm form;
  form.addSection("Method");
  form.addTable(ReconstructionRunOptionsTable(), &run);
  form.addTable(ReconstructionOptionsTable(), &run.joint);
  int method_headings = 0;
  for (QLabel* label : form.findChildren<QLabel*>()) {
    if (label->text() == "<b>Method</b>") ++method_headings;
  }
  EXPECT_EQ(method_headings, 1);
}

}  // namespace
}  // namespace swarmtrack

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
