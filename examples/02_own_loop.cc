// Example 02: the controller in your own loop, without the Simulator and without YAML on the
// hot path. Loads the RSM vehicle file once, builds the H_r controller (yaw compensates sway)
// and the paper's seabed-scanning trajectory, then runs the loop a real-time system would:
// sample the state, evaluate the reference, ControlStep, apply the forces over dt (here the
// plant is PlantRk4Step; on a vehicle it is the water). Nothing in the loop allocates or throws.
//                                                    Usage: 02_own_loop [VEHICLE_FILE]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "handy/control/handy_controller.h"
#include "handy/guidance/kinematic_guidance.h"
#include "handy/io/vehicle_file.h"
#include "handy/sim/plant_step.h"
#include "handy/trajectory/trajectory.h"

int main(int argc, char** argv) {
  using namespace handy;
  const std::string path = argc > 1 ? argv[1] : HANDY_SOURCE_DIR "/vehicles/rsm.yaml";
  std::shared_ptr<const VehicleModel> model;
  std::unique_ptr<HandyController> controller;
  try {  // setup may throw (bad file, design rules of section 4.3); the loop below does not
    model = std::make_shared<const VehicleModel>(io::LoadVehicleFile(path).params);
    HandyControllerParams params;     // Table 1: E = [0.2, 0, 0.2] m, K = Kp = 8, Ki = 2
    params.freed_rotations(5) = 1.0;  // yaw compensates sway: H_r of eq. (22)
    controller = std::make_unique<HandyController>(model, params);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  const auto trajectory = MakeSeabedScan({});  // 3 rails of 10 m, turns of 1.5 m, 0.25 m/s
  const Vector3 E = controller->tracking_point();

  // Start on the reference with E at 2 m depth, moving at the path speed.
  Vector12 x;
  x.head<6>() = BodyPoseFromTrackingPoint(Vector3(0.0, 0.0, 2.0), Vector3::Zero(), E);
  x.tail<6>() << 0.25, 0.0, 0.0, 0.0, 0.0, 0.0;

  const double dt = 0.01;
  const long steps = std::lround(trajectory->duration() / dt);
  ControlOutput out;  // fixed capacity (16 thrusters): no heap, ever
  double peak_position_error = 0.0, peak_thrust = 0.0;
  for (long k = 0; k < steps; ++k) {
    ControlInput in;
    in.t = static_cast<double>(k) * dt;
    in.eta = x.head<6>();
    in.nu = x.tail<6>();
    in.ref = trajectory->Evaluate(in.t);
    controller->Step(in, dt, &out);  // eqs. (12), (14)-(15), (21), then u = B⁺ tau (11)
    x = PlantRk4Step(*model, x, out.tau, Vector3::Zero(), dt);
    if (!x.allFinite()) {
      std::fprintf(stderr, "the state became non-finite at t = %.2f s\n", in.t);
      return 3;
    }
    const Vector6 e = TrackingError(in.ref, in.eta, E);
    peak_position_error = std::max(peak_position_error, e.head<3>().cwiseAbs().maxCoeff());
    peak_thrust = std::max(peak_thrust, out.u.cwiseAbs().maxCoeff());
  }
  std::printf("%ld steps of %.2f s with H_r: peak |e| of E %.2f mm, peak thrust %.2f N\n", steps,
              dt, 1e3 * peak_position_error, peak_thrust);
  return 0;
}
