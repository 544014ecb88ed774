#include "handy/trajectory/trajectory.h"

#include <cmath>
#include <limits>

#include "handy/common/angles.h"
#include "handy/common/error.h"

namespace handy {

namespace {

/// Fills what a segment caches: cos and sin of its heading, an easement's knots.
void Prepare(PathSegment* s) {
  s->cos_heading = std::cos(s->heading);
  s->sin_heading = std::sin(s->heading);
  if (s->easement) {
    if (!(s->length > 0.0) || !std::isfinite(s->length)) {
      throw ConfigError("", "an easement needs a finite length > 0 [m]");
    }
    s->knots = ComputeEasementKnots(s->Shape());
  }
}

/// The segment that continues from prev's end (position and heading).
PathSegment ContinueFrom(const PathSegment& prev_in) {
  PathSegment prev = prev_in;
  Prepare(&prev);
  const PathPoint end = Path::SegmentPoint(prev, prev.length, 0);
  PathSegment s;
  s.start = end.position;
  s.heading = end.heading;
  s.cos_heading = end.tangent.x();
  s.sin_heading = end.tangent.y();
  return s;
}

}  // namespace

Path::Path(std::vector<PathSegment> segments) : segments_(std::move(segments)) {
  length_ = 0.0;
  for (auto& s : segments_) {
    s.s_begin = length_;
    Prepare(&s);
    length_ += s.length;
  }
}

PathSegment Path::Next(const PathSegment& prev, double curvature, double length) {
  PathSegment s = ContinueFrom(prev);
  s.curvature = curvature;
  s.length = length;
  return s;
}

PathSegment Path::NextEasement(const PathSegment& prev, double end_curvature, double length) {
  PathSegment s = ContinueFrom(prev);
  s.easement = true;
  s.curvature = prev.EndCurvature();
  s.end_curvature = end_curvature;
  s.length = length;
  Prepare(&s);
  return s;
}

PathPoint Path::SegmentPoint(const PathSegment& seg, double ls, int index) noexcept {
  PathPoint p;
  p.segment = index;
  if (seg.easement) {
    // sin^2 easement (trajectory/easement.h): heading, curvature and its rate in closed form,
    // the position by quadrature from the nearest knot below.
    const EasementShape e = seg.Shape();
    p.curvature = e.Curvature(ls);
    p.curvature_rate = e.CurvatureRate(ls);
    p.heading = e.Heading(ls);
    p.tangent = Vector2(std::cos(p.heading), std::sin(p.heading));
    p.position = seg.start + EasementDisplacement(e, seg.knots, ls);
    return p;
  }
  p.curvature = seg.curvature;
  p.heading = seg.heading + seg.curvature * ls;
  const Vector2 t0(seg.cos_heading, seg.sin_heading);
  if (seg.curvature == 0.0) {
    p.tangent = t0;
    p.position = seg.start + ls * t0;
  } else {
    // p(s) = p0 + (n(psi0) - n(psi(s))) / kappa, with the starboard normal n = [-sin, cos]:
    // dp/ds = tangent (baselines.md section 3.3).
    p.tangent = Vector2(std::cos(p.heading), std::sin(p.heading));
    const Vector2 n0(-t0.y(), t0.x());
    const Vector2 n1(-p.tangent.y(), p.tangent.x());
    p.position = seg.start + (n0 - n1) / seg.curvature;
  }
  return p;
}

PathPoint Path::At(double s) const noexcept {
  if (segments_.empty()) return {};
  if (s <= 0.0) return SegmentPoint(segments_.front(), 0.0, 0);
  if (s > length_) {  // beyond the end: straight on along the final tangent
    const int last = static_cast<int>(segments_.size()) - 1;
    PathPoint end = SegmentPoint(segments_.back(), segments_.back().length, last);
    end.position += (s - length_) * end.tangent;
    end.curvature = 0.0;
    end.curvature_rate = 0.0;
    return end;
  }
  for (size_t i = 0; i < segments_.size(); ++i) {
    const auto& seg = segments_[i];
    if (s < seg.s_begin + seg.length || i + 1 == segments_.size()) {
      const double ls = s - seg.s_begin;
      return SegmentPoint(seg, ls, static_cast<int>(i));
    }
  }
  return {};
}

int Path::SegmentIndexAt(double s) const noexcept {
  const int n = static_cast<int>(segments_.size());
  for (int i = 0; i < n; ++i) {
    if (s < segments_[static_cast<size_t>(i)].s_begin + segments_[static_cast<size_t>(i)].length) {
      return i;
    }
  }
  return n > 0 ? n - 1 : 0;
}

namespace {

/// Local station of the point of an easement closest to p, in [0, length]: the nearest of the
/// knots, then Newton's method on g(s) = (p - p(s)) . t(s), g'(s) = -1 + kappa(s) (p - p(s)) . n(s)
/// (n the starboard normal), clamped to the easement.
double ProjectOntoEasement(const PathSegment& seg, const Vector2& p) noexcept {
  const double h = seg.length / kEasementKnots;
  int nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= kEasementKnots; ++k) {
    const double d = (seg.start + seg.knots[static_cast<size_t>(k)] - p).squaredNorm();
    if (d < best) {
      best = d;
      nearest = k;
    }
  }
  double ls = nearest == kEasementKnots ? seg.length : nearest * h;
  for (int it = 0; it < 20; ++it) {
    const PathPoint pp = Path::SegmentPoint(seg, ls, 0);
    const Vector2 d = p - pp.position;
    const Vector2 n(-pp.tangent.y(), pp.tangent.x());
    const double g = d.dot(pp.tangent);
    double dg = -1.0 + pp.curvature * d.dot(n);
    if (dg > -0.1) dg = -0.1;  // beyond the centre of curvature: keep stepping along g
    double next = ls - g / dg;
    next = next < 0.0 ? 0.0 : (next > seg.length ? seg.length : next);
    const double step = next - ls;
    ls = next;
    if (std::abs(step) < 1e-14 * (1.0 + seg.length)) break;
  }
  return ls;
}

}  // namespace

PathProjection Path::ProjectOntoSegment(int index, const Vector2& p, bool open_end) const noexcept {
  PathProjection r;
  if (segments_.empty()) return r;
  const int last = static_cast<int>(segments_.size()) - 1;
  index = index < 0 ? 0 : (index > last ? last : index);
  const PathSegment& seg = segments_[static_cast<size_t>(index)];
  double ls;  // local station of the unclamped projection
  if (seg.easement) {
    ls = ProjectOntoEasement(seg, p);
  } else if (seg.curvature == 0.0) {
    ls = (p - seg.start).dot(Vector2(std::cos(seg.heading), std::sin(seg.heading)));
  } else {
    // Centre c = p0 + n(psi0)/kappa; the point at heading psi is c - n(psi)/kappa, so the
    // projection's heading satisfies n(psi) = -sign(kappa) (p - c)/|p - c|.
    const Vector2 n0(-std::sin(seg.heading), std::cos(seg.heading));
    const Vector2 d = p - (seg.start + n0 / seg.curvature);
    const double sg = seg.curvature > 0.0 ? 1.0 : -1.0;
    const double mid = seg.heading + 0.5 * seg.curvature * seg.length;
    if (d.norm() < 1e-12) {
      ls = 0.5 * seg.length;
    } else {
      const double psi = std::atan2(sg * d.x(), -sg * d.y());
      // Unwrap around the arc's middle so the whole arc (and the opposite side) is covered.
      ls = (mid - seg.heading + Ssa(psi - mid)) / seg.curvature;
    }
  }
  const bool extend = open_end && index == last && seg.curvature == 0.0;
  if (ls < 0.0) ls = 0.0;
  if (ls > seg.length && !extend) ls = seg.length;
  const PathPoint pp = SegmentPoint(seg, ls, index);
  r.segment = index;
  r.station = seg.s_begin + ls;
  r.point = pp.position;
  r.heading = pp.heading;
  r.curvature = pp.curvature;
  const Vector2 diff = p - pp.position;
  // along x_e = d·t, cross y_e = d·n with n the starboard normal (baselines.md section 0).
  r.along_track = diff.x() * std::cos(pp.heading) + diff.y() * std::sin(pp.heading);
  r.cross_track = -diff.x() * std::sin(pp.heading) + diff.y() * std::cos(pp.heading);
  return r;
}

PathProjection Path::Project(const Vector2& p, double station_hint) const noexcept {
  const int n = static_cast<int>(segments_.size());
  const int centre = SegmentIndexAt(station_hint);
  PathProjection best;
  double best_dist = std::numeric_limits<double>::infinity();
  for (int i = centre - 1; i <= centre + 1; ++i) {
    if (i < 0 || i >= n) continue;
    const PathProjection c = ProjectOntoSegment(i, p, /*open_end=*/true);
    const double dist = std::hypot(c.along_track, c.cross_track);
    // Strictly nearer wins; at a junction both neighbours give the same point.
    if (dist < best_dist - 1e-12) {
      best = c;
      best_dist = dist;
    }
  }
  return best;
}

PathTrajectory::PathTrajectory(Path path, TimeLaw law, double depth)
    : path_(std::move(path)), law_(law), depth_(depth) {
  RequireNumber("speed", law_.speed, Positive("m/s"));
  RequireNumber("ramp_time", law_.ramp_time, NonNegative("s"));
  RequireNumber("depth", depth_, Finite("m"));
  if (!(path_.length() > 0.0)) throw ConfigError("", "the path has zero length");
  if (!std::isfinite(path_.length())) {
    throw ConfigError("", "the path length overflows (rails, lengths or radius too large)");
  }
  if (!(law_.speed * law_.ramp_time <= path_.length())) {
    throw ConfigError("ramp_time", "the start and stop ramps are longer than the path");
  }
  duration_ = path_.length() / law_.speed + law_.ramp_time;
  if (!std::isfinite(duration_)) {
    throw ConfigError("speed", "the duration of the path at this speed overflows");
  }
}

void PathTrajectory::ArcLength(double t, double* s, double* sd, double* sdd) const noexcept {
  const double U = law_.speed, Ta = law_.ramp_time, L = path_.length();
  if (t >= duration_) {
    if (Ta > 0.0) {  // stopped by the ramp: hold the end
      *s = L;
      *sd = *sdd = 0.0;
    } else {  // constant speed: carry on along the final tangent (Path::At extrapolates)
      *s = U * t;
      *sd = U;
      *sdd = 0.0;
    }
    return;
  }
  if (t <= 0.0) {
    *s = 0.0;
    *sd = Ta > 0.0 ? 0.0 : U;
    *sdd = 0.0;
    return;
  }
  if (Ta <= 0.0) {
    *s = U * t;
    *sd = U;
    *sdd = 0.0;
    return;
  }
  // Quintic smoothstep ramp on the speed (baselines.md section 3.3), mirrored at the end.
  auto ramp = [&](double tau, double* rs, double* rsd, double* rsdd) {
    const double t2 = tau * tau, t3 = t2 * tau, t4 = t3 * tau;
    *rs = U * Ta * (2.5 * t4 - 3.0 * t4 * tau + t4 * t2);
    *rsd = U * (10.0 * t3 - 15.0 * t4 + 6.0 * t4 * tau);
    *rsdd = U / Ta * (30.0 * t2 - 60.0 * t3 + 30.0 * t4);
  };
  if (t < Ta) {
    ramp(t / Ta, s, sd, sdd);
  } else if (t > duration_ - Ta) {
    double rs, rsd, rsdd;
    ramp((duration_ - t) / Ta, &rs, &rsd, &rsdd);
    *s = L - rs;
    *sd = rsd;
    *sdd = -rsdd;
  } else {
    *s = 0.5 * U * Ta + U * (t - Ta);
    *sd = U;
    *sdd = 0.0;
  }
}

Reference PathTrajectory::Evaluate(double t) const noexcept {
  double s, sd, sdd;
  ArcLength(t, &s, &sd, &sdd);
  const PathPoint p = path_.At(s);
  const double c = p.tangent.x(), sn = p.tangent.y();
  Reference r;
  r.arc_length = s;
  r.segment = p.segment;
  r.eta << p.position.x(), p.position.y(), depth_, 0.0, 0.0, p.heading;
  r.eta_dot << sd * c, sd * sn, 0.0, 0.0, 0.0, p.curvature * sd;
  // p_ddot = t sigma_ddot + kappa n sigma_dot^2, psi_ddot = kappa sigma_ddot + kappa' sigma_dot^2
  // (kappa' = dkappa/ds: zero on lines and arcs, where a junction's jump is dropped).
  const double k2 = p.curvature * sd * sd;
  r.eta_ddot << sdd * c - k2 * sn, sdd * sn + k2 * c, 0.0, 0.0, 0.0, p.curvature * sdd;
  if (p.curvature_rate != 0.0) r.eta_ddot(5) += p.curvature_rate * sd * sd;
  return r;
}

std::unique_ptr<PathTrajectory> MakeSeabedScan(const SeabedScanParams& p) {
  ValidateFields(p);
  const bool eased = p.junctions == Junctions::kEased;
  EasedTurn turn;
  if (eased) turn = SolveEasedTurn(2.0 * p.turn_radius, p.easement_length);
  std::vector<PathSegment> segs;
  PathSegment rail;
  rail.start = p.start;
  rail.heading = p.heading;
  rail.length = p.rail_length;
  segs.push_back(rail);
  double sign = p.first_turn_starboard ? 1.0 : -1.0;
  for (int i = 1; i < p.rails; ++i) {
    if (eased) {  // easement, arc (none when the easements meet), easement
      const double kappa = sign * turn.peak_curvature;
      segs.push_back(Path::NextEasement(segs.back(), kappa, turn.easement_length));
      if (turn.arc_length > 0.0) segs.push_back(Path::Next(segs.back(), kappa, turn.arc_length));
      segs.push_back(Path::NextEasement(segs.back(), 0.0, turn.easement_length));
    } else {
      segs.push_back(Path::Next(segs.back(), sign / p.turn_radius, kPi * p.turn_radius));
    }
    segs.push_back(Path::Next(segs.back(), 0.0, p.rail_length));
    sign = -sign;  // alternate turns: a lawnmower
  }
  return std::make_unique<PathTrajectory>(Path(std::move(segs)), TimeLaw{p.speed, p.ramp_time},
                                          p.depth);
}

std::unique_ptr<PathTrajectory> MakeStraightLine(const StraightLineParams& p) {
  ValidateFields(p);
  PathSegment seg;
  seg.start = p.start;
  seg.heading = p.heading;
  seg.length = p.length;
  return std::make_unique<PathTrajectory>(Path({seg}), TimeLaw{p.speed, p.ramp_time}, p.depth);
}

}  // namespace handy
