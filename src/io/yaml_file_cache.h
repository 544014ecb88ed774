// What the io module knows of the YamlFileCache (handy/io/yaml_reader.h) beyond its class: the
// period it lives in, for the caches of what is derived from the files it keeps (the vehicle
// files' VehicleSpec, src/io/scenario.cc). Private to the io module.
#pragma once

#include <cstdint>

namespace handy::io::detail {

/// 0 when no YamlFileCache lives; otherwise the number of the period during which one has
/// lived without interruption (a new number each time the first one of a period is made), so
/// that a value derived from a cached file is used in its period only.
uint64_t YamlFileCacheEpoch();

}  // namespace handy::io::detail
