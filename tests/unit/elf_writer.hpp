// A small ELF writer for tests: builds ELF32 executables (segments, symbols) from <elf.h> structs,
// and lets a test break any header field to produce a bad input.
//
// Layout: ELF header, program headers, segment bytes, then .symtab/.strtab/.shstrtab and the
// section headers (only when there are symbols). Big-endian output byte-swaps every header field.
#pragma once

#include <elf.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace gap8::test {

struct ElfSegment {
  uint32_t paddr = 0;
  uint32_t vaddr = 0;
  std::vector<uint8_t> bytes;  ///< p_filesz = bytes.size()
  uint32_t memsz = 0;          ///< 0: same as bytes.size()
  uint32_t type = PT_LOAD;
};

struct ElfSymbol {
  std::string name;
  uint32_t value = 0;
  uint32_t size = 0;
  unsigned type = STT_FUNC;
  uint16_t shndx = 1;  ///< any defined section (SHN_UNDEF = 0 and SHN_ABS are filtered by the loader)
};

/// Little-endian instruction words as bytes.
inline std::vector<uint8_t> words_le(std::initializer_list<uint32_t> words) {
  std::vector<uint8_t> out;
  for (uint32_t w : words)
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(w >> (8 * i)));
  return out;
}

class ElfWriter {
 public:
  uint32_t entry = 0x1C000000;
  uint16_t machine = EM_RISCV;
  uint16_t type = ET_EXEC;
  bool big_endian = false;
  std::vector<ElfSegment> segments;
  std::vector<ElfSymbol> symbols;

  std::vector<uint8_t> bytes() const {
    const bool syms = !symbols.empty();
    std::vector<uint8_t> out(sizeof(Elf32_Ehdr) + segments.size() * sizeof(Elf32_Phdr), 0);
    std::vector<Elf32_Phdr> ph;
    for (const ElfSegment& s : segments) {
      Elf32_Phdr p{};
      p.p_type = s.type;
      p.p_offset = static_cast<uint32_t>(out.size());
      p.p_vaddr = s.vaddr != 0 ? s.vaddr : s.paddr;
      p.p_paddr = s.paddr;
      p.p_filesz = static_cast<uint32_t>(s.bytes.size());
      p.p_memsz = s.memsz != 0 ? s.memsz : p.p_filesz;
      p.p_flags = PF_R | PF_W | PF_X;
      p.p_align = 4;
      out.insert(out.end(), s.bytes.begin(), s.bytes.end());
      while (out.size() % 4) out.push_back(0);
      ph.push_back(p);
    }
    std::vector<Elf32_Shdr> sh;
    uint16_t shstrndx = 0;
    if (syms) {
      std::string strtab(1, '\0'), shstrtab(1, '\0');
      std::vector<Elf32_Sym> st(1);  // index 0: the null symbol
      for (const ElfSymbol& s : symbols) {
        Elf32_Sym e{};
        e.st_name = static_cast<uint32_t>(strtab.size());
        strtab += s.name;
        strtab += '\0';
        e.st_value = s.value;
        e.st_size = s.size;
        e.st_info = static_cast<unsigned char>(ELF32_ST_INFO(STB_GLOBAL, s.type));
        e.st_shndx = s.shndx;
        st.push_back(e);
      }
      auto add_name = [&shstrtab](const char* n) {
        uint32_t off = static_cast<uint32_t>(shstrtab.size());
        shstrtab += n;
        shstrtab += '\0';
        return off;
      };
      uint32_t n_symtab = add_name(".symtab"), n_strtab = add_name(".strtab"), n_shstrtab = add_name(".shstrtab");
      sh.resize(4);  // null, .symtab, .strtab, .shstrtab
      sh[1].sh_name = n_symtab;
      sh[1].sh_type = SHT_SYMTAB;
      sh[1].sh_offset = static_cast<uint32_t>(out.size());
      sh[1].sh_size = static_cast<uint32_t>(st.size() * sizeof(Elf32_Sym));
      sh[1].sh_link = 2;
      sh[1].sh_info = 1;
      sh[1].sh_entsize = sizeof(Elf32_Sym);
      sh[1].sh_addralign = 4;
      for (Elf32_Sym e : st) append(out, swap(e));
      sh[2].sh_name = n_strtab;
      sh[2].sh_type = SHT_STRTAB;
      sh[2].sh_offset = static_cast<uint32_t>(out.size());
      sh[2].sh_size = static_cast<uint32_t>(strtab.size());
      sh[2].sh_addralign = 1;
      out.insert(out.end(), strtab.begin(), strtab.end());
      sh[3].sh_name = n_shstrtab;
      sh[3].sh_type = SHT_STRTAB;
      sh[3].sh_offset = static_cast<uint32_t>(out.size());
      sh[3].sh_size = static_cast<uint32_t>(shstrtab.size());
      sh[3].sh_addralign = 1;
      out.insert(out.end(), shstrtab.begin(), shstrtab.end());
      while (out.size() % 4) out.push_back(0);
      shstrndx = 3;
    }
    Elf32_Ehdr eh{};
    std::memcpy(eh.e_ident, ELFMAG, SELFMAG);
    eh.e_ident[EI_CLASS] = ELFCLASS32;
    eh.e_ident[EI_DATA] = big_endian ? ELFDATA2MSB : ELFDATA2LSB;
    eh.e_ident[EI_VERSION] = EV_CURRENT;
    eh.e_type = type;
    eh.e_machine = machine;
    eh.e_version = EV_CURRENT;
    eh.e_entry = entry;
    eh.e_phoff = segments.empty() ? 0 : sizeof(Elf32_Ehdr);
    eh.e_ehsize = sizeof(Elf32_Ehdr);
    eh.e_phentsize = sizeof(Elf32_Phdr);
    eh.e_phnum = static_cast<uint16_t>(segments.size());
    eh.e_shentsize = sizeof(Elf32_Shdr);
    if (syms) {
      eh.e_shoff = static_cast<uint32_t>(out.size());
      eh.e_shnum = static_cast<uint16_t>(sh.size());
      eh.e_shstrndx = shstrndx;
      for (Elf32_Shdr s : sh) append(out, swap(s));
    }
    Elf32_Ehdr seh = swap(eh);
    std::memcpy(out.data(), &seh, sizeof seh);
    for (size_t i = 0; i < ph.size(); ++i) {
      Elf32_Phdr p = swap(ph[i]);
      std::memcpy(out.data() + sizeof(Elf32_Ehdr) + i * sizeof(Elf32_Phdr), &p, sizeof p);
    }
    return out;
  }

 private:
  template <typename T>
  static void append(std::vector<uint8_t>& out, const T& v) {
    const auto* p = reinterpret_cast<const uint8_t*>(&v);
    out.insert(out.end(), p, p + sizeof(T));
  }
  template <typename T>
  void sw(T& v) const {
    if (!big_endian) return;
    if constexpr (sizeof(T) == 2) v = static_cast<T>(__builtin_bswap16(static_cast<uint16_t>(v)));
    if constexpr (sizeof(T) == 4) v = static_cast<T>(__builtin_bswap32(static_cast<uint32_t>(v)));
  }
  Elf32_Ehdr swap(Elf32_Ehdr e) const {
    sw(e.e_type), sw(e.e_machine), sw(e.e_version), sw(e.e_entry), sw(e.e_phoff), sw(e.e_shoff);
    sw(e.e_flags), sw(e.e_ehsize), sw(e.e_phentsize), sw(e.e_phnum), sw(e.e_shentsize), sw(e.e_shnum);
    sw(e.e_shstrndx);
    return e;
  }
  Elf32_Phdr swap(Elf32_Phdr p) const {
    sw(p.p_type), sw(p.p_offset), sw(p.p_vaddr), sw(p.p_paddr), sw(p.p_filesz), sw(p.p_memsz);
    sw(p.p_flags), sw(p.p_align);
    return p;
  }
  Elf32_Shdr swap(Elf32_Shdr s) const {
    sw(s.sh_name), sw(s.sh_type), sw(s.sh_flags), sw(s.sh_addr), sw(s.sh_offset), sw(s.sh_size);
    sw(s.sh_link), sw(s.sh_info), sw(s.sh_addralign), sw(s.sh_entsize);
    return s;
  }
  Elf32_Sym swap(Elf32_Sym s) const {
    sw(s.st_name), sw(s.st_value), sw(s.st_size), sw(s.st_shndx);
    return s;
  }
};

/// A per-test temporary directory, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "gap8sim_test_XXXXXX").string();
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    if (mkdtemp(buf.data()) != nullptr) path_ = buf.data();
  }
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  std::string write(const std::string& name, const std::vector<uint8_t>& bytes) const {
    std::filesystem::path p = path_ / name;
    std::ofstream f(p, std::ios::binary);
    f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return p.string();
  }
  std::string write(const std::string& name, const std::string& text) const {
    return write(name, std::vector<uint8_t>(text.begin(), text.end()));
  }

 private:
  std::filesystem::path path_;
};

}  // namespace gap8::test
