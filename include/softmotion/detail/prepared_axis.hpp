// softmotion — room for one axis's set-up between step 1 and step 2 (not API).
#pragma once

#include <cstddef>

namespace softmotion::detail {

/// Opaque storage for one axis's prepared problem (src/solver/prepared.hpp: the
/// brake pre-profile, the relative problem after it, its tolerances). The N-axis
/// layer keeps it from step 1 to step 2, which would otherwise set the axis up
/// again for every duration it tries (a twentieth of a synchronised calculation;
/// a brake start computes two candidate enumerations there).
struct PreparedAxis {
  static constexpr std::size_t kBytes = 320;
  alignas(double) unsigned char bytes[kBytes];
  bool ready = false;  ///< set by step 1 when it prepared the axis (not for its rest-to-rest lane)
};

}  // namespace softmotion::detail
