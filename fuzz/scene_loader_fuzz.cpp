// libFuzzer target: any bytes as a scene file. The loader must return a scene or one message, never
// crash, hang, leak or reach undefined behaviour (built with -fsanitize=fuzzer,address,undefined).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "drape_scene/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const drape_scene::SceneResult result = drape_scene::parseScene(text, "fuzz.json");
  if (result.ok() == !result.error.empty()) __builtin_trap();  // exactly one of a scene and a message
  return 0;
}
