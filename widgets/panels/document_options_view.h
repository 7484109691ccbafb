#pragma once

#include "core/project/options_json.h"
#include "widgets/document/document.h"
#include "widgets/panels/options_form.h"

#include <functional>
#include <string>
#include <vector>

namespace swarmtrack {

// Makes an options panel a view of run options that the Document owns. The
// form's fields edit `fields`, which is only their edit buffer: every edit
// whose options pass `validate` goes to the Document through `set`, and the
// Document's options (an opened project, a test, another view) come back
// into the fields through `changed`. An invalid value stays in its field,
// marked, while the Document keeps the last valid one. Compared through the
// options table, so that only real changes mark the project modified.
template <typename Options>
void ViewDocumentOptions(OptionsPanel* panel, Document* document, Options* fields,
                         const OptionsTable<Options>& table,
                         const Options& (Document::*get)() const,
                         void (Document::*set)(const Options&), void (Document::*changed)(),
                         std::function<std::vector<std::string>(const Options&)> validate) {
  const auto differs = [=, &table] {
    return table.ToJson(*fields) != table.ToJson((document->*get)());
  };
  const auto show = [=] {
    if (!differs()) return;
    *fields = (document->*get)();
    panel->form()->reload();
  };
  QObject::connect(panel->form(), &OptionsForm::edited, panel, [=] {
    if (validate(*fields).empty() && differs()) (document->*set)(*fields);
  });
  QObject::connect(document, changed, panel, show);
  show();
}

}  // namespace swarmtrack
