#include "bench/shard/shard_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace herdbench::bench {
namespace {

bool ParseInt(const std::string& text, int* value) {
  if (text.empty() || text.size() > 9) return false;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
  }
  *value = std::stoi(text);
  return true;
}

}  // namespace

ShardSpec ParseShardSpec(const std::string& text) {
  const auto slash = text.find('/');
  ShardSpec spec;
  const bool ok = slash != std::string::npos &&
                  ParseInt(text.substr(0, slash), &spec.index) &&
                  ParseInt(text.substr(slash + 1), &spec.count) &&
                  spec.count >= 1 && spec.index >= 1 &&
                  spec.index <= spec.count;
  if (!ok) {
    throw std::invalid_argument(
        "--shard: expected K/N with integers 1 <= K <= N (e.g. 2/4), got '" +
        text + "'");
  }
  return spec;
}

std::vector<int> ShardPlan::Members(int shard) const {
  std::vector<int> members;
  for (std::size_t i = 0; i < shard_of.size(); ++i) {
    if (shard_of[i] == shard) members.push_back(static_cast<int>(i));
  }
  return members;
}

double ShardPlan::Imbalance() const {
  if (load.empty()) return 1;
  const double total = std::accumulate(load.begin(), load.end(), 0.0);
  const double mean = total / static_cast<double>(load.size());
  return mean > 0 ? *std::max_element(load.begin(), load.end()) / mean : 1;
}

std::string ShardPlan::Fingerprint(
    const std::vector<std::string>& names) const {
  std::string text = std::to_string(count) + "\n";
  for (std::size_t i = 0; i < names.size() && i < shard_of.size(); ++i) {
    text += names[i] + "\t" + std::to_string(shard_of[i]) + "\n";
  }
  return Fnv1aHex(text);
}

ShardPlan PlanShards(const std::vector<std::string>& names,
                     const std::vector<double>& costs, int count) {
  if (costs.size() != names.size()) {
    throw std::invalid_argument("shard plan: " + std::to_string(names.size()) +
                                " benchmarks but " +
                                std::to_string(costs.size()) + " costs");
  }
  if (count < 1 || static_cast<std::size_t>(count) > names.size()) {
    throw std::invalid_argument(
        "--shard: " + std::to_string(count) + " shards of " +
        std::to_string(names.size()) +
        " benchmarks; expected between 1 and the number of benchmarks "
        "(every shard gets at least one)");
  }
  for (std::size_t i = 0; i < costs.size(); ++i) {
    if (!std::isfinite(costs[i]) || costs[i] <= 0) {
      throw std::invalid_argument("shard plan: cost of '" + names[i] +
                                  "' is not a finite number > 0");
    }
  }
  std::vector<int> order(names.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return costs[a] > costs[b]; });
  ShardPlan plan;
  plan.count = count;
  plan.shard_of.assign(names.size(), 0);
  plan.load.assign(count, 0.0);
  for (int i : order) {
    // The least loaded shard, the lowest number on ties. The first `count`
    // benchmarks each open a new shard since costs are > 0.
    const auto lightest = std::min_element(plan.load.begin(), plan.load.end());
    plan.shard_of[i] = static_cast<int>(lightest - plan.load.begin()) + 1;
    *lightest += costs[i];
  }
  return plan;
}

std::string Fnv1aHex(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(hash));
  return hex;
}

std::string SuiteVersion(const std::vector<std::string>& all_names) {
  std::string text;
  for (const std::string& name : all_names) text += name + "\n";
  return Fnv1aHex(text);
}

}  // namespace herdbench::bench
