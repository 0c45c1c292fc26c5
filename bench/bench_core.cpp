// Times the paradyn core per sample: the whole pipeline (evaluate), the
// batch of the actuators' outputs on one thread (run_batch, in packs), the
// workspace measures with statics (PoseBatch, in packs, and measure_pose()
// one pose at a time), each stage alone, Newton-Euler and the diagnostics, over random samples inside
// the workspace, and the equations of motion (forward dynamics, one RK4 step
// of 1 ms) under each sample's own actuator forces, for the paper's robot and
// for the Gough-Stewart platform of examples/gough_stewart.toml (keys
// stewart_*), the 6-RUS platform of examples/rus_stewart.toml (rus_stewart_*)
// and the Delta of examples/delta.toml (delta_*), and each of those members'
// forces at one fixed sample (PREFIX_check, which bench.py compares with
// paradyn's for the preset). Prints one JSON object.
//
//   bench_core [--samples N] [--passes P]
//   bench_core --count paper|stewart|rus_stewart|delta [--samples N]   evaluate only, untimed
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
  std::vector<VecX> q, qd, qdd;
};

// The paper's robot: the distributions of tests/conftest.py's random_motion.
// Another member: within `reach` (m, rad) of home, rates and accelerations
// of the same sizes.
Samples random_samples(const Model& model, size_t n, unsigned seed, double reach) {
  std::mt19937_64 engine(seed);
  const auto uniform = [&engine](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine);
  };
  const int k = model.coordinates();
  Samples s;
  for (size_t i = 0; i < n; ++i) {
    VecX q = model.home(), qd(k), qdd(k);
    if (model.paper()) {
      q += Vec3(uniform(-0.1, 0.2), uniform(-0.3, 0.3), uniform(-0.3, 0.3));
      qd = Vec3(0.5 * uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      qdd = Vec3(uniform(-2, 2), uniform(-2, 2), uniform(-2, 2));
    } else {
      for (int j = 0; j < k; ++j) {
        q(j) += uniform(-reach, reach);
        qd(j) = uniform(-1, 1);
        qdd(j) = uniform(-2, 2);
      }
    }
    s.q.push_back(q);
    s.qd.push_back(qd);
    s.qdd.push_back(qdd);
  }
  return s;
}

ChainJointParameters chain_joint(const char* name, JointType type, const Vec3& axis, const Vec3& point, double home) {
  ChainJointParameters j;
  j.name = name;
  j.joint = type;
  j.axis = axis;
  j.point = point;
  j.home = home;
  return j;
}

// x, y, z along the base axes (home: G), then yaw, pitch, roll about z, y, x through G.
std::vector<ChainJointParameters> free_chain(const Vec3& G) {
  const auto P = JointType::prismatic, R = JointType::revolute;
  return {chain_joint("x", P, Vec3::UnitX(), Vec3::Zero(), G(0)), chain_joint("y", P, Vec3::UnitY(), Vec3::Zero(), G(1)),
          chain_joint("z", P, Vec3::UnitZ(), Vec3::Zero(), G(2)), chain_joint("yaw", R, Vec3::UnitZ(), G, 0.0),
          chain_joint("pitch", R, Vec3::UnitY(), G, 0.0), chain_joint("roll", R, Vec3::UnitX(), G, 0.0)};
}

// The Gough-Stewart platform of examples/gough_stewart.toml, with its
// numbers as written there (rounded to 0.1 mm; the model normalises the
// directions as the config's loader does). bench.py checks that it is the
// same robot: the forces of check_sample() below must be paradyn's
// for that preset to 1e-12.
Mechanism gough_stewart() {
  Mechanism m;
  m.gravity = 9.81;
  m.platform.origin = Vec3(0.0, 0.0, 1.0);
  m.platform.mass = 100.0;
  m.platform.com = Vec3::Zero();
  m.platform.inertia = Vec3(12.3, 12.3, 24.5).asDiagonal();
  m.chain = free_chain(m.platform.origin);
  struct Numbers {
    const char* name;
    Vec3 base, platform, hooke_axis, ball_axis;
  };
  const Numbers legs[] = {
      {"A", {0.9848, -0.1736, 0.0}, {0.3857, -0.4596, 0.0}, {0.4308, -0.9025, 0.0}, {-0.4991, -0.2383, 0.8331}},
      {"B", {0.9848, 0.1736, 0.0}, {0.3857, 0.4596, 0.0}, {-0.4308, -0.9025, 0.0}, {-0.4991, 0.2383, 0.8331}},
      {"C", {-0.3420, 0.9397, 0.0}, {0.2052, 0.5638, 0.0}, {0.5662, 0.8243, 0.0}, {0.4559, -0.3131, 0.8331}},
      {"D", {-0.6428, 0.7660, 0.0}, {-0.5909, 0.1042, 0.0}, {0.9969, 0.0782, 0.0}, {0.0432, -0.5514, 0.8331}},
      {"E", {-0.6428, -0.7660, 0.0}, {-0.5909, -0.1042, 0.0}, {-0.9969, 0.0782, 0.0}, {0.0432, 0.5514, 0.8331}},
      {"F", {-0.3420, -0.9397, 0.0}, {0.2052, -0.5638, 0.0}, {-0.5662, 0.8243, 0.0}, {0.4559, 0.3131, 0.8331}},
  };
  for (const Numbers& numbers : legs) {
    LegParameters leg;
    leg.name = numbers.name;
    leg.kind = LegKind::ups;
    leg.base = numbers.base;
    leg.platform = numbers.platform;
    leg.hooke_axis = numbers.hooke_axis;
    leg.ball_axis = numbers.ball_axis;
    leg.closed_length = 1.0;
    leg.cylinder = {12.0, 0.35, 0.7, 0.02, 0.8};  // mass, com, inertia_transverse, inertia_axial, length
    leg.piston = {5.0, 0.4, 0.27, 0.005, 0.8};
    m.legs.push_back(leg);
  }
  return m;
}

// One RUS leg of a preset, its numbers as its config writes them; the
// Hooke joint's first axis is the motor's, the crank's inertia about its com.
struct RusNumbers {
  const char* name;
  Vec3 base, axis, crank_tip, platform, crank_com;
  double inertia[6];  // xx, xy, xz, yy, yz, zz
};

LegParameters rus_leg(const RusNumbers& numbers, double crank_mass, double rod_mass, const Vec3& ball_axis) {
  LegParameters leg;
  leg.name = numbers.name;
  leg.kind = LegKind::rus;
  leg.base = numbers.base;
  leg.axis = numbers.axis;
  leg.crank_tip = numbers.crank_tip;
  leg.platform = numbers.platform;
  leg.hooke_axis = numbers.axis;
  leg.ball_axis = ball_axis;
  const double* i = numbers.inertia;
  RigidBodyParameters crank;
  crank.mass = crank_mass;
  crank.com = numbers.crank_com;
  crank.inertia << i[0], i[1], i[2], i[1], i[3], i[4], i[2], i[4], i[5];
  leg.crank = crank;
  leg.rod.mass = rod_mass;
  return leg;
}

// The 6-RUS motion platform of examples/rus_stewart.toml (key prefix
// rus_stewart_); bench.py checks it is that preset, as the Gough-Stewart.
Mechanism rus_stewart() {
  Mechanism m;
  m.gravity = 9.81;
  m.platform.origin = Vec3(0.0, 0.0, 0.6);
  m.platform.mass = 60.0;
  m.platform.com = Vec3(0.0, 0.0, 0.1);
  m.platform.inertia = Vec3(1.84, 1.84, 3.68).asDiagonal();
  m.chain = free_chain(m.platform.origin);
  const RusNumbers legs[] = {
      {"M1", {0.579555, 0.155291, 0.0}, {-0.258819, 0.965926, 0.0}, {0.289778, 0.0776457, 0.0}, {0.176777, 0.176777, 0.0}, {0.434667, 0.116469, 0.0}, {0.173122, -0.043375, 0.0, 0.323378, 0.0, 0.175}},
      {"M2", {0.579555, -0.155291, 0.0}, {0.258819, 0.965926, 0.0}, {0.289778, -0.0776457, 0.0}, {0.176777, -0.176777, 0.0}, {0.434667, -0.116469, 0.0}, {0.173122, 0.043375, 0.0, 0.323378, 0.0, 0.175}},
      {"M3", {-0.424264, 0.424264, 0.0}, {-0.707107, -0.707107, 0.0}, {-0.212132, 0.212132, 0.0}, {-0.241481, 0.0647048, 0.0}, {-0.318198, 0.318198, 0.0}, {0.24825, 0.08675, 0.0, 0.24825, 0.0, 0.175}},
      {"M4", {-0.155291, 0.579555, 0.0}, {-0.965926, -0.258819, 0.0}, {-0.0776457, 0.289778, 0.0}, {0.0647048, 0.241481, 0.0}, {-0.116469, 0.434667, 0.0}, {0.323378, 0.043375, 0.0, 0.173122, 0.0, 0.175}},
      {"M5", {-0.155291, -0.579555, 0.0}, {0.965926, -0.258819, 0.0}, {-0.0776457, -0.289778, 0.0}, {0.0647048, -0.241481, 0.0}, {-0.116469, -0.434667, 0.0}, {0.323378, -0.043375, 0.0, 0.173122, 0.0, 0.175}},
      {"M6", {-0.424264, -0.424264, 0.0}, {0.707107, -0.707107, 0.0}, {-0.212132, -0.212132, 0.0}, {-0.241481, -0.0647048, 0.0}, {-0.318198, -0.318198, 0.0}, {0.24825, -0.08675, 0.0, 0.24825, 0.0, 0.175}},
  };
  for (const RusNumbers& numbers : legs) m.legs.push_back(rus_leg(numbers, 2.0, 1.5, Vec3::UnitZ()));
  return m;
}

// The Delta robot of examples/delta.toml (key prefix delta_).
Mechanism delta() {
  Mechanism m;
  m.gravity = 9.81;
  m.platform.origin = Vec3(0.0, 0.0, -0.6);
  m.platform.mass = 0.5;
  m.platform.com = Vec3(0.0, 0.0, -0.02);
  m.platform.inertia = Vec3(0.00045, 0.00045, 0.0009).asDiagonal();
  m.chain = free_chain(m.platform.origin);
  m.chain.resize(3);  // x, y, z: the plate translates
  const RusNumbers legs[] = {
      {"A", {0.2, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.425112, 0.0, -0.108741}, {0.05, 0.0, 0.0}, {0.312556, 0.0, -0.0543707}, {0.00306307, 0.0, 0.000734369, 0.00708333, 0.0, 0.00422859}},
      {"B", {-0.1, 0.173205, 0.0}, {-0.866025, -0.5, 0.0}, {-0.212556, 0.368158, -0.108741}, {-0.025, 0.0433013, 0.0}, {-0.156278, 0.270681, -0.0543707}, {0.00607827, 0.00174082, -0.000367184, 0.00406814, 0.000635982, 0.00422859}},
      {"C", {-0.1, -0.173205, 0.0}, {0.866025, -0.5, 0.0}, {-0.212556, -0.368158, -0.108741}, {-0.025, -0.0433013, 0.0}, {-0.156278, -0.270681, -0.0543707}, {0.00607827, -0.00174082, -0.000367184, 0.00406814, -0.000635982, 0.00422859}},
  };
  for (const RusNumbers& numbers : legs) m.legs.push_back(rus_leg(numbers, 0.4, 0.15, -Vec3::UnitZ()));
  return m;
}

// The sample whose forces bench.py compares with paradyn's for a preset:
// every coordinate off home, every rate and acceleration non-zero.
Samples check_sample(const Model& model) {
  const int k = model.coordinates();
  Samples s;
  s.q.push_back(model.home() + (VecX(6) << 0.03, -0.02, 0.04, 0.05, -0.04, 0.06).finished().head(k));
  s.qd.push_back((VecX(6) << 0.3, -0.2, 0.1, 0.4, -0.5, 0.6).finished().head(k));
  s.qdd.push_back((VecX(6) << -1.0, 0.8, 1.5, -0.7, 1.2, -0.9).finished().head(k));
  return s;
}

std::string json_vector(const VecX& v) {
  std::string text = "[";
  char number[32];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(number, sizeof number, "%s%.17g", i ? ", " : "", v(i));
    text += number;
  }
  return text + "]";
}

// "<prefix>check": the sample and the forces of the pipeline there.
std::string check(const Model& model, const std::string& prefix) {
  const Samples s = check_sample(model);
  Data data(model);
  const Status status = evaluate(model, data, s.q[0], s.qd[0], s.qdd[0]);
  if (status != Status::ok) {
    std::fprintf(stderr, "bench_core: the %scheck sample failed: %s\n", prefix.c_str(), describe(status));
    std::exit(1);
  }
  return "\"" + prefix + "check\": {\"q\": " + json_vector(s.q[0]) + ", \"qd\": " + json_vector(s.qd[0]) +
         ", \"qdd\": " + json_vector(s.qdd[0]) + ", \"force\": " + json_vector(data.force) + "}";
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

  // ns per sample of run_batch on one thread for the actuators' outputs,
  // the batch path that takes the samples in packs (batch.cpp).
  double batch() {
    const std::vector<std::string> names = {"stroke", "stroke_rate", "stroke_accel", "force", "power"};
    const std::vector<const Output*> outputs = select_outputs(model_, Method::virtual_powers, &names);
    const size_t n = samples_.q.size();
    const int k = model_.coordinates();
    std::vector<double> q, qd, qdd;
    for (size_t s = 0; s < n; ++s) {
      q.insert(q.end(), samples_.q[s].data(), samples_.q[s].data() + k);
      qd.insert(qd.end(), samples_.qd[s].data(), samples_.qd[s].data() + k);
      qdd.insert(qdd.end(), samples_.qdd[s].data(), samples_.qdd[s].data() + k);
    }
    std::vector<std::vector<double>> values(outputs.size());
    std::vector<BatchColumn> columns;
    for (size_t c = 0; c < outputs.size(); ++c) {
      values[c].resize(n * outputs[c]->size(model_));
      columns.push_back({outputs[c], values[c].data(), outputs[c]->size(model_)});
    }
    std::vector<double> ns;
    for (int pass = -1; pass < passes_; ++pass) {
      const Clock::time_point t0 = Clock::now();
      const BatchResult result = run_batch(model_, columns, BatchOptions{}, q.data(), qd.data(), qdd.data(), n, 1);
      if (pass >= 0) ns.push_back(1e9 * seconds(Clock::now() - t0) / static_cast<double>(n));
      if (result.failure.status != Status::ok) {
        std::fprintf(stderr, "bench_core: the batch failed at sample %zu: %s\n", result.failure.index,
                     describe(result.failure.status));
        std::exit(1);
      }
    }
    return median(ns);
  }

  // ns per pose of the workspace measures with statics and no limits, one
  // thread, at the samples' q: a PoseBatch (in packs for 3 or 6
  // coordinates), or measure_pose() one pose at a time.
  double workspace(bool packed) {
    const size_t n = samples_.q.size();
    const int k = model_.coordinates();
    std::vector<double> q;
    for (size_t s = 0; s < n; ++s) q.insert(q.end(), samples_.q[s].data(), samples_.q[s].data() + k);
    const Limits limits;
    PoseBatch poses(model_, limits, true);
    Data& data = block_[0];
    PoseMeasures measures;
    std::vector<double> ns;
    for (int pass = -1; pass < passes_; ++pass) {
      const Clock::time_point t0 = Clock::now();
      for (size_t s = 0; s < n; ++s) {
        const Status status =
            packed ? poses.measure(q.data(), s, n) : measure_pose(model_, data, samples_.q[s], limits, true, measures);
        if (status != Status::ok) {
          std::fprintf(stderr, "bench_core: a workspace pose failed: %s\n", describe(status));
          std::exit(1);
        }
      }
      if (pass >= 0) ns.push_back(1e9 * seconds(Clock::now() - t0) / static_cast<double>(n));
      checksum_ += packed ? poses.measures().jacobian_determinant : measures.jacobian_determinant;
    }
    return median(ns);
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

constexpr double kStep = 1e-3;  // s: the RK4 step timed, a 1 kHz loop

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

[[noreturn]] void fail(const std::string& prefix, const char* what, size_t sample, const std::string& detail) {
  std::fprintf(stderr, "bench_core: %s%s at sample %zu: %s\n", prefix.c_str(), what, sample, detail.c_str());
  std::exit(1);
}

// The actuator forces of each sample's motion, from the pipeline (virtual
// powers); and the check that forward_dynamics() undoes it: its qdd under
// those forces satisfies M qdd + h = J^T f to 1e-9 of |J^T f| (M qdd + h from
// the pipeline again, at that qdd).
std::vector<VecX> forces(const Model& model, const Samples& s, const std::string& prefix) {
  Data data(model);
  std::vector<VecX> f(s.q.size());
  VecX qdd;
  for (size_t i = 0; i < s.q.size(); ++i) {
    Status status = evaluate(model, data, s.q[i], s.qd[i], s.qdd[i]);
    if (status != Status::ok) fail(prefix, "evaluate", i, describe(status));
    f[i] = data.force;
    status = forward_dynamics(model, data, s.q[i], s.qd[i], f[i], qdd);
    if (status != Status::ok) fail(prefix, "forward_dynamics", i, describe(status));
    const VecX generalized = data.jacobian.transpose() * f[i];
    evaluate(model, data, s.q[i], s.qd[i], qdd);
    const double residual = (data.generalized_force - generalized).lpNorm<Eigen::Infinity>() /
                            generalized.lpNorm<Eigen::Infinity>();
    if (!(residual <= 1e-9)) fail(prefix, "forward dynamics: |M qdd + h - J^T f| / |J^T f|", i, number(residual));
  }
  return f;
}

// The check of rk4_step(): fourth order. From the first sample under its
// forces, one step of h and two of h/2 differ by C h^5 (the local error's
// leading term); at h/2, by C h^5 / 32.
void check_rk4(const Model& model, const Samples& s, const VecX& force, const std::string& prefix) {
  Data data(model);
  const auto apart = [&](double h) {
    VecX q1 = s.q[0], qd1 = s.qd[0], q2 = s.q[0], qd2 = s.qd[0];
    Status status = rk4_step(model, data, q1, qd1, force, h);
    for (int half = 0; half < 2 && status == Status::ok; ++half) status = rk4_step(model, data, q2, qd2, force, h / 2);
    if (status != Status::ok) fail(prefix, "rk4_step", 0, describe(status));
    return std::max((q1 - q2).lpNorm<Eigen::Infinity>(), (qd1 - qd2).lpNorm<Eigen::Infinity>());
  };
  const double ratio = apart(0.02) / apart(0.01);
  if (!(ratio > 24 && ratio < 40)) {
    fail(prefix, "rk4_step: not fourth order, step-halving ratio (32)", 0, number(ratio));
  }
}

// Every figure of one member, as "prefix<stage>_ns": value pairs.
std::string bench_member(const Model& model, size_t n, int passes, const std::string& prefix, double reach,
                         double& checksum) {
  const Samples s = random_samples(model, n, 20261212, reach);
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
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> y(model.legs(), model.parameter_count());
  const double t_regressor = alone(virt, [&](Data& d, size_t) { regressor(model, d, y); });
  const double t_newton = alone(all, [&](Data& d, size_t i) { newton_euler(model, d, reactions[i % kBlock]); });
  const double t_diag = alone(all, [&](Data& d, size_t i) { diagnostics(model, d, diagnosed[i % kBlock]); });
  // The equations of motion under each sample's own forces: forward
  // dynamics from (q, qd), and one RK4 step of kStep from there.
  const std::vector<VecX> f = forces(model, s, prefix);
  check_rk4(model, s, f[0], prefix);
  std::vector<VecX> qdd(kBlock), q_step(kBlock), qd_step(kBlock);
  const double t_forward =
      alone(none, [&](Data& d, size_t i) { forward_dynamics(model, d, s.q[i], s.qd[i], f[i], qdd[i % kBlock]); });
  const Step start = [&](Data&, size_t i) { q_step[i % kBlock] = s.q[i], qd_step[i % kBlock] = s.qd[i]; };
  const double t_rk4 = alone(start, [&](Data& d, size_t i) {
    rk4_step(model, d, q_step[i % kBlock], qd_step[i % kBlock], f[i], kStep);
  });
  const auto [t_pipeline, t_p99] = bench.pipeline();
  const double t_batch = bench.batch();
  const double t_workspace = bench.workspace(true), t_workspace_one_by_one = bench.workspace(false);
  checksum += bench.checksum();
  char text[2048];
  std::snprintf(text, sizeof text,
                "\"%spipeline_ns\": %.1f, \"%spipeline_p99_ns\": %.1f, \"%spositions_ns\": %.1f, "
                "\"%svelocities_ns\": %.1f, \"%saccelerations_ns\": %.1f, \"%svirtual_velocities_ns\": %.1f, "
                "\"%sinverse_dynamics_ns\": %.1f, \"%snewton_euler_ns\": %.1f, \"%sdiagnostics_ns\": %.1f, "
                "\"%sforward_dynamics_ns\": %.1f, \"%srk4_step_ns\": %.1f, \"%sregressor_ns\": %.1f, "
                "\"%sbatch_ns\": %.1f, \"%sworkspace_ns\": %.1f, \"%sworkspace_one_by_one_ns\": %.1f",
                prefix.c_str(), t_pipeline, prefix.c_str(), t_p99, prefix.c_str(), t_pos, prefix.c_str(), t_vel,
                prefix.c_str(), t_acc, prefix.c_str(), t_virt, prefix.c_str(), t_dyn, prefix.c_str(), t_newton,
                prefix.c_str(), t_diag, prefix.c_str(), t_forward, prefix.c_str(), t_rk4, prefix.c_str(),
                t_regressor, prefix.c_str(), t_batch, prefix.c_str(), t_workspace, prefix.c_str(),
                t_workspace_one_by_one);
  return text;
}

// --count: evaluate over the samples once, untimed, for an instruction
// count (valgrind --tool=callgrind; bench/run divides the inclusive count of
// each stage by the samples).
int count(const Model& model, size_t n, double reach = 0.1) {
  const Samples s = random_samples(model, n, 20261212, reach);
  Data data(model);
  double checksum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Status status = evaluate(model, data, s.q[i], s.qd[i], s.qdd[i]);
    if (status != Status::ok) {
      std::fprintf(stderr, "bench_core: a sample failed: %s\n", describe(status));
      return 1;
    }
    checksum += data.power.sum();
  }
  std::printf("{\"samples\": %zu, \"checksum\": %.17g}\n", n, checksum);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  size_t n = 100000;
  int passes = 15;
  std::string member;
  for (int a = 1; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--samples")) n = std::strtoul(argv[a + 1], nullptr, 10);
    if (!std::strcmp(argv[a], "--passes")) passes = std::atoi(argv[a + 1]);
    if (!std::strcmp(argv[a], "--count")) member = argv[a + 1];
  }
  if (member == "paper") return count(Model(), n);
  if (member == "stewart") return count(Model(gough_stewart()), n);
  if (member == "rus_stewart") return count(Model(rus_stewart()), n, 0.05);
  if (member == "delta") return count(Model(delta()), n);
  if (!member.empty()) {
    std::fprintf(stderr, "bench_core: --count takes paper, stewart, rus_stewart or delta, got %s\n", member.c_str());
    return 2;
  }
  double checksum = 0.0;
  const std::string paper = bench_member(Model(), n, passes, "", 0.1, checksum);
  std::string members;
  // Each member's samples within `reach` (m, rad) of home: a 6-RUS platform's
  // cranks reach less far than the Gough-Stewart's legs.
  const struct {
    const char* prefix;
    Mechanism mechanism;
    double reach;
  } members_timed[] = {{"stewart_", gough_stewart(), 0.1}, {"rus_stewart_", rus_stewart(), 0.05}, {"delta_", delta(), 0.1}};
  for (const auto& member : members_timed) {
    const Model model(member.mechanism);
    members += ", " + bench_member(model, n, passes, member.prefix, member.reach, checksum) + ", " +
               check(model, member.prefix);
  }
  std::printf("{\"samples\": %zu, \"passes\": %d, \"march\": \"%s\", %s%s, \"checksum\": %.17g}\n", n, passes,
              PARADYN_BENCH_MARCH, paper.c_str(), members.c_str(), checksum);
  return 0;
}
