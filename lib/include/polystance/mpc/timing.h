#pragma once
/// \file Transition timings and the staircase stance functions they define (spec/mpc.md
/// MPC-006 … MPC-008).
///
/// Convention (MPC-006): with N switches ahead of the current stance N0, τ_1 < τ_2 < … < τ_m < K
/// and τ_{m+1} = … = τ_N = K; step k ∈ 0..K uses stance N0 + #{j : τ_j < k}. So τ_j is the last
/// step spent in stance N0 + j − 1, τ_1 = 0 means step 1 already uses stance N0 + 1, and τ_j = K
/// means "switch j is not within the horizon". Every intermediate stance lasts ≥ 1 step.

#include <array>
#include <cstdint>
#include <string>

namespace polystance::mpc {

/// Largest lookahead N supported (fixed storage: no allocation in the search loops).
inline constexpr int kMaxLookahead = 6;

struct Timing {
  std::array<int, kMaxLookahead> tau{};  ///< τ_1..τ_N in tau[0..size−1]
  int size = 0;                          ///< N

  /// #{j : τ_j < k}: the stance of step k is N0 + StanceOffset(k).
  int StanceOffset(int k) const {
    int n = 0;
    for (int j = 0; j < size; ++j) n += tau[j] < k ? 1 : 0;
    return n;
  }
  /// Number of switches within the horizon (τ_j < K).
  int SwitchesWithin(int horizon) const { return StanceOffset(horizon); }
  bool operator==(const Timing& other) const;
  /// "(τ_1, …, τ_N)".
  std::string ToString() const;
};

/// The timing with every τ_j = K (no switch within the horizon).
Timing NoSwitchTiming(int lookahead, int horizon);

/// True when `t` follows MPC-006 for this horizon; else false with the reason in *why.
bool IsValidTiming(const Timing& t, int horizon, std::string* why);

/// p_i(K): partitions of K into exactly i positive parts (p_i(K) = p_{i−1}(K−1) + p_i(K−i)).
std::uint64_t PartitionsIntoExactly(int k, int i);
/// [paper] eq. 18: Σ_{i=1}^{N+1} p_i(K)·i! (129 for K = 15, N = 2) (MPC-007).
std::uint64_t PaperCandidateCount(int horizon, int lookahead);
/// (N+1)^K, every function {1..K} → {0..N} (14348907 for K = 15, N = 2); throws
/// std::overflow_error beyond 2⁶⁴.
std::uint64_t FullSpaceCount(int horizon, int lookahead);
/// Compositions of the K steps into i ≤ N+1 non-empty runs: Σ_{i=1}^{N+1} C(K−1, i−1) — what
/// eq. 18 means to count (its i! over-counts partitions with equal parts) (MPC-007).
std::uint64_t CompositionCount(int horizon, int lookahead);
/// Our candidate set (MPC-008): Σ_{m=0}^{N} C(K, m) staircases (121 for K = 15, N = 2) =
/// CompositionCount + Σ_{m=1}^{N} C(K−1, m−1) (those whose first run in 1..K is empty, τ_1 = 0).
std::uint64_t StaircaseCount(int horizon, int lookahead);
/// The space of [paper] Algorithm 1 generalised to N (MPC-011): 0 ≤ τ_1 < … < τ_N ≤ K, C(K+1, N)
/// (120 for K = 15, N = 2; it never tries "no switch within the horizon").
std::uint64_t MintimSpaceCount(int horizon, int lookahead);
/// C(n, k) (0 when k < 0 or k > n).
std::uint64_t Binomial(int n, int k);

/// Calls f(const Timing&) for every staircase of MPC-008 in lexicographic order of τ (ending
/// with the no-switch timing); no allocation.
template <class F>
void ForEachStaircase(int horizon, int lookahead, F&& f) {
  Timing t;
  t.size = lookahead;
  // Recursive enumeration without recursion: τ_j ranges over (τ_{j−1}, K], and once τ_j = K all
  // later ones are K as well.
  auto fill_from = [&](int j, int start) {
    for (int i = j; i < lookahead; ++i) t.tau[i] = start + (i - j) < horizon ? start + (i - j) : horizon;
  };
  fill_from(0, 0);
  for (;;) {
    f(static_cast<const Timing&>(t));
    // Advance the last index that can grow.
    int j = lookahead - 1;
    while (j >= 0 && t.tau[j] == horizon) --j;
    if (j < 0) return;
    // tau[j] < K: increase it; later entries restart just above it (capped at K).
    ++t.tau[j];
    fill_from(j + 1, t.tau[j] + 1);
    if (t.tau[j] == horizon) fill_from(j, horizon);
  }
}

}  // namespace polystance::mpc
