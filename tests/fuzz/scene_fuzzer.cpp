// Fuzzes the scene parser: any text through scene::resolve_text, and a scene it accepts through
// the geometry checks of run::validate_scene. Bad input must come back as errors with a path and a
// reason, never as a crash, an exception or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "solver/run/run.h"
#include "solver/scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace twinmix;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const scene::Resolution r = scene::resolve_text(text);
  const std::string message = scene::format_errors(r.errors);
  if (!r.ok() && message.empty()) std::abort();  // refused without saying why
  if (r.ok()) {
    // What resolve() fills in, resolve() accepts: the resolved scene is what runs and is hashed.
    if (!scene::resolve(r.scene.resolved).ok()) std::abort();
    const scene::Resolution checked = run::validate_scene(r.scene.resolved);
    for (const auto& e : checked.errors) {
      if (e.reason.empty()) std::abort();
    }
  }
  return 0;
}
