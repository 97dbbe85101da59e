#pragma once

#include <QByteArray>
#include <QString>

namespace augmap {

// rosbridge's "png" compression of one outgoing message: the UTF-8 JSON text packed into the
// pixels of a near-square RGB image (padded with '\n'), saved as PNG, base64'd, and sent as
// {"op":"png","data":"..."} (roslibjs decodes it with decompressPng).
QString pngCompressedFrame(const QByteArray& json);
// The inverse: the JSON text inside a "png" frame's data (padding '\n' kept). Empty on bad input.
QByteArray pngDecompress(const QByteArray& base64);

}  // namespace augmap
