// The binary scene form (SceneSerialize.h).
//
// Every type is described once, by an `io` function templated on the
// direction (Writer or Reader), so the two directions cannot drift apart.
// Layout: "IMGS", u32 version, then the fields in the order of the io
// functions; integers little-endian, doubles as their IEEE-754 bits, strings
// and lists as a u32 count followed by the items, enums as one byte.
#include "runtime/scene/SceneSerialize.h"

#include "runtime/math/Fingerprint.h"
#include "runtime/platform/FilePages.h"

#include <cstring>
#include <optional>
#include <utility>

namespace imagin {
namespace {

constexpr char kMagic[4] = {'I', 'M', 'G', 'S'};
constexpr int kMaxNesting = 10000;   // composites within composites

// The writers' memory of the last material written: a loop of objects with
// one material stores it once (format 3), then a flag an object.
struct LastMaterialWritten {
  bool have = false;
  Material value;
  // True when m equals, bit for bit, the last one written; else m is now it.
  bool repeats(const Material &m) {
    if (have && std::memcmp(&value, &m, sizeof(Material)) == 0) return true;
    value = m;
    have = true;
    return false;
  }
};

class Writer {
public:
  static constexpr bool reading = false;
  std::string out;
  LastMaterialWritten lastMaterial;

  // Without a sink, `out` collects every byte. With one, `out` is handed to
  // it and emptied at the end of each object once it holds a megabyte, so a
  // scene of 10^6 objects (200 MB) never sits in memory whole, nor in a
  // string that doubles up to 256 MB with the 128 MB it outgrew beside it.
  explicit Writer(const SceneByteSink *sink = nullptr) : sink_(sink) {
    if (sink_) out.reserve(kPiece + kPiece / 4);
  }

  void u8(uint8_t &v) { out.push_back(static_cast<char>(v)); }
  void u32(uint32_t &v) { le(v, 4); }
  void u64(uint64_t &v) { le(v, 8); }
  void i32(int32_t &v) {
    uint32_t u = static_cast<uint32_t>(v);
    u32(u);
  }
  void f64(double &v) {
    uint64_t bits;
    std::memcpy(&bits, &v, 8);
    u64(bits);
  }
  void flag(bool &v) {
    uint8_t x = v ? 1 : 0;
    u8(x);
  }
  void str(std::string &s) {
    uint32_t n = static_cast<uint32_t>(s.size());
    u32(n);
    out.append(s);
  }
  template <class E> void en(E &e, unsigned) {
    uint8_t x = static_cast<uint8_t>(e);
    u8(x);
  }
  bool count(uint32_t &n) {
    u32(n);
    return true;
  }
  bool ok() const { return true; }
  bool enter() { return true; }
  void leave() {
    if (sink_ && out.size() >= kPiece) flush();
  }

  // Hands what is left to the sink; false when the sink refused a piece.
  bool finish() {
    if (sink_ && !out.empty()) flush();
    return !refused_;
  }
  uint64_t written() const { return handed_ + out.size(); }

private:
  static constexpr size_t kPiece = size_t(1) << 20;

  void le(uint64_t v, int n) {
    char bytes[8];
    for (int i = 0; i < n; ++i) bytes[i] = static_cast<char>((v >> (8 * i)) & 0xff);
    out.append(bytes, size_t(n));
  }
  void flush() {
    // After a refusal the rest is counted but not handed on: the caller
    // reports the failed write, and stopping the walk midway would need a
    // check in every io function.
    if (!refused_ && !(*sink_)(out)) refused_ = true;
    handed_ += out.size();
    out.clear();
  }

  const SceneByteSink *sink_;
  uint64_t handed_ = 0;
  bool refused_ = false;
};

// Feeds every value to a Fingerprint instead of a string: the same fields,
// in the same order, as Writer.
class Digest {
public:
  static constexpr bool reading = false;
  Fingerprint print;
  LastMaterialWritten lastMaterial;

  void u8(uint8_t &v) { print.addU64(v); }
  void u32(uint32_t &v) { print.addU64(v); }
  void u64(uint64_t &v) { print.addU64(v); }
  void i32(int32_t &v) { print.addU64(uint64_t(int64_t(v))); }
  void f64(double &v) { print.addF64(v); }
  void flag(bool &v) { print.addU64(v ? 1 : 0); }
  void str(std::string &s) { print.add(s); }
  template <class E> void en(E &e, unsigned) { print.addU64(static_cast<uint64_t>(e)); }
  bool count(uint32_t &n) {
    print.addU64(n);
    return true;
  }
  bool ok() const { return true; }
  bool enter() { return true; }
  void leave() {}
};

class Reader {
public:
  static constexpr bool reading = true;
  explicit Reader(std::string_view in) : in_(in) {}
  std::string error;

  void fail(const std::string &why) {
    if (error.empty()) error = why + " at byte " + std::to_string(pos_);
    pos_ = in_.size();
  }
  bool ok() const { return error.empty(); }
  size_t left() const { return in_.size() - pos_; }

  SharedValue<Transform> interned(const Transform &t) { return transforms_(t); }
  SharedValue<Material> interned(const Material &m) { return materials_(m); }

  // The last material read, for the objects that repeat it.
  std::optional<SharedValue<Material>> lastMaterial;

  void u8(uint8_t &v) {
    v = 0;
    if (left() < 1) return fail("unexpected end of data");
    v = static_cast<uint8_t>(in_[pos_++]);
  }
  void u32(uint32_t &v) {
    v = 0;
    if (left() < 4) return fail("unexpected end of data");
    for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(static_cast<uint8_t>(in_[pos_++])) << (8 * i);
  }
  void u64(uint64_t &v) {
    v = 0;
    if (left() < 8) return fail("unexpected end of data");
    for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(static_cast<uint8_t>(in_[pos_++])) << (8 * i);
  }
  void i32(int32_t &v) {
    uint32_t u;
    u32(u);
    v = static_cast<int32_t>(u);
  }
  void f64(double &v) {
    uint64_t bits;
    u64(bits);
    std::memcpy(&v, &bits, 8);
  }
  void flag(bool &v) {
    uint8_t x;
    u8(x);
    if (x > 1) fail("a flag that is neither 0 nor 1");
    v = x == 1;
  }
  void str(std::string &s) {
    uint32_t n;
    u32(n);
    if (n > left()) return fail("a string longer than the data left");
    s.assign(in_.substr(pos_, n));
    pos_ += n;
  }
  template <class E> void en(E &e, unsigned limit) {
    uint8_t x;
    u8(x);
    if (x >= limit) return fail("an enumeration value out of range");
    e = static_cast<E>(x);
  }
  // A list count: every item takes at least one byte, so a count beyond the
  // bytes left is damage, caught before anything is allocated for it.
  bool count(uint32_t &n) {
    u32(n);
    if (ok() && n > left()) fail("a list longer than the data left");
    return ok();
  }
  bool enter() {
    if (++depth_ > kMaxNesting) {
      fail("objects nested too deep");
      return false;
    }
    return true;
  }
  // At the end of each object: the pages read so far go back to the system
  // once dropPages() was asked for and 4 MiB more have been read.
  void leave() {
    --depth_;
    if (dropping_ && pos_ - dropped_ >= kDropStep) {
      dropFilePages(in_.data() + dropped_, pos_ - dropped_);
      dropped_ = pos_;
    }
  }
  void dropPages() { dropping_ = true; }

private:
  static constexpr size_t kDropStep = size_t(4) << 20;
  std::string_view in_;
  size_t pos_ = 0;
  bool dropping_ = false;
  size_t dropped_ = 0;   // pages below it (whole ones) were given back
  SharedValueInterner<Transform> transforms_;
  SharedValueInterner<Material> materials_;
  int depth_ = 0;
};

// Reading, a list is allocated whole when its items could fill at most four
// times the bytes left (a scene of 10^5 objects is not moved twice while it
// grows); a count beyond that grows item by item, so that damaged data never
// allocates more than a few times its own size.
// V: a std::vector, an InlineVector or a HeapVector (the scene records' lists).
template <class A, class V, class F> void list(A &a, V &v, F &&each) {
  using T = typename V::value_type;
  uint32_t n = static_cast<uint32_t>(v.size());
  if (!a.count(n)) return;
  if constexpr (A::reading) {
    v.clear();
    if (uint64_t(n) * sizeof(T) <= 4 * uint64_t(a.left()) + 4096) v.reserve(n);
    for (uint32_t i = 0; i < n && a.ok(); ++i) {
      v.emplace_back();
      each(v.back());
    }
  } else {
    for (T &x : v) each(x);
  }
}

template <class A> void io(A &a, Vec3 &v) {
  a.f64(v.x);
  a.f64(v.y);
  a.f64(v.z);
}

template <class A> void io(A &a, Affine &m) {
  for (auto &row : m.m)
    for (double &x : row) a.f64(x);
}

// Most objects and texture layers have no transform: one byte then, not 24
// doubles (a field of 10^5 spheres embeds 38 MB less in its executable).
template <class A> void io(A &a, Transform &t) {
  bool identity = false;
  if constexpr (!A::reading) identity = SharedValue<Transform>::isDefaultValue(t);   // bit for bit
  a.flag(identity);
  if (identity) {
    if constexpr (A::reading) t = Transform{};
    return;
  }
  io(a, t.forward);
  io(a, t.backward);
}

template <class A> void io(A &a, SceneLoc &l) { a.u32(l.locId); }

template <class A> void io(A &a, Camera &c) {
  io(a, c.location);
  io(a, c.lookAt);
  a.f64(c.focal);
  a.f64(c.diameter);
  a.f64(c.aperture);
  bool hasFocus = c.focus.has_value();
  double focus = c.focus.value_or(0);
  a.flag(hasFocus);
  a.f64(focus);
  if constexpr (A::reading) c.focus = hasFocus ? std::optional<double>(focus) : std::nullopt;
  a.f64(c.roll);
  a.en(c.projection, 3);
  io(a, c.loc);
}

template <class A> void io(A &a, Light &l) {
  a.en(l.kind, 4);
  io(a, l.color);
  a.f64(l.intensity);
  io(a, l.location);
  io(a, l.lookAt);
  io(a, l.direction);
  a.f64(l.opening);
  a.f64(l.falloff);
  a.f64(l.dimension);
  a.f64(l.fadeDistance);
  a.f64(l.fadePower);
  a.en(l.interpolation, 3);
  io(a, l.loc);
}

template <class A> void io(A &a, ColorMap &m) {
  list(a, m.items, [&](ColorMap::Item &it) {
    a.f64(it.position);
    io(a, it.color);
  });
  a.en(m.interpolation, 3);
}

template <class A> void io(A &a, HeightMap &m) {
  list(a, m.items, [&](HeightMap::Item &it) {
    a.f64(it.position);
    a.f64(it.height);
  });
  a.en(m.interpolation, 3);
}

template <class A> void io(A &a, std::optional<Noise> &n) {
  bool has = n.has_value();
  a.flag(has);
  if (!has) {
    if constexpr (A::reading) n.reset();
    return;
  }
  if constexpr (A::reading) n.emplace();
  a.f64(n->amplitude);
  a.f64(n->periodicity);
  a.i32(n->octaves);
  a.flag(n->positive);
  a.en(n->interpolation, 3);
  a.flag(n->blur);
}

template <class A> void io(A &a, TextureFunction &f) {
  a.en(f.kind, 8);
  a.u32(f.userFunction);
  list(a, f.captures, [&](double &x) { a.f64(x); });
}

template <class A> void io(A &a, Material &m) {
  io(a, m.diffusion);
  io(a, m.specular);
  io(a, m.reflection);
  io(a, m.transparency);
  a.f64(m.angularReflectivity);
  a.f64(m.brightness);
  a.f64(m.refractionIndex);
  a.f64(m.absorptivity);
  a.f64(m.metallicity);
  a.f64(m.metallicityAngular);
}

// An out-of-line value (SharedValue.h): written as the value itself; read
// values that repeat are stored once.
template <class A, class T> void io(A &a, SharedValue<T> &v) {
  T value = v.get();
  io(a, value);
  if constexpr (A::reading) v = a.interned(value);
}

// The pattern's fields around the transform, in the order they had when they
// were the layer's own (the format kept it); read back, a pattern is stored
// for the layers that are not solid.
template <class A> void io(A &a, TextureLayer &L) {
  a.en(L.kind, 6);
  a.en(L.op, 4);
  a.en(L.side, 3);
  io(a, L.color1);
  TexturePattern read;
  // Writers only read through the reference.
  TexturePattern &p = A::reading ? read : const_cast<TexturePattern &>(L.pattern.get());
  io(a, p.color2);
  a.f64(p.width);
  io(a, p.map);
  io(a, p.function);
  io(a, p.noise);
  io(a, L.transform);
  a.str(p.file);
  a.f64(p.resolution);
  a.flag(p.mosaic);
  a.en(p.interpolation, 3);
  io(a, L.loc);
  if constexpr (A::reading)
    if (L.kind != TextureLayer::Kind::Solid) L.pattern = std::move(read);
}

template <class A> void io(A &a, BumpsLayer &L) {
  a.en(L.kind, 3);
  a.en(L.side, 3);
  io(a, L.map);
  io(a, L.function);
  io(a, L.noise);
  io(a, L.transform);
  a.str(L.file);
  a.f64(L.amplitude);
  a.f64(L.resolution);
  a.flag(L.mosaic);
  a.en(L.interpolation, 3);
  io(a, L.loc);
}

template <class A> void io(A &a, Curve2D &c) {
  a.en(c.kind, 4);
  for (double &x : c.x) a.f64(x);
  for (double &y : c.y) a.f64(y);
  io(a, c.loc);
}

template <class A> void io(A &a, Sweep &w) {
  list(a, w.curves, [&](Curve2D &c) { io(a, c); });
  list(a, w.profile, [&](std::pair<double, double> &p) {
    a.f64(p.first);
    a.f64(p.second);
  });
  a.f64(w.conicFactor);
  a.str(w.text);
  a.str(w.font);
  a.f64(w.spacing);
  a.u8(w.hAlignment);
  a.u8(w.vAlignment);
}

// Written whole, default or not (the fields were the object's own before they
// went out of line, and the format kept them); read back, stored only for the
// objects that are swept.
template <class A> void io(A &a, OutOfLine<Sweep> &v, Object::Kind kind) {
  if constexpr (A::reading) {
    Sweep w;
    io(a, w);
    if (kind == Object::Kind::Prism || kind == Object::Kind::Sor || kind == Object::Kind::Text) v = std::move(w);
  } else {
    io(a, const_cast<Sweep &>(v.get()));   // read only: the writers take their fields by reference
  }
}

template <class A> void io(A &a, Object &o) {
  if (!a.enter()) return;
  a.en(o.kind, static_cast<unsigned>(Object::Kind::Cut) + 1);
  list(a, o.points, [&](Vec3 &p) { io(a, p); });
  list(a, o.scalars, [&](double &x) { a.f64(x); });
  a.en(o.closure, 2);
  io(a, o.sweep, o.kind);
  list(a, o.children, [&](Object &c) { io(a, c); });
  io(a, o.worldFromObject);
  a.flag(o.hasMaterial);
  // The material only where it is not the default one.
  bool material = true;
  if constexpr (!A::reading) material = o.hasMaterial || !o.material.holdsDefault();
  a.flag(material);
  if (material) {
    // A material equal to the last one written is one flag (format 3).
    bool repeat = false;
    if constexpr (!A::reading) repeat = a.lastMaterial.repeats(o.material.get());
    a.flag(repeat);
    if constexpr (A::reading) {
      if (repeat && !a.lastMaterial) return a.fail("an object repeats a material before any was written");
      if (repeat) {
        o.material = *a.lastMaterial;
      } else {
        io(a, o.material);
        a.lastMaterial = o.material;
      }
    } else if (!repeat) {
      io(a, o.material);
    }
  }
  list(a, o.textures, [&](TextureLayer &L) { io(a, L); });
  list(a, o.bumps, [&](BumpsLayer &L) { io(a, L); });
  a.en(o.localBase, 2);
  a.flag(o.shadows);
  a.flag(o.sturm);
  a.i32(o.textureShader);
  a.i32(o.bumpsShader);
  io(a, o.loc);
  a.leave();
}

template <class A> void io(A &a, Fog &f) {
  a.flag(f.ground);
  io(a, f.color);
  a.f64(f.density);
  a.f64(f.threshold);
  a.f64(f.decrease);
  io(a, f.loc);
}

template <class A> void io(A &a, Scene &s) {
  bool hasCamera = s.camera.has_value();
  a.flag(hasCamera);
  if (hasCamera) {
    if constexpr (A::reading) s.camera.emplace();
    io(a, *s.camera);
  } else if constexpr (A::reading) {
    s.camera.reset();
  }
  list(a, s.lights, [&](Light &l) { io(a, l); });
  list(a, s.objects, [&](Object &o) { io(a, o); });
  a.flag(s.background.isMap);
  io(a, s.background.color);
  io(a, s.background.map);
  list(a, s.fogs, [&](Fog &f) { io(a, f); });
  Scene::Features &f = s.features;
  for (bool *b : {&f.fog, &f.groundFog, &f.transparency, &f.reflection, &f.textures, &f.bumps,
                  &f.softShadows, &f.depthOfField, &f.csg, &f.curved})
    a.flag(*b);
}

} // namespace

namespace {

void writeScene(Writer &w, const Scene &scene) {
  w.out.append(kMagic, 4);
  uint32_t version = kSceneFormatVersion;
  w.u32(version);
  // The writer only reads through the reference; io is shared with the reader.
  io(w, const_cast<Scene &>(scene));
}

} // namespace

std::string serializeScene(const Scene &scene) {
  Writer w;
  writeScene(w, scene);
  return std::move(w.out);
}

bool serializeScene(const Scene &scene, const SceneByteSink &sink, uint64_t &written) {
  Writer w(&sink);
  writeScene(w, scene);
  const bool ok = w.finish();
  written = w.written();
  return ok;
}

std::string fingerprintScene(const Scene &scene) {
  Digest d;
  uint32_t version = kSceneFormatVersion;
  d.u32(version);
  io(d, const_cast<Scene &>(scene));
  return d.print.hex();
}

bool deserializeScene(std::string_view data, Scene &scene, std::string &error, ReadBytes read) {
  if (data.size() < 8 || std::memcmp(data.data(), kMagic, 4) != 0) {
    error = "not a serialized scene";
    return false;
  }
  Reader r(data.substr(4));
  if (read == ReadBytes::DropPages && isReadOnlyFileMapping(data.data(), data.size())) r.dropPages();
  uint32_t version;
  r.u32(version);
  if (version != kSceneFormatVersion) {
    error = "scene format version " + std::to_string(version) + ", expected " +
            std::to_string(kSceneFormatVersion);
    return false;
  }
  Scene s;
  io(r, s);
  if (r.ok() && r.left() != 0) r.fail("trailing bytes");
  if (!r.ok()) {
    error = "damaged scene data: " + r.error;
    return false;
  }
  scene = std::move(s);
  return true;
}

} // namespace imagin
