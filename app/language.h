#pragma once

#include <QString>
#include <QStringList>

namespace swarmtrack {

// The language of the user interface. SwarmTrack follows the system locale
// unless Edit > Preferences stored a choice; `swarmtrack --lang NAME`
// overrides both for one run. Names are locale names: "en", "de", "zh_CN".

// "en" plus every language with a catalogue built into the binary.
QStringList AvailableLanguages();

// The language the system locale gets: the catalogue that fits it, else "en".
QString SystemLanguage();

// The language stored in the preferences; empty means "follow the system".
QString StoredLanguage();
void StoreLanguage(const QString& language);

// The language's own name for itself, e.g. "Deutsch" for "de".
QString LanguageDisplayName(const QString& language);

// Installs SwarmTrack's catalogue and, when Qt's translations are installed,
// Qt's own (qtbase) for `language` (empty = the system locale), replacing the
// ones installed before, and makes it QLocale's default. A language without
// a catalogue gets the English one (plural forms only). Needs a
// QCoreApplication; call it before creating widgets.
void InstallTranslators(const QString& language);

}  // namespace swarmtrack
