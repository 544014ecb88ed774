// The vehicles shipped in vehicles/, loaded through the file loader.
#pragma once

#include <memory>
#include <string>

#include "handy/io/vehicle_file.h"
#include "handy/model/vehicle_model.h"
#include "testing/fixtures.h"

namespace handy::testing {

inline std::string VehiclePath(const std::string& file) {
  return std::string(HANDY_SOURCE_DIR) + "/vehicles/" + file;
}

inline VehicleParams LoadShipped(const std::string& file) {
  return io::LoadVehicleFile(VehiclePath(file)).params;
}

inline std::shared_ptr<const VehicleModel> ShippedModel(const std::string& file) {
  return std::make_shared<const VehicleModel>(LoadShipped(file));
}

}  // namespace handy::testing
