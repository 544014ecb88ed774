// The vehicles shipped in vehicles/, loaded through the file loader, for the tests of issue 4.
#pragma once

#include <memory>
#include <string>

#include "handy/io/vehicle_file.h"
#include "handy/model/vehicle_model.h"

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

inline DofMask Mask(std::initializer_list<int> dofs) {
  DofMask m = DofMask::Zero();
  for (int d : dofs) m(d) = 1.0;
  return m;
}

// DOF indices, for readable masks.
inline constexpr int kSurge = 0, kSway = 1, kHeave = 2, kRoll = 3, kPitch = 4, kYaw = 5;

}  // namespace handy::testing
