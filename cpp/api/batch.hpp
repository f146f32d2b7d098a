// Contract v1.1, rl.batch: the single-item functions over flat arrays of n
// items (quaternions w,x,y,z; matrices row-major; Euler angles and vectors
// 3 numbers), looped here so that JavaScript crosses into wasm once per
// batch. Same conventions and the same core functions as the single-item
// API; each item is validated as it is read, and the first bad one stops the
// loop with a message naming its index (items before it are written, the rest
// of out is left as it was).
#pragma once

#include <cstddef>
#include <string_view>

#include "rotlab/message.hpp"

namespace rotlab::api::batch {

// Each returns no message (code None) on success, else the first problem.
Message quatFromEuler(std::string_view seq, const double* angles, double* quats, std::size_t n);
Message eulerFromQuat(const double* quats, std::string_view seq, double* angles, std::size_t n);
Message matrixFromQuat(const double* quats, double* matrices, std::size_t n);
Message quatFromMatrix(const double* matrices, double* quats, std::size_t n);
// ts is null for one t for all items.
Message slerp(const double* q0s, const double* q1s, const double* ts, double t, double* quats, std::size_t n);
Message rotateVectors(const double* quats, const double* vectors, double* out, std::size_t n);

}  // namespace rotlab::api::batch
