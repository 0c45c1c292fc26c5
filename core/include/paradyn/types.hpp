// Fixed-size types shared by the whole core.
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products, rotations
#include <Eigen/LU>        // 3x3 inverses and determinants

namespace paradyn {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Active legs A, B, C in this order; the passive leg D comes after them
// wherever the four legs are stored together.
inline constexpr int kActiveLegs = 3;
inline constexpr int kLegD = 3;
inline constexpr int kLegs = 4;
inline constexpr std::array<char, kLegs> kLegNames = {'A', 'B', 'C', 'D'};

}  // namespace paradyn
