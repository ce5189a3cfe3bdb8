#pragma once
/// \file Double description for polyhedral cones in R^d (spec GEO-018 … GEO-020), e.g. the
/// contact wrench cone in R⁶.
///
/// H → V: `ConeGenerators({x : A x ≤ 0, E x = 0})` returns the minimal generators
/// span(lines) + cone(rays) by the double description method (Motzkin et al.; Fukuda & Prodon
/// 1996): start from R^d = span(e_1..e_d) and intersect with one constraint at a time. While a line
/// l has aᵀl ≠ 0 the constraint is absorbed by the lineality space (l becomes the ray −sign(aᵀl)·l,
/// the other generators are shifted along l onto aᵀx = 0); otherwise the rays split into R+, R0,
/// R− by the sign of aᵀr and each *adjacent* pair (p ∈ R+, n ∈ R−) gives the new ray
/// (aᵀp)·n − (aᵀn)·p on aᵀx = 0. Adjacency is the combinatorial test: with Z(r) the constraints
/// tight at r, p and n are adjacent iff |Z(p) ∩ Z(n)| ≥ d − #lines − 2 and no other ray t has
/// Z(p) ∩ Z(n) ⊆ Z(t). Every output ray is extreme, so the output is irredundant.
/// V → H: by duality. The polar of C = span(L) + cone(R) is {y : rᵀy ≤ 0, lᵀy = 0}; its generators
/// (R°, L°) give C = {x : r°ᵀx ≤ 0 ∀ r° ∈ R°, l°ᵀx = 0 ∀ l° ∈ L°}: facets and equalities of C.
///
/// Tolerance for double: input rows are scaled to unit ∞-norm and rays are kept at unit ∞-norm;
/// aᵀr is zero iff |aᵀr| ≤ relative_tolerance · ‖a‖₁ · ‖r‖∞. Exact types decide exactly.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "polystance/geometry/number_traits.h"

namespace polystance::geometry {

enum class DdStatus {
  kNotRun,          ///< not computed
  kOk,              ///< generators (or faces) computed
  kTooManyRays,     ///< an intermediate cone exceeded DdOptions::max_rays; output is empty
  kInvalidOptions,  ///< DdOptions::Validate failed
};

std::string ToString(DdStatus status);

struct DdOptions {
  /// aᵀr counts as 0 iff |aᵀr| ≤ relative_tolerance · ‖a‖₁ · ‖r‖∞ (double only).
  double relative_tolerance = 1e-10;
  /// Cap on the number of rays of an intermediate cone (memory guard).
  int max_rays = 2'000'000;
  bool Validate(std::string* why) const;
};

/// Counters of one run.
struct DdSummary {
  DdStatus status = DdStatus::kNotRun;
  int constraints = 0;             ///< rows processed (equalities + inequalities)
  int max_intermediate_rays = 0;   ///< largest ray count reached
  long long candidate_pairs = 0;   ///< (R+, R−) pairs that passed the cardinality test
  long long adjacent_pairs = 0;    ///< pairs found adjacent (= rays created by combination)
};

/// {x ∈ R^dim : inequalities[i]ᵀx ≤ 0, equalities[j]ᵀx = 0}.
template <class T>
struct ConeFaces {
  int dim = 0;
  std::vector<std::vector<T>> inequalities;
  std::vector<std::vector<T>> equalities;
  DdSummary summary;
};

/// span(lines) + cone(rays) ⊆ R^dim.
template <class T>
struct ConeGenerators {
  int dim = 0;
  std::vector<std::vector<T>> rays;
  std::vector<std::vector<T>> lines;
  DdSummary summary;
};

/// H → V. Throws std::invalid_argument naming `faces.dim` (< 1), `faces.inequalities[i]` or
/// `faces.equalities[j]` (wrong size or non-finite).
template <class T>
ConeGenerators<T> ComputeConeGenerators(const ConeFaces<T>& faces, const DdOptions& options = {});

/// V → H by duality (facets = extreme rays of the polar). Throws std::invalid_argument naming
/// `generators.dim`, `generators.rays[i]` or `generators.lines[j]`.
template <class T>
ConeFaces<T> ComputeConeFaces(const ConeGenerators<T>& generators, const DdOptions& options = {});

// ------------------------------------------------------------------------------------------------
// Implementation.

namespace internal {

template <class T>
class DoubleDescription {
 public:
  DoubleDescription(int dim, const DdOptions& options) : d_(dim), options_(options) {}

  // Runs on the rows (equalities first); fills rays/lines (normalized), returns the summary.
  DdSummary Run(const std::vector<std::vector<T>>& inequalities,
                const std::vector<std::vector<T>>& equalities, std::vector<std::vector<T>>* rays,
                std::vector<std::vector<T>>* lines) {
    DdSummary summary;
    const int m = static_cast<int>(inequalities.size());
    words_ = std::max(1, (m + 63) / 64);
    lines_.clear();
    for (int i = 0; i < d_; ++i) {
      std::vector<T> e(d_, T(0));
      e[i] = T(1);
      lines_.push_back(std::move(e));
    }
    num_rays_ = 0;
    ray_.clear();
    zero_.clear();
    std::vector<T> row(d_);
    for (const auto& e : equalities) {
      ++summary.constraints;
      ScaledCopy(e, &row);
      int pivot = PivotLine(row);
      if (pivot < 0) continue;  // dependent on earlier equalities
      EliminateLine(row, pivot);
      lines_.erase(lines_.begin() + pivot);
    }
    for (int i = 0; i < m; ++i) {
      ++summary.constraints;
      ScaledCopy(inequalities[i], &row);
      if (!AddInequality(row, i, &summary)) {
        summary.status = DdStatus::kTooManyRays;
        rays->clear();
        lines->clear();
        return summary;
      }
      summary.max_intermediate_rays = std::max(summary.max_intermediate_rays, num_rays_);
    }
    rays->assign(num_rays_, std::vector<T>(d_));
    for (int r = 0; r < num_rays_; ++r) {
      for (int k = 0; k < d_; ++k) (*rays)[r][k] = ray_[r * d_ + k];
    }
    *lines = lines_;
    summary.status = DdStatus::kOk;
    return summary;
  }

 private:
  static T MaxAbs(const T* x, int n) {
    T best(0);
    for (int k = 0; k < n; ++k) {
      T a = Abs(x[k]);
      if (best < a) best = a;
    }
    return best;
  }

  // Scale to unit ∞-norm (double), or by the first nonzero entry's magnitude (exact): rays and
  // rows are defined up to a positive factor, and a canonical scale keeps numbers bounded.
  static void Normalize(T* x, int n) {
    T s(0);
    if constexpr (NumberTraits<T>::kExact) {
      for (int k = 0; k < n && s == T(0); ++k) s = Abs(x[k]);
    } else {
      s = MaxAbs(x, n);
    }
    if (s == T(0)) return;
    for (int k = 0; k < n; ++k) x[k] = x[k] / s;
  }

  void ScaledCopy(const std::vector<T>& in, std::vector<T>* out) const {
    *out = in;
    if constexpr (!NumberTraits<T>::kExact) Normalize(out->data(), d_);
  }

  // aᵀx, and whether it counts as zero.
  T DotWithZero(const std::vector<T>& a, const T* x, bool* is_zero) const {
    T s(0);
    if constexpr (NumberTraits<T>::kExact) {
      for (int k = 0; k < d_; ++k) s = s + a[k] * x[k];
      *is_zero = s == T(0);
    } else {
      // Scale ‖a‖₁·‖x‖∞, not Σ|a_k x_k|: an entry of x that should be 0 carries an error relative
      // to ‖x‖, so a product of two tiny terms must still count as zero.
      double a1 = 0.0, xinf = 0.0;
      for (int k = 0; k < d_; ++k) {
        s += a[k] * x[k];
        a1 += std::abs(a[k]);
        xinf = std::max(xinf, std::abs(x[k]));
      }
      *is_zero = std::abs(s) <= options_.relative_tolerance * a1 * xinf;
    }
    return s;
  }

  // The line with the largest |aᵀl| that is not zero (first on ties), or −1.
  int PivotLine(const std::vector<T>& a) const {
    int pivot = -1;
    T best(0);
    for (std::size_t j = 0; j < lines_.size(); ++j) {
      bool zero = false;
      T v = DotWithZero(a, lines_[j].data(), &zero);
      if (zero) continue;
      if (pivot < 0 || best < Abs(v)) pivot = static_cast<int>(j), best = Abs(v);
    }
    return pivot;
  }

  // Shifts every other line and every ray along lines_[pivot] onto aᵀx = 0.
  void EliminateLine(const std::vector<T>& a, int pivot) {
    bool zero = false;
    const std::vector<T> l = lines_[pivot];
    const T vp = DotWithZero(a, l.data(), &zero);
    for (std::size_t j = 0; j < lines_.size(); ++j) {
      if (static_cast<int>(j) == pivot) continue;
      const T f = DotWithZero(a, lines_[j].data(), &zero) / vp;
      for (int k = 0; k < d_; ++k) lines_[j][k] = lines_[j][k] - f * l[k];
      Normalize(lines_[j].data(), d_);
    }
    for (int r = 0; r < num_rays_; ++r) {
      T* x = &ray_[r * d_];
      const T f = DotWithZero(a, x, &zero) / vp;
      for (int k = 0; k < d_; ++k) x[k] = x[k] - f * l[k];
      Normalize(x, d_);
    }
  }

  bool AddInequality(const std::vector<T>& a, int index, DdSummary* summary) {
    const std::uint64_t bit = std::uint64_t{1} << (index % 64);
    const int word = index / 64;
    const int pivot = PivotLine(a);
    if (pivot >= 0) {
      bool zero = false;
      const T vp = DotWithZero(a, lines_[pivot].data(), &zero);
      const std::vector<T> l = lines_[pivot];
      EliminateLine(a, pivot);
      for (int r = 0; r < num_rays_; ++r) zero_[r * words_ + word] |= bit;
      // The new ray −sign(aᵀl)·l is tight on every earlier inequality (lines lie in their kernel).
      ray_.resize((num_rays_ + 1) * d_);
      zero_.resize((num_rays_ + 1) * words_, 0);
      T* x = &ray_[num_rays_ * d_];
      for (int k = 0; k < d_; ++k) x[k] = vp < T(0) ? l[k] : T(-l[k]);
      Normalize(x, d_);
      std::uint64_t* z = &zero_[num_rays_ * words_];
      for (int i = 0; i < index; ++i) z[i / 64] |= std::uint64_t{1} << (i % 64);
      ++num_rays_;
      lines_.erase(lines_.begin() + pivot);
      return true;
    }
    // Split the rays by the sign of aᵀr.
    value_.resize(num_rays_);
    sign_.resize(num_rays_);
    plus_.clear();
    minus_.clear();
    for (int r = 0; r < num_rays_; ++r) {
      bool zero = false;
      value_[r] = DotWithZero(a, &ray_[r * d_], &zero);
      sign_[r] = zero ? 0 : (T(0) < value_[r] ? 1 : -1);
      if (sign_[r] > 0) plus_.push_back(r);
      if (sign_[r] < 0) minus_.push_back(r);
    }
    if (plus_.empty()) {
      for (int r = 0; r < num_rays_; ++r) {
        if (sign_[r] == 0) zero_[r * words_ + word] |= bit;
      }
      return true;
    }
    // Kept rays (R0 ∪ R−, in order), then one new ray per adjacent (R+, R−) pair.
    new_ray_.clear();
    new_zero_.clear();
    int kept = 0;
    for (int r = 0; r < num_rays_; ++r) {
      if (sign_[r] > 0) continue;
      new_ray_.insert(new_ray_.end(), ray_.begin() + r * d_, ray_.begin() + (r + 1) * d_);
      new_zero_.insert(new_zero_.end(), zero_.begin() + r * words_, zero_.begin() + (r + 1) * words_);
      if (sign_[r] == 0) new_zero_[kept * words_ + word] |= bit;
      ++kept;
    }
    const int need = d_ - static_cast<int>(lines_.size()) - 2;
    common_.resize(words_);
    BuildIncidence(index);
    int total = kept;
    for (int p : plus_) {
      const std::uint64_t* zp = &zero_[p * words_];
      for (int n : minus_) {
        const std::uint64_t* zn = &zero_[n * words_];
        int count = 0;
        for (int w = 0; w < words_; ++w) {
          common_[w] = zp[w] & zn[w];
          count += std::popcount(common_[w]);
        }
        if (count < need) continue;
        ++summary->candidate_pairs;
        // A ray t with Z(p) ∩ Z(n) ⊆ Z(t) is tight on every constraint of the intersection, so
        // only the rays tight on its rarest constraint need the subset test (the same answer as
        // scanning every ray).
        int rarest = -1;
        for (int w = 0; w < words_; ++w) {
          for (std::uint64_t bits = common_[w]; bits != 0; bits &= bits - 1) {
            const int c = w * 64 + std::countr_zero(bits);
            if (rarest < 0 || incidence_begin_[c + 1] - incidence_begin_[c] <
                                  incidence_begin_[rarest + 1] - incidence_begin_[rarest])
              rarest = c;
          }
        }
        bool adjacent = true;
        const int from = rarest < 0 ? 0 : incidence_begin_[rarest];
        const int to = rarest < 0 ? num_rays_ : incidence_begin_[rarest + 1];
        for (int at = from; at < to && adjacent; ++at) {
          const int t = rarest < 0 ? at : incidence_[at];
          if (t == p || t == n) continue;
          const std::uint64_t* zt = &zero_[t * words_];
          bool subset = true;
          for (int w = 0; w < words_ && subset; ++w) subset = (common_[w] & ~zt[w]) == 0;
          if (subset) adjacent = false;
        }
        if (!adjacent) continue;
        ++summary->adjacent_pairs;
        if (total >= options_.max_rays) return false;
        // (aᵀp)·n − (aᵀn)·p: both coefficients positive, and aᵀ(·) = 0.
        const std::size_t at = new_ray_.size();
        new_ray_.resize(at + d_);
        for (int k = 0; k < d_; ++k) {
          new_ray_[at + k] = value_[p] * ray_[n * d_ + k] - value_[n] * ray_[p * d_ + k];
        }
        Normalize(&new_ray_[at], d_);
        const std::size_t zat = new_zero_.size();
        new_zero_.insert(new_zero_.end(), common_.begin(), common_.end());
        new_zero_[zat + word] |= bit;
        ++total;
      }
    }
    ray_.swap(new_ray_);
    zero_.swap(new_zero_);
    num_rays_ = total;
    return true;
  }

  // incidence_[incidence_begin_[c] .. incidence_begin_[c + 1]) lists the rays tight on inequality
  // c < `count` (ascending), from zero_.
  void BuildIncidence(int count) {
    incidence_begin_.assign(count + 2, 0);
    for (int r = 0; r < num_rays_; ++r) {
      const std::uint64_t* z = &zero_[r * words_];
      for (int w = 0; w < words_; ++w)
        for (std::uint64_t bits = z[w]; bits != 0; bits &= bits - 1) {
          const int c = w * 64 + std::countr_zero(bits);
          if (c < count) ++incidence_begin_[c + 2];
        }
    }
    for (int c = 0; c < count; ++c) incidence_begin_[c + 2] += incidence_begin_[c + 1];
    incidence_.resize(incidence_begin_[count + 1]);
    for (int r = 0; r < num_rays_; ++r) {
      const std::uint64_t* z = &zero_[r * words_];
      for (int w = 0; w < words_; ++w)
        for (std::uint64_t bits = z[w]; bits != 0; bits &= bits - 1) {
          const int c = w * 64 + std::countr_zero(bits);
          if (c < count) incidence_[incidence_begin_[c + 1]++] = r;
        }
    }
  }

  int d_;
  DdOptions options_;
  int words_ = 1;
  std::vector<std::vector<T>> lines_;
  int num_rays_ = 0;
  std::vector<T> ray_;              // num_rays_ × d_, row-major
  std::vector<std::uint64_t> zero_;  // num_rays_ × words_: bit i set iff inequality i is tight
  // Workspace.
  std::vector<T> value_;
  std::vector<int> sign_, plus_, minus_;
  std::vector<T> new_ray_;
  std::vector<std::uint64_t> new_zero_, common_;
  std::vector<int> incidence_begin_, incidence_;
};

template <class T>
void CheckRows(const std::vector<std::vector<T>>& rows, int dim, const std::string& name) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string where = name + "[" + std::to_string(i) + "]";
    if (static_cast<int>(rows[i].size()) != dim) {
      throw std::invalid_argument(where + " has size " + std::to_string(rows[i].size()) +
                                  ", expected " + std::to_string(dim));
    }
    if constexpr (!NumberTraits<T>::kExact) {
      for (const T& x : rows[i]) {
        if (!IsFinite(x)) throw std::invalid_argument(where + " is not finite");
      }
    }
  }
}

}  // namespace internal

template <class T>
ConeGenerators<T> ComputeConeGenerators(const ConeFaces<T>& faces, const DdOptions& options) {
  if (faces.dim < 1) throw std::invalid_argument("faces.dim must be ≥ 1");
  internal::CheckRows(faces.inequalities, faces.dim, "faces.inequalities");
  internal::CheckRows(faces.equalities, faces.dim, "faces.equalities");
  ConeGenerators<T> out;
  out.dim = faces.dim;
  std::string why;
  if (!options.Validate(&why)) {
    out.summary.status = DdStatus::kInvalidOptions;
    return out;
  }
  internal::DoubleDescription<T> dd(faces.dim, options);
  out.summary = dd.Run(faces.inequalities, faces.equalities, &out.rays, &out.lines);
  return out;
}

template <class T>
ConeFaces<T> ComputeConeFaces(const ConeGenerators<T>& generators, const DdOptions& options) {
  if (generators.dim < 1) throw std::invalid_argument("generators.dim must be ≥ 1");
  internal::CheckRows(generators.rays, generators.dim, "generators.rays");
  internal::CheckRows(generators.lines, generators.dim, "generators.lines");
  ConeFaces<T> out;
  out.dim = generators.dim;
  std::string why;
  if (!options.Validate(&why)) {
    out.summary.status = DdStatus::kInvalidOptions;
    return out;
  }
  // Polar: {y : rᵀy ≤ 0, lᵀy = 0}; its rays are the facet normals, its lines the equalities.
  internal::DoubleDescription<T> dd(generators.dim, options);
  out.summary = dd.Run(generators.rays, generators.lines, &out.inequalities, &out.equalities);
  return out;
}

extern template ConeGenerators<double> ComputeConeGenerators(const ConeFaces<double>&,
                                                             const DdOptions&);
extern template ConeFaces<double> ComputeConeFaces(const ConeGenerators<double>&, const DdOptions&);

}  // namespace polystance::geometry
