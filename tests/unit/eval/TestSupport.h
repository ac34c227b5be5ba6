// Shared helpers of the evaluator tests: a context whose errors, warnings
// and prints are captured for the assertions.
#pragma once

#include "runtime/abi/ScriptContext.h"
#include "runtime/scene/SceneBuilder.h"

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace imagin::test {

struct Report {
  uint32_t loc;
  std::string message;
};

struct Captured {
  std::vector<Report> errors, warnings;
  std::ostringstream out;

  ErrorSink sink() {
    ErrorSink s;
    s.error = [this](uint32_t loc, std::string_view m) { errors.push_back({loc, std::string(m)}); };
    s.warning = [this](uint32_t loc, std::string_view m) { warnings.push_back({loc, std::string(m)}); };
    return s;
  }
  ContextPtr context(ContextOptions o = {}) {
    o.sink = sink();
    o.out = &out;
    return createContext(o);
  }
  std::string firstError() const { return errors.empty() ? std::string("(no error)") : errors[0].message; }
};

// The events of `material { 0.75, 0.25, 0, 0 }` inside the object being
// built: the one material a loop of objects repeats.
inline void loopMaterial(SceneBuilder &b) {
  b.begin(NodeKind::Material, Field::MaterialField, 1);
  b.color(Field::Diffusion, 0.75, 0.75, 0.75, 1);
  b.color(Field::Specular, 0.25, 0.25, 0.25, 1);
  b.color(Field::Reflection, 0, 0, 0, 1);
  b.color(Field::Transparency, 0, 0, 0, 1);
  b.end();
}

} // namespace imagin::test
