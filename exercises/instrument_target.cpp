#include "exercises/instrument_target.h"

namespace exercises {

std::optional<Instrument> instrumentFromName(std::string_view name) {
  for (int i = 0; i < kInstrumentCount; ++i)
    if (kInstrumentNames[static_cast<std::size_t>(i)] == name) return static_cast<Instrument>(i);
  return std::nullopt;
}

}  // namespace exercises
