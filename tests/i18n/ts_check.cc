// ts_check: is every catalogue complete and in step with the sources?
//
//   ts_check [--lupdate PATH] [--source-dir DIR] [FILE.ts...]
//
// The defaults are the lupdate and the source tree this build was configured
// with, and every DIR/translations/*.ts.
// Runs lupdate over DIR/app, DIR/widgets, DIR/tools and the options tables into a temporary copy of
// each .ts file, so the catalogues themselves are never touched, then compares: a message of the
// sources missing from the catalogue, an unfinished translation, an entry the sources no longer
// have, and a translation that drops a placeholder (%1, %n) or the accelerator (&X) are each
// printed with their context and source text. Exit status 1 when anything is printed.
#include <QCoreApplication>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QMap>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <algorithm>
#include <iostream>

namespace {

struct Message {
  QString context;
  QString source;
  QString comment;
  QString type;              // "", "unfinished", "vanished" or "obsolete"
  QStringList translations;  // one per plural form
};

QString Key(const Message& message) {
  return message.context + '\x1f' + message.source + '\x1f' + message.comment;
}

bool ReadTs(const QString& path, QMap<QString, Message>* messages, QString* error) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    *error = path + ": cannot open";
    return false;
  }
  QXmlStreamReader xml(&file);
  QString context;
  Message message;
  while (!xml.atEnd()) {
    xml.readNext();
    if (xml.isStartElement()) {
      const auto name = xml.name();
      if (name == QLatin1String("name")) {
        context = xml.readElementText();
      } else if (name == QLatin1String("message")) {
        message = Message{context, {}, {}, {}, {}};
      } else if (name == QLatin1String("source")) {
        message.source = xml.readElementText();
      } else if (name == QLatin1String("comment")) {
        message.comment = xml.readElementText();
      } else if (name == QLatin1String("translation")) {
        message.type = xml.attributes().value("type").toString();
        // Plural forms are <numerusform> children; otherwise the text itself.
        QString text;
        while (!xml.atEnd()) {
          xml.readNext();
          if (xml.isCharacters()) text += xml.text();
          if (xml.isStartElement() && xml.name() == QLatin1String("numerusform")) {
            message.translations << xml.readElementText();
          }
          if (xml.isEndElement() && xml.name() == QLatin1String("translation")) break;
        }
        if (message.translations.isEmpty()) message.translations << text;
      }
    } else if (xml.isEndElement() && xml.name() == QLatin1String("message")) {
      messages->insert(Key(message), message);
    }
  }
  if (xml.hasError()) {
    *error = QStringLiteral("%1:%2: %3").arg(path).arg(xml.lineNumber()).arg(xml.errorString());
    return false;
  }
  return true;
}

// %1..%99, %L1 and %n, as a sorted list.
QStringList Placeholders(const QString& text) {
  static const QRegularExpression pattern("%L?(\\d+|n)");
  QStringList found;
  for (auto it = pattern.globalMatch(text); it.hasNext();) found << it.next().captured(1);
  found.sort();
  found.removeDuplicates();
  return found;
}

// A single & before a letter or digit marks the accelerator; && is a literal &.
bool HasAccelerator(const QString& text) {
  for (int i = 0; i + 1 < text.size(); ++i) {
    if (text[i] != '&') continue;
    if (text[i + 1] == '&') {
      ++i;
    } else if (text[i + 1].isLetterOrNumber()) {
      return true;
    }
  }
  return false;
}

QStringList TranslatableSources(const QString& source_dir) {
  QStringList files;
  for (const char* folder : {"app", "widgets", "tools"}) {
    QDirIterator it(source_dir + '/' + folder, {"*.cc", "*.h"}, QDir::Files,
                    QDirIterator::Subdirectories);
    while (it.hasNext()) {
      const QString file = it.next();
      if (!file.endsWith("_test.cc")) files << file;
    }
  }
  // The options tables' GUI texts (SWARMTRACK_TR, context "Options").
  files << source_dir + "/core/project/options_json.cc";
  files.sort();
  return files;
}

int Fail(const QString& message) {
  std::cerr << "ts_check: " << message.toStdString() << "\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QStringList args = app.arguments().mid(1);
  QString lupdate = SWARMTRACK_LUPDATE;
  QString source_dir = SWARMTRACK_SOURCE_DIR;
  QStringList ts_files;
  for (int i = 0; i < args.size(); ++i) {
    if (args[i] == "--lupdate" && i + 1 < args.size()) {
      lupdate = args[++i];
    } else if (args[i] == "--source-dir" && i + 1 < args.size()) {
      source_dir = args[++i];
    } else if (args[i].endsWith(".ts")) {
      ts_files << args[i];
    } else {
      return Fail("unknown argument '" + args[i] +
                  "'; usage: ts_check [--lupdate PATH] [--source-dir DIR] [FILE.ts...]");
    }
  }
  if (ts_files.isEmpty()) {
    const QDir dir(source_dir + "/translations");
    for (const QString& name : dir.entryList({"*.ts"}, QDir::Files)) ts_files << dir.filePath(name);
    if (ts_files.isEmpty()) return Fail("no .ts files in " + dir.path());
  }

  QTemporaryDir temp;
  if (!temp.isValid()) return Fail("cannot create a temporary directory");
  QFile list(temp.filePath("sources.lst"));
  if (!list.open(QIODevice::WriteOnly | QIODevice::Text)) return Fail("cannot write the list");
  for (const QString& file : TranslatableSources(source_dir)) list.write((file + '\n').toUtf8());
  list.close();

  int problems = 0;
  for (const QString& ts : ts_files) {
    const QString copy = temp.filePath(QFileInfo(ts).fileName());
    QFile::remove(copy);
    if (!QFile::copy(ts, copy)) return Fail(ts + ": cannot copy to " + copy);
    QFile::setPermissions(copy, QFile::ReadOwner | QFile::WriteOwner);
    QProcess process;
    QStringList lupdate_args = {"-silent",
                                "-tr-function-alias",
                                "QT_TRANSLATE_NOOP+=SWARMTRACK_TR",
                                "-I",
                                source_dir,
                                "@" + list.fileName(),
                                "-ts",
                                copy};
    // English is the source language: its catalogue holds only plural forms.
    if (ts.endsWith("_en.ts")) lupdate_args.prepend("-pluralonly");
    process.start(lupdate, lupdate_args);
    if (!process.waitForFinished(120000) || process.exitCode() != 0) {
      return Fail(lupdate + " failed on " + ts + ":\n" +
                  QString::fromLocal8Bit(process.readAllStandardError()));
    }
    QMap<QString, Message> before, after;
    QString error;
    if (!ReadTs(ts, &before, &error) || !ReadTs(copy, &after, &error)) return Fail(error);

    auto report = [&](const char* kind, const Message& message, const QString& note = {}) {
      ++problems;
      std::cout << QFileInfo(ts).fileName().toStdString() << ": " << kind << ": ["
                << message.context.toStdString() << "] \"" << message.source.toStdString() << "\""
                << (note.isEmpty() ? "" : " (" + note.toStdString() + ")") << "\n";
    };
    for (const Message& message : after) {
      if (message.type == "vanished" || message.type == "obsolete") {
        report("obsolete, no longer in the sources", message);
        continue;
      }
      if (!before.contains(Key(message))) {
        report("missing from the catalogue", message);
        continue;
      }
      const bool empty = std::any_of(message.translations.begin(), message.translations.end(),
                                     [](const QString& text) { return text.isEmpty(); });
      if (message.type == "unfinished" || empty) {
        report("unfinished", message);
        continue;
      }
      for (const QString& translation : message.translations) {
        if (Placeholders(translation) != Placeholders(message.source)) {
          report("placeholders differ", message, translation);
        } else if (HasAccelerator(message.source) && !HasAccelerator(translation)) {
          report("accelerator (&) missing", message, translation);
        }
      }
    }
    std::cout << QFileInfo(ts).fileName().toStdString() << ": " << after.size()
              << " messages checked\n";
  }
  if (problems > 0) {
    std::cout << problems
              << " problem(s). Run scripts/update-translations, then translate the entries "
                 "above in Qt Linguist or by editing the .ts files.\n";
    return 1;
  }
  return 0;
}
