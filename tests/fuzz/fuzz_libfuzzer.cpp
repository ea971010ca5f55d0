// libFuzzer main for one target, chosen at compile time (RINGSIDE_FUZZ_TARGET = bvh, gltf, xml or bout).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ringside::fuzz::RINGSIDE_FUZZ_TARGET(data, size);
  return 0;
}
