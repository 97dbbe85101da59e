#include "rosbridge/png_compression.h"

#include <QBuffer>
#include <QImage>

#include <cmath>
#include <cstring>

namespace augmap {

QString pngCompressedFrame(const QByteArray& json) {
    const auto length = static_cast<double>(json.size());
    // As rosbridge's pngcompression.encode: width = floor(sqrt(n / 3)), height = ceil(n / 3 / w).
    const int width = std::max(1, static_cast<int>(std::floor(std::sqrt(length / 3.0))));
    const int height = std::max(1, static_cast<int>(std::ceil(length / 3.0 / width)));
    QImage image(width, height, QImage::Format_RGB888);
    const qsizetype row = static_cast<qsizetype>(width) * 3;
    for (int y = 0; y < height; ++y) {
        uchar* line = image.scanLine(y);
        const qsizetype start = y * row;
        const qsizetype n = std::clamp<qsizetype>(json.size() - start, 0, row);
        if (n > 0) std::memcpy(line, json.constData() + start, static_cast<std::size_t>(n));
        std::memset(line + n, '\n', static_cast<std::size_t>(row - n));
    }
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return QStringLiteral("{\"op\":\"png\",\"data\":\"") + QString::fromLatin1(png.toBase64()) +
           QStringLiteral("\"}");
}

QByteArray pngDecompress(const QByteArray& base64) {
    QImage image;
    if (!image.loadFromData(QByteArray::fromBase64(base64), "PNG")) return {};
    image = image.convertToFormat(QImage::Format_RGB888);
    QByteArray out;
    out.reserve(static_cast<qsizetype>(image.width()) * image.height() * 3);
    for (int y = 0; y < image.height(); ++y)
        out.append(reinterpret_cast<const char*>(image.constScanLine(y)),
                   static_cast<qsizetype>(image.width()) * 3);
    return out;
}

}  // namespace augmap
