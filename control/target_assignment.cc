// AssignTargets with dlib's Hungarian method (HERDBENCH_WITH_DLIB=ON).
#include <herdbench/control/target_assignment.h>

#include <dlib/matrix.h>
#include <dlib/optimization/max_cost_assignment.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace herdbench {

namespace {

void CheckStacked(const Eigen::Ref<const Eigen::VectorXd>& v,
                  const char* what) {
  if (v.size() % 2 != 0) {
    throw std::invalid_argument(
        std::string("AssignTargets: ") + what +
        " must be stacked 2D positions (even length), got " +
        std::to_string(v.size()) + " entries");
  }
  if (!v.allFinite()) {
    throw std::invalid_argument(std::string("AssignTargets: ") + what +
                                " contain a non-finite coordinate");
  }
}

}  // namespace

bool TargetAssignmentAvailable() {
  return true;
}

std::vector<int> AssignTargets(
    const Eigen::Ref<const Eigen::VectorXd>& evaders,
    const Eigen::Ref<const Eigen::VectorXd>& targets) {
  CheckStacked(evaders, "evader positions");
  CheckStacked(targets, "target positions");
  const long m = evaders.size() / 2;
  const long k = targets.size() / 2;
  if (k < m) {
    throw std::invalid_argument("AssignTargets: " + std::to_string(m) +
                                " evaders but only " + std::to_string(k) +
                                " targets");
  }
  if (m == 0) return {};
  // dlib's Hungarian method needs integer costs: squared distances in units
  // of 1e-12 m^2 (exact ordering for differences above that), negated into
  // a profit. Extra rows (k > m) are dummy evaders with zero profit.
  double max_d2 = 0.0;
  for (long j = 0; j < m; ++j) {
    for (long t = 0; t < k; ++t) {
      max_d2 = std::max(max_d2,
                        (evaders.segment<2>(2 * j) - targets.segment<2>(2 * t))
                            .squaredNorm());
    }
  }
  // Keep k * max profit below 2^62.
  const double limit = 4.0e18 / static_cast<double>(k);
  const double scale = max_d2 > 0.0 ? std::min(1e12, limit / max_d2) : 1.0;
  dlib::matrix<std::int64_t> profit(k, k);
  for (long row = 0; row < k; ++row) {
    for (long t = 0; t < k; ++t) {
      if (row < m) {
        const double d2 =
            (evaders.segment<2>(2 * row) - targets.segment<2>(2 * t))
                .squaredNorm();
        profit(row, t) = -static_cast<std::int64_t>(std::llround(d2 * scale));
      } else {
        profit(row, t) = 0;
      }
    }
  }
  const std::vector<long> assignment = dlib::max_cost_assignment(profit);
  std::vector<int> result(static_cast<size_t>(m));
  for (long j = 0; j < m; ++j)
    result[static_cast<size_t>(j)] = static_cast<int>(assignment[j]);
  return result;
}

}  // namespace herdbench
