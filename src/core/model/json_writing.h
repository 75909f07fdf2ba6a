// SPDX-License-Identifier: MIT
// json_writing.h: what the writers of the file formats (choreography_json.h, checks_json.h) share,
// inside the core: a point as [x, y], the limits as the format writes them, and compact text.
#pragma once

#include "model/choreography.h"

#include <nlohmann/json.hpp>

#include <string>

namespace samba::json_writing {

using nlohmann::ordered_json;

inline ordered_json pointJson(const Point& p) { return ordered_json::array({p.x(), p.y()}); }

inline ordered_json limitsJson(const Limits& limits) {
  return {{"spacing", limits.spacing}, {"speed", limits.speed}, {"acceleration", limits.acceleration}};
}

// Compact text; invalid UTF-8 would be replaced rather than thrown on.
inline std::string dump(const ordered_json& j) {
  return j.dump(-1, ' ', false, ordered_json::error_handler_t::replace);
}

}  // namespace samba::json_writing
