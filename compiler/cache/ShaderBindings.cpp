// ShaderBindings.h: one walk over the objects, shared by both directions.
#include "compiler/cache/ShaderBindings.h"

#include <cstring>
#include <vector>

namespace imagin {

namespace {

// A texture layer's user function id. Its pattern is shared by the layers
// copied from one another (SharedValue.h's OutOfLine), so storing the id it
// already has leaves the pattern shared; storing another one copies it.
struct PatternFunctionId {
  OutOfLine<TexturePattern> &pattern;
  int64_t value() const { return pattern->function.userFunction; }
};

int64_t fieldValue(int32_t v) { return v; }
int64_t fieldValue(uint32_t v) { return v; }
int64_t fieldValue(const PatternFunctionId &f) { return f.value(); }
void storeField(int32_t &v, int64_t w) { v = static_cast<int32_t>(w); }
void storeField(uint32_t &v, int64_t w) { v = static_cast<uint32_t>(w); }
void storeField(PatternFunctionId f, int64_t w) {
  if (f.value() != int64_t(static_cast<uint32_t>(w))) f.pattern.edit().function.userFunction = static_cast<uint32_t>(w);
}

// The bound fields of one object (not its children), in a fixed order.
template <class F> void fieldsOf(Object &o, F &&field) {
  field(o.textureShader);
  field(o.bumpsShader);
  for (TextureLayer &l : o.textures) field(PatternFunctionId{l.pattern});
  for (BumpsLayer &l : o.bumps) field(l.function.userFunction);
}

// Every object, depth first (the scene's list, or an object's children).
template <class Objects, class F> void eachObject(Objects &objects, F &&visit) {
  for (Object &o : objects) {
    visit(o);
    eachObject(o.children, visit);
  }
}

std::vector<int64_t> recordOf(Object &o) {
  std::vector<int64_t> r;
  fieldsOf(o, [&](auto &&v) { r.push_back(fieldValue(v)); });
  return r;
}

void put64(std::string &out, int64_t v) { out.append(reinterpret_cast<const char *>(&v), 8); }

} // namespace

// Layout: runs of (field count n, n values, repeat count), each an int64:
// the objects of a big scene mostly repeat their neighbour's record.
std::string encodeShaderBindings(const Scene &scene) {
  std::string out;
  std::vector<int64_t> last;
  int64_t repeat = 0;
  auto flush = [&] {
    if (repeat == 0) return;
    put64(out, int64_t(last.size()));
    for (int64_t v : last) put64(out, v);
    put64(out, repeat);
  };
  eachObject(const_cast<Scene &>(scene).objects, [&](Object &o) {   // reads only
    std::vector<int64_t> r = recordOf(o);
    if (repeat > 0 && r == last) {
      ++repeat;
      return;
    }
    flush();
    last = std::move(r);
    repeat = 1;
  });
  flush();
  return out;
}

bool applyShaderBindings(std::string_view encoded, Scene &scene) {
  if (encoded.size() % 8 != 0) return false;
  std::vector<int64_t> words(encoded.size() / 8);
  std::memcpy(words.data(), encoded.data(), encoded.size());
  struct Run {
    size_t first, count;   // values at words[first, first + count)
    int64_t repeat;
  };
  std::vector<Run> runs;
  for (size_t i = 0; i < words.size();) {
    int64_t n = words[i];
    if (n < 0 || size_t(n) + 2 > words.size() - i) return false;
    int64_t repeat = words[i + 1 + size_t(n)];
    if (repeat <= 0) return false;
    runs.push_back({i + 1, size_t(n), repeat});
    i += size_t(n) + 2;
  }
  // First check that every object's record has its run's shape, then write:
  // all or nothing.
  for (int pass = 0; pass < 2; ++pass) {
    size_t run = 0;
    int64_t left = runs.empty() ? 0 : runs[0].repeat;
    bool fits = true;
    eachObject(scene.objects, [&](Object &o) {
      if (!fits) return;
      if (run >= runs.size()) {
        fits = false;
        return;
      }
      const Run &r = runs[run];
      if (pass == 0) {
        size_t n = 0;
        fieldsOf(o, [&](auto &&) { ++n; });
        fits = n == r.count;
      } else {
        size_t k = r.first;
        fieldsOf(o, [&](auto &&v) { storeField(v, words[k++]); });
      }
      if (--left == 0 && ++run < runs.size()) left = runs[run].repeat;
    });
    if (!fits || run != runs.size()) return false;
  }
  return true;
}

} // namespace imagin
