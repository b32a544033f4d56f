// libFuzzer target for one mesh reader (RELIEFSEG_FUZZ_FORMAT): any input must either load as a
// valid mesh or throw InvalidInput, within the fuzzer's time and memory limits.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const reliefseg::BuiltMesh built = reliefseg::read_mesh_from_memory(
        bytes, reliefseg::MeshFormat::RELIEFSEG_FUZZ_FORMAT, "fuzz");
    // Walk the connectivity so a broken mesh shows up here, not later.
    for (reliefseg::Vertex v : built.mesh.vertices()) (void)built.mesh.valence(v);
  } catch (const reliefseg::InvalidInput&) {
  }
  return 0;
}
