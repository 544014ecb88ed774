// handy.load_scenario, handy.run, handy.run_scenario: the library behind `handy run`
// (include/handy/io/run.h). The simulation runs without the GIL, so Python threads can run
// several scenarios at once; a scenario is only read while it runs.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "handy/io/builder.h"
#include "handy/io/resolved_scenario.h"
#include "handy/io/run.h"
#include "handy/io/scenario.h"
#include "handy/kinematics/kinematics.h"

namespace py = pybind11;

namespace handy::python {
namespace {

/// A run with its timeseries as a table whose columns are those of timeseries.csv.
struct RunRecord {
  io::RunResult result;
  std::vector<std::string> columns;
  Eigen::MatrixXd table;  ///< samples x columns; column-major, so each column is contiguous
};

std::vector<std::string> SplitHeader(const std::string& header) {
  std::vector<std::string> columns;
  size_t begin = 0;
  while (true) {
    const size_t comma = header.find(',', begin);
    columns.push_back(header.substr(begin, comma - begin));
    if (comma == std::string::npos) return columns;
    begin = comma + 1;
  }
}

/// The rows io::WriteTimeseriesCsv writes, as numbers (same order, same values).
Eigen::MatrixXd TimeseriesTable(const io::RunResult& r, Eigen::Index num_columns) {
  Eigen::MatrixXd table(static_cast<Eigen::Index>(r.samples.size()), num_columns);
  std::vector<double> row;
  for (size_t k = 0; k < r.samples.size(); ++k) {
    io::TimeseriesRow(r, r.samples[k], &row);
    for (Eigen::Index c = 0; c < num_columns; ++c)
      table(static_cast<Eigen::Index>(k), c) = row[static_cast<size_t>(c)];
  }
  return table;
}

/// Runs without the GIL: the simulation and the table are pure C++.
std::unique_ptr<RunRecord> RunWithoutGil(const io::Scenario& scenario) {
  auto record = std::make_unique<RunRecord>();
  py::gil_scoped_release release;
  record->result = io::RunScenarioRows(scenario);  // handy run's rows (output.every)
  record->columns = SplitHeader(io::TimeseriesHeader(record->result));
  record->table =
      TimeseriesTable(record->result, static_cast<Eigen::Index>(record->columns.size()));
  return record;
}

}  // namespace

void BindIo(py::module_& m) {
  py::class_<io::Scenario>(m, "Scenario",
                           "A scenario file loaded strictly with its overrides "
                           "(docs/configuration.md). Read-only.")
      .def_readonly("name", &io::Scenario::name)
      .def_readonly("description", &io::Scenario::description)
      .def_property_readonly("file",
                             [](const io::Scenario& s) { return s.source ? s.source->file : ""; })
      .def_property_readonly(
          "vehicle_file", [](const io::Scenario& s) { return s.vehicle.file; },
          "The vehicle file, or '' for an inline vehicle.")
      .def_property_readonly(
          "vehicle", [](const io::Scenario& s) { return VehicleModel(s.vehicle.params); },
          "The scenario's VehicleModel (a copy).")
      .def_property_readonly("controller",
                             [](const io::Scenario& s) { return io::ControllerKind(s.controller); })
      .def_property_readonly(
          "solution",
          [](const io::Scenario& s) { return io::ControllerSolutionName(s.controller); })
      .def_property_readonly(
          "tracking_point",
          [](const io::Scenario& s) -> Vector3 {
            return io::BuildScenario(s).simulator->tracking_point();  // the built controller's
          },
          "[m] E in the body frame, the point whose errors the run logs (builds the scenario).")
      .def_property_readonly(
          "dt", [](const io::Scenario& s) { return s.simulation.dt; }, "[s]")
      .def(
          "resolved_yaml", [](const io::Scenario& s) { return io::ResolvedScenarioYaml(s); },
          "The scenario with every key explicit and the vehicle inline (the scenario.yaml of a "
          "run folder). Raises ValueError like run().")
      .def("__repr__", [](const io::Scenario& s) { return "<handy.Scenario '" + s.name + "'>"; });

  py::class_<RunRecord>(m, "RunResult",
                        "One run: status, metrics (the metrics.json keys) and timeseries "
                        "(the timeseries.csv columns). Arrays are copies.")
      .def_property_readonly("scenario", [](const RunRecord& r) { return r.result.scenario; })
      .def_property_readonly("controller", [](const RunRecord& r) { return r.result.controller; })
      .def_property_readonly("solution", [](const RunRecord& r) { return r.result.solution; })
      .def_property_readonly(
          "status", [](const RunRecord& r) { return std::string(io::StatusName(r.result.status)); },
          "'finished' or 'failed'.")
      .def_property_readonly("finished", [](const RunRecord& r) { return r.result.finished(); })
      .def_property_readonly(
          "message", [](const RunRecord& r) { return r.result.message; },
          "Why the run failed ('t = 12.340 s: w is nan'), else ''.")
      .def_property_readonly(
          "dt", [](const RunRecord& r) { return r.result.dt; }, "[s]")
      .def_property_readonly(
          "tracking_point", [](const RunRecord& r) -> Vector3 { return r.result.tracking_point; },
          "[m] E in the body frame.")
      .def_property_readonly("thruster_names",
                             [](const RunRecord& r) { return r.result.thruster_names; })
      .def_property_readonly(
          "columns", [](const RunRecord& r) { return r.columns; },
          "The timeseries.csv header, in order.")
      .def_property_readonly(
          "metrics",
          [](const RunRecord& r) {
            // Parsed from the very text metrics.json gets, so keys and values are the CLI's.
            return py::module_::import("json").attr("loads")(io::MetricsJson(r.result));
          },
          "dict with the keys and values of metrics.json.")
      .def_property_readonly(
          "timeseries",
          [](const RunRecord& r) {
            py::dict series;
            for (size_t c = 0; c < r.columns.size(); ++c) {
              const auto column = r.table.col(static_cast<Eigen::Index>(c));
              series[py::str(r.columns[c])] =
                  py::array_t<double>(column.size(), column.data());  // copies
            }
            return series;
          },
          "dict column name -> float64 array (one value per row of timeseries.csv: the samples "
          "t_0, t_every, ... and the last, as handy run writes them with output.every; SI "
          "units, angles in rad, saturated as 0/1), the numbers of timeseries.csv.")
      .def_property_readonly("resolved_yaml",
                             [](const RunRecord& r) { return r.result.resolved_yaml; })
      .def_property_readonly("wall_time_s", [](const RunRecord& r) { return r.result.wall_time_s; })
      .def(
          "write",
          [](const RunRecord& r, const std::filesystem::path& out, bool force) {
            py::gil_scoped_release release;
            io::WriteRunFolder(r.result, out, force);
          },
          py::arg("out"), py::arg("force") = false,
          "Writes the run folder (timeseries.csv, metrics.json, scenario.yaml) atomically; a "
          "non-empty folder is refused (ValueError) without force.")
      .def("__repr__", [](const RunRecord& r) {
        return "<handy.RunResult '" + r.result.scenario + "' " + io::StatusName(r.result.status) +
               ", " + std::to_string(r.result.samples.size()) + " samples>";
      });

  m.def("load_scenario", &io::LoadScenario, py::arg("path"),
        py::arg("overrides") = std::vector<std::string>{},
        "Loads a scenario file with KEY=VALUE overrides (as `handy run --set`); raises ValueError "
        "with the CLI's message (file or --set, key, what was expected).");
  m.def("run", &RunWithoutGil, py::arg("scenario"),
        "Simulates a Scenario (without the GIL), keeping the rows handy run writes (output.every; "
        "more rows than output.max_samples is refused before the run, ValueError). Numerical "
        "trouble is not an exception: the result's status is 'failed' and message says when and "
        "what.");
  m.def(
      "run_scenario",
      [](const std::string& path, const std::vector<std::string>& overrides,
         const std::optional<std::filesystem::path>& out, bool force) {
        const io::Scenario scenario = io::LoadScenario(path, overrides);
        if (out) io::CheckOutputFolder(*out, force);  // refuse before a long run, not after
        std::unique_ptr<RunRecord> record = RunWithoutGil(scenario);
        if (out && record->result.finished()) {
          py::gil_scoped_release release;
          io::WriteRunFolder(record->result, *out, force);
        }
        return record;
      },
      py::arg("path"), py::arg("overrides") = std::vector<std::string>{},
      py::arg("out") = py::none(), py::arg("force") = false,
      "load_scenario + run, and with `out` the run folder `handy run --out` writes (only for a "
      "finished run, as the CLI; a failed run writes nothing and returns status 'failed').");
}

}  // namespace handy::python
