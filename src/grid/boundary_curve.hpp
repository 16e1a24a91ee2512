#pragma once
// Boundary curves of a body-fitted grid (model.md 6.2, 6.4): the four sides of the computational
// domain, y = b0(x) on the surface (j = 0), x = b1(y) on the front (i = imax), y = b2(x) on the
// bottom (j = jmax) and x = b3(y) on the rear (i = 0). The source writes them as explicit
// functions; here every side is a parametric curve P(t), t in [0, 1], from its start corner to
// its end corner, so that arcs (the circular domain) and profiles that are not graphs fit too.
// Boundary nodes slide along P(t) during the relaxation (the Dirichlet condition).
//
// Kinds (keys of model.md 6.4):
//   line      from -> to
//   sinusoid  the chord from -> to plus amplitude (1 - cos(2 pi waves t)) along the chord's normal
//             (the +y side of a left-to-right chord): y = y_from + amplitude (1 - cos(2 pi waves
//             (x - x_from)/(x_to - x_from))) for a horizontal chord, exactly model.md 6.4
//   bump      the chord from -> to with one 1 - cos bump of length L and height h (up positive, so
//             against the chord's normal) centred at x = x_c: y = y_chord - h (1 - cos(2 pi (x -
//             x_c + L/2) / L)) / 2 for |x - x_c| < L/2 on a horizontal chord
//   iso8608   the chord from -> to with a random profile of ISO 8608 (grid/iso8608_profile.hpp)
//             raised on it: y = y_chord - z(x) on a horizontal chord (z up positive)
//   arc       center + radius (cos a, sin a), a from from_deg to to_deg; angles as model.md 1
//             (atan2(y, x) with y down, so they increase clockwise on the screen)
//   polyline  straight segments through points, parametrised by arc length
//   profile   a polyline read from a CSV file with columns x, y
#include <filesystem>
#include <string>
#include <vector>

#include "grid/iso8608_profile.hpp"

namespace wheelsoil {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

inline Point2 operator+(Point2 a, Point2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline Point2 operator-(Point2 a, Point2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline Point2 operator*(double s, Point2 a) {
  return {s * a.x, s * a.y};
}
double distance(Point2 a, Point2 b);

enum class CurveKind { line, sinusoid, bump, iso8608, arc, polyline, profile };
const char* curve_kind_name(CurveKind kind);

class BoundaryCurve {
 public:
  static BoundaryCurve line(Point2 from, Point2 to);
  static BoundaryCurve sinusoid(Point2 from, Point2 to, double amplitude, double waves);
  // A bump centred at x = center_x, inside the chord's x range, on a chord that is not vertical.
  // Throws std::invalid_argument otherwise or for a length that is not positive.
  static BoundaryCurve bump(Point2 from, Point2 to, double center_x, double length, double height);
  // The profile z(x) raised on a chord that is not vertical.
  static BoundaryCurve iso8608(Point2 from, Point2 to, Iso8608Profile profile);
  static BoundaryCurve arc(Point2 center, double radius, double from_deg, double to_deg);
  // At least two points; consecutive points must differ. Throws std::invalid_argument.
  static BoundaryCurve polyline(std::vector<Point2> points);
  // Reads a CSV profile (columns x, y; an optional header line; '#' comments) into a
  // polyline. Throws std::runtime_error naming the file (and line) when it cannot be read.
  static BoundaryCurve profile(const std::filesystem::path& csv_file);

  CurveKind kind() const { return kind_; }
  Point2 point(double t) const;       // P(t), t in [0, 1]
  Point2 derivative(double t) const;  // dP/dt (one-sided at polyline vertices)
  Point2 start() const { return point(0.0); }
  Point2 end() const { return point(1.0); }
  // y of the curve at x, for a curve whose x grows along it (a surface that is a graph y(x)):
  // P(t).x = x solved by bisection on t to round-off; the end values beyond the ends.
  double y_at(double x) const;
  // The same curve run from end to start.
  BoundaryCurve reversed() const;
  // Points P(k/segments), k = 0..segments (polylines add their vertices): for plots and for
  // the crossing check.
  std::vector<Point2> sample(int segments) const;
  // One line for messages, e.g. "line from (0, 0) to (100, 0)".
  std::string describe() const;

 private:
  double local_parameter(double t) const { return reversed_ ? 1.0 - t : t; }

  CurveKind kind_ = CurveKind::line;
  bool reversed_ = false;
  Point2 from_{}, to_{};                  // line, sinusoid
  double amplitude_ = 0.0, waves_ = 0.0;  // sinusoid; amplitude_: a bump's height
  double bump_start_ = 0.0, bump_length_ = 0.0;  // bump: its start x and length
  Iso8608Profile road_;                          // iso8608
  Point2 center_{};                       // arc
  double radius_ = 0.0, from_rad_ = 0.0, to_rad_ = 0.0;
  std::vector<Point2> points_;      // polyline, profile
  std::vector<double> arc_length_;  // cumulative, normalised to [0, 1]
  std::string source_;              // profile file name, for messages
};

}  // namespace wheelsoil
