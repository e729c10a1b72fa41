#include "bench/testset/test_set_results.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace herdbench::testset {

std::string FormatResultsLabel(const TestSet& set,
                               const std::string& library_version,
                               const std::vector<ProblemResult>& results) {
  std::string out = set.name + " seed=" + std::to_string(set.seed) +
                    " generator=" + set.generator_version + " | " +
                    library_version + " | results";
  char token[64];
  for (const ProblemResult& r : results) {
    if (!r.applicable) {
      std::snprintf(token, sizeof token, " %d:N", r.index);
    } else {
      std::snprintf(token, sizeof token, " %d:%c:%d:%.4g:%.3g:%.3g:%.3g",
                    r.index, r.solved ? 'S' : 'F', r.iterations, r.time_s * 1e6,
                    r.residual_norm, r.stationarity, r.step_from_start);
    }
    out += token;
  }
  return out;
}

bool ParseResultsLabel(const std::string& label, LabelledResults* out,
                       std::string* error) {
  *out = LabelledResults{};
  const auto bar1 = label.find(" | ");
  const auto bar2 =
      bar1 == std::string::npos ? bar1 : label.find(" | ", bar1 + 3);
  if (bar2 == std::string::npos) {
    *error = "expected '<set> seed=.. generator=.. | <library> | results ...'";
    return false;
  }
  std::istringstream head(label.substr(0, bar1));
  std::string seed, generator;
  head >> out->set >> seed >> generator;
  if (seed.rfind("seed=", 0) != 0 || generator.rfind("generator=", 0) != 0) {
    *error = "expected 'seed=' and 'generator=' after the set name";
    return false;
  }
  char* end = nullptr;
  out->seed = std::strtoull(seed.c_str() + 5, &end, 10);
  if (*end != '\0') {
    *error = "bad seed '" + seed + "'";
    return false;
  }
  out->generator = generator.substr(10);
  out->library = label.substr(bar1 + 3, bar2 - bar1 - 3);
  std::istringstream tail(label.substr(bar2 + 3));
  std::string word;
  tail >> word;
  if (word != "results") {
    *error = "expected 'results' after the library";
    return false;
  }
  while (tail >> word) {
    ProblemResult r;
    char kind = 0;
    double time_us = 0;
    int consumed = 0;
    if (std::sscanf(word.c_str(), "%d:%c%n", &r.index, &kind, &consumed) < 2 ||
        r.index < 0) {
      *error = "bad result '" + word + "'";
      return false;
    }
    if (kind == 'N' && word.size() == static_cast<std::size_t>(consumed)) {
      r.applicable = false;
    } else if (kind == 'S' || kind == 'F') {
      // :<iterations>:<time us>, then (since the quality was recorded)
      // :<||h||>:<||J^T h||>:<||u - u0||>.
      const std::string rest = word.substr(consumed);
      int used = 0;
      if (std::sscanf(rest.c_str(), ":%d:%lf%n", &r.iterations, &time_us,
                      &used) != 2) {
        *error = "bad result '" + word + "'";
        return false;
      }
      if (static_cast<std::size_t>(used) != rest.size()) {
        int more = 0;
        if (std::sscanf(rest.c_str() + used, ":%lf:%lf:%lf%n", &r.residual_norm,
                        &r.stationarity, &r.step_from_start, &more) != 3 ||
            static_cast<std::size_t>(used + more) != rest.size()) {
          *error = "bad result '" + word + "'";
          return false;
        }
      }
      r.solved = kind == 'S';
      r.time_s = time_us * 1e-6;
    } else {
      *error = "bad result '" + word + "'";
      return false;
    }
    out->results.push_back(r);
  }
  return true;
}

}  // namespace herdbench::testset
