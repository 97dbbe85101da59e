#pragma once

#include <QString>
#include <QUrl>

#include <filesystem>

namespace augmap {

// A path given by QML as a plain path or a file:// URL, as a filesystem path.
inline std::filesystem::path localPath(const QString& pathOrUrl) {
    const QUrl url(pathOrUrl);
    return (url.isLocalFile() ? url.toLocalFile() : pathOrUrl).toStdString();
}

}  // namespace augmap
