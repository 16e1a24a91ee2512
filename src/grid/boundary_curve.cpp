#include "grid/boundary_curve.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace wheelsoil {

namespace {

std::string format_point(Point2 p) {
  std::ostringstream s;
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

// Unit normal of a chord on its +y side for a left-to-right chord: (1, 0) -> (0, 1).
Point2 chord_normal(Point2 chord) {
  const double length = std::hypot(chord.x, chord.y);
  return {-chord.y / length, chord.x / length};
}

}  // namespace

double distance(Point2 a, Point2 b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

const char* curve_kind_name(CurveKind kind) {
  switch (kind) {
    case CurveKind::line:
      return "line";
    case CurveKind::sinusoid:
      return "sinusoid";
    case CurveKind::bump:
      return "bump";
    case CurveKind::iso8608:
      return "iso8608";
    case CurveKind::arc:
      return "arc";
    case CurveKind::polyline:
      return "polyline";
    case CurveKind::profile:
      return "profile";
  }
  return "?";
}

BoundaryCurve BoundaryCurve::line(Point2 from, Point2 to) {
  if (distance(from, to) == 0.0)
    throw std::invalid_argument("a line needs two different end points, got " + format_point(from) +
                                " twice");
  BoundaryCurve c;
  c.kind_ = CurveKind::line;
  c.from_ = from;
  c.to_ = to;
  return c;
}

BoundaryCurve BoundaryCurve::sinusoid(Point2 from, Point2 to, double amplitude, double waves) {
  BoundaryCurve c = line(from, to);
  c.kind_ = CurveKind::sinusoid;
  c.amplitude_ = amplitude;
  c.waves_ = waves;
  return c;
}

BoundaryCurve BoundaryCurve::bump(Point2 from, Point2 to, double center_x, double length, double height) {
  BoundaryCurve c = line(from, to);
  if (from.x == to.x) throw std::invalid_argument("a bump needs a chord that is not vertical");
  if (!(length > 0.0)) throw std::invalid_argument("a bump needs a positive length");
  if (!(center_x > std::min(from.x, to.x) && center_x < std::max(from.x, to.x)))
    throw std::invalid_argument("the bump's centre x = " + std::to_string(center_x) + " m is not between the ends");
  c.kind_ = CurveKind::bump;
  c.amplitude_ = height;
  c.bump_start_ = center_x - 0.5 * length;
  c.bump_length_ = length;
  return c;
}

BoundaryCurve BoundaryCurve::iso8608(Point2 from, Point2 to, Iso8608Profile profile) {
  BoundaryCurve c = line(from, to);
  if (from.x == to.x) throw std::invalid_argument("an ISO 8608 profile needs a chord that is not vertical");
  c.kind_ = CurveKind::iso8608;
  c.road_ = std::move(profile);
  return c;
}

BoundaryCurve BoundaryCurve::arc(Point2 center, double radius, double from_deg, double to_deg) {
  if (!(radius > 0.0)) throw std::invalid_argument("an arc needs a positive radius");
  if (from_deg == to_deg) throw std::invalid_argument("an arc needs from_deg != to_deg");
  BoundaryCurve c;
  c.kind_ = CurveKind::arc;
  c.center_ = center;
  c.radius_ = radius;
  c.from_rad_ = from_deg * std::numbers::pi / 180.0;
  c.to_rad_ = to_deg * std::numbers::pi / 180.0;
  return c;
}

BoundaryCurve BoundaryCurve::polyline(std::vector<Point2> points) {
  if (points.size() < 2) throw std::invalid_argument("a polyline needs at least 2 points");
  BoundaryCurve c;
  c.kind_ = CurveKind::polyline;
  c.arc_length_.assign(points.size(), 0.0);
  for (std::size_t k = 1; k < points.size(); ++k) {
    const double step = distance(points[k - 1], points[k]);
    if (step == 0.0)
      throw std::invalid_argument("polyline points " + std::to_string(k - 1) + " and " +
                                  std::to_string(k) + " coincide at " + format_point(points[k]));
    c.arc_length_[k] = c.arc_length_[k - 1] + step;
  }
  const double total = c.arc_length_.back();
  for (double& s : c.arc_length_) s /= total;
  c.arc_length_.back() = 1.0;
  c.points_ = std::move(points);
  return c;
}

BoundaryCurve BoundaryCurve::profile(const std::filesystem::path& csv_file) {
  std::ifstream in(csv_file);
  if (!in) throw std::runtime_error("cannot read profile file '" + csv_file.string() + "'");
  std::vector<Point2> points;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    Point2 p;
    if (!(fields >> p.x >> p.y)) {
      if (points.empty() && line.find_first_of("xXyY") != std::string::npos) continue;  // header
      throw std::runtime_error(csv_file.string() + ":" + std::to_string(line_number) +
                               ": expected two numbers x, y, found '" + line + "'");
    }
    points.push_back(p);
  }
  if (points.size() < 2)
    throw std::runtime_error("profile file '" + csv_file.string() + "' holds " +
                             std::to_string(points.size()) +
                             " points; at least 2 (columns x, y) are needed");
  BoundaryCurve c;
  try {
    c = polyline(std::move(points));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("profile file '" + csv_file.string() + "': " + e.what());
  }
  c.kind_ = CurveKind::profile;
  c.source_ = csv_file.string();
  return c;
}

Point2 BoundaryCurve::point(double t) const {
  const double s = local_parameter(std::clamp(t, 0.0, 1.0));
  switch (kind_) {
    case CurveKind::line:
      return from_ + s * (to_ - from_);
    case CurveKind::sinusoid: {
      const Point2 chord = to_ - from_;
      const double bulge = amplitude_ * (1.0 - std::cos(2.0 * std::numbers::pi * waves_ * s));
      return from_ + s * chord + bulge * chord_normal(chord);
    }
    case CurveKind::bump: {
      const Point2 chord = to_ - from_;
      const double u = (from_.x + s * chord.x - bump_start_) / bump_length_;  // 0..1 across the bump
      const double rise = u > 0.0 && u < 1.0 ? 0.5 * amplitude_ * (1.0 - std::cos(2.0 * std::numbers::pi * u)) : 0.0;
      return from_ + s * chord - rise * chord_normal(chord);
    }
    case CurveKind::iso8608: {
      const Point2 chord = to_ - from_;
      return from_ + s * chord - road_.elevation(from_.x + s * chord.x) * chord_normal(chord);
    }
    case CurveKind::arc: {
      const double a = from_rad_ + s * (to_rad_ - from_rad_);
      return {center_.x + radius_ * std::cos(a), center_.y + radius_ * std::sin(a)};
    }
    case CurveKind::polyline:
    case CurveKind::profile: {
      const auto it = std::upper_bound(arc_length_.begin(), arc_length_.end(), s);
      const std::size_t k = std::min<std::size_t>(
          std::size_t(std::max<std::ptrdiff_t>(it - arc_length_.begin(), 1)), points_.size() - 1);
      const double w = (s - arc_length_[k - 1]) / (arc_length_[k] - arc_length_[k - 1]);
      return points_[k - 1] + w * (points_[k] - points_[k - 1]);
    }
  }
  return {};
}

Point2 BoundaryCurve::derivative(double t) const {
  const double s = local_parameter(std::clamp(t, 0.0, 1.0));
  const double sign = reversed_ ? -1.0 : 1.0;  // d s / d t
  Point2 d{};
  switch (kind_) {
    case CurveKind::line:
      d = to_ - from_;
      break;
    case CurveKind::sinusoid: {
      const Point2 chord = to_ - from_;
      const double w = 2.0 * std::numbers::pi * waves_;
      d = chord + (amplitude_ * w * std::sin(w * s)) * chord_normal(chord);
      break;
    }
    case CurveKind::bump: {
      const Point2 chord = to_ - from_;
      const double u = (from_.x + s * chord.x - bump_start_) / bump_length_;
      const double w = 2.0 * std::numbers::pi;
      const double slope = u > 0.0 && u < 1.0 ? 0.5 * amplitude_ * w * std::sin(w * u) * chord.x / bump_length_ : 0.0;
      d = chord - slope * chord_normal(chord);
      break;
    }
    case CurveKind::iso8608: {
      const Point2 chord = to_ - from_;
      d = chord - (road_.slope(from_.x + s * chord.x) * chord.x) * chord_normal(chord);
      break;
    }
    case CurveKind::arc: {
      const double a = from_rad_ + s * (to_rad_ - from_rad_);
      const double da = to_rad_ - from_rad_;
      d = {-radius_ * std::sin(a) * da, radius_ * std::cos(a) * da};
      break;
    }
    case CurveKind::polyline:
    case CurveKind::profile: {
      const auto it = std::upper_bound(arc_length_.begin(), arc_length_.end(), s);
      const std::size_t k = std::min<std::size_t>(
          std::size_t(std::max<std::ptrdiff_t>(it - arc_length_.begin(), 1)), points_.size() - 1);
      d = (1.0 / (arc_length_[k] - arc_length_[k - 1])) * (points_[k] - points_[k - 1]);
      break;
    }
  }
  return sign * d;
}

BoundaryCurve BoundaryCurve::reversed() const {
  BoundaryCurve c = *this;
  c.reversed_ = !reversed_;
  return c;
}

std::vector<Point2> BoundaryCurve::sample(int segments) const {
  std::vector<Point2> out;
  if (kind_ == CurveKind::polyline || kind_ == CurveKind::profile) {
    out = points_;
    if (reversed_) std::reverse(out.begin(), out.end());
    return out;
  }
  segments = std::max(segments, 1);
  out.reserve(std::size_t(segments) + 1);
  for (int k = 0; k <= segments; ++k) out.push_back(point(double(k) / double(segments)));
  return out;
}

std::string BoundaryCurve::describe() const {
  std::string text = std::string(curve_kind_name(kind_));
  if (kind_ == CurveKind::profile) text += " '" + source_ + "'";
  return text + " from " + format_point(start()) + " to " + format_point(end());
}

double BoundaryCurve::y_at(double x) const {
  double lo = 0.0, hi = 1.0;
  if (x <= point(lo).x) return point(lo).y;
  if (x >= point(hi).x) return point(hi).y;
  // 60 halvings bring t to 1e-18, below the round-off of t itself.
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (point(mid).x < x ? lo : hi) = mid;
  }
  const Point2 a = point(lo), b = point(hi);
  return b.x > a.x ? a.y + (x - a.x) / (b.x - a.x) * (b.y - a.y) : a.y;
}

}  // namespace wheelsoil
