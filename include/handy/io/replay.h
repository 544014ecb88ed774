// The data of the 3-D replay (`handy view`, docs/viewer.md): the run folders of one run or of a
// study read back (timeseries.csv, metrics.json, scenario.yaml) and packed into the viewer's
// HTML page (viewer/), so that the page draws exactly the logged poses.
//
//   const io::Replay replay = io::LoadReplay("out/paper");         // a study or a run folder
//   const std::string html = io::ReplayHtml(page_template, replay);  // one self-contained page
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "handy/io/scenario.h"

namespace handy::io {

/// One run folder read back. Series are row-major per sample, in the units of timeseries.csv.
struct ReplayRun {
  std::string label;             ///< the study's label, or the run folder's name
  std::filesystem::path folder;  ///< the run folder
  std::string controller;        ///< metrics.json "controller" (handy, los, smc, ...)
  std::string solution;          ///< metrics.json "solution" (roll, yaw, none, ...)
  std::string status;            ///< metrics.json "status": finished | failed
  std::string message;           ///< metrics.json "message": why a failed run stopped
  std::string los_integral;      ///< scenario controller.integral of a LOS run (ilos, alos)
  Scenario scenario;             ///< the run's resolved scenario.yaml
  std::vector<std::string> thruster_names;
  std::vector<double> t;           ///< [s] sample times
  std::vector<double> pose;        ///< eta = x, y, z [m], phi, theta, psi [rad]; 6 per sample
  std::vector<double> E;           ///< x_E, y_E, z_E [m] NED; 3 per sample
  std::vector<double> E_d;         ///< x_d, y_d, z_d [m] NED; 3 per sample
  std::vector<double> error;       ///< e_x, e_y, e_z [m], e_phi, e_theta, e_psi [rad]; 6 per sample
  std::vector<double> thrust;      ///< F_<name> [N]; one per thruster per sample
  std::vector<uint8_t> saturated;  ///< 1 where a thruster sits at a finite limit; as `thrust`
  /// E_d along the whole trajectory (x, y, z [m] NED, every kReferenceStep s to the run's
  /// duration), evaluated from the scenario: a run that stopped early still shows all its path.
  std::vector<double> reference;
  double duration = 0.0;  ///< [s] simulation.duration of the scenario

  size_t samples() const noexcept { return t.size(); }
};

/// What `handy view` replays: one run, or the runs of a study in comparison.json's order.
struct Replay {
  std::string kind;         ///< "run" or "study"
  std::string title;        ///< the study's name, or the run's scenario name
  std::string description;  ///< the study's or scenario's description
  std::filesystem::path source;
  std::vector<ReplayRun> runs;
};

/// [s] spacing of ReplayRun::reference.
inline constexpr double kReferenceStep = 0.05;

/// Reads a run folder (timeseries.csv, metrics.json, scenario.yaml) or a study folder
/// (comparison.json and the run folders it lists; runs that could not start are skipped).
/// Throws InputError naming the file, the line or key, what was expected and what was found.
Replay LoadReplay(const std::filesystem::path& dir);

/// Reads one run folder; `label` names it in the replay.
ReplayRun LoadReplayRun(const std::filesystem::path& folder, const std::string& label);

/// The replay as the JSON the page reads (docs/viewer.md, "The data in the page"): metadata
/// as JSON; each series column-major, byte-shuffled, deflated and base64, of little-endian
/// float64 (t, poses, E, E_d, reference), float32 (errors, thrust) or uint8 (saturation).
/// Safe inside an HTML <script> element.
std::string ReplayJson(const Replay& replay);

/// The placeholder of the viewer's page template that ReplayHtml replaces with ReplayJson.
inline constexpr const char* kReplayDataPlaceholder = "@@HANDY_REPLAY_DATA@@";

/// The page: `page_template` (the built viewer, viewer/build.mjs) with its one data placeholder
/// replaced by ReplayJson. Throws std::runtime_error when the template has no placeholder.
std::string ReplayHtml(const std::string& page_template, const Replay& replay);

/// Base64 (RFC 4648, with padding) of `size` bytes.
std::string Base64(const void* data, size_t size);
std::string Base64(const std::vector<unsigned char>& bytes);

/// zlib's compress2 (RFC 1950, what the browser's DecompressionStream("deflate") reads).
std::vector<unsigned char> Deflate(const void* data, size_t size);

}  // namespace handy::io
