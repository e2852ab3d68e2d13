#include "sim/elf_symbols.h"

#include <fcntl.h>
#include <gelf.h>
#include <libelf.h>
#include <unistd.h>

#include <cstring>

namespace lmsim {

std::optional<uint32_t> elf_symbol(const std::string& elf_path, const std::string& name) {
  if (elf_version(EV_CURRENT) == EV_NONE) return std::nullopt;
  const int fd = open(elf_path.c_str(), O_RDONLY);
  if (fd < 0) return std::nullopt;
  std::optional<uint32_t> found;
  Elf* elf = elf_begin(fd, ELF_C_READ, nullptr);
  for (Elf_Scn* scn = nullptr; elf && !found && (scn = elf_nextscn(elf, scn)) != nullptr;) {
    GElf_Shdr shdr;
    if (!gelf_getshdr(scn, &shdr) || shdr.sh_type != SHT_SYMTAB) continue;
    Elf_Data* data = elf_getdata(scn, nullptr);
    const size_t count = shdr.sh_entsize ? shdr.sh_size / shdr.sh_entsize : 0;
    for (size_t i = 0; data && i < count; ++i) {
      GElf_Sym sym;
      if (!gelf_getsym(data, static_cast<int>(i), &sym)) continue;
      const char* n = elf_strptr(elf, shdr.sh_link, sym.st_name);
      if (n && name == n) {
        found = static_cast<uint32_t>(sym.st_value);
        break;
      }
    }
  }
  if (elf) elf_end(elf);
  close(fd);
  return found;
}

}  // namespace lmsim
