#include "polystance/mpc/timing.h"

#include <limits>
#include <stdexcept>
#include <vector>

namespace polystance::mpc {
namespace {

std::uint64_t CheckedAdd(std::uint64_t a, std::uint64_t b) {
  if (a > std::numeric_limits<std::uint64_t>::max() - b) throw std::overflow_error("count exceeds 2^64");
  return a + b;
}

std::uint64_t CheckedMul(std::uint64_t a, std::uint64_t b) {
  if (b != 0 && a > std::numeric_limits<std::uint64_t>::max() / b) throw std::overflow_error("count exceeds 2^64");
  return a * b;
}

void CheckSizes(int horizon, int lookahead) {
  if (horizon < 1) throw std::invalid_argument("horizon: must be >= 1, got " + std::to_string(horizon));
  if (lookahead < 0) throw std::invalid_argument("lookahead: must be >= 0, got " + std::to_string(lookahead));
}

}  // namespace

bool Timing::operator==(const Timing& other) const {
  if (size != other.size) return false;
  for (int j = 0; j < size; ++j) {
    if (tau[j] != other.tau[j]) return false;
  }
  return true;
}

std::string Timing::ToString() const {
  std::string s = "(";
  for (int j = 0; j < size; ++j) s += (j ? ", " : "") + std::to_string(tau[j]);
  return s + ")";
}

Timing NoSwitchTiming(int lookahead, int horizon) {
  Timing t;
  t.size = lookahead;
  for (int j = 0; j < lookahead; ++j) t.tau[j] = horizon;
  return t;
}

bool IsValidTiming(const Timing& t, int horizon, std::string* why) {
  auto fail = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (t.size < 0 || t.size > kMaxLookahead) return fail("size: outside 0.." + std::to_string(kMaxLookahead));
  for (int j = 0; j < t.size; ++j) {
    if (t.tau[j] < 0 || t.tau[j] > horizon) {
      return fail("tau[" + std::to_string(j) + "] = " + std::to_string(t.tau[j]) + " outside 0..K = " +
                  std::to_string(horizon));
    }
    if (j > 0 && t.tau[j - 1] == horizon && t.tau[j] != horizon) {
      return fail("tau[" + std::to_string(j) + "] follows a switch outside the horizon");
    }
    if (j > 0 && t.tau[j - 1] < horizon && !(t.tau[j] > t.tau[j - 1])) {
      return fail("tau[" + std::to_string(j) + "] = " + std::to_string(t.tau[j]) +
                  " is not above tau[" + std::to_string(j - 1) + "] = " + std::to_string(t.tau[j - 1]));
    }
  }
  return true;
}

std::uint64_t PartitionsIntoExactly(int k, int i) {
  if (k < 0 || i < 0) return 0;
  // table[n][p] = partitions of n into exactly p parts.
  std::vector<std::vector<std::uint64_t>> table(k + 1, std::vector<std::uint64_t>(i + 1, 0));
  table[0][0] = 1;
  for (int n = 1; n <= k; ++n) {
    for (int p = 1; p <= i && p <= n; ++p) table[n][p] = CheckedAdd(table[n - 1][p - 1], table[n - p][p]);
  }
  return table[k][i];
}

std::uint64_t PaperCandidateCount(int horizon, int lookahead) {
  CheckSizes(horizon, lookahead);
  std::uint64_t total = 0, factorial = 1;
  for (int i = 1; i <= lookahead + 1; ++i) {
    factorial = CheckedMul(factorial, static_cast<std::uint64_t>(i));
    total = CheckedAdd(total, CheckedMul(PartitionsIntoExactly(horizon, i), factorial));
  }
  return total;
}

std::uint64_t FullSpaceCount(int horizon, int lookahead) {
  CheckSizes(horizon, lookahead);
  std::uint64_t total = 1;
  for (int k = 0; k < horizon; ++k) total = CheckedMul(total, static_cast<std::uint64_t>(lookahead + 1));
  return total;
}

std::uint64_t Binomial(int n, int k) {
  if (k < 0 || n < 0 || k > n) return 0;
  if (k > n - k) k = n - k;
  std::uint64_t r = 1;
  // r·(n−k+i)/i stays an integer at every step (it is C(n−k+i, i)).
  for (int i = 1; i <= k; ++i) r = CheckedMul(r, static_cast<std::uint64_t>(n - k + i)) / static_cast<std::uint64_t>(i);
  return r;
}

std::uint64_t CompositionCount(int horizon, int lookahead) {
  CheckSizes(horizon, lookahead);
  std::uint64_t total = 0;
  for (int i = 1; i <= lookahead + 1; ++i) total = CheckedAdd(total, Binomial(horizon - 1, i - 1));
  return total;
}

std::uint64_t StaircaseCount(int horizon, int lookahead) {
  CheckSizes(horizon, lookahead);
  std::uint64_t total = 0;
  for (int m = 0; m <= lookahead; ++m) total = CheckedAdd(total, Binomial(horizon, m));
  return total;
}

std::uint64_t MintimSpaceCount(int horizon, int lookahead) {
  CheckSizes(horizon, lookahead);
  return lookahead == 0 ? 1 : Binomial(horizon + 1, lookahead);
}

}  // namespace polystance::mpc
