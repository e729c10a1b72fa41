// The generator of herd-v1 (test_set.h, docs/testset.md). Every random draw
// goes through PortableRandom, in a fixed order per stream, and each problem
// (and each closed loop) has its own stream derived from (name, seed, which
// part), so problems do not depend on one another's draws.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <Eigen/SVD>

#include "bench/testset/portable_random.h"
#include "bench/testset/test_set.h"
#include <herdbench/control/herding_residual.h>
#include <herdbench/control/implicit_controller.h>
#include <herdbench/models/static_reference.h>
#include <herdbench/sim/closed_loop/closed_loop_simulator.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::testset {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kKf = 0.25;
constexpr int kInstances = 2;
/// Closed loops the snapshots come from: T = 0.1 s, 40 samples (4 s),
/// v_max = 0.4 m/s, implicit `lm` with the comparison's tolerance.
constexpr double kLoopSampleTime = 0.1;
constexpr int kLoopSteps = 40;
constexpr double kLoopVMax = 0.4;
constexpr int kMaxLoopsPerCombination = 10;
/// A root counts as well posed when the smallest singular value of J_u is
/// at least this fraction of the largest (an isolated, well-conditioned
/// root for square herds, full row rank for wide ones).
constexpr double kMinSingularRatio = 1e-6;
/// Warm starts keep every herder this far from every evader (the Inverse
/// model is singular where a herder sits on an evader).
constexpr double kMinClearance = 0.05;
/// The verifying solve of a snapshot: lm-adaptive to ||h|| <= 1e-11.
constexpr double kVerifyTolerance = 1e-11;
constexpr int kVerifyIterations = 100;
/// A snapshot's root must lie within this distance (per herder) of the
/// herders' positions u_k (excludes only solves that ran away).
constexpr double kMaxRootShift = 10.0;

/// Stream ids: planted problems use their index; the others are offset.
constexpr std::uint64_t kLoopStream = 1u << 20;
constexpr std::uint64_t kStartStream = 2u << 20;

EvaderParameters DrawEvader(EvaderModelKind kind, PortableRandom& rng) {
  EvaderParameters e;
  e.kind = kind;
  if (kind == EvaderModelKind::kInverse) {
    e.gamma = rng.Uniform(0.5, 1.5);
  } else {
    e.alpha = rng.Uniform(0.4, 0.8);
    e.beta = rng.Uniform(0.3, 0.7);
    e.sigma = rng.Uniform(1.8, 2.5);
    e.scare_radius = 1.0;
  }
  return e;
}

/// Mixed herds alternate the two models from a random first one, so every
/// mixed herd (m >= 2) has both.
std::vector<EvaderParameters> DrawHerd(ModelClass model, int m,
                                       PortableRandom& rng) {
  std::vector<EvaderParameters> herd;
  const int first = rng.Index(2);
  for (int j = 0; j < m; ++j) {
    EvaderModelKind kind = EvaderModelKind::kInverse;
    if (model == ModelClass::kExponential ||
        (model == ModelClass::kMixed && (j + first) % 2 == 1)) {
      kind = EvaderModelKind::kExponential;
    }
    herd.push_back(DrawEvader(kind, rng));
  }
  return herd;
}

/// Evaders on a jittered grid (±0.5 m per coordinate), 4 m spacing: wide
/// enough that the exponential model's broad tails (sigma ~2 m) couple
/// neighbours only weakly.
Eigen::VectorXd DrawEvaderPositions(int m, double spacing,
                                    PortableRandom& rng) {
  const int cols = static_cast<int>(std::ceil(std::sqrt(double(m))));
  Eigen::VectorXd x(kDim * m);
  for (int j = 0; j < m; ++j) {
    x[2 * j] = spacing * (j % cols) + rng.Uniform(-0.5, 0.5);
    x[2 * j + 1] = spacing * (j / cols) + rng.Uniform(-0.5, 0.5);
  }
  return x;
}

/// Herder i at distance [r_low, r_high) from evader (i mod m); the extra
/// herders of a wide herd on the far side of the same evader.
Eigen::VectorXd DrawHerderPositions(const Eigen::VectorXd& x, int n,
                                    double r_low, double r_high,
                                    PortableRandom& rng) {
  const int m = static_cast<int>(x.size()) / kDim;
  Eigen::VectorXd u(kDim * n);
  std::vector<double> angle(m);
  for (int i = 0; i < n; ++i) {
    const int j = i % m;
    if (i < m) angle[j] = rng.Uniform(0, 2 * kPi);
    const double a = angle[j] + (i < m ? 0.0 : kPi * rng.Uniform(0.75, 1.25));
    const double r = rng.Uniform(r_low, r_high);
    u[2 * i] = x[2 * j] + r * std::cos(a);
    u[2 * i + 1] = x[2 * j + 1] + r * std::sin(a);
  }
  return u;
}

/// J_u(u) finite and well conditioned (kMinSingularRatio).
bool WellPosed(HerdingProblem& problem, const Eigen::VectorXd& u) {
  Eigen::VectorXd h(problem.state_size());
  Eigen::MatrixXd J(problem.state_size(), problem.action_size());
  if (!problem.Evaluate(u.data(), h.data(), J.data())) return false;
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(J);
  const Eigen::VectorXd& s = svd.singularValues();
  return s.size() > 0 && s[0] > 0 &&
         s[s.size() - 1] >= kMinSingularRatio * s[0];
}

double Clearance(const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
  double best = INFINITY;
  for (Eigen::Index i = 0; i < u.size(); i += kDim) {
    for (Eigen::Index j = 0; j < x.size(); j += kDim) {
      best = std::min(best, (u.segment<kDim>(i) - x.segment<kDim>(j)).norm());
    }
  }
  return best;
}

/// u0 = u* + d s_i (cos b_i, sin b_i) per herder with s_i in [0.5, 1) and
/// s = 1 for one random herder, so max_i |u0_i - u*_i| = d, d drawn in the
/// distance class (near: d in (0.02, 0.1]). Redrawn while a herder would
/// sit within kMinClearance of an evader.
Eigen::VectorXd DrawWarmStart(const Eigen::VectorXd& x,
                              const Eigen::VectorXd& root, DistanceClass c,
                              PortableRandom& rng) {
  double low = 0, high = 0;
  DistanceBounds(c, &low, &high);
  if (c == DistanceClass::kNear) low = 0.02;
  const int n = static_cast<int>(root.size()) / kDim;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const double d = high - (high - low) * rng.Unit();  // (low, high]
    const int longest = rng.Index(n);
    Eigen::VectorXd u0 = root;
    for (int i = 0; i < n; ++i) {
      const double s = i == longest ? 1.0 : rng.Uniform(0.5, 1.0);
      const double b = rng.Uniform(0, 2 * kPi);
      u0[2 * i] += d * s * std::cos(b);
      u0[2 * i + 1] += d * s * std::sin(b);
    }
    if (Clearance(x, u0) >= kMinClearance) return u0;
  }
  throw std::runtime_error("test set: no warm start clear of the evaders");
}

TestProblem MakeRecord(const std::string& name, int index, ModelClass model,
                       Origin origin, DistanceClass dc, int instance,
                       std::vector<EvaderParameters> herd, int n,
                       const Eigen::VectorXd& x, const Eigen::VectorXd& x_star,
                       const Eigen::VectorXd& root, std::uint64_t start_seed) {
  TestProblem p;
  p.index = index;
  char id[16];
  std::snprintf(id, sizeof id, "%03d", index);
  p.id = name + "/" + id;
  p.model = model;
  p.origin = origin;
  p.distance_class = dc;
  p.instance = instance;
  p.evaders = std::move(herd);
  p.num_herders = n;
  p.k_f = kKf;
  p.x = x;
  p.x_star = x_star;
  p.f_star = -kKf * (x - x_star);
  p.u_star = root;
  PortableRandom rng(start_seed);
  p.u0 = DrawWarmStart(x, root, dc, rng);
  auto problem = MakeHerdingProblem(p);
  p.root_residual = ResidualNorm(*problem, p.u_star);
  p.start_residual = ResidualNorm(*problem, p.u0);
  p.start_distance = MaxHerderDistance(p.u0, p.u_star);
  return p;
}

struct Planted {
  std::vector<EvaderParameters> herd;
  Eigen::VectorXd x, x_star, root;
};

/// u* drawn 0.8-1.2 m from the evaders; x* = x + f(x, u*) / K_f so that
/// f* = f(x, u*) and h(u*) = 0 up to rounding. Redrawn while J_u(u*) is
/// ill-conditioned or the residual exceeds kRootTolerance.
Planted DrawPlanted(ModelClass model, int m, int n, std::uint64_t seed,
                    int* rejected) {
  PortableRandom rng(seed);
  for (int attempt = 0; attempt < 100; ++attempt) {
    Planted out;
    out.herd = DrawHerd(model, m, rng);
    out.x = DrawEvaderPositions(m, 4.0, rng);
    out.root = DrawHerderPositions(out.x, n, 0.8, 1.2, rng);
    Eigen::VectorXd f(kDim * m);
    Herd(out.herd).Velocities(out.x.data(), out.root.data(), n, f.data());
    out.x_star = out.x + f / kKf;
    auto problem = std::make_unique<HerdingProblem>(
        Herd(out.herd), n,
        std::make_shared<StaticReference>(std::vector<double>(
            out.x_star.data(), out.x_star.data() + out.x_star.size())),
        kKf);
    problem->SetSample(out.x, 0.0);
    if (ResidualNorm(*problem, out.root) <= kRootTolerance &&
        WellPosed(*problem, out.root)) {
      return out;
    }
    ++*rejected;
  }
  throw std::runtime_error("test set: no well-posed planted problem");
}

/// A snapshot with its verified root.
struct Snapshot {
  Eigen::VectorXd x, root;
};

/// One closed loop of a random herd (implicit lm, started at a root), then
/// its samples in a
/// random order, each kept when a tight solve from u_k finds a
/// well-conditioned root within kMaxRootShift of u_k. Appends to `out`
/// until it holds `wanted`.
void CollectSnapshots(const std::vector<EvaderParameters>& herd, int n,
                      PortableRandom& rng, std::size_t wanted,
                      Eigen::VectorXd* x_star_out, std::vector<Snapshot>* out,
                      int* rejected) {
  const int m = static_cast<int>(herd.size());
  // A consistent start: the herders at a root of the initial state, the
  // reference x* = x0 + f(x0, u0) / K_f, so the root moves continuously as
  // the herd converges and the controller tracks it.
  const Eigen::VectorXd x0 = DrawEvaderPositions(m, 4.0, rng);
  // Herders 0.5-0.9 m from their evader: inside the exponential model's
  // scare radius (1 m), so the first samples do not cross its switch, and
  // short of sigma / sqrt(2), where its radial response vanishes.
  const Eigen::VectorXd u0 = DrawHerderPositions(x0, n, 0.5, 0.9, rng);
  Eigen::VectorXd f0(kDim * m);
  Herd(herd).Velocities(x0.data(), u0.data(), n, f0.data());
  const Eigen::VectorXd x_star = x0 + f0 / kKf;
  auto reference = std::make_shared<StaticReference>(
      std::vector<double>(x_star.data(), x_star.data() + x_star.size()));
  auto model = std::make_unique<HerdingProblem>(Herd(herd), n, reference, kKf);
  auto lm = MakeRootSolverOrThrow("lm");
  CommonOptions loop_options;
  loop_options.residual_tolerance = 1e-3;
  loop_options.step_tolerance = 1e-6;
  loop_options.max_iterations = 50;
  lm->Setup({kDim * n, kDim * m}, loop_options);
  ImplicitController controller(std::move(model), std::move(lm),
                                kLoopSampleTime);
  SimulationSettings settings;  // T is the controller's
  settings.steps = kLoopSteps;
  settings.v_max = kLoopVMax;
  const Trajectory tr =
      SimulateClosedLoop(controller, Herd(herd), *reference, x0, u0, settings);

  // Candidate samples 1..steps-1 in a random order (Fisher-Yates).
  std::vector<int> order;
  for (int k = 1; k < tr.steps; ++k) order.push_back(k);
  for (int i = static_cast<int>(order.size()) - 1; i > 0; --i) {
    std::swap(order[i], order[rng.Index(i + 1)]);
  }
  auto verifier = MakeRootSolverOrThrow("lm-adaptive");
  CommonOptions tight;
  tight.residual_tolerance = kVerifyTolerance;
  tight.step_tolerance = 1e-15;
  tight.max_iterations = kVerifyIterations;
  verifier->Setup({kDim * n, kDim * m}, tight);
  HerdingProblem problem(Herd(herd), n, reference, kKf);
  HerdingResidual residual(problem);
  for (const int k : order) {
    if (out->size() >= wanted) break;
    const Eigen::VectorXd x = tr.evaders.col(k);
    const Eigen::VectorXd uk = tr.herders.col(k);
    if (!x.allFinite() || !uk.allFinite()) continue;
    problem.SetSample(x, 0.0);
    // Start from the controller's own root at this sample, u_k + T v_k
    // (v_k before saturation), then from u_k.
    const Eigen::VectorXd controller_root =
        uk + kLoopSampleTime * tr.command.col(k);
    Eigen::VectorXd u = controller_root.allFinite() ? controller_root : uk;
    verifier->ResetWarmState();
    verifier->Solve(residual, u);
    if (ResidualNorm(problem, u) > kRootTolerance) {
      u = uk;
      verifier->ResetWarmState();
      verifier->Solve(residual, u);
    }
    if (ResidualNorm(problem, u) <= kRootTolerance &&
        MaxHerderDistance(u, uk) <= kMaxRootShift &&
        Clearance(x, u) >= kMinClearance && WellPosed(problem, u)) {
      out->push_back({x, u});
    } else {
      ++*rejected;
    }
  }
  *x_star_out = x_star;
}

}  // namespace

const std::vector<std::pair<int, int>>& HerdV1Sizes() {
  static const std::vector<std::pair<int, int>> sizes = {
      {2, 2},   {3, 3}, {5, 5},  {10, 10}, {20, 20},
      {50, 50}, {2, 4}, {5, 10}, {10, 20}};
  return sizes;
}

TestSet GenerateTestSet(const std::string& name, std::uint64_t seed,
                        const TestSetProgress& progress) {
  if (name != kHerdV1) {
    throw std::invalid_argument("unknown test set '" + name + "'; expected " +
                                kHerdV1);
  }
  const auto t0 = std::chrono::steady_clock::now();
  TestSet set;
  set.name = name;
  set.seed = seed;
  set.generator_version = kGeneratorVersion;
  const std::uint64_t base = MixSeed(HashText(name), seed);
  const ModelClass models[] = {ModelClass::kInverse, ModelClass::kExponential,
                               ModelClass::kMixed};
  const DistanceClass distances[] = {DistanceClass::kNear, DistanceClass::kMid,
                                     DistanceClass::kFar};
  const auto& sizes = HerdV1Sizes();
  // The expected work of a combination, for the progress: its closed loops
  // dominate, each sample a dense solve in n unknowns.
  const auto weight = [](int m, int n) {
    return static_cast<double>(m) * n * n;
  };
  double total_weight = 0, done_weight = 0;
  for (const auto& [m, n] : sizes) total_weight += 3 * weight(m, n);
  int combinations_done = 0;
  for (std::size_t s = 0; s < sizes.size(); ++s) {
    const auto [m, n] = sizes[s];
    for (int mi = 0; mi < 3; ++mi) {
      const ModelClass model = models[mi];
      // Planted problems: one stream each.
      for (int di = 0; di < 3; ++di) {
        for (int inst = 0; inst < kInstances; ++inst) {
          const int index = static_cast<int>(set.problems.size());
          const Planted pl = DrawPlanted(model, m, n, MixSeed(base, index),
                                         &set.rejected_planted);
          set.problems.push_back(
              MakeRecord(name, index, model, Origin::kPlanted, distances[di],
                         inst, pl.herd, n, pl.x, pl.x_star, pl.root,
                         MixSeed(base, kStartStream + index)));
        }
      }
      // Snapshots: closed loops of one random herd per combination (more
      // loops, each with a new herd, only when too few samples verify).
      const std::size_t wanted = 3 * kInstances;
      std::vector<Snapshot> snaps;
      std::vector<std::vector<EvaderParameters>> herds;
      std::vector<Eigen::VectorXd> targets;
      std::vector<int> loop_of;
      for (int loop = 0; snaps.size() < wanted; ++loop) {
        if (loop == kMaxLoopsPerCombination) {
          throw std::runtime_error("test set: too few verified snapshots for " +
                                   std::string(ToString(model)) +
                                   " m:" + std::to_string(m) +
                                   ",n:" + std::to_string(n));
        }
        PortableRandom rng(MixSeed(base, kLoopStream + 64 * s + 8 * mi + loop));
        herds.push_back(DrawHerd(model, m, rng));
        targets.emplace_back();
        const std::size_t before = snaps.size();
        CollectSnapshots(herds.back(), n, rng, wanted, &targets.back(), &snaps,
                         &set.rejected_snapshots);
        loop_of.insert(loop_of.end(), snaps.size() - before, loop);
      }
      for (int di = 0; di < 3; ++di) {
        for (int inst = 0; inst < kInstances; ++inst) {
          const int index = static_cast<int>(set.problems.size());
          const std::size_t k = di * kInstances + inst;
          set.problems.push_back(MakeRecord(
              name, index, model, Origin::kSnapshot, distances[di], inst,
              herds[loop_of[k]], n, snaps[k].x, targets[loop_of[k]],
              snaps[k].root, MixSeed(base, kStartStream + index)));
        }
      }
      done_weight += weight(m, n);
      if (progress) {
        progress(++combinations_done, static_cast<int>(3 * sizes.size()),
                 done_weight / total_weight,
                 "m:" + std::to_string(m) + ",n:" + std::to_string(n) + " " +
                     std::string(ToString(model)));
      }
    }
  }
  set.generation_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count();
  return set;
}

const TestSet& DefaultTestSet() {
  static const TestSet set = GenerateTestSet(kHerdV1, kDefaultSeed);
  return set;
}

}  // namespace herdbench::testset
