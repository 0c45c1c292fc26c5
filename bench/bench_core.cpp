// Times the paradyn core per sample: the whole pipeline (evaluate), each
// stage alone, Newton-Euler and the diagnostics, over random samples inside
// the workspace. Prints one JSON object.
//
//   bench_core [--samples N] [--passes P]
//
// Every figure is the median over P passes of (time of one pass over all N
// samples) / N, after one pass of warm-up. A stage alone is timed on blocks of
// Data prepared by the stages before it (untimed), so that only the stage's
// own work is counted; the cost of reading the timer is measured the same way
// with an empty stage and subtracted.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "paradyn/paradyn.hpp"

using namespace paradyn;
using Clock = std::chrono::steady_clock;

namespace {

constexpr size_t kBlock = 32;  // Data per timed block: 32 x 6 kB stays in L2

struct Samples {
  std::vector<Vec3> q, qd, qdd;
};

// The distributions of tests/conftest.py's random_motion.
Samples random_samples(const Model& model, size_t n, unsigned seed) {
  std::mt19937_64 engine(seed);
  const auto uniform = [&engine](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine);
  };
  Samples s;
  for (size_t i = 0; i < n; ++i) {
    s.q.emplace_back(model.home_height() + uniform(-0.1, 0.2), uniform(-0.3, 0.3), uniform(-0.3, 0.3));
    s.qd.emplace_back(0.5 * uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    s.qdd.emplace_back(uniform(-2, 2), uniform(-2, 2), uniform(-2, 2));
  }
  return s;
}

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())))];
}

using Step = std::function<void(Data&, size_t)>;

class Bench {
 public:
  Bench(const Model& model, const Samples& samples, int passes)
      : model_(model), samples_(samples), passes_(passes), block_(kBlock, Data(model)) {}

  // ns per sample of `stage` on Data that `prepare` has brought up to it.
  double stage(const Step& prepare, const Step& stage) {
    std::vector<double> ns;
    for (int pass = -1; pass < passes_; ++pass) {  // pass -1 warms up
      const double t = stage_pass(prepare, stage);
      if (pass >= 0) ns.push_back(t);
    }
    return median(ns);
  }

  // ns per sample of the whole pipeline run sample after sample on one Data,
  // as a controller would; and the 99th percentile of single calls, each
  // timed on its own (timer included).
  std::pair<double, double> pipeline() {
    Data data(model_);
    const size_t n = samples_.q.size();
    std::vector<double> ns;
    for (int pass = -1; pass < passes_; ++pass) {
      const Clock::time_point t0 = Clock::now();
      for (size_t s = 0; s < n; ++s) check(evaluate(model_, data, samples_.q[s], samples_.qd[s], samples_.qdd[s]), data);
      if (pass >= 0) ns.push_back(1e9 * seconds(Clock::now() - t0) / static_cast<double>(n));
    }
    std::vector<double> single(n);
    for (size_t s = 0; s < n; ++s) {
      const Clock::time_point t0 = Clock::now();
      evaluate(model_, data, samples_.q[s], samples_.qd[s], samples_.qdd[s]);
      single[s] = 1e9 * seconds(Clock::now() - t0);
    }
    return {median(ns), percentile(single, 0.99)};
  }

  double checksum() const { return checksum_; }

 private:
  void check(Status status, const Data& data) {
    if (status != Status::ok) {
      std::fprintf(stderr, "bench_core: a sample failed: %s\n", describe(status));
      std::exit(1);
    }
    checksum_ += data.power.sum();
  }

  double stage_pass(const Step& prepare, const Step& stage) {
    const size_t n = samples_.q.size();
    Clock::duration total{};
    for (size_t begin = 0; begin < n; begin += kBlock) {
      const size_t count = std::min(kBlock, n - begin);
      for (size_t j = 0; j < count; ++j) prepare(block_[j], begin + j);
      const Clock::time_point t0 = Clock::now();
      for (size_t j = 0; j < count; ++j) stage(block_[j], begin + j);
      total += Clock::now() - t0;
    }
    return 1e9 * seconds(total) / static_cast<double>(n);
  }

  const Model& model_;
  const Samples& samples_;
  int passes_;
  std::vector<Data> block_;
  double checksum_ = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  size_t n = 100000;
  int passes = 15;
  for (int a = 1; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--samples")) n = std::strtoul(argv[a + 1], nullptr, 10);
    if (!std::strcmp(argv[a], "--passes")) passes = std::atoi(argv[a + 1]);
  }
  const Model model;
  const Samples s = random_samples(model, n, 20261212);
  Bench bench(model, s, passes);

  const Step none = [](Data&, size_t) {};
  const Step pos = [&](Data& d, size_t i) { positions(model, d, s.q[i]); };
  const Step vel = [&](Data& d, size_t i) { pos(d, i), velocities(model, d, s.qd[i]); };
  const Step acc = [&](Data& d, size_t i) { vel(d, i), accelerations(model, d, s.qdd[i]); };
  const Step virt = [&](Data& d, size_t i) { acc(d, i), virtual_velocities(model, d); };
  const Step all = [&](Data& d, size_t i) { evaluate(model, d, s.q[i], s.qd[i], s.qdd[i]); };
  std::vector<Reactions> reactions(kBlock);
  std::vector<Diagnostics> diagnosed(kBlock);

  const double timer = bench.stage(none, none);
  const auto alone = [&](const Step& prepare, const Step& stage) {
    return std::max(0.0, bench.stage(prepare, stage) - timer);
  };
  const double t_pos = alone(none, pos);
  const double t_vel = alone(pos, [&](Data& d, size_t i) { velocities(model, d, s.qd[i]); });
  const double t_acc = alone(vel, [&](Data& d, size_t i) { accelerations(model, d, s.qdd[i]); });
  const double t_virt = alone(acc, [&](Data& d, size_t) { virtual_velocities(model, d); });
  const double t_dyn = alone(virt, [&](Data& d, size_t) { inverse_dynamics(model, d); });
  const double t_newton = alone(all, [&](Data& d, size_t i) { newton_euler(model, d, reactions[i % kBlock]); });
  const double t_diag = alone(all, [&](Data& d, size_t i) { diagnostics(model, d, diagnosed[i % kBlock]); });
  const auto [t_pipeline, t_p99] = bench.pipeline();

  std::printf(
      "{\"samples\": %zu, \"passes\": %d, \"march\": \"%s\", \"pipeline_ns\": %.1f, \"pipeline_p99_ns\": %.1f, "
      "\"positions_ns\": %.1f, \"velocities_ns\": %.1f, \"accelerations_ns\": %.1f, "
      "\"virtual_velocities_ns\": %.1f, \"inverse_dynamics_ns\": %.1f, \"newton_euler_ns\": %.1f, "
      "\"diagnostics_ns\": %.1f, \"timer_ns\": %.2f, \"checksum\": %.17g}\n",
      n, passes, PARADYN_BENCH_MARCH, t_pipeline, t_p99, t_pos, t_vel, t_acc, t_virt, t_dyn, t_newton,
      t_diag, timer, bench.checksum());
  return 0;
}
