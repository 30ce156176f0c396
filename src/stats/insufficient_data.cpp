// Message formatting for InsufficientData.
#include "stats/insufficient_data.hpp"

namespace rainslide::stats {

InsufficientData::InsufficientData(const std::string& fit, std::size_t given, std::size_t needed,
                                   const std::string& unit)
    : std::runtime_error(fit + ": " + std::to_string(given) + " " + unit + " given, at least " +
                         std::to_string(needed) + " needed"),
      given_(given),
      needed_(needed) {}

}  // namespace rainslide::stats
