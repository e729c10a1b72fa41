#pragma once

#include <optional>
#include <string_view>

namespace herdbench {

/// The evader motion models of the paper (Sec. II).
enum class EvaderModelKind {
  /// f_j = gamma_j * sum_i d_ij / |d_ij|^3            (eq. 2)
  kInverse,
  /// f_j = g_j * sum_i d_ij * exp(-|d_ij|^2 / sigma_j^2), g_j = alpha_j when
  /// any herder is within scare_radius of evader j ("scared"), beta_j*alpha_j
  /// otherwise (eq. 3 with the switch applied per evader).
  kExponential,
};

std::string_view ToString(EvaderModelKind kind);
std::optional<EvaderModelKind> ParseEvaderModelKind(std::string_view name);

/// One evader's model and parameters. Only the fields of its kind are used.
struct EvaderParameters {
  EvaderModelKind kind = EvaderModelKind::kInverse;
  double gamma = 1.0;         ///< Inverse: gain (> 0).
  double alpha = 0.6;         ///< Exponential: gain when scared (> 0).
  double beta = 0.5;          ///< Exponential: calm factor, 0 < beta < 1.
  double sigma = 2.0;         ///< Exponential: length scale (> 1 in the paper).
  double scare_radius = 1.0;  ///< Exponential: r, metres (> 0).
};

}  // namespace herdbench
