#pragma once

#include <QFormLayout>
#include <QLabel>
#include <QLayout>
#include <QString>
#include <QWidget>

namespace swarmtrack {

// A form row whose field is a layout (an edit with a Browse button, two spin
// boxes). QFormLayout::addRow(text, layout) cannot give the label a buddy, so
// its mnemonic would show as a literal '&' ("F&ile:"); here `buddy`, the
// row's first input, takes the label's Alt+key.
inline QLabel* AddFormRow(QFormLayout* form, const QString& text, QLayout* row, QWidget* buddy) {
  auto* label = new QLabel(text);
  label->setBuddy(buddy);
  form->addRow(label, row);
  return label;
}

}  // namespace swarmtrack
