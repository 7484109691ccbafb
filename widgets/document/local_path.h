#pragma once

#include <QFile>
#include <QString>

#include <string>

namespace swarmtrack {

// A path from a file dialog or the command line as core's std::string path,
// in the file system's encoding (QString::toStdString would assume UTF-8).
inline std::string LocalPath(const QString& path) { return QFile::encodeName(path).toStdString(); }

}  // namespace swarmtrack
