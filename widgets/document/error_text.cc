#include "widgets/document/error_text.h"

#include <QCoreApplication>
#include <QStringList>

namespace swarmtrack {

QString ErrorSummary(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument:
      return QCoreApplication::translate("swarmtrack::ErrorText",
                                         "A value or an option is not valid.");
    case ErrorCode::kFileNotFound:
      return QCoreApplication::translate("swarmtrack::ErrorText",
                                         "The file does not exist or cannot be opened.");
    case ErrorCode::kParse:
      return QCoreApplication::translate("swarmtrack::ErrorText",
                                         "The file is not in the expected format.");
    case ErrorCode::kValidation:
      return QCoreApplication::translate("swarmtrack::ErrorText",
                                         "The file is readable, but its content is not valid.");
    case ErrorCode::kUnsupportedVersion:
      return QCoreApplication::translate("swarmtrack::ErrorText",
                                         "The file was written by a newer version of SwarmTrack.");
    case ErrorCode::kIo:
      return QCoreApplication::translate("swarmtrack::ErrorText",
                                         "Reading or writing the file failed.");
    case ErrorCode::kCancelled:
      return QCoreApplication::translate("swarmtrack::ErrorText", "The operation was cancelled.");
    case ErrorCode::kInternal:
      return QCoreApplication::translate("swarmtrack::ErrorText",
                                         "SwarmTrack hit an internal error. Please report it.");
  }
  return QCoreApplication::translate("swarmtrack::ErrorText", "An unknown error occurred.");
}

QString ErrorLocationText(const ErrorLocation& location, const QString& fallback_file) {
  QStringList parts;
  const QString file =
      location.file.empty() ? fallback_file : QString::fromStdString(location.file);
  if (!file.isEmpty()) parts << file;
  if (location.line > 0) {
    parts << QCoreApplication::translate("swarmtrack::ErrorText", "line %1").arg(location.line);
  }
  if (!location.key.empty()) {
    parts << QCoreApplication::translate("swarmtrack::ErrorText", "field \u201c%1\u201d",
                                         "a key of a YAML/JSON file or a CSV column")
                 .arg(QString::fromStdString(location.key));
  }
  return parts.join(
      QCoreApplication::translate("swarmtrack::ErrorText", ", ", "between parts of a location"));
}

QString ErrorText(const Error& error, const QString& fallback_file) {
  QString text = ErrorSummary(error.code());
  const QString where = ErrorLocationText(error.location(), fallback_file);
  if (!where.isEmpty()) {
    text += '\n' + QCoreApplication::translate("swarmtrack::ErrorText", "Location: %1").arg(where);
  }
  if (!error.message().empty()) {
    text += '\n' + QCoreApplication::translate("swarmtrack::ErrorText", "Details: %1")
                       .arg(QString::fromStdString(error.message()));
  }
  return text;
}

QString ErrorText(const std::exception& error, const QString& fallback_file) {
  if (const auto* core = dynamic_cast<const Error*>(&error)) return ErrorText(*core, fallback_file);
  return QString::fromStdString(error.what());
}

QString StageText(const QString& stage) {
  if (stage == "background") {
    return QCoreApplication::translate("swarmtrack::StageText", "background estimation");
  }
  if (stage == "detect") return QCoreApplication::translate("swarmtrack::StageText", "detection");
  if (stage == "reconstruct") {
    return QCoreApplication::translate("swarmtrack::StageText", "reconstruction");
  }
  if (stage == "render") return QCoreApplication::translate("swarmtrack::StageText", "rendering");
  if (stage == "write") return QCoreApplication::translate("swarmtrack::StageText", "writing");
  return stage;
}

}  // namespace swarmtrack
