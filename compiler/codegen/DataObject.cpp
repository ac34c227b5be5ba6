// The ELF64 little-endian relocatable object of DataObject.h: six sections
// (null, the data, .symtab, .strtab, .note.GNU-stack, .shstrtab) and one
// symbol besides the null one.
#include "compiler/codegen/DataObject.h"

#include <cstdint>
#include <filesystem>
#include <fstream>

namespace imagin::codegen {

namespace {

constexpr uint16_t kEmX86_64 = 62, kEmAarch64 = 183;
constexpr uint32_t kShtProgbits = 1, kShtSymtab = 2, kShtStrtab = 3;
constexpr uint64_t kShfAlloc = 2;

class Bytes {
public:
  std::string out;
  void u8(uint8_t v) { out.push_back(char(v)); }
  void u16(uint16_t v) { le(v, 2); }
  void u32(uint32_t v) { le(v, 4); }
  void u64(uint64_t v) { le(v, 8); }
  void padTo(size_t alignment) {
    while (out.size() % alignment) out.push_back('\0');
  }

private:
  void le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out.push_back(char((v >> (8 * i)) & 0xff));
  }
};

struct Section {
  uint32_t name = 0, type = 0;
  uint64_t flags = 0, offset = 0, size = 0;
  uint32_t link = 0, info = 0;
  uint64_t align = 1, entsize = 0;
};

// Appends s and its terminating NUL to a string table; returns its offset.
uint32_t addString(std::string &table, std::string_view s) {
  uint32_t at = uint32_t(table.size());
  table.append(s);
  table.push_back('\0');
  return at;
}

} // namespace

unsigned elfMachineOf(std::string_view triple) {
  std::string_view arch = triple.substr(0, triple.find('-'));
  if (arch == "x86_64") return kEmX86_64;
  if (arch == "aarch64") return kEmAarch64;
  return 0;
}

bool writeDataObject(const std::string &path, std::string_view symbol, unsigned machine, const DataSource &produce,
                     uint64_t &size, std::string &error) {
  // Layout: the 64-byte header, the data (at 64: 16-byte aligned), then the
  // tail (symbols, string tables, section headers). The data is streamed
  // first and the header, which needs the tail's offset, written over the
  // placeholder at the start once the data's size is known.
  const uint64_t dataOffset = 64;
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  const std::string placeholder(dataOffset, '\0');
  file.write(placeholder.data(), std::streamsize(placeholder.size()));
  size = 0;
  const bool produced = produce([&](std::string_view piece) {
    file.write(piece.data(), std::streamsize(piece.size()));
    size += piece.size();
    return bool(file);
  });
  if (!produced || !file) {
    file.close();
    std::error_code ec;
    std::filesystem::remove(path, ec);
    if (error.empty()) error = "cannot write " + path;
    return false;
  }

  std::string shstr(1, '\0'), str(1, '\0');
  const uint32_t dataName = addString(shstr, ".rodata." + std::string(symbol));
  const uint32_t symtabName = addString(shstr, ".symtab");
  const uint32_t strtabName = addString(shstr, ".strtab");
  const uint32_t stackName = addString(shstr, ".note.GNU-stack");   // no executable stack wanted
  const uint32_t shstrtabName = addString(shstr, ".shstrtab");
  const uint32_t symbolName = addString(str, symbol);
  Section sections[6];   // [0]: the null section

  sections[1] = {dataName, kShtProgbits, kShfAlloc, dataOffset, size, 0, 0, 16, 0};
  const uint64_t tailOffset = (dataOffset + size + 7) / 8 * 8;
  const std::string padding(tailOffset - dataOffset - size, '\0');
  Bytes tail;
  auto offset = [&] { return tailOffset + tail.out.size(); };
  // Symbols: the null symbol, then the global one (first non-local: 1).
  sections[2] = {symtabName, kShtSymtab, 0, offset(), 48, 3, 1, 8, 24};
  tail.out.append(24, '\0');
  tail.u32(symbolName);
  tail.u8(0x11);   // STB_GLOBAL << 4 | STT_OBJECT
  tail.u8(0);      // default visibility
  tail.u16(1);     // in the data section
  tail.u64(0);
  tail.u64(size);
  sections[3] = {strtabName, kShtStrtab, 0, offset(), str.size(), 0, 0, 1, 0};
  tail.out.append(str);
  sections[4] = {stackName, kShtProgbits, 0, offset(), 0, 0, 0, 1, 0};
  sections[5] = {shstrtabName, kShtStrtab, 0, offset(), shstr.size(), 0, 0, 1, 0};
  tail.out.append(shstr);
  tail.padTo(8);
  const uint64_t sectionHeaders = offset();
  for (const Section &sec : sections) {
    tail.u32(sec.name);
    tail.u32(sec.type);
    tail.u64(sec.flags);
    tail.u64(0);   // address
    tail.u64(sec.offset);
    tail.u64(sec.size);
    tail.u32(sec.link);
    tail.u32(sec.info);
    tail.u64(sec.align);
    tail.u64(sec.entsize);
  }

  Bytes head;
  for (char c : {'\x7f', 'E', 'L', 'F'}) head.u8(uint8_t(c));
  head.u8(2);   // 64-bit
  head.u8(1);   // little-endian
  head.u8(1);   // version
  head.out.append(9, '\0');
  head.u16(1);  // ET_REL
  head.u16(uint16_t(machine));
  head.u32(1);
  head.u64(0);  // entry
  head.u64(0);  // program headers: none
  head.u64(sectionHeaders);
  head.u32(0);  // flags
  head.u16(64); // header size
  head.u16(0);
  head.u16(0);
  head.u16(64); // section header size
  head.u16(6);
  head.u16(5);  // .shstrtab

  file.write(padding.data(), std::streamsize(padding.size()));
  file.write(tail.out.data(), std::streamsize(tail.out.size()));
  file.seekp(0);
  file.write(head.out.data(), std::streamsize(head.out.size()));
  if (!file.flush()) {
    file.close();
    std::error_code ec;
    std::filesystem::remove(path, ec);
    error = "cannot write " + path;
    return false;
  }
  return true;
}

bool writeDataObject(const std::string &path, std::string_view symbol, std::string_view bytes, unsigned machine,
                     std::string &error) {
  uint64_t size = 0;
  return writeDataObject(
      path, symbol, machine, [&](const DataSink &sink) { return sink(bytes); }, size, error);
}

} // namespace imagin::codegen
