// The scene reader: any bytes as a scene file are parsed and checked (engine, specimen, loading
// sections), never built: a scene that passes is what `kolsky run` would accept.
#include "fuzz_input.hpp"
#include "io/input_error.hpp"
#include "run/scene_run.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = kolsky::fuzz::as_file(data, size, "scene.toml");
  try {
    (void)kolsky::parse_scene(path);
  } catch (const kolsky::InputError&) {
  }
  return 0;
}
