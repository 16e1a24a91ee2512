#pragma once
// Conservative remap of element fields between two positions of one structured quadrilateral
// grid (same connectivity, nodes moved), by swept regions (model.md 2.10; Dukowicz and Baumgardner
// 2000, "Incremental remapping as a transport/advection algorithm", J. Comput. Phys. 160).
//
// Every face of the grid sweeps, from its old to its new position, the quadrilateral
// (a', b', b, a); its signed area G is what the element on one side gains and the other loses, so
// that the new areas are the old ones plus the swept areas exactly (geometric conservation: the
// shoelace identity A(new) - A(old) = sum over the edges of their swept areas). The material in a
// swept region is the upwind element's (the one that loses it), reconstructed linearly,
//   integral of q over the region = G q_u + grad q_u . (M - G c_u),
// with M the region's signed first moment and c_u the upwind element's centroid. The gradient is
// the least-squares fit to the face neighbours' values (exact for a linear field), limited by
// Barth and Jespersen (1989) at the element's face midpoints so that no reconstruction leaves the
// range of the element and its face neighbours. The scheme is second order for smooth fields,
// preserves constant and (where unlimited) linear fields to round-off, conserves every field's
// integral to round-off (except through the grid's outer faces, below), and is bounded for swept
// regions small against the elements (a mesh motion of a fraction of an element per remap).
//
// The outer faces of the grid (the surface, the sides, the bottom) carry the element's own value,
// unreconstructed: where the surface's nodes slide along it, the slivers between the old and new
// chords are the element's own material, so that a field keeps its value there. Their mass
// carries one density for all of them (the mean of their elements', weighted by the slivers'
// areas): the slivers' areas sum to zero over an area-preserving relocation (model.md 2.10), and
// so do their masses.
//
// How a field is remapped (RemapKind):
//   per_volume: an intensive value per unit volume (stress, strain, hereditary integrals): the
//     element's integral q A is conserved.
//   per_mass: an intensive value per unit mass (velocity): q m is conserved, with the mass fluxes
//     of the density's remap (remap_density first).
//   extensive: the element's total (plastic dissipation, J/m): remapped as its density per
//     volume, q / A, and given back as a total.
//   kept: not remapped (a flag that the next update sets again).
//
// Only the elements next to a face that moved take part (active_elements()): the others keep
// their values bit for bit, and a remap costs in proportion to the region the mesh motion moved.
// No heap allocation after the first prepare() of a grid size.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "material/state_variable.hpp"

namespace wheelsoil {

class SweptRemap {
 public:
  // The old and new node coordinates of an imax x jmax grid (StructuredMesh numbering, (imax+1) x
  // (jmax+1) nodes): areas, centroids, the least-squares fits and the faces' swept regions.
  void prepare(int imax, int jmax, const double* x_old, const double* y_old, const double* x_new,
               const double* y_new);
  // Remaps the density, kg/m^3 per element, in place, and keeps the faces' mass fluxes for
  // remap_per_mass.
  void remap_density(double* density);
  void remap_per_volume(double* q);
  void remap_per_mass(double* q);  // after remap_density
  void remap_extensive(double* q);
  void remap(RemapKind kind, double* q);

  // The elements with a node that moved, ascending: the others keep every value.
  const std::vector<std::size_t>& active_elements() const { return active_; }
  // The active elements and their face neighbours, ascending: the elements whose values a remap
  // reads (a field must be current there).
  const std::vector<std::size_t>& read_elements() const { return geometry_; }
  const std::vector<double>& old_area() const { return area_old_; }
  const std::vector<double>& new_area() const { return area_new_; }
  // Element masses before and after the density's remap, kg per unit width.
  const std::vector<double>& old_mass() const { return mass_old_; }
  const std::vector<double>& new_mass() const { return mass_new_; }
  // Calls f(plus, minus, G, Mx, My, mass) for every face that moved: the element that gains G
  // (-1 outside), the one that loses it, the swept region's signed area and first moment, and the
  // mass flux of remap_density (gained by `plus`). For a remap of another field's own
  // reconstruction over the same swept regions (the nodal momenta on the subcell grid).
  template <class F>
  void for_each_face(F&& f) const {
    for (const Face& face : faces_) f(face.plus, face.minus, face.g, face.mx, face.my, face.mass);
  }
  // The largest |G| / A over the faces and their elements: the remap's Courant number.
  double courant() const { return courant_; }

 private:
  struct Face {
    double g = 0.0;         // signed swept area: gained by `plus`, lost by `minus`, m^2
    double mx = 0.0, my = 0.0;  // signed first moment of the swept region, m^3
    double mass = 0.0;      // mass flux (remap_density), kg
    long plus = -1, minus = -1;  // elements (-1: outside the grid)
  };
  // Limited least-squares gradient of q into gx_, gy_.
  void limited_gradients(const double* q);
  // The integral of q over the swept region of face f, reconstructed in its upwind element.
  double swept_integral(const Face& f, const double* q) const;
  // q of the upwind element of face f at the swept region's centroid (its reconstruction).
  double swept_value(const Face& f, const double* q) const;
  long upwind(const Face& f) const { return f.g > 0.0 ? f.minus : f.plus; }
  void add_face(long plus, long minus, double ax, double ay, double bx, double by, double anx,
                double any, double bnx, double bny);

  int imax_ = 0, jmax_ = 0;
  std::vector<double> area_old_, area_new_, cx_, cy_;
  std::vector<double> gx_, gy_, total_;
  std::vector<double> mass_old_, mass_new_, per_volume_;
  // The elements with a node that moved (active_), those and their face neighbours (geometry_),
  // both ascending, and the faces of the active elements that moved; stamps mark this remap's.
  std::vector<Face> faces_;
  std::vector<std::size_t> active_, geometry_;
  std::vector<std::uint32_t> element_stamp_, geometry_stamp_, face_stamp_;
  std::uint32_t stamp_ = 0;
  void element_geometry(std::size_t e, const double* x_old, const double* y_old, const double* x_new,
                        const double* y_new);
  // Per active element: its face neighbours (left, right, above, below; itself where there is
  // none), the least-squares weights of their differences, and the limiter's face-midpoint offsets.
  struct Stencil {
    std::size_t neighbour[4];
    double wx[4], wy[4], rx[4], ry[4];
  };
  std::vector<Stencil> stencils_;
  void least_squares(std::size_t e, Stencil& st);
  // The face midpoints of each element (old positions), for the limiter.
  std::vector<double> mid_x_, mid_y_;  // 4 per element: top, right, bottom, left
  double courant_ = 0.0;
};

}  // namespace wheelsoil
