// Symbol lookup in the firmware ELF (libelf), e.g. __heap_start for the stack
// measurement.
//
//   std::optional<uint32_t> a = lmsim::elf_symbol("linemaster.elf", "__heap_start");
#pragma once
#include <stdint.h>

#include <optional>
#include <string>

namespace lmsim {

std::optional<uint32_t> elf_symbol(const std::string& elf_path, const std::string& name);

}  // namespace lmsim
