// libFuzzer target for one annotation reader or the .npy reader (RELIEFSEG_FUZZ_READER:
// parse_spots, parse_curves, parse_labels or parse_npy): any input must either parse or throw
// InvalidInput, within the fuzzer's time and memory limits.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "reliefseg/core/annotations.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/core/npy.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)reliefseg::RELIEFSEG_FUZZ_READER(text, "fuzz");
  } catch (const reliefseg::InvalidInput&) {
  }
  return 0;
}
