// Fixed-size types shared by the whole core.
#pragma once

#include <array>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products, rotations
#include <Eigen/LU>        // inverses and determinants

namespace paradyn {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
// The same of another scalar, for the stages templated on it.
template <typename S>
using Vec3Of = Eigen::Matrix<S, 3, 1>;
template <typename S>
using Vec2Of = Eigen::Matrix<S, 2, 1>;
template <typename S>
using Mat3Of = Eigen::Matrix<S, 3, 3>;

// A member of the family has k coordinates (the passive chain's joints) and
// as many legs, k <= kMaxCoordinates. Per-coordinate and per-leg values are
// stored at that capacity and sized k: no heap, whatever the member.
inline constexpr int kMaxCoordinates = 6;
inline constexpr int kMaxLegs = kMaxCoordinates;

// The singularity measure above which a pose is singular, unless
// limits.singularity_condition says otherwise (docs/method.md).
inline constexpr double kSingularityCondition = 1e8;

template <typename S>
using VecXOf = Eigen::Matrix<S, Eigen::Dynamic, 1, 0, kMaxCoordinates, 1>;
template <typename S>
using MatXOf = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCoordinates, kMaxCoordinates>;
template <typename S>
using Mat3XOf = Eigen::Matrix<S, 3, Eigen::Dynamic, 0, 3, kMaxCoordinates>;
using VecX = VecXOf<double>;
using MatX = MatXOf<double>;
using Mat3X = Mat3XOf<double>;
using MatX3 = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxCoordinates, 3>;

// Inputs of k values: any contiguous vector (Vec3, VecX, a mapped array).
using VectorRef = Eigen::Ref<const Eigen::VectorXd>;

enum class JointType { revolute, prismatic };

// a where m holds, else b: for one sample's scalar (a double, a
// derivative's); a pack of samples chooses lane by lane (src/pack.hpp).
template <typename S>
S select(bool m, const S& a, const S& b) {
  return m ? a : b;
}

// A k-sized vector or matrix (of Data, sized once, or an input) seen as the
// fixed-size Rows x Cols matrix it holds, for the algorithms written for a
// compile-time K: their arithmetic is then unrolled.
template <int Rows, int Cols, typename Plain>
auto fixed(Plain&& m) {
  using Scalar = std::remove_pointer_t<decltype(m.data())>;  // const for read-only storage
  using Matrix = Eigen::Matrix<std::remove_const_t<Scalar>, Rows, Cols>;
  eigen_assert(m.rows() == Rows && m.cols() == Cols);
  return Eigen::Map<std::conditional_t<std::is_const_v<Scalar>, const Matrix, Matrix>>(m.data());
}
// Runs f(std::integral_constant<int, K>) for the member's k, 1..6: the
// per-sample algorithms are written once for a compile-time K, so that
// their matrices are fixed-size.
template <typename F>
decltype(auto) with_coordinates(int k, F&& f) {
  switch (k) {
    case 1: return f(std::integral_constant<int, 1>{});
    case 2: return f(std::integral_constant<int, 2>{});
    case 3: return f(std::integral_constant<int, 3>{});
    case 4: return f(std::integral_constant<int, 4>{});
    case 5: return f(std::integral_constant<int, 5>{});
    default: return f(std::integral_constant<int, 6>{});
  }
}

}  // namespace paradyn
