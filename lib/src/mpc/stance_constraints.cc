#include "polystance/mpc/stance_constraints.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "polystance/geometry/hv_conversion.h"

namespace polystance::mpc {
namespace {

void CheckBlock(const RowMatrix3& h, const Eigen::VectorXd& b, const std::string& name,
                const std::string& h_field, const std::string& b_field) {
  if (h.rows() != b.size()) {
    throw std::invalid_argument(name + "." + b_field + ": size " + std::to_string(b.size()) +
                                " differs from the " + std::to_string(h.rows()) + " rows of " +
                                h_field);
  }
  for (int i = 0; i < h.rows(); ++i) {
    if (!h.row(i).allFinite()) {
      throw std::invalid_argument(name + "." + h_field + ": row " + std::to_string(i) + " is not finite");
    }
    if (!(h.row(i).norm() > 0.0)) {
      throw std::invalid_argument(name + "." + h_field + ": row " + std::to_string(i) + " is zero");
    }
    if (!std::isfinite(b[i])) {
      throw std::invalid_argument(name + "." + b_field + ": entry " + std::to_string(i) + " is not finite");
    }
  }
}

void AppendRow(RowMatrix3* h, Eigen::VectorXd* b, const Vec3& n, double offset) {
  const double norm = n.norm();
  h->conservativeResize(h->rows() + 1, Eigen::NoChange);
  b->conservativeResize(b->size() + 1);
  h->row(h->rows() - 1) = (n / norm).transpose();
  (*b)[b->size() - 1] = offset / norm;
}

double Cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Counter-clockwise convex hull of 2D points (Andrew's monotone chain); points within `tol` of a
// hull edge's line are dropped, so collinear points do not create zero-length facets.
std::vector<Eigen::Vector2d> ConvexHull2(std::vector<Eigen::Vector2d> pts, double tol) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  std::size_t k = 0;
  auto turn_ok = [&](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    // Strict left turn beyond tolerance: |cross| / |b − o| is the distance of a to line ob.
    const double len = (b - o).norm();
    return Cross2(o, a, b) > tol * std::max(len, 1e-300);
  };
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && !turn_ok(hull[k - 2], hull[k - 1], pts[i])) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && !turn_ok(hull[k - 2], hull[k - 1], pts[i - 1])) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

}  // namespace

void ValidateStanceConstraints(const StanceConstraints& s, const std::string& name) {
  if (s.h_p.rows() < 1) throw std::invalid_argument(name + ".h_p: needs at least one row");
  CheckBlock(s.h_p, s.b_p, name, "h_p", "b_p");
  CheckBlock(s.h_g, s.b_g, name, "h_g", "b_g");
  CheckBlock(s.a_eq_g, s.b_eq_g, name, "a_eq_g", "b_eq_g");
  for (const Vec3& v : s.p_vertices) {
    if (!v.allFinite()) throw std::invalid_argument(name + ".p_vertices: a vertex is not finite");
  }
  for (const Vec3& v : s.g_vertices) {
    if (!v.allFinite()) throw std::invalid_argument(name + ".g_vertices: a vertex is not finite");
  }
}

HRep3 ConvexHullHRep(const std::vector<Vec3>& vertices, double tol) {
  if (vertices.empty()) throw std::invalid_argument("vertices: empty");
  double scale = 1.0;
  Vec3 mean = Vec3::Zero();
  for (const Vec3& v : vertices) {
    if (!v.allFinite()) throw std::invalid_argument("vertices: a vertex is not finite");
    scale = std::max(scale, v.norm());
    mean += v;
  }
  mean /= static_cast<double>(vertices.size());
  Eigen::Matrix<double, 3, Eigen::Dynamic> d(3, vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) d.col(i) = vertices[i] - mean;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(d, Eigen::ComputeFullU);
  const double zero = tol * scale;
  int dim = 0;
  for (int i = 0; i < 3 && i < static_cast<int>(svd.singularValues().size()); ++i) {
    if (svd.singularValues()[i] > zero) ++dim;
  }
  const Mat3 u = svd.matrixU();
  HRep3 out;
  out.dimension = dim;
  out.h.resize(0, 3);
  out.b.resize(0);
  out.a_eq.resize(3 - dim, 3);
  out.b_eq.resize(3 - dim);
  for (int r = 0; r < 3 - dim; ++r) {
    const Vec3 n = u.col(dim + r);
    out.a_eq.row(r) = n.transpose();
    out.b_eq[r] = n.dot(mean);
  }
  if (dim == 1) {
    const Vec3 e = u.col(0);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vec3& v : vertices) {
      lo = std::min(lo, e.dot(v));
      hi = std::max(hi, e.dot(v));
    }
    AppendRow(&out.h, &out.b, e, hi);
    AppendRow(&out.h, &out.b, -e, -lo);
  } else if (dim == 2) {
    const Vec3 e0 = u.col(0), e1 = u.col(1);
    std::vector<Eigen::Vector2d> pts;
    pts.reserve(vertices.size());
    for (const Vec3& v : vertices) pts.emplace_back(e0.dot(v - mean), e1.dot(v - mean));
    const std::vector<Eigen::Vector2d> hull = ConvexHull2(pts, zero);
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()];
      // Counter-clockwise polygon: the outward normal of edge a→b is (dy, −dx).
      const Eigen::Vector2d n2((b - a).y(), -(b - a).x());
      const Vec3 n = n2.x() * e0 + n2.y() * e1;
      AppendRow(&out.h, &out.b, n, n2.dot(a) + n.dot(mean));
    }
  } else if (dim == 3) {
    std::vector<geometry::Vec3T<double>> pts;
    pts.reserve(vertices.size());
    for (const Vec3& v : vertices) pts.emplace_back(v.x(), v.y(), v.z());
    const geometry::PointsHull3<double> hull = geometry::HullOfPoints(pts);
    if (hull.status != geometry::ConversionStatus::kOk) {
      // Spread above the SVD tolerance but below the hull's: bound it by its box in the frame u.
      for (int r = 0; r < 3; ++r) {
        const Vec3 e = u.col(r);
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const Vec3& v : vertices) {
          lo = std::min(lo, e.dot(v));
          hi = std::max(hi, e.dot(v));
        }
        AppendRow(&out.h, &out.b, e, hi);
        AppendRow(&out.h, &out.b, -e, -lo);
      }
    } else {
      for (const auto& f : hull.polytope.halfspaces) AppendRow(&out.h, &out.b, geometry::ToEigen(f.normal), f.offset);
    }
  }
  return out;
}

StanceConstraints StanceConstraintsFromPolytope(const geometry::Polytope3d& polytope, const AccelerationPolytope& g,
                                                double tol) {
  if (polytope.halfspaces.empty()) throw std::invalid_argument("polytope: has no halfspace (empty polyhedron)");
  RowMatrix3 h(static_cast<int>(polytope.halfspaces.size()), 3);
  Eigen::VectorXd b(h.rows());
  for (int k = 0; k < h.rows(); ++k) {
    const auto& hs = polytope.halfspaces[k];
    h.row(k) << hs.normal.x, hs.normal.y, hs.normal.z;
    b[k] = hs.offset;
  }
  StanceConstraints s = MakeStanceConstraints(h, b, g, tol);
  for (const auto& v : polytope.vertices) s.p_vertices.emplace_back(v.x, v.y, v.z);
  return s;
}

StanceConstraints MakeStanceConstraints(const RowMatrix3& h_p, const Eigen::VectorXd& b_p,
                                        const AccelerationPolytope& g, double tol) {
  const HRep3 rep = ConvexHullHRep(g.vertices(), tol);
  StanceConstraints s;
  s.h_p = h_p;
  s.b_p = b_p;
  s.h_g = rep.h;
  s.b_g = rep.b;
  s.a_eq_g = rep.a_eq;
  s.b_eq_g = rep.b_eq;
  s.g_vertices = g.vertices();
  return s;
}

void BoxHRep(const Vec3& lo, const Vec3& hi, RowMatrix3* h, Eigen::VectorXd* b) {
  h->setZero(6, 3);
  b->resize(6);
  for (int a = 0; a < 3; ++a) {
    (*h)(2 * a, a) = -1.0;
    (*b)[2 * a] = -lo[a];
    (*h)(2 * a + 1, a) = 1.0;
    (*b)[2 * a + 1] = hi[a];
  }
}

std::vector<Vec3> PolyhedronVertices(const RowMatrix3& h, const Eigen::VectorXd& b, double box) {
  std::vector<geometry::Halfspace3<double>> hs(h.rows());
  for (int i = 0; i < h.rows(); ++i) {
    const double norm = h.row(i).norm();
    hs[i].normal = {h(i, 0) / norm, h(i, 1) / norm, h(i, 2) / norm};
    hs[i].offset = b[i] / norm;
  }
  const auto cut = geometry::IntersectHalfspaces(hs, geometry::Vec3T<double>(-box, -box, -box),
                                                 geometry::Vec3T<double>(box, box, box));
  std::vector<Vec3> out;
  if (cut.status != geometry::ConversionStatus::kOk || cut.touches_box) return out;
  for (const auto& v : cut.polytope.vertices) out.push_back(geometry::ToEigen(v));
  return out;
}

double MaxViolation(const RowMatrix3& h, const Eigen::VectorXd& b, const Vec3& x) {
  if (h.rows() == 0) return -std::numeric_limits<double>::infinity();
  return (h * x - b).maxCoeff();
}

}  // namespace polystance::mpc
