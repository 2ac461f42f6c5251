// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The camera-model family: projection between points in a camera's optical frame (z along the
// axis, x right, y down; metres) and pixels ((0, 0) = centre of the top-left pixel).
//
// Identities every implementation satisfies (the conformance suite checks them):
//   - project(p) is invalid, never a wrapped pixel, outside the model's valid region;
//   - for a valid pixel uv, project(s · unproject(uv)) == uv for every s > 0 (to 1e-6 px);
//   - unproject returns unit vectors;
//   - identical inputs give identical outputs.
#ifndef AVM_SDK_CAMERA_MODEL_H_
#define AVM_SDK_CAMERA_MODEL_H_

#include <array>
#include <cstddef>
#include <cstdint>

#include "avm/sdk/abi.h"
#include "avm/sdk/plugin.h"
#include "avm/sdk/status.h"

namespace avm::sdk {

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;

struct ImageSize {
  int32_t width = 0;
  int32_t height = 0;
};

// Implement this to provide a camera model.
class CameraModelPlugin : public Plugin {
 public:
  static constexpr avm_family kFamily = AVM_FAMILY_CAMERA_MODEL;
  using Table = avm_camera_model_table;
  using Plugin::Plugin;

  // Pixel of a point in the optical frame; false outside the valid region.
  virtual bool project(const Vec3& p_cam, Vec2* uv) const = 0;
  // Unit ray in the optical frame through pixel uv; false where the pixel has no ray.
  virtual bool unproject(const Vec2& uv, Vec3* ray) const = 0;
  // The image size the instance was configured for [px].
  virtual ImageSize image_size() const = 0;

  static void fill_table(Table* table) {
    table->project = [](avm_instance* instance, const double* p_cam, size_t count, double* uv,
                        uint8_t* valid, avm_error* error) {
      return guard(error, [&] {
        const auto& self = family_of<CameraModelPlugin>(instance);
        for (size_t i = 0; i < count; ++i) {
          Vec2 out{0.0, 0.0};
          valid[i] = self.project({p_cam[3 * i], p_cam[3 * i + 1], p_cam[3 * i + 2]}, &out) ? 1 : 0;
          uv[2 * i] = out[0];
          uv[2 * i + 1] = out[1];
        }
      });
    };
    table->unproject = [](avm_instance* instance, const double* uv, size_t count, double* rays,
                          uint8_t* valid, avm_error* error) {
      return guard(error, [&] {
        const auto& self = family_of<CameraModelPlugin>(instance);
        for (size_t i = 0; i < count; ++i) {
          Vec3 ray{0.0, 0.0, 0.0};
          valid[i] = self.unproject({uv[2 * i], uv[2 * i + 1]}, &ray) ? 1 : 0;
          for (int k = 0; k < 3; ++k) {
            rays[3 * i + k] = ray[k];
          }
        }
      });
    };
    table->image_size = [](avm_instance* instance, int32_t* width, int32_t* height,
                           avm_error* error) {
      return guard(error, [&] {
        const ImageSize size = family_of<CameraModelPlugin>(instance).image_size();
        *width = size.width;
        *height = size.height;
      });
    };
  }
};

// Calls a camera-model instance through its table (the kernel, or a plugin that composes one).
// Throws Error on a failed call.
class CameraModel {
 public:
  CameraModel(avm_instance* instance, const avm_camera_model_table* table)
      : instance_(instance), table_(table) {}

  bool project(const Vec3& p_cam, Vec2* uv) const {
    uint8_t valid = 0;
    project(p_cam.data(), 1, uv->data(), &valid);
    return valid != 0;
  }
  bool unproject(const Vec2& uv, Vec3* ray) const {
    uint8_t valid = 0;
    unproject(uv.data(), 1, ray->data(), &valid);
    return valid != 0;
  }
  void project(const double* p_cam, size_t count, double* uv, uint8_t* valid) const {
    avm_error error{};
    throw_on_error(table_->project(instance_, p_cam, count, uv, valid, &error), error, "project");
  }
  void unproject(const double* uv, size_t count, double* rays, uint8_t* valid) const {
    avm_error error{};
    throw_on_error(table_->unproject(instance_, uv, count, rays, valid, &error), error,
                   "unproject");
  }
  ImageSize image_size() const {
    avm_error error{};
    ImageSize size;
    throw_on_error(table_->image_size(instance_, &size.width, &size.height, &error), error,
                   "image_size");
    return size;
  }

 private:
  avm_instance* instance_;
  const avm_camera_model_table* table_;
};

}  // namespace avm::sdk

#endif  // AVM_SDK_CAMERA_MODEL_H_
