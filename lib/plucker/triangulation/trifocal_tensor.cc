#include "plucker/triangulation/trifocal_tensor.h"

#include <Eigen/LU>

namespace plucker {

namespace {

// The 2×4 matrix of `p` without row i.
Eigen::Matrix<double, 2, 4> WithoutRow(const Matrix34d& p, int i) {
  Eigen::Matrix<double, 2, 4> out;
  out.row(0) = p.row(i == 0 ? 1 : 0);
  out.row(1) = p.row(i == 2 ? 1 : 2);
  return out;
}

int LeviCivita(int i, int j, int k) {
  if (i == j || j == k || i == k) return 0;
  return ((j - i + 3) % 3 == 1) ? 1 : -1;
}

// The six 2×2 minors of two 4-vectors, column pairs in the order (01, 02, 03, 12, 13, 23).
using Minors = Eigen::Matrix<double, 6, 1>;

Minors PairMinors(const Eigen::RowVector4d& u, const Eigen::RowVector4d& v) {
  Minors m;
  m << u(0) * v(1) - u(1) * v(0), u(0) * v(2) - u(2) * v(0), u(0) * v(3) - u(3) * v(0), u(1) * v(2) - u(2) * v(1),
      u(1) * v(3) - u(3) * v(1), u(2) * v(3) - u(3) * v(2);
  return m;
}

// det[u; v; w; z] by the Laplace expansion along the first two rows: Σ ± minor(u, v) · complement(w, z).
double LaplaceDeterminant(const Minors& top, const Minors& bottom) {
  return top(0) * bottom(5) - top(1) * bottom(4) + top(2) * bottom(3) + top(3) * bottom(2) - top(4) * bottom(1) +
         top(5) * bottom(0);
}

}  // namespace

TrifocalTensor TrifocalTensorFromCameras(const Matrix34d& a, const Matrix34d& b, const Matrix34d& c) {
  // 27 determinants sharing their top halves (3) and bottom halves (9): 2×2 minors once, then 6 products.
  Minors bottom[3][3];
  for (int q = 0; q < 3; ++q)
    for (int r = 0; r < 3; ++r) bottom[q][r] = PairMinors(b.row(q), c.row(r));
  TrifocalTensor t;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Matrix<double, 2, 4> rest = WithoutRow(a, i);
    const Minors top = PairMinors(rest.row(0), rest.row(1));
    const double sign = (i % 2 == 0) ? 1.0 : -1.0;
    for (int q = 0; q < 3; ++q)
      for (int r = 0; r < 3; ++r) t[i](q, r) = sign * LaplaceDeterminant(top, bottom[q][r]);
  }
  return t;
}

Eigen::Matrix3d FundamentalFromCameras(const Matrix34d& a, const Matrix34d& b) {
  Eigen::Matrix3d f;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Eigen::Matrix4d m;
      m.topRows<2>() = WithoutRow(a, i);
      m.bottomRows<2>() = WithoutRow(b, j);
      f(j, i) = (((i + j) % 2 == 0) ? 1.0 : -1.0) * m.determinant();
    }
  }
  return f;
}

Eigen::Matrix3d TrilinearConstraintContracted(const Eigen::Matrix3d& a, const Eigen::Vector3d& y,
                                              const Eigen::Vector3d& z) {
  Eigen::Matrix3d out;
  for (int p = 0; p < 3; ++p) {
    const int p1 = (p + 1) % 3;
    const int p2 = (p + 2) % 3;
    for (int q = 0; q < 3; ++q) {
      const int q1 = (q + 1) % 3;
      const int q2 = (q + 2) % 3;
      out(p, q) =
          a(p1, q1) * y(p2) * z(q2) - a(p2, q1) * y(p1) * z(q2) - a(p1, q2) * y(p2) * z(q1) + a(p2, q2) * y(p1) * z(q1);
    }
  }
  return out;
}

Eigen::Matrix3d TrilinearConstraint(const TrifocalTensor& t, const Eigen::Vector3d& x, const Eigen::Vector3d& y,
                                    const Eigen::Vector3d& z) {
  const Eigen::Matrix3d a = x(0) * t[0] + x(1) * t[1] + x(2) * t[2];
  return TrilinearConstraintContracted(a, y, z);
}

Eigen::Matrix3d TrilinearConstraintNaive(const TrifocalTensor& t, const Eigen::Vector3d& x, const Eigen::Vector3d& y,
                                         const Eigen::Vector3d& z) {
  Eigen::Matrix3d out = Eigen::Matrix3d::Zero();
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k)
            for (int l = 0; l < 3; ++l)
              for (int m = 0; m < 3; ++m)
                out(p, q) += LeviCivita(l, j, p) * LeviCivita(m, k, q) * t[i](l, m) * x(i) * y(j) * z(k);
  return out;
}

}  // namespace plucker

namespace plucker {

namespace {

void Store(const Eigen::Matrix3d& m, double* out) {
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) out[3 * p + q] = m(p, q);
}

// [y]×ᵀ·M: column j is M.col(j) × y.
Eigen::Matrix3d LeftCross(const Eigen::Vector3d& y, const Eigen::Matrix3d& m) {
  Eigen::Matrix3d out;
  for (int j = 0; j < 3; ++j) out.col(j) = m.col(j).cross(y);
  return out;
}

// M·[z]×: row i is M.row(i) × z.
Eigen::Matrix3d RightCross(const Eigen::Matrix3d& m, const Eigen::Vector3d& z) {
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i) out.row(i) = m.row(i).cross(z.transpose());
  return out;
}

}  // namespace

void LinearizeTrilinear(const TrifocalTensor& t, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c, TrilinearValues* values, TrilinearJacobian* jacobian) {
  // T_pq = ([b]×ᵀ A [c]×)_pq with A = Σ a^i T_i: Eq. (34)'s four terms per entry are the two cross
  // products, so the value and all six derivatives share A, [b]×ᵀA and A[c]×. The derivatives in b and c
  // replace a factor by a unit vector, which only permutes (and negates) rows or columns.
  const Eigen::Matrix3d contracted = a(0) * t[0] + a(1) * t[1] + a(2) * t[2];
  const Eigen::Matrix3d left = LeftCross(b, contracted);    // [b]×ᵀ A
  const Eigen::Matrix3d right = RightCross(contracted, c);  // A [c]×
  Store(RightCross(left, c), values->data());
  Store(RightCross(LeftCross(b, t[0]), c), jacobian->col(0).data());
  Store(RightCross(LeftCross(b, t[1]), c), jacobian->col(1).data());
  Eigen::Matrix3d d;
  // ∂/∂b0: [e0]×ᵀ·right = rows (0, right.row(2), −right.row(1)).
  d.row(0).setZero();
  d.row(1) = right.row(2);
  d.row(2) = -right.row(1);
  Store(d, jacobian->col(2).data());
  // ∂/∂b1: rows (−right.row(2), 0, right.row(0)).
  d.row(0) = -right.row(2);
  d.row(1).setZero();
  d.row(2) = right.row(0);
  Store(d, jacobian->col(3).data());
  // ∂/∂c0: left·[e0]× = columns (0, left.col(2), −left.col(1)).
  d.col(0).setZero();
  d.col(1) = left.col(2);
  d.col(2) = -left.col(1);
  Store(d, jacobian->col(4).data());
  // ∂/∂c1: columns (−left.col(2), 0, left.col(0)).
  d.col(0) = -left.col(2);
  d.col(1).setZero();
  d.col(2) = left.col(0);
  Store(d, jacobian->col(5).data());
}

}  // namespace plucker

namespace plucker {

namespace {

// Top-left 2×2 block of [b]×ᵀ·m·[c]× (entries 00, 01, 10, 11): rows 0, 1 of L = [b]×ᵀm (column j is
// m.col(j) × b), then Y_p0 = L_p1 c2 − L_p2 c1, Y_p1 = L_p2 c0 − L_p0 c2. Also returns L's third column.
inline void Block2(const Eigen::Matrix3d& m, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double* y, double* l02,
                   double* l12) {
  double l[2][3];
  for (int j = 0; j < 3; ++j) {
    l[0][j] = m(1, j) * b(2) - m(2, j) * b(1);
    l[1][j] = m(2, j) * b(0) - m(0, j) * b(2);
  }
  for (int p = 0; p < 2; ++p) {
    y[2 * p] = l[p][1] * c(2) - l[p][2] * c(1);
    y[2 * p + 1] = l[p][2] * c(0) - l[p][0] * c(2);
  }
  if (l02 != nullptr) {
    *l02 = l[0][2];
    *l12 = l[1][2];
  }
}

}  // namespace

void LinearizeTrilinear4(const TrifocalTensor& t, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c, TrilinearValues4* values, TrilinearJacobian4* jacobian) {
  const Eigen::Matrix3d contracted = a(0) * t[0] + a(1) * t[1] + a(2) * t[2];
  double l02, l12;
  Block2(contracted, b, c, values->data(), &l02, &l12);
  Block2(t[0], b, c, jacobian->col(0).data(), nullptr, nullptr);
  Block2(t[1], b, c, jacobian->col(1).data(), nullptr, nullptr);
  // ∂/∂b_s: [e_s]×ᵀ·R with R = A[c]×; only R's third row (columns 0, 1) survives in the block.
  const double r20 = contracted(2, 1) * c(2) - contracted(2, 2) * c(1);
  const double r21 = contracted(2, 2) * c(0) - contracted(2, 0) * c(2);
  jacobian->col(2) << 0.0, 0.0, r20, r21;
  jacobian->col(3) << -r20, -r21, 0.0, 0.0;
  // ∂/∂c_s: L·[e_s]×; only L's third column survives.
  jacobian->col(4) << 0.0, l02, 0.0, l12;
  jacobian->col(5) << -l02, 0.0, -l12, 0.0;
}

}  // namespace plucker
