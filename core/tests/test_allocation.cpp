// Real-time safety: the per-sample algorithms never touch the heap, so that a
// controller can call them in its loop. Every allocation of this test
// program goes through the counters below: the global operator new and
// delete and, with glibc, malloc and its family (Eigen allocates with malloc).
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#include <gtest/gtest.h>

#include "testing.hpp"

namespace {

std::atomic<long> heap_calls{0};
thread_local bool counting = false;  // only on the test's thread, only while it asks

void note() {
  if (counting) ++heap_calls;
}

}  // namespace

void* operator new(std::size_t size) {
  note();
  if (void* p = std::malloc(size > 0 ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  note();
  return std::malloc(size > 0 ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void* operator new(std::size_t size, std::align_val_t align) {
  note();
  const std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) { return operator new(size, align); }
void operator delete(void* p) noexcept {
  note();
  std::free(p);
}
void operator delete[](void* p) noexcept { operator delete(p); }
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }
void operator delete[](void* p, std::size_t) noexcept { operator delete(p); }
void operator delete(void* p, std::align_val_t) noexcept { operator delete(p); }
void operator delete[](void* p, std::align_val_t) noexcept { operator delete(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { operator delete(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { operator delete(p); }

#ifdef __GLIBC__
extern "C" {
void* __libc_malloc(std::size_t) noexcept;
void* __libc_calloc(std::size_t, std::size_t) noexcept;
void* __libc_realloc(void*, std::size_t) noexcept;
void __libc_free(void*) noexcept;

void* malloc(std::size_t size) noexcept {
  note();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  note();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  note();
  return __libc_realloc(p, size);
}
void free(void* p) noexcept {
  if (p) note();
  __libc_free(p);
}
}
#endif

namespace paradyn {
namespace {

using testing::Random;

// Heap calls made by `work` on this thread.
template <typename Work>
long heap_calls_during(Work work) {
  const long before = heap_calls;
  counting = true;
  work();
  counting = false;
  return heap_calls - before;
}

void* volatile escape;  // keeps the compiler from leaving out the allocations below

TEST(Allocation, CountersSeeTheHeap) {
  EXPECT_GE(heap_calls_during([] {
              double* p = new double(1.0);
              escape = p;
              delete p;
            }),
            2);
#ifdef __GLIBC__
  EXPECT_GE(heap_calls_during([] {
              escape = std::malloc(64);
              std::free(escape);
            }),
            2);
#endif
}

// Heap calls during one Batch::run of the rows q, qd, qdd into columns of
// `outputs`, each sample's limits flagged; `done`: it went through.
long heap_calls_of_batch(const Model& model, const std::vector<const Output*>& outputs, BatchOptions options,
                         const std::vector<double>& q, const std::vector<double>& qd, const std::vector<double>& qdd,
                         bool& done) {
  const size_t n = q.size() / static_cast<size_t>(model.coordinates());
  std::vector<std::vector<double>> values;
  std::vector<BatchColumn> columns;
  for (const Output* o : outputs) {
    values.emplace_back(n * o->size(model));
    columns.push_back({o, values.back().data(), o->size(model)});
  }
  const std::unique_ptr<bool[]> violated(new bool[n]());
  Batch batch(model, columns, options);
  return heap_calls_during([&] { done = batch.run(q.data(), qd.data(), qdd.data(), 0, n, violated.get()); });
}

// The batch over every output, regular samples and one exactly on a Hooke
// joint's singularity kept with its NaN.
TEST(Allocation, NoneInTheBatchPerSample) {
  const Model model(testing::one_leg_on_z(Vec3(1.0, 0.0, 0.0), Vec3(0.5, 0.0, 0.0), Vec3::UnitX()));
  const size_t n = 1000;
  std::vector<double> q(n), qd(n, 0.1), qdd(n, 0.2);
  for (size_t s = 0; s < n; ++s) q[s] = s % 10 == 0 ? 0.0 : 1.0 + 0.1 * std::sin(0.01 * s);
  Limits limits;
  limits.stroke_max = 0.01;
  bool done = false;
  EXPECT_EQ(heap_calls_of_batch(model, select_outputs(model, Method::newton_euler, nullptr), {false, &limits}, q, qd,
                                qdd, done),
            0);
  EXPECT_TRUE(done);
}

// The batch in packs of samples, with limits, for every kind: the outputs
// that copy a field of Data.
TEST(Allocation, NoneInThePackedBatchWithLimits) {
  Random random(12);
  for (const auto kind : testing::kKinds) {
    const Model model(random.member(kind));
    const auto [q, qd, qdd] = testing::random_motion_rows(random, model, 203);
    std::vector<const Output*> fields;
    for (const Output* o : select_outputs(model, Method::virtual_powers, nullptr)) {
      if (o->write.field) fields.push_back(o);
    }
    Limits limits;
    limits.hooke_angle_max = 0.1;
    bool done = false;
    EXPECT_EQ(heap_calls_of_batch(model, fields, {true, &limits}, q, qd, qdd, done), 0) << testing::kind_name(kind);
    EXPECT_TRUE(done) << testing::kind_name(kind);
  }
}

TEST(Allocation, NoneInTheLoopOfEveryKind) {
  Random random(11);
  for (const auto kind : testing::kKinds) {
    const Model model(random.member(kind));
    std::vector<testing::Motion> motions;
    for (int s = 0; s < 2000; ++s) motions.push_back(testing::random_motion(random, model));
    Data data(model);
    Reactions reactions;
    Diagnostics diag;
    Limits limits;
    limits.stroke_max = 0.01;
    LimitValues values;
    LimitReport report;
    PoseMeasures measures;
    PoseBatch poses(model, limits, true);
    std::vector<double> rows;
    for (const testing::Motion& m : motions) rows.insert(rows.end(), m.q0.data(), m.q0.data() + m.q0.size());
    const ComputedTorque computed_torque(model, ControlGains{});
    const StrokePD stroke_pd(model, ControlGains{});
    Data scratch(model);
    Hydraulics hydraulics;
    for (Cylinder& c : hydraulics.cylinder) c = {2e-3, 1e-3, 1e-4, 1e-4, -10.0, 10.0};  // areas, volumes, ends
    Vibration vibration(model);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> y(model.legs(), model.parameter_count());
    VecX qdd, f, q, qd;
    int failures = 0;
    double sink = 0.0;
    const long calls = heap_calls_during([&] {
      for (size_t s = 0; s < motions.size(); ++s) {
        const testing::Motion& m = motions[s];
        if (evaluate(model, data, m.q0, m.qd0, m.qdd0) != Status::ok) ++failures;
        virtual_velocities(model, data);
        regressor(model, data, y);
        sink += y.sum();
        if (newton_euler(model, data, reactions) != Status::ok) ++failures;
        diagnostics(model, data, diag);
        limit_values(model, limits, data, diag, true, values);
        report.add(static_cast<long>(s), values);
        sink += kinetic_energy(model, data) + potential_energy(model, data) + mechanical_power(model, data) +
                newton_euler_residual(model, data, reactions);
        const VecX strokes = data.stroke;
        const NewtonReport newton = forward_kinematics(model, data, strokes, model.home());
        sink += newton.residual;
        if (measure_pose(model, data, m.q0, limits, true, measures) != Status::ok) ++failures;
        sink += measures.diagnostics.jacobian_condition;
        if (poses.measure(rows.data(), s, motions.size()) != Status::ok) ++failures;
        sink += poses.measures().diagnostics.jacobian_condition;
        if (forward_dynamics(model, data, m.q0, m.qd0, strokes, qdd) != Status::ok) ++failures;
        if (natural_frequencies(model, data, hydraulics, vibration) != Status::ok) ++failures;
        sink += vibration.frequency.sum();
        if (computed_torque.force(scratch, m.q0, m.qd0, m.q0, m.qd0, m.qdd0, f) != Status::ok) ++failures;
        q = m.q0;
        qd = m.qd0;
        if (rk4_step(model, data, q, qd, f, 1e-4) != Status::ok) ++failures;
        if (stroke_pd.force(scratch, q, qd, strokes, strokes, f) != Status::ok) ++failures;
        sink += qdd.sum() + f.sum() + q.sum();
      }
    });
    EXPECT_EQ(calls, 0) << testing::kind_name(kind);
    EXPECT_EQ(failures, 0) << testing::kind_name(kind);
    EXPECT_TRUE(std::isfinite(sink));
  }
}

// The searches of every assembly mode: the proven one (up to three
// coordinates) and the one by Newton starts.
TEST(Allocation, NoneInTheAssemblyModeSearches) {
  Random random(12);
  for (const auto kind : testing::kKinds) {
    const Model model(random.member(kind));
    const VecX strokes = testing::strokes_at(model, random.pose(model));
    Data data(model);
    AssemblyModes proven;
    FoundModes found;
    AssemblySearchOptions options;
    options.starts = 200;
    int modes = 0;
    const long calls = heap_calls_during([&] {
      if (model.coordinates() <= kMaxProvenCoordinates) {
        if (assembly_modes(model, data, strokes, proven) == Status::ok) modes += proven.count;
      }
      if (assembly_search(model, data, strokes, found, options) == Status::ok) modes += found.count;
    });
    EXPECT_EQ(calls, 0) << testing::kind_name(kind);
    EXPECT_GT(modes, 0) << testing::kind_name(kind);
  }
}

}  // namespace
}  // namespace paradyn
