#include "grid_fields.h"

#include <cstdint>
#include <string>

#include "io/io_error.h"  // kMaxIoCells

namespace augmap::json_fields {

using nlohmann::json;

void gridSize(const json& obj, const Where& where, int& width, int& height) {
    const std::int64_t w = integer(member(obj, where, "width"), where / "width", 0, kMaxGridSide);
    const std::int64_t h = integer(member(obj, where, "height"), where / "height", 0, kMaxGridSide);
    // Both are below 2^31, so the product cannot overflow 64 bits.
    const auto cells = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
    if (cells > kMaxIoCells)
        fail(where, "width x height = " + std::to_string(w) + " x " + std::to_string(h) + " = " +
                        std::to_string(cells) + " cells exceeds the limit of " +
                        std::to_string(kMaxIoCells));
    width = static_cast<int>(w);
    height = static_cast<int>(h);
}

void geometry(const GridInfo& g, const Where& where) {
    const std::string error = g.geometryError();
    if (!error.empty()) fail(where, error);
}

}  // namespace augmap::json_fields
