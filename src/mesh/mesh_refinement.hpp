#pragma once
// The grid lines of a scenario's soil domain (model.md 6.1): packing intensities given per unit of
// the normalised coordinate, so that the grading does not depend on the number of grid lines, and
// refinement by an integer factor that keeps every grid line of the unrefined grid.
namespace wheelsoil {

// Grid lines after refinement by `refine` (>= 1): every element is split into `refine` along this
// direction, (lines - 1) refine + 1.
int refined_line_count(int lines, int refine);

// The per-interval factor B of the packing function g(j) = jmax sinh(B j) / sinh(B jmax)
// (model.md 6.1, (4.1)-(4.17)) that gives the grading of intensity `beta` per unit of the
// normalised coordinate eta = j / jmax, g / jmax = sinh(beta eta) / sinh(beta): B = beta / jmax,
// computed as beta (1 / jmax) so that beta = 2.7 on 9 intervals gives the double 0.3 (the
// thesis's B) exactly, and halving the intervals' length halves B exactly.
double packing_per_interval(double beta, int intervals);

}  // namespace wheelsoil
