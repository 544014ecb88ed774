// Errors raised at setup time (never in the control or simulation step, which return a
// status instead). A ConfigError carries the key it is about in the core's own words: the
// field of the parameters the throwing constructor or function was given ("lookahead",
// "K[2]", "thrusters[1].direction"), or of another input it was given (its subject: the
// vehicle, the trajectory). The io layer adds the file's section ("controller.lookahead")
// in one place (src/io/builder.cc), so that the user reads "FILE: KEY: what was expected".
#pragma once

#include <stdexcept>
#include <string>

namespace handy {

/// What a ConfigError's key is a field of.
enum class ConfigSubject {
  kParams,      ///< the parameters of the constructor or function that threw
  kVehicle,     ///< the vehicle it was given (VehicleParams)
  kTrajectory,  ///< the trajectory or path it was given
};

class ConfigError : public std::invalid_argument {
 public:
  ConfigError(std::string key, const std::string& message,
              ConfigSubject subject = ConfigSubject::kParams)
      : std::invalid_argument(key.empty() ? message : key + ": " + message),
        key_(std::move(key)),
        message_(message),
        subject_(subject) {}
  /// Dotted key within the subject, e.g. "thrusters[2].direction" (may be empty).
  const std::string& key() const noexcept { return key_; }
  /// The message without the key.
  const std::string& message() const noexcept { return message_; }
  ConfigSubject subject() const noexcept { return subject_; }

 private:
  std::string key_;
  std::string message_;
  ConfigSubject subject_;
};

}  // namespace handy
