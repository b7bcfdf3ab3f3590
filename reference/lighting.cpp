#include "reference/lighting.h"

#include <algorithm>
#include <cmath>

namespace shadecheck::reference {

std::string_view to_string(PrecisionModel model) {
  switch (model) {
    case PrecisionModel::Exact:
      return "exact";
    case PrecisionModel::Fp32:
      return "fp32";
    case PrecisionModel::Fp16:
      return "fp16";
  }
  return "unknown";
}

glm::dmat4 normal_matrix(const glm::dmat4& model) { return glm::transpose(glm::inverse(model)); }

namespace {

// Determinant of the 3x3 minor of m that leaves out column `skip_col` and row `skip_row`
// (glm indexing: m[column][row]).
double minor3(const glm::dmat4& m, int skip_col, int skip_row) {
  double a[3][3];
  for (int c = 0, cc = 0; c < 4; ++c) {
    if (c == skip_col) continue;
    for (int r = 0, rr = 0; r < 4; ++r) {
      if (r == skip_row) continue;
      a[cc][rr++] = m[c][r];
    }
    ++cc;
  }
  return a[0][0] * (a[1][1] * a[2][2] - a[2][1] * a[1][2]) -
         a[1][0] * (a[0][1] * a[2][2] - a[2][1] * a[0][2]) +
         a[2][0] * (a[0][1] * a[1][2] - a[1][1] * a[0][2]);
}

}  // namespace

// Cofactor C[col][row] = (-1)^(row+col) * det(minor without that row and column). Since
// inverse(M) = transpose(C) / det(M), C = det(M) * transpose(inverse(M)) with no division.
glm::dmat4 cofactor_normal_matrix(const glm::dmat4& model) {
  glm::dmat4 c(0.0);
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row)
      c[col][row] = (((row + col) % 2) != 0 ? -1.0 : 1.0) * minor3(model, col, row);
  return c;
}

glm::dmat4 scaled_cofactor_normal_matrix(const glm::dmat4& model) {
  glm::dmat4 c = cofactor_normal_matrix(model);
  const double det = glm::determinant(glm::dmat3(model));
  double largest = 0.0;
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row) largest = std::max(largest, std::fabs(c[col][row]));
  // A zero cofactor matrix (rank <= 1) has nothing to scale; NaN in M stays NaN.
  const double factor = (det < 0.0 ? -1.0 : 1.0) / (largest > 0.0 ? largest : 1.0);
  return c * factor;
}

glm::dmat4 normal_matrix_in_form(const glm::dmat4& model, scene::NormalMatrixForm form) {
  return form == scene::NormalMatrixForm::Cofactor ? scaled_cofactor_normal_matrix(model)
                                                   : normal_matrix(model);
}

}  // namespace shadecheck::reference
