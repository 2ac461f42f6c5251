// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The image-to-image families of the perception chain [provisional, ABI 0.x]:
//   StitcherPlugin      the rig's camera images (rig order) → one BEV image (BGR8 or GRAY8);
//   FlareRemoverPlugin  BEV → BEV with ceiling-light reflections removed (+ optional mask);
//   SegmenterPlugin     BEV → LABEL8 image of the same size (class ids, 255 = ignore).
// Returned views point into memory the plugin owns (keep an sdk::Image member); they stay
// valid until the next call on the same instance. Identical inputs give identical outputs.
#ifndef AVM_SDK_IMAGE_FAMILIES_H_
#define AVM_SDK_IMAGE_FAMILIES_H_

#include <cstddef>

#include "avm/sdk/abi.h"
#include "avm/sdk/image.h"
#include "avm/sdk/plugin.h"
#include "avm/sdk/status.h"

namespace avm::sdk {

class StitcherPlugin : public Plugin {
 public:
  static constexpr avm_family kFamily = AVM_FAMILY_STITCHER;
  using Table = avm_stitcher_table;
  using Plugin::Plugin;

  virtual avm_image_view stitch(const avm_image_view* images, size_t count) = 0;

  static void fill_table(Table* table) {
    table->stitch = [](avm_instance* instance, const avm_image_view* images, size_t count,
                       avm_image_view* bev_out, avm_error* error) {
      return guard(error,
                   [&] { *bev_out = family_of<StitcherPlugin>(instance).stitch(images, count); });
    };
  }
};

struct FlareRemoval {
  avm_image_view bev{};   // the cleaned BEV image
  avm_image_view mask{};  // GRAY8, 255 where a flare was removed; data == nullptr when none
};

class FlareRemoverPlugin : public Plugin {
 public:
  static constexpr avm_family kFamily = AVM_FAMILY_FLARE_REMOVER;
  using Table = avm_flare_remover_table;
  using Plugin::Plugin;

  virtual FlareRemoval remove(const avm_image_view& bev) = 0;

  static void fill_table(Table* table) {
    table->remove = [](avm_instance* instance, const avm_image_view* bev, avm_image_view* bev_out,
                       avm_image_view* mask_out, avm_error* error) {
      return guard(error, [&] {
        check_image_view(*bev, "flare remover input");
        const FlareRemoval result = family_of<FlareRemoverPlugin>(instance).remove(*bev);
        *bev_out = result.bev;
        if (mask_out != nullptr) {
          *mask_out = result.mask;
        }
      });
    };
  }
};

class SegmenterPlugin : public Plugin {
 public:
  static constexpr avm_family kFamily = AVM_FAMILY_SEGMENTER;
  using Table = avm_segmenter_table;
  using Plugin::Plugin;

  virtual avm_image_view segment(const avm_image_view& bev) = 0;

  static void fill_table(Table* table) {
    table->segment = [](avm_instance* instance, const avm_image_view* bev,
                        avm_image_view* labels_out, avm_error* error) {
      return guard(error, [&] {
        check_image_view(*bev, "segmenter input");
        *labels_out = family_of<SegmenterPlugin>(instance).segment(*bev);
      });
    };
  }
};

// Clients: call an instance of each family through its table; throw Error on failure.
class Stitcher {
 public:
  Stitcher(avm_instance* instance, const avm_stitcher_table* table)
      : instance_(instance), table_(table) {}
  avm_image_view stitch(const avm_image_view* images, size_t count) const {
    avm_image_view out{};
    avm_error error{};
    throw_on_error(table_->stitch(instance_, images, count, &out, &error), error, "stitch");
    return out;
  }

 private:
  avm_instance* instance_;
  const avm_stitcher_table* table_;
};

class FlareRemover {
 public:
  FlareRemover(avm_instance* instance, const avm_flare_remover_table* table)
      : instance_(instance), table_(table) {}
  FlareRemoval remove(const avm_image_view& bev) const {
    FlareRemoval out;
    avm_error error{};
    throw_on_error(table_->remove(instance_, &bev, &out.bev, &out.mask, &error), error,
                   "remove flares");
    return out;
  }

 private:
  avm_instance* instance_;
  const avm_flare_remover_table* table_;
};

class Segmenter {
 public:
  Segmenter(avm_instance* instance, const avm_segmenter_table* table)
      : instance_(instance), table_(table) {}
  avm_image_view segment(const avm_image_view& bev) const {
    avm_image_view out{};
    avm_error error{};
    throw_on_error(table_->segment(instance_, &bev, &out, &error), error, "segment");
    return out;
  }

 private:
  avm_instance* instance_;
  const avm_segmenter_table* table_;
};

}  // namespace avm::sdk

#endif  // AVM_SDK_IMAGE_FAMILIES_H_
