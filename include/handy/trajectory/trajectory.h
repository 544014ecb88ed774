// Reference trajectories eta_d(t) with first and second derivatives in closed form.
//
// A PathTrajectory moves a point along a horizontal path made of straight lines, circular
// arcs and sin^2 easements (trajectory/easement.h) at a constant depth, with yaw tangent to the
// path and unwrapped (continuous), roll and pitch references zero. The seabed-scanning task of
// paper section 2.1 and a straight line are built from it. With semicircular turns (the
// default, `Junctions::kArc`) the yaw-rate reference jumps at each rail/turn junction (its
// derivative, an impulse, is dropped: docs/conventions.md section 4); with eased turns
// (`Junctions::kEased`) curvature and curvature rate are continuous, and so are yaw rate and yaw
// acceleration. After the end, a constant-speed reference carries on straight along the final
// tangent; one with stop ramps holds the final pose.
#pragma once

#include <memory>
#include <vector>

#include "handy/common/field.h"
#include "handy/common/types.h"
#include "handy/trajectory/easement.h"

namespace handy {

/// The reference at one instant: eta_d, its first and second time derivatives (NED, ZYX Euler).
struct Reference {
  Vector6 eta = Vector6::Zero();
  Vector6 eta_dot = Vector6::Zero();
  Vector6 eta_ddot = Vector6::Zero();
  double arc_length = 0.0;  ///< [m] path station sigma(t)
  int segment = 0;          ///< index of the path segment
};

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  /// eta_d(t) and its derivatives; noexcept and allocation-free.
  virtual Reference Evaluate(double t) const noexcept = 0;
  /// [s] the trajectory's own duration.
  virtual double duration() const noexcept = 0;
};

/// A straight line (curvature 0), a circular arc (curvature ±1/R, > 0 turns to starboard,
/// i.e. positive yaw rate) or an easement (curvature from `curvature` to `end_curvature` as
/// sin^2, trajectory/easement.h), starting at `start` with heading `heading` [rad, from north to
/// east].
struct PathSegment {
  Vector2 start = Vector2::Zero();
  double heading = 0.0;
  double curvature = 0.0;                       ///< [1/m] (an easement's: at its start)
  double length = 0.0;                          ///< [m]
  double s_begin = 0.0;                         ///< [m] arc length at the segment's start
  double cos_heading = 1.0, sin_heading = 0.0;  ///< of `heading`; Path's constructor fills them
  bool easement = false;                        ///< an easement rather than a line or an arc
  double end_curvature = 0.0;                   ///< [1/m] an easement's curvature at its end
  /// An easement's quadrature knots (trajectory/easement.h); Path's constructor fills them.
  EasementKnots knots = ZeroEasementKnots();

  /// The easement's shape (meaningful when `easement`).
  EasementShape Shape() const noexcept { return {heading, curvature, end_curvature, length}; }
  /// [1/m] curvature at the segment's end.
  double EndCurvature() const noexcept { return easement ? end_curvature : curvature; }
  /// Whether any part of the segment turns (an arc or an easement).
  bool Turns() const noexcept { return easement || curvature != 0.0; }
};

/// A point of the path: position, tangent heading, curvature and its rate.
struct PathPoint {
  Vector2 position = Vector2::Zero();
  double heading = 0.0;
  Vector2 tangent = Vector2::UnitX();  ///< [cos(heading), sin(heading)]
  double curvature = 0.0;              ///< [1/m]
  double curvature_rate = 0.0;         ///< [1/m^2] dkappa/ds (non-zero only in easements)
  int segment = 0;
};

/// The closest point of a path to a horizontal position, with the path-tangential errors of
/// that position (baselines.md sections 0 and 1.1; MSS crosstrack.m).
struct PathProjection {
  int segment = 0;                  ///< index of the segment projected onto
  double station = 0.0;             ///< [m] arc length of the projected point p_p
  Vector2 point = Vector2::Zero();  ///< [m] p_p (north, east)
  double heading = 0.0;             ///< [rad] tangent heading chi_p at p_p (unwrapped, as the path)
  double curvature = 0.0;           ///< [1/m] curvature at p_p (> 0 turns to starboard)
  /// [m] along-track error (p - p_p)·t; zero in a segment's interior, non-zero only where the
  /// projection is clamped at the path's start (or at the end of a final arc).
  double along_track = 0.0;
  double cross_track = 0.0;  ///< [m] cross-track error (p - p_p)·n, positive to starboard
};

class Path {
 public:
  Path() = default;
  explicit Path(std::vector<PathSegment> segments);
  /// Point at arc length s (s < 0: the start; s > length(): straight on along the end tangent).
  PathPoint At(double s) const noexcept;
  double length() const noexcept { return length_; }
  const std::vector<PathSegment>& segments() const noexcept { return segments_; }

  /// Appends a segment that continues from the current end (tangent continuous).
  static PathSegment Next(const PathSegment& prev, double curvature, double length);
  /// Appends an easement from prev's end curvature to `end_curvature` over `length` (tangent
  /// and curvature continuous).
  static PathSegment NextEasement(const PathSegment& prev, double end_curvature, double length);
  /// Point at local arc length `local_s` of `seg` (uses seg's cached cos/sin of its heading).
  static PathPoint SegmentPoint(const PathSegment& seg, double local_s, int index) noexcept;

  /// Index of the segment that contains arc length s (clamped to the first and last).
  int SegmentIndexAt(double s) const noexcept;
  /// Projection of p onto segment `index`, clamped to the segment; when `open_end` the
  /// projection may run past the segment's end (a final straight line extends straight on, as
  /// At() does). Lines: orthogonal projection; arcs: p_p = c + R (p - c)/|p - c| (baselines.md
  /// section 1.1), at the centre itself the arc's midpoint; easements: Newton's method on
  /// (p - p(s)) . t(s) = 0 from the nearest quadrature knot.
  PathProjection ProjectOntoSegment(int index, const Vector2& p,
                                    bool open_end = false) const noexcept;
  /// Closest-point projection of p onto the segment containing `station_hint` and its two
  /// neighbours, the nearest of the three. The hint (e.g. the target's station) keeps the
  /// projection on the right part of the path where distant parts come close (the rails of a
  /// lawnmower) and lets it pass a junction without jumping. Allocation-free.
  PathProjection Project(const Vector2& p, double station_hint) const noexcept;

 private:
  std::vector<PathSegment> segments_;
  double length_ = 0.0;
};

/// Time law along the path: constant speed U from t = 0, optionally with quintic smooth start
/// and stop ramps of duration ramp_time (baselines.md section 3.3).
struct TimeLaw {
  double speed = 0.25;     ///< [m/s]
  double ramp_time = 0.0;  ///< [s] 0: constant speed from t = 0 (the project's default)
};

class PathTrajectory final : public Trajectory {
 public:
  PathTrajectory(Path path, TimeLaw law, double depth);
  Reference Evaluate(double t) const noexcept override;
  double duration() const noexcept override { return duration_; }
  const Path& path() const noexcept { return path_; }
  double depth() const noexcept { return depth_; }
  const TimeLaw& time_law() const noexcept { return law_; }

  /// sigma(t), sigma_dot(t), sigma_ddot(t).
  void ArcLength(double t, double* s, double* s_dot, double* s_ddot) const noexcept;

 private:
  Path path_;
  TimeLaw law_;
  double depth_;
  double duration_;
};

/// How the rails of a seabed scan meet their turns.
enum class Junctions {
  kArc,    ///< semicircles of turn_radius: the curvature jumps from 0 to 1/R (the paper's turns)
  kEased,  ///< easement, arc, easement (EasedTurn): curvature and its rate continuous
};

/// Seabed scanning (paper section 2.1, Fig. 4; docs/conventions.md section 4). Eased junctions keep
/// the rails, their spacing (2 turn_radius) and the speed; each turn solves its own peak curvature
/// (SolveEasedTurn) and is longer than the semicircle, so the scan takes longer.
struct SeabedScanParams {
  int rails = 3;
  double rail_length = 10.0;  ///< [m]
  double turn_radius = 1.5;   ///< [m] rail spacing is twice this
  Junctions junctions = Junctions::kArc;
  double easement_length = 1.0;     ///< [m] each easement of an eased turn (with kEased)
  double speed = 0.25;              ///< [m/s]
  double depth = 2.0;               ///< [m]
  Vector2 start = Vector2::Zero();  ///< [m] north, east of the first point
  double heading = 0.0;             ///< [rad] direction of the first rail (heading_deg in files)
  bool first_turn_starboard = true;
  double ramp_time = 0.0;  ///< [s]

  /// The fields (common/field.h): the scenario's `trajectory:` map for kind seabed_scan.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rails", &rails, AtLeast(1));
    a->Visit("rail_length", &rail_length, Positive("m"));
    a->Visit("turn_radius", &turn_radius, Positive("m"));
    a->Visit("first_turn", &first_turn_starboard, kFirstTurnNames);
    a->Visit("junctions", &junctions, kJunctionNames);
    a->Visit("easement_length", &easement_length, Positive("m"));
    a->Visit("speed", &speed, Positive("m/s"));
    a->Visit("depth", &depth, Finite("m"));
    a->Visit("start", &start, Finite("m"));
    a->Visit("heading_deg", &heading, Degrees());
    a->Visit("ramp_time", &ramp_time, NonNegative("s"));
  }
  static constexpr std::array<Choice<bool>, 2> kFirstTurnNames = {
      {{true, "starboard"}, {false, "port"}}};
  static constexpr std::array<Choice<Junctions>, 2> kJunctionNames = {
      {{Junctions::kArc, "arc"}, {Junctions::kEased, "eased"}}};
};
/// Throws ConfigError keyed by the field ("rails") on a bad parameter.
std::unique_ptr<PathTrajectory> MakeSeabedScan(const SeabedScanParams& p);

/// One straight rail (the parallel-convergence task of Fig. 6).
struct StraightLineParams {
  double length = 20.0;             ///< [m]
  double speed = 0.25;              ///< [m/s]
  double depth = 2.0;               ///< [m]
  Vector2 start = Vector2::Zero();  ///< [m] north, east
  double heading = 0.0;             ///< [rad] (heading_deg in files)
  double ramp_time = 0.0;           ///< [s]

  /// The fields (common/field.h): the scenario's `trajectory:` map for kind straight_line.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("length", &length, Positive("m"));
    a->Visit("speed", &speed, Positive("m/s"));
    a->Visit("depth", &depth, Finite("m"));
    a->Visit("start", &start, Finite("m"));
    a->Visit("heading_deg", &heading, Degrees());
    a->Visit("ramp_time", &ramp_time, NonNegative("s"));
  }
};
std::unique_ptr<PathTrajectory> MakeStraightLine(const StraightLineParams& p);

}  // namespace handy
