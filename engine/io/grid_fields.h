#pragma once

// Internal to engine/io: the grid fields shared by the session and OccupancyGrid JSON readers,
// read with the engine's typed JSON reader (core/json_fields.h).

#include <nlohmann/json.hpp>

#include "core/json_fields.h"
#include "grid/grid_info.h"

namespace augmap::json_fields {

// Members "width" and "height" of obj: whole numbers 0..kMaxGridSide (even when the other is
// 0) whose product is at most kMaxIoCells (checked without overflow). Sets width and height.
void gridSize(const nlohmann::json& obj, const Where& where, int& width, int& height);
// Throws "<where>: <GridInfo::geometryError()>" for a geometry no grid may have (a resolution of
// 1e-300, an origin of 1e300, ...).
void geometry(const GridInfo& g, const Where& where);

}  // namespace augmap::json_fields
